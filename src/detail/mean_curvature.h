// mean_curvature.h — signed mean curvature per vertex from the cotangent Laplacian.
#pragma once

#include <vector>

#include "interlock/mesh.h"

namespace interlock::detail {

/// H_i = 1/2 |L x_i| with L the cotangent Laplacian normalised by the barycentric area
/// (1/3 of the incident faces' area), signed positive where the surface bulges outward
/// (a sphere of radius R gives +1/R). Requires a closed, outward-oriented mesh.
std::vector<double> mean_curvature(const TriMesh& mesh);

}  // namespace interlock::detail
