// deform_fragments.h — stage 4: remesh, then push tiny and disconnected fragments out of
// their voxels with the paper's Eq. (1), then re-sample (paper §4, Figure 4).
//
// For every undesired voxel (tiny, or more than one connected piece), each fragment to
// remove (all of a tiny voxel's content; every piece but the largest of a disconnected
// voxel) is moved iteratively:
//     V <- V - alpha * (2r - |V - Vc|) * N     for every vertex V with |V - Vc| < 2r,
// with Vc, N, r the centroid, mean outward normal and bounding radius of the surface
// triangles that bound the fragment, recomputed every iteration, until the fragment is gone
// from its voxel. Before that, the surface around the undesired voxels is remeshed
// (CGAL isotropic remeshing, or longest-edge bisection: DeformOptions::remesh) to
// triangles about one sample spacing long, so the motion stays local. Rounds of (find undesired voxels, deform, re-sample) repeat until none is
// left or the round budget ends.
// Postconditions: the mesh is closed, manifold, and free of self-intersections (checked
// around every moved vertex); the VoxelGrid is the analysis of the deformed mesh.
// Fails: ErrorCode::GeometryFailure when remeshing fails, folds the surface where
// remeshing again does not mend it, or the deformation would self-intersect.
#pragma once

#include <cstdint>

#include "interlock/grid.h"
#include "interlock/mesh.h"
#include "interlock/result.h"
#include "interlock/sample_voxels.h"

namespace interlock {

/// How the surface around the voxels to fix is made fine before Eq. (1) moves it.
enum class RemeshMethod : uint8_t {
  Isotropic,  ///< CGAL's isotropic remeshing: regular triangles, but its vertices slide over
              ///< the surface, and on a coarse input with sharp creases that can fold it
  Split,      ///< longest-edge bisection: no vertex moves, the surface cannot fold; never
              ///< coarsens (more faces for the later stages on a fine input)
};

const char* remesh_method_name(RemeshMethod m);

struct DeformOptions {
  bool enabled = true;
  RemeshMethod remesh = RemeshMethod::Isotropic;
  double alpha = 0.01;          ///< Eq. (1) step factor (paper: 0.01)
  int max_iterations = 400;     ///< per fragment
  int max_rounds = 6;           ///< deform + re-sample rounds
  double remesh_edge_samples = 2.0;  ///< target edge length, in sample spacings (h / K)
  int remesh_iterations = 2;
  /// Where isotropic remeshing folds the surface, the cells the crossing faces meet are
  /// remeshed again up to this many times before the deformation fails (GeometryFailure).
  int remesh_mendings = 2;
  /// Check every isotropic remeshing for folds right away (and mend them), not only where it
  /// refined a coarse patch: the pipeline's second try after the final check found a fold.
  bool check_every_remesh = false;
};

/// The error message of a deformation whose final check found the surface self-intersecting.
inline constexpr const char* kDeformationFolded =
    "deforming tiny fragments made the surface self-intersect (try another --seed or --resolution)";

struct DeformReport {
  int64_t tiny_before = 0, disconnected_before = 0;
  int64_t tiny_after = 0, disconnected_after = 0;
  RemeshMethod remesh = RemeshMethod::Isotropic;  ///< the method used
  int64_t faces_remeshed = 0;   ///< input faces replaced by remeshing
  int64_t faces_after = 0;      ///< faces of the deformed mesh
  int64_t folds_remeshed = 0;   ///< isotropic remeshing folded the surface there; remeshed again
  int64_t fragments_moved = 0;
  int64_t fragments_reverted = 0;  ///< undone: the motion would have folded the surface
  int64_t iterations = 0;       ///< Eq. (1) steps in all
  int rounds = 0;
  double max_displacement_mm = 0;      ///< farthest deformed vertex from the input surface
  double max_displacement_voxels = 0;  ///< the same in voxel sizes
  double seconds_remesh = 0, seconds_deform = 0, seconds_resample = 0, seconds_check = 0;
};

struct DeformedModel {
  TriMesh mesh;
  VoxelGrid grid;
  DeformReport report;
};

Result<DeformedModel> deform_fragments(TriMesh mesh, VoxelGrid grid, const DeformOptions& options,
                                       const SampleOptions& sample_options);

}  // namespace interlock
