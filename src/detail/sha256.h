// sha256.h — SHA-256 (FIPS 180-4) of a file, for the provenance in assembly.json.
#pragma once

#include <optional>
#include <string>

namespace interlock::detail {

/// Lower-case hex digest of `bytes`.
std::string sha256_hex(const std::string& bytes);
/// Of a file's contents; nullopt when it cannot be read.
std::optional<std::string> sha256_file(const std::string& path);

}  // namespace interlock::detail
