// mesh_saliency.h — Lee, Varshney, Jacobs, "Mesh Saliency" (SIGGRAPH 2005), the paper's [32].
//
// In:  a closed, outward-oriented mesh (mm).
// Out: saliency per vertex, >= 0 (a sum of five normalised maps, so at most 5).
// Method: C = signed mean curvature per vertex (cotangent Laplacian). For a scale s,
//   G(C, s)(v) = sum over vertices x with |x - v| < 2s of C(x) exp(-|x-v|^2 / (2 s^2)),
//   divided by the sum of the weights. At each scale s_i in {2,3,4,5,6} eps, eps = 0.3% of
//   the bounding-box diagonal, S_i = |G(C, s_i) - G(C, 2 s_i)|; S_i is normalised to [0, 1]
//   and multiplied by (1 - m)^2, m the mean of its local maxima (1-ring) other than the
//   global one (Itti's non-linear suppression: a map with one strong peak keeps it, a map
//   with many similar peaks is damped); saliency = the sum over the five scales.
// Which mesh: the input (after the load check), not the fine remesh made for deformation:
//   saliency describes the model as given, and the cost grows with vertices x neighbours.
//   Above `max_vertices` the sums run over that many vertices evenly spread over the vertex
//   order, and the other vertices take the value of their nearest evaluated vertex, which
//   keeps the cost bounded on meshes of a million faces.
// Cost: every pair of evaluated vertices closer than 24 eps weighed once for both, all
//   eight Gaussians from three exponentials (detail::gaussian_sums: cells 24 eps wide, in
//   27 classes run one after another, each class's cells in parallel); nanoflann only for
//   the nearest evaluated vertex above `max_vertices`.
#pragma once

#include <vector>

#include "interlock/mesh.h"
#include "interlock/parallel.h"

namespace interlock {

struct SaliencyOptions {
  double epsilon_fraction = 0.003;  ///< eps as a fraction of the bounding-box diagonal
  size_t max_vertices = 50000;      ///< above this, evaluate on a subset (see above)
  unsigned max_threads = 0;         ///< 0: worker_count(); the result is the same with any
  /// When set, the loops run through it, so that another thread can join them (parallel.h).
  SharedLoops* loops = nullptr;
};

struct MeshSaliency {
  std::vector<float> per_vertex;  ///< #V
  double epsilon_mm = 0;
  size_t evaluated_vertices = 0;  ///< the subset size (all vertices up to max_vertices)
  double mean_neighbours = 0;     ///< average neighbours within 24 eps
};

MeshSaliency compute_mesh_saliency(const TriMesh& mesh, const SaliencyOptions& options);

}  // namespace interlock
