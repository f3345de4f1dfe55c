// verify_command.h — `interlock verify DIR`: the exact verifier on an output folder.
#pragma once

#include <iosfwd>
#include <string>

namespace interlock::cli {

/// Reads DIR/assembly.json, checks that every part file is there and runs the verifier
/// (group size and build volume as recorded). Prints one verdict line (or JSON) on `out`,
/// the failure on `err`; returns the exit status: 0 verified, 2 unreadable folder, 3 not
/// verified.
int run_verify(const std::string& dir, bool json, std::ostream& out, std::ostream& err);

}  // namespace interlock::cli
