// parse_args.h — command line to options; the only place that knows the flag spellings.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "interlock/result.h"

namespace interlock::cli {

/// The most --threads accepts.
constexpr unsigned kMaxThreads = 64;

struct CliOptions {
  bool help = false;
  bool version = false;
  bool check = false;  ///< load, validate, print the input report, stop
  bool json = false;   ///< report as JSON on stdout
  bool quiet = false;  ///< no warnings or progress on stderr
  bool list_printers = false;  ///< --printer list: print the presets and stop
  unsigned threads = 0;        ///< --threads: at most this many threads at once (0: the default)
  PipelineOptions pipeline;  ///< input path and every stage's options
};

/// Parses argv; unknown options and bad values are ErrorCode::InvalidArgument.
Result<CliOptions> parse_args(int argc, const char* const* argv);

/// "250x210x220" (mm, positive) or nothing.
std::optional<std::array<double, 3>> parse_build_volume(const std::string& text);

/// "12345" (decimal digits, 0 to 2^64 - 1) or nothing: no sign, no wrap, no clamping
/// (--seed and --threads: CLI11 would wrap "-5" and clamp 2^64 silently).
std::optional<uint64_t> parse_whole_number(const std::string& text);

/// CLI11's parse error as our messages read: an unknown option with the nearest one ("did
/// you mean --parts?"), a second INPUT, a missing value, an option given twice, a value
/// that does not convert. Anything else as it came.
std::string usage_message(const std::string& what, const std::vector<std::string>& options);

/// The man-page style text printed by --help.
const char* help_text();

/// Every long option the parser accepts (tests check that --help documents each one).
std::vector<std::string> long_option_names();

}  // namespace interlock::cli
