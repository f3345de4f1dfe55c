#include "interlock/choose_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "interlock/parallel.h"
#include "interlock/random.h"

namespace interlock {

Result<GridChoice> choose_grid(const TriMesh& mesh, const GridOptions& options) {
  const Box3 box = bounding_box(mesh.vertices);
  const Vec3 size = box.size();
  const double longest = std::max({size.x, size.y, size.z});
  if (options.subsamples_per_axis < 1 || options.subsamples_per_axis > 16)
    return make_error(ErrorCode::InvalidArgument, "--subsamples must be between 1 and 16");
  if (options.voxel_size_mm <= 0 && options.resolution < 1)
    return make_error(ErrorCode::InvalidArgument, "--resolution must be at least 1");
  if (options.size_trials < 1) return make_error(ErrorCode::InvalidArgument, "--size-trials must be at least 1");
  Rng rng(options.seed ^ 0x6772696473ull);  // "grids": a stream of its own
  // Draw every candidate first (one random stream, in order), evaluate them in parallel,
  // then pick in order: the result does not depend on the number of threads.
  std::vector<GridSpec> specs;
  for (int t = 0; t < options.size_trials; ++t) {
    GridSpec spec;
    spec.subsamples_per_axis = options.subsamples_per_axis;
    const double u = rng.uniform(0.1, 0.9);
    spec.voxel_size = options.voxel_size_mm > 0 ? options.voxel_size_mm : longest / (options.resolution - u);
    const double split[3] = {rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8)};
    for (int a = 0; a < 3; ++a) {
      const double cells = std::ceil(size[a] / spec.voxel_size + 0.1);
      if (!(cells < 1e6)) return make_error(ErrorCode::InvalidArgument, "voxel size too small for the model");
      spec.dims[size_t(a)] = std::max(1, int(cells));
      const double slack = spec.dims[size_t(a)] * spec.voxel_size - size[a];
      spec.origin[a] = box.min[a] - slack * split[a];
    }
    const double voxels = double(spec.dims[0]) * double(spec.dims[1]) * double(spec.dims[2]);
    if (voxels > double(options.max_voxels))
      return make_error(ErrorCode::InvalidArgument,
                        "grid too large: " + std::to_string(spec.dims[0]) + "x" + std::to_string(spec.dims[1]) + "x" +
                            std::to_string(spec.dims[2]) + " = " + std::to_string(int64_t(voxels)) +
                            " voxels, over --max-voxels " + std::to_string(options.max_voxels) +
                            "; lower --resolution or raise --max-voxels");
    const auto ld = spec.lattice_dims();
    const double points = double(ld[0]) * double(ld[1]) * double(ld[2]);
    if (points > double(kMaxLatticePoints))
      return make_error(ErrorCode::InvalidArgument,
                        "grid too fine: " + std::to_string(spec.dims[0]) + "x" + std::to_string(spec.dims[1]) + "x" +
                            std::to_string(spec.dims[2]) + " voxels with " + std::to_string(spec.subsamples_per_axis) +
                            " subsamples need " + std::to_string(int64_t(points)) +
                            " lattice points (limit " + std::to_string(kMaxLatticePoints) +
                            "); lower --resolution or --subsamples");
    specs.push_back(spec);
  }
  std::vector<VoxelGrid> grids(specs.size());
  parallel_for(specs.size(), [&](size_t t) { grids[t] = sample_voxels(mesh, specs[t], options.sample); });
  GridChoice best;
  int64_t best_undesired = -1, best_full = -1;
  for (size_t t = 0; t < specs.size(); ++t) {
    const VoxelGrid& grid = grids[t];
    GridTrial trial{specs[t], grid.count_tiny(), grid.count_disconnected(), grid.count(VoxelType::Full),
                    grid.count_nonempty()};
    best.trials.push_back(trial);
    const int64_t undesired = trial.tiny + trial.disconnected;
    // Fewest undesired voxels; then the most full voxels (more room for interlocking).
    if (best_undesired < 0 || undesired < best_undesired || (undesired == best_undesired && trial.full > best_full)) {
      best_undesired = undesired;
      best_full = trial.full;
      best.chosen_trial = int(t);
    }
  }
  best.spec = specs[size_t(best.chosen_trial)];
  best.grid = std::move(grids[size_t(best.chosen_trial)]);
  return best;
}

}  // namespace interlock
