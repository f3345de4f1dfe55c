// mesh.h — the plain triangle meshes that cross stage boundaries.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/vec3.h"

namespace interlock {

/// A triangle soup as a reader found it: indices are unchecked (may be negative or out of
/// range) so that validation can count such defects instead of a reader crashing on them.
struct RawMesh {
  std::vector<Vec3> vertices;                    ///< #V positions, file units
  std::vector<std::array<int64_t, 3>> triangles;  ///< #F fan-triangulated faces, unchecked
  int64_t short_polygons = 0;                    ///< faces with fewer than 3 corners
};

/// A checked triangle mesh: every index in [0, #V), coordinates finite, in mm once loaded.
struct TriMesh {
  std::vector<Vec3> vertices;                    ///< #V positions
  std::vector<std::array<int32_t, 3>> triangles;  ///< #F counter-clockwise seen from outside
};

/// Axis-aligned bounding box.
struct Box3 {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  Vec3 size() const { return max - min; }
};

Box3 bounding_box(const std::vector<Vec3>& points);
/// Numbers the vertices by their first use in the triangle list and drops unused ones, so
/// that the numbering depends on the triangles alone (CGAL's results number them in an
/// order that can differ between runs; a triangle-soup format like STL hides that, an
/// indexed one like 3MF or glTF would not). settle_rounded_mesh() applies it to every part
/// mesh, so the writers take the numbering as it comes.
void renumber_by_first_use(TriMesh& mesh);

/// Total area of the triangles.
double surface_area(const TriMesh& mesh);

/// Signed volume by the divergence theorem (positive for an outward-oriented closed mesh).
double signed_volume(const TriMesh& mesh);

}  // namespace interlock
