#include "cli/parse_args.h"

#include <CLI/CLI.hpp>

#include <cmath>

namespace interlock::cli {
namespace {

struct Parser {
  CLI::App app{"interlock", "interlock"};
  CliOptions opts;
  std::string unit = "mm";
  bool no_repair = false;

  Parser() {
    app.set_help_flag();  // our own --help text, see help_text.cpp
    app.allow_extras(false);
    app.add_flag("-h,--help", opts.help);
    app.add_flag("--version", opts.version);
    app.add_flag("--check", opts.check);
    app.add_flag("--json", opts.json);
    app.add_flag("-q,--quiet", opts.quiet);
    app.add_option("--unit", unit);
    app.add_option("--scale", opts.load.scale);
    app.add_flag("--no-repair", no_repair);
    app.add_option("input", opts.input);
  }
};

}  // namespace

std::vector<std::string> long_option_names() {
  Parser p;
  std::vector<std::string> names;
  for (const CLI::Option* o : p.app.get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  }
  return names;
}

Result<CliOptions> parse_args(int argc, const char* const* argv) {
  Parser p;
  try {
    p.app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    return make_error(ErrorCode::InvalidArgument, what);
  }
  CliOptions opts = p.opts;
  if (opts.help || opts.version) return opts;
  auto unit = parse_unit(p.unit);
  if (!unit)
    return make_error(ErrorCode::InvalidArgument, "--unit must be one of mm, cm, m, in (got '" + p.unit + "')");
  opts.load.unit = *unit;
  if (!std::isfinite(opts.load.scale) || opts.load.scale <= 0)
    return make_error(ErrorCode::InvalidArgument, "--scale must be a positive finite number");
  opts.load.repair = !p.no_repair;
  if (opts.input.empty()) return make_error(ErrorCode::InvalidArgument, "no input file given (see --help)");
  return opts;
}

}  // namespace interlock::cli
