// end_to_end.cpp — the whole pipeline on every shared model, checked like the data test
// checks the small ones: Table 1 grids and part counts (the rest at tests/data settings),
// the model scaled to 200 mm, a cube build volume of FRACTION x 200 mm (default 0.95, so
// every model must be split), SEEDS seeds each. A run counts only when the written folder
// verifies and every STL, read back strictly, is one clean closed solid that fits.
//   interlock_end_to_end [SEEDS] [FRACTION]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "interlock/assembly_file.h"
#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "interlock/timer.h"
#include "interlock/verify_interlocking.h"
#include "paper_models.h"

using namespace interlock;

namespace {

struct Case {
  const char* file;
  int resolution, parts;
};
constexpr Case kCases[] = {{"duck.obj", 11, 6},      {"bimba.obj", 11, 8},        {"max_planck.obj", 11, 10},
                           {"bunny.obj", 12, 12},    {"rabbit.off", 16, 16},      {"buddha_head.obj", 16, 20},
                           {"duck.glb", 11, 6},      {"ball.off", 12, 10},        {"pumpkin.obj", 12, 10},
                           {"vase.obj", 12, 6},      {"torus.stl", 16, 6},        {"ring.obj", 16, 6},
                           {"fertility.off", 28, 4}, {"fixed_top.ply", 48, 8}};
// fixed_top is a square plate: in a cube smaller than its side each of its four corners
// needs its own part, so the data tests' 3 parts cannot fit; 8 here.

/// Empty when the folder is good; the first defect otherwise.
std::string check_folder(const std::string& dir, double limit) {
  auto a = read_assembly(dir);
  if (!a) return a.error().message;
  // As `interlock verify` checks a folder: the interlocking on the voxels, the build
  // volume on the part files (a part's voxel box may overhang the printer where its end
  // voxels are partly empty: the parts are sized by their material).
  VerifyOptions v;
  v.group_size = a.value().group_size;
  const VerifyReport report = verify_interlocking(a.value().layout, v);
  if (!report.ok) return "verify: " + report.failures[0].message;
  for (const std::string& f : a.value().part_files) {
    LoadOptions strict;
    strict.repair = false;
    auto part = load_mesh(dir + "/" + f, strict);
    if (!part) return f + ": " + part.error().message;
    if (part.value().report.components != 1) return f + ": several components";
    const Vec3 s = part.value().report.bbox_mm.size();
    if (std::max({s.x, s.y, s.z}) > limit) return f + ": does not fit";
  }
  return {};
}

PipelineOptions options_for(const std::string& dir, const Case& c, int seed, double limit) {
  PipelineOptions p;
  p.input = dir + "/" + c.file;
  const MeshCheck probe = check_mesh_file(p.input, LoadOptions{});
  const Vec3 s = probe.report.bbox_mm.size();
  p.load.scale = 200.0 / std::max({s.x, s.y, s.z});
  p.grid.resolution = c.resolution;
  p.grid.seed = uint64_t(seed);
  p.extraction.parts = c.parts;
  p.build_volume_mm = {limit, limit, limit};
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 3;
  const double fraction = argc > 2 ? std::atof(argv[2]) : 0.95;
  const std::string dir = bench::models_dir();
  if (dir.empty()) {
    std::printf("../shared/data/models is absent: nothing to run\n");
    return 0;
  }
  const std::string tmp = std::filesystem::temp_directory_path() / ("interlock-e2e-" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const double limit = 200.0 * fraction;
  std::printf("model scaled to 200 mm, build volume %.0f mm cube, %d seeds, clearance 0.2 mm\n\n", limit, seeds);
  std::printf("%-16s %5s %5s %7s %9s %9s %9s %10s  %s\n", "model", "grid", "parts", "ok", "median s", "csg s", "loss %",
              "vol err c=0", "first failure");
  for (const Case& c : kCases) {
    std::vector<double> total, csg;
    double loss = 0;
    int ok = 0;
    std::string failure;
    for (int seed = 1; seed <= seeds; ++seed) {
      PipelineOptions p = options_for(dir, c, seed, limit);
      p.output_dir = tmp + "/" + std::to_string(seed) + "_" + c.file;
      Stopwatch watch;
      auto r = run_pipeline(p);
      const double t = watch.lap();
      std::string defect = r ? check_folder(p.output_dir, limit) : r.error().message;
      std::filesystem::remove_all(p.output_dir);
      if (!defect.empty()) {
        if (failure.empty()) failure = "seed " + std::to_string(seed) + ": " + defect.substr(0, 90);
        continue;
      }
      ++ok;
      total.push_back(t);
      for (const StageTime& st : r.value().timings)
        if (st.stage == "csg") csg.push_back(st.seconds);
      loss += 100 * (1 - r.value().cut.parts_volume_mm3 / r.value().cut.model_volume_mm3);
    }
    // The volume check without clearance (seed 1): the parts add up to the model.
    double volume_error = -1;
    {
      PipelineOptions p = options_for(dir, c, 1, limit);
      p.solids.clearance_mm = 0;
      if (auto r = run_pipeline(p))
        volume_error = std::abs(r.value().cut.parts_volume_mm3 - r.value().cut.model_volume_mm3) / r.value().cut.model_volume_mm3;
    }
    auto median = [](std::vector<double> v) {
      if (v.empty()) return 0.0;
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    char err[32] = "-";
    if (volume_error >= 0) std::snprintf(err, sizeof err, "%.1e", volume_error);
    std::printf("%-16s %5d %5d %4d/%-2d %9.2f %9.2f %9.2f %10s  %s\n", c.file, c.resolution, c.parts, ok, seeds, median(total),
                median(csg), ok ? loss / ok : 0.0, err, failure.c_str());
    std::fflush(stdout);
  }
  std::filesystem::remove_all(tmp);
  return 0;
}
