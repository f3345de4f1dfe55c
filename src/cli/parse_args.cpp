#include "cli/parse_args.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "interlock/format_mm.h"

namespace interlock::cli {
namespace {

struct Parser {
  CLI::App app{"interlock", "interlock"};
  CliOptions opts;
  std::string unit = "mm";
  bool no_repair = false;
  bool no_deform = false;
  bool no_seams = false;
  bool reproducible = false;  // the default since timings left assembly.json; kept for scripts
  std::string build_volume;
  std::string printer;
  double margin = kDefaultMarginMm;
  std::string csg = "auto";
  std::string seed;     // both read by parse_whole_number: CLI11 wraps "-5" and clamps
  std::string threads;  // 2^64 silently

  Parser() {
    app.set_help_flag();  // our own --help text, see help_text.cpp
    app.allow_extras(false);
    app.add_flag("-h,--help", opts.help);
    app.add_flag("--version", opts.version);
    app.add_flag("--check", opts.check);
    app.add_flag("--json", opts.json);
    app.add_flag("-q,--quiet", opts.quiet);
    PipelineOptions& p = opts.pipeline;
    app.add_option("--unit", unit);
    app.add_option("--scale", p.load.scale);
    app.add_option("--longest", p.load.fit_longest_mm);
    app.add_flag("--no-repair", no_repair);
    app.add_option("--resolution", p.grid.resolution);
    app.add_option("--voxel-size", p.grid.voxel_size_mm);
    app.add_option("--subsamples", p.grid.subsamples_per_axis);
    app.add_option("--size-trials", p.grid.size_trials);
    app.add_option("--max-voxels", p.grid.max_voxels);
    app.add_option("--seed", seed);
    app.add_option("--tiny-volume", p.grid.sample.tiny_volume);
    app.add_option("--internal-min-volume", p.classify.internal_min_volume);
    app.add_option("--tiny-contact", p.classify.tiny_contact);
    app.add_flag("--no-deform", no_deform);
    app.add_option("--parts", p.extraction.parts);
    app.add_option("--group-size", p.extraction.group_size);
    app.add_option("--build-volume", build_volume);
    app.add_option("--printer", printer);
    app.add_option("--margin", margin);
    p.extraction.time_limit_s = kDefaultTimeLimitS;
    app.add_option("--time-limit", p.extraction.time_limit_s);
    app.add_flag("--no-seams", no_seams);
    app.add_option("--clearance", p.solids.clearance_mm);
    app.add_option("--csg", csg);
    app.add_option("-o,--output", p.output_dir);
    app.add_flag("--force", p.force);
    app.add_flag("--reproducible", reproducible);
    app.add_flag("--timings", p.write_timings);
    app.add_option("--dump-dir", p.dump_dir);
    app.add_option("--threads", threads);
    app.add_option("input", p.input);
  }
};

}  // namespace

std::optional<std::array<double, 3>> parse_build_volume(const std::string& text) {
  std::array<double, 3> v{};
  size_t pos = 0;
  for (int a = 0; a < 3; ++a) {
    if (a > 0) {
      if (pos >= text.size() || (text[pos] != 'x' && text[pos] != 'X')) return std::nullopt;
      ++pos;
    }
    const char* begin = text.c_str() + pos;
    char* end = nullptr;
    v[size_t(a)] = std::strtod(begin, &end);
    if (end == begin || !std::isfinite(v[size_t(a)]) || v[size_t(a)] <= 0) return std::nullopt;
    pos += size_t(end - begin);
  }
  if (pos != text.size()) return std::nullopt;
  return v;
}

/// A whole number as typed: decimal digits only, 0 to 2^64 - 1.
std::optional<uint64_t> parse_whole_number(const std::string& text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  for (char c : text)
    if (c < '0' || c > '9') return std::nullopt;
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

namespace {

/// Edit distance (insertions, deletions, substitutions) between two short strings.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string usage_message(const std::string& what, const std::vector<std::string>& options) {
  const auto starts = [&](const std::string& p) { return what.rfind(p, 0) == 0; };
  // "The following argument(s) was/were not expected: X [Y ...]"
  if (starts("The following argument")) {
    // The unknown option first, if any (CLI11 lists "--part 3" as "3 --part").
    const size_t colon = what.find(": ");
    std::string first, list = colon == std::string::npos ? std::string() : what.substr(colon + 2);
    for (size_t at = 0; at < list.size();) {
      const size_t end = std::min(list.find(' ', at), list.size());
      const std::string token = list.substr(at, end - at);
      if (first.empty() || (token.rfind("-", 0) == 0 && first.rfind("-", 0) != 0)) first = token;
      at = end + 1;
    }
    if (first.rfind("-", 0) == 0) {
      const std::string name = first.substr(0, first.find('='));
      std::string best;
      size_t best_distance = 3;  // at most two edits away, and closer than the others
      for (const std::string& o : options)
        if (const size_t dist = edit_distance(name, o); dist < best_distance) best_distance = dist, best = o;
      // Or the one option it begins ("--out": --output).
      if (best.empty() && name.size() >= 4) {
        std::vector<std::string> begun;
        for (const std::string& o : options)
          if (o.rfind(name, 0) == 0) begun.push_back(o);
        if (begun.size() == 1) best = begun.front();
      }
      return "unknown option " + name + (best.empty() ? "" : "; did you mean " + best + "?") + " (see --help)";
    }
    if (!first.empty()) return "unexpected argument '" + first + "': interlock takes one INPUT file (see --help)";
  }
  const size_t colon = what.find(": ");
  const std::string option = colon == std::string::npos ? std::string() : what.substr(0, colon);
  if (option.rfind("--", 0) == 0 || option.rfind("-o", 0) == 0) {
    const std::string rest = what.substr(colon + 2);
    // "--parts: 1 required INT missing"
    if (rest.find("required") != std::string::npos && rest.find("missing") != std::string::npos)
      return option + " needs a value (see --help)";
    // "--longest: At Most 1 required but received 2"
    if (rest.rfind("At Most 1 required but received ", 0) == 0)
      return option + " is given " + rest.substr(std::string("At Most 1 required but received ").size()) +
             " times; give it once";
  }
  // "Could not convert: --parts = 99999999999"
  const std::string prefix = "Could not convert: ";
  if (const size_t eq = what.find(" = "); starts(prefix) && eq != std::string::npos)
    return what.substr(prefix.size(), eq - prefix.size()) + ": '" + what.substr(eq + 3) +
           "' is not a value it takes (see --help)";
  return what;
}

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
    return make_error(ErrorCode::InvalidArgument, usage_message(e.what(), long_option_names()));
  }
  CliOptions opts = p.opts;
  opts.pipeline.auto_parts = p.app.count("--parts") == 0;
  opts.pipeline.auto_resolution = p.app.count("--resolution") == 0 && p.app.count("--voxel-size") == 0;
  // Both automatic: a fifth more, held back for the closest attempt's second try.
  if (opts.pipeline.auto_parts && opts.pipeline.auto_resolution && p.app.count("--time-limit") == 0)
    opts.pipeline.extraction.time_limit_s = kDefaultAutoTimeLimitS;
  if (opts.help || opts.version) return opts;
  auto unit = parse_unit(p.unit);
  if (!unit)
    return make_error(ErrorCode::InvalidArgument, "--unit must be one of mm, cm, m, in (got '" + p.unit + "')");
  PipelineOptions& po = opts.pipeline;
  po.load.unit = *unit;
  auto bad = [](const std::string& what) { return make_error(ErrorCode::InvalidArgument, what); };
  if (p.app.count("--seed")) {
    const auto seed = parse_whole_number(p.seed);
    if (!seed) return bad("--seed must be a whole number from 0 to 18446744073709551615 (got '" + p.seed + "')");
    po.grid.seed = *seed;
  }
  if (p.app.count("--threads")) {
    const auto n = parse_whole_number(p.threads);
    if (!n || *n < 1 || *n > kMaxThreads)
      return bad("--threads must be a whole number from 1 to " + std::to_string(kMaxThreads) + " (got '" + p.threads + "')");
    opts.threads = unsigned(*n);
  }
  if (!std::isfinite(po.load.scale) || po.load.scale <= 0) return bad("--scale must be a positive finite number");
  if (!std::isfinite(po.load.fit_longest_mm) || po.load.fit_longest_mm < 0)
    return bad("--longest must be a positive number of mm");
  po.load.repair = !p.no_repair;
  po.deform.enabled = !p.no_deform;
  po.seams.enabled = !p.no_seams;
  if (p.reproducible && po.write_timings)
    return bad("give --timings or --reproducible, not both (timings in assembly.json make every run's folder different)");
  if (po.grid.resolution < 2 || po.grid.resolution > 1000) return bad("--resolution must be between 2 and 1000");
  if (!(po.grid.voxel_size_mm >= 0) || !std::isfinite(po.grid.voxel_size_mm))
    return bad("--voxel-size must be a positive number of mm");
  if (po.grid.subsamples_per_axis < 1 || po.grid.subsamples_per_axis > 16) return bad("--subsamples must be between 1 and 16");
  if (po.grid.size_trials < 1 || po.grid.size_trials > 1000) return bad("--size-trials must be between 1 and 1000");
  if (po.grid.max_voxels < 8 || po.grid.max_voxels > (int64_t(1) << 32))
    return bad("--max-voxels must be between 8 and 4294967296");
  auto fraction = [](double v) { return std::isfinite(v) && v >= 0 && v <= 1; };
  if (!fraction(po.grid.sample.tiny_volume)) return bad("--tiny-volume must be between 0 and 1");
  if (!fraction(po.classify.internal_min_volume)) return bad("--internal-min-volume must be between 0 and 1");
  if (!fraction(po.classify.tiny_contact)) return bad("--tiny-contact must be between 0 and 1");
  if (po.extraction.parts < 2 || po.extraction.parts > 1000) return bad("--parts must be between 2 and 1000");
  if (po.extraction.group_size < 3 || po.extraction.group_size > 16) return bad("--group-size must be between 3 and 16");
  if (!std::isfinite(po.extraction.time_limit_s) || po.extraction.time_limit_s <= 0)
    return bad("--time-limit must be a positive number of seconds");
  // The build volume: a printer preset, a custom size, or the default; less the margin on
  // every side. "--printer none" runs without a limit.
  if (p.printer == "list") {
    opts.list_printers = true;
    return opts;
  }
  if (!std::isfinite(p.margin) || p.margin < 0) return bad("--margin must be a number of mm, 0 or more");
  if (!p.printer.empty() && !p.build_volume.empty()) return bad("give --printer or --build-volume, not both");
  BuildVolumeSource& src = po.build_volume_source;
  if (p.printer == "none") {
    src = {};
  } else if (!p.printer.empty()) {
    const PrinterPreset* preset = find_printer(p.printer);
    if (!preset) return bad("unknown printer '" + p.printer + "' (see --printer list, or give --build-volume XxYxZ)");
    src = {preset->name, preset->volume_mm, p.margin};
  } else if (!p.build_volume.empty()) {
    auto v = parse_build_volume(p.build_volume);
    if (!v) return bad("--build-volume must be XxYxZ in mm, e.g. 250x210x220 (got '" + p.build_volume + "')");
    src = {"custom", *v, p.margin};
  } else {
    src = {"default", {kDefaultBuildVolumeMm, kDefaultBuildVolumeMm, kDefaultBuildVolumeMm}, p.margin};
  }
  if (!src.printer.empty()) {
    for (int a = 0; a < 3; ++a) {
      po.build_volume_mm[size_t(a)] = src.printer_mm[size_t(a)] - 2 * src.margin_mm;
      if (po.build_volume_mm[size_t(a)] <= 0)
        return bad("--margin " + format_mm(src.margin_mm) + " mm on each side leaves no room in the build volume (" +
                   format_mm(src.printer_mm[size_t(a)]) + " mm along one axis)");
    }
  }
  if (!std::isfinite(po.solids.clearance_mm) || po.solids.clearance_mm < 0)
    return bad("--clearance must be a number of mm, 0 or more");
  if (!parse_csg_method(p.csg, po.csg)) return bad("--csg must be one of auto, epick, epeck, nef (got '" + p.csg + "')");
  if (po.input.empty()) return bad("no input file given (see --help)");
  return opts;
}

}  // namespace interlock::cli
