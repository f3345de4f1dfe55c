// Google Benchmark: voxelization + local shape analysis + deformation per paper model.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "interlock/choose_grid.h"
#include "interlock/classify_voxels.h"
#include "interlock/deform_fragments.h"
#include "interlock/load_mesh.h"
#include "interlock/mesh_saliency.h"
#include "interlock/pipeline.h"
#include "paper_models.h"

namespace {

using namespace interlock;

void BM_VoxelizeAndDeform(benchmark::State& state, const bench::PaperModel* model) {
  const std::string dir = bench::models_dir();
  if (dir.empty()) {
    state.SkipWithError("../shared/data/models is absent");
    return;
  }
  auto loaded = load_mesh(dir + "/" + model->file, {});
  if (!loaded) {
    state.SkipWithError(loaded.error().message.c_str());
    return;
  }
  GridOptions grid_options;
  grid_options.resolution = model->resolution;
  for (auto _ : state) {
    auto grid = choose_grid(loaded.value().mesh, grid_options);
    auto deformed = deform_fragments(loaded.value().mesh, std::move(grid.value().grid), {}, grid_options.sample);
    VoxelClasses classes = classify_voxels(deformed.value().grid, {});
    benchmark::DoNotOptimize(classes.internal);
    state.counters["remesh_s"] = deformed.value().report.seconds_remesh;
    state.counters["deform_s"] = deformed.value().report.seconds_deform;
    state.counters["check_s"] = deformed.value().report.seconds_check;
  }
  state.counters["peak_rss_MiB"] = double(peak_rss_kib()) / 1024.0;
}

/// Midpoint subdivision (each face into four), for a denser copy of a model.
TriMesh subdivided(const TriMesh& m) {
  TriMesh out;
  out.vertices = m.vertices;
  std::map<std::pair<int32_t, int32_t>, int32_t> mid;
  auto middle = [&](int32_t a, int32_t b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    out.vertices.push_back((m.vertices[size_t(a)] + m.vertices[size_t(b)]) * 0.5);
    return mid[key] = int32_t(out.vertices.size() - 1);
  };
  for (const auto& t : m.triangles) {
    const int32_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({t[1], bc, ab});
    out.triangles.push_back({t[2], ca, bc});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

void BM_Saliency(benchmark::State& state, const char* file, bool subdivide, size_t max_vertices) {
  const std::string dir = bench::models_dir();
  if (dir.empty()) {
    state.SkipWithError("../shared/data/models is absent");
    return;
  }
  auto loaded = load_mesh(dir + "/" + file, {});
  if (!loaded) {
    state.SkipWithError(loaded.error().message.c_str());
    return;
  }
  const TriMesh mesh = subdivide ? subdivided(loaded.value().mesh) : loaded.value().mesh;
  for (auto _ : state) {
    SaliencyOptions options;
    options.max_vertices = max_vertices;
    MeshSaliency s = compute_mesh_saliency(mesh, options);
    benchmark::DoNotOptimize(s.per_vertex.data());
    state.counters["neighbours"] = s.mean_neighbours;
    state.counters["evaluated"] = double(s.evaluated_vertices);
  }
  state.counters["vertices"] = double(mesh.vertices.size());
}

}  // namespace

namespace interlock::bench {
void register_extract_benchmarks();
}

namespace {

int register_all() {
  interlock::bench::register_extract_benchmarks();
  const size_t budget = SaliencyOptions{}.max_vertices;
  benchmark::RegisterBenchmark("Saliency/bunny.obj", BM_Saliency, "bunny.obj", false, budget)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Saliency/buddha_head.obj", BM_Saliency, "buddha_head.obj", false, budget)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Saliency/bunny_x4_60k_all_evaluated", BM_Saliency, "bunny.obj", true, size_t(1) << 30)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Saliency/bunny_x4_60k_budget", BM_Saliency, "bunny.obj", true, budget)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (const bench::PaperModel& m : bench::kPaperModels)
    benchmark::RegisterBenchmark((std::string("VoxelizeAndDeform/") + m.file).c_str(), BM_VoxelizeAndDeform, &m)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0)
        ->UseRealTime();
  return 0;
}
const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
