// arrange_plates.h — the print-posed parts laid out on as few build plates as hold them
// (parts.3mf): footprints (x, y of each part's box) packed in shelves, tallest first, with
// a gap between parts so a slicer keeps them apart; the plates in rows along +x, the rows
// along +y, as square as their count allows (plate_origin).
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
  double pitch_x = 0, pitch_y = 0;  ///< from one plate's origin to the next one's in its row, and row to row
  int columns = 1;                  ///< plates per row: ceil(sqrt(plates))
  /// Where plate k (0-based) starts: column k % columns, row k / columns. A square keeps
  /// every part near the origin: PrusaSlicer 2.5 (Debian 12) slices nothing farther than
  /// about 2.1 m from it (32-bit coordinates in nanometres), which a single row of twelve
  /// 170 mm plates passed (Buddha head and pumpkin at 300 mm into the MINI).
  Vec3 plate_origin(int k) const { return {double(k % columns) * pitch_x, double(k / columns) * pitch_y, 0}; }
};

constexpr double kPlateGapMm = 6;       ///< between parts (PrusaSlicer's default object distance)
constexpr double kPlateSpacingMm = 20;  ///< between plates in parts.3mf

/// `boxes`: each part's box in its print pose; `bed` the build volume x, y (z unused; 0:
/// no limit, then one square plate that holds everything). Each footprint must fit the
/// bed (print poses do). First fit by decreasing footprint depth, then index.
PlateLayout arrange_plates(const std::vector<Box3>& boxes, const std::array<double, 3>& bed);

}  // namespace interlock
