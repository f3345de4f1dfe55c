// output_folder.h — the output folder appears complete or not at all.
//
// Files are written into a sibling temporary folder (DIR.interlock-tmp-PID) which is then
// renamed to DIR. An existing DIR is replaced only with `force`, and only after the new
// folder is complete (the old one is moved aside, the new one renamed in, the old removed).
// A failure removes the temporary folder and leaves DIR as it was. SIGINT, SIGTERM, SIGHUP
// and SIGQUIT are held while the folder is written and take effect after it (a Ctrl-C
// there leaves the finished folder, not a temporary one).
#pragma once

#include <string>
#include <vector>

#include "interlock/result.h"

namespace interlock {

struct OutputFile {
  std::string name;   ///< relative to the folder
  std::string bytes;
};

/// Before any work: DIR must not exist unless `force` (InvalidArgument), and its nearest
/// existing ancestor must be a folder (OutputFailure); missing parents are made on writing.
Status check_output_folder(const std::string& dir, bool force);

Status write_output_folder(const std::string& dir, const std::vector<OutputFile>& files, bool force);

}  // namespace interlock
