// print_orientation.h — each part turned for printing: axis-aligned rotations only (the 24
// of the cube), the largest flat face that is extreme along its normal put on the bed
// (z = 0, facing down), the part moved to the bed's corner and checked against the build
// volume. The seams are voxel faces, so a part's largest flat face is usually a cut face:
// it prints without supports beneath it and with a flat first layer.
#pragma once

#include <array>

#include "interlock/mesh.h"

namespace interlock {

struct PrintPose {
  std::array<std::array<int, 3>, 3> rotation{};  ///< p' = R p + t; R a signed permutation, det +1
  Vec3 translation;
  int down = 5;            ///< the part's own direction (0..5: +x,-x,+y,-y,+z,-z) put on the bed
  double bed_area_mm2 = 0;  ///< area of the flat face on the bed
  bool fits = true;         ///< within the build volume (x, y on the bed, z up)
  TriMesh mesh;             ///< the part in its print pose
};

/// A slicer's first layer (mm): faces this close to the bed carry the print's first lines.
constexpr double kFirstLayerMm = 0.2;

/// The pose above for `part`; `build_volume` x, y, z in mm (0 = no limit). Among the
/// directions, the largest resting face wins; a pose that fits beats one that does not;
/// between equal faces (none flat, say: a whole organic model) the larger first-layer
/// contact (the projected area of the faces facing the bed within kFirstLayerMm of it),
/// then the lower pose, then the lowest direction and the first of the four turns about z.
PrintPose orient_for_print(const TriMesh& part, const std::array<double, 3>& build_volume);

/// `pose` turned by `quarter_turns` quarter turns about z (the same face on the bed), moved
/// back to the bed's corner; `fits` against `build_volume` as above.
PrintPose turned_about_z(const TriMesh& part, const PrintPose& pose, int quarter_turns,
                         const std::array<double, 3>& build_volume);

}  // namespace interlock
