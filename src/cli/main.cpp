// main.cpp — parse, run, print, map errors to exit codes. No algorithm lives here.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <string>

#include "cli/parse_args.h"
#include "cli/print_report.h"
#include "cli/verify_command.h"
#include "interlock/load_mesh.h"
#include "interlock/mesh_report_json.h"
#include "interlock/parallel.h"
#include "interlock/pipeline.h"
#include "interlock/timer.h"

namespace {

int run(int argc, char** argv) {
  using namespace interlock;
  // `interlock verify DIR [--json]`: the verifier on an output folder.
  if (argc >= 2 && std::string(argv[1]) == "verify") {
    std::string dir;
    bool json = false;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--json") json = true;
      else if (dir.empty() && a.rfind("-", 0) != 0) dir = a;
      else {
        std::cerr << "error: usage: interlock verify DIR [--json] (unexpected '" << a << "')\n";
        return 1;
      }
    }
    if (dir.empty()) {
      std::cerr << "error: usage: interlock verify DIR [--json]\n";
      return 1;
    }
    return cli::run_verify(dir, json, std::cout, std::cerr);
  }
  auto parsed = cli::parse_args(argc, argv);
  if (!parsed) {
    std::cerr << "error: " << parsed.error().message << "\n";
    return exit_code(parsed.error().code);
  }
  const cli::CliOptions& opts = parsed.value();
  if (opts.threads > 0) set_worker_count(opts.threads);
  if (opts.help) {
    std::cout << cli::help_text();
    return 0;
  }
  if (opts.list_printers) {
    std::printf("%-10s %-30s %s\n", "name", "printer", "build volume (mm)");
    for (const PrinterPreset& p : printer_presets())
      std::printf("%-10s %-30s %g x %g x %g\n", p.name, p.model, p.volume_mm[0], p.volume_mm[1], p.volume_mm[2]);
    std::printf("\nThe margin (--margin, default %g mm) is kept free on every side: a part must fit\n"
                "the volume less twice the margin. Without --printer or --build-volume: %g mm cube.\n",
                kDefaultMarginMm, kDefaultBuildVolumeMm);
    return 0;
  }
  if (opts.version) {
    std::cout << "interlock " << INTERLOCK_VERSION << "\n";
    return 0;
  }
  if (opts.check) {
    MeshCheck check = check_mesh_file(opts.pipeline.input, opts.pipeline.load);
    if (!opts.quiet)
      for (const std::string& w : check.report.warnings)
        std::cerr << "warning: " << check.report.path << ": " << w << "\n";
    if (opts.json) std::cout << mesh_report_json(check.report) << "\n";
    else cli::print_mesh_report(std::cout, check.report);
    if (check.error) {
      std::cerr << "error: " << check.error->message << "\n";
      return exit_code(check.error->code);
    }
    return 0;
  }
  // Progress: a line for every stage that took more than a second.
  auto progress = [&](const StageTime& t) {
    if (!opts.quiet && t.seconds > 1.0)
      std::cerr << "interlock: " << t.stage << " done in " << std::fixed << std::setprecision(2) << t.seconds << " s\n"
                << std::defaultfloat << std::setprecision(6);
  };
  // And, once the run has taken a second, one for every part count the automatic count
  // tries: the ball at 300 mm into the MINI climbs through 15 counts on three grids for 25 s.
  const Stopwatch run_watch;
  PipelineOptions options = opts.pipeline;
  options.on_progress = [&](const std::string& line) {
    if (!opts.quiet && run_watch.seconds() > 1.0)
      std::cerr << "interlock: " << line << " (" << std::fixed << std::setprecision(1) << run_watch.seconds() << " s)\n"
                << std::defaultfloat << std::setprecision(6);
  };
  auto result = run_pipeline(options, progress);
  if (!result) {
    std::cerr << "error: " << result.error().message << "\n";
    if (opts.json) std::cout << pipeline_error_json(result.error(), opts.pipeline) << "\n";
    return exit_code(result.error().code);
  }
  if (!opts.quiet) {
    for (const std::string& w : result.value().input.warnings)
      std::cerr << "warning: " << result.value().input.path << ": " << w << "\n";
    for (const std::string& w : result.value().warnings)
      std::cerr << "warning: " << result.value().input.path << ": " << w << "\n";
  }
  if (opts.json) std::cout << pipeline_report_json(result.value(), opts.pipeline) << "\n";
  else cli::print_pipeline_summary(std::cout, result.value());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 5;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 5;
  }
}
