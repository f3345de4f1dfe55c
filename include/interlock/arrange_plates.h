// arrange_plates.h — the print-posed parts laid out on as few build plates as hold them
// (parts.3mf): footprints (x, y of each part's box) packed in shelves, tallest first, with
// a gap between parts so a slicer keeps them apart; plates side by side along +x.
#pragma once

#include <array>
#include <vector>

#include "interlock/mesh.h"

namespace interlock {

struct PlatePlacement {
  int plate = 0;  ///< 0-based
  Vec3 offset;    ///< added to the part's print pose (plate pitch included)
};

struct PlateLayout {
  std::vector<PlatePlacement> parts;  ///< per part, in part order
  int plates = 0;
  double bed_x = 0, bed_y = 0;  ///< the plate's usable size
  double pitch_x = 0;           ///< plate k starts at x = k * pitch_x
};

constexpr double kPlateGapMm = 6;       ///< between parts (PrusaSlicer's default object distance)
constexpr double kPlateSpacingMm = 20;  ///< between plates in parts.3mf

/// `boxes`: each part's box in its print pose; `bed` the build volume x, y (z unused; 0:
/// no limit, then one square plate that holds everything). Each footprint must fit the
/// bed (print poses do). First fit by decreasing footprint depth, then index.
PlateLayout arrange_plates(const std::vector<Box3>& boxes, const std::array<double, 3>& bed);

}  // namespace interlock
