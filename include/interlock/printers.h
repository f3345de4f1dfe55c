// printers.h — build volumes of common printers, as their makers' slicer profiles give
// them (PrusaSlicer's bundled Prusa profiles, Bambu Studio's and Creality Print's), and
// how a run's build volume was chosen.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace interlock {

struct PrinterPreset {
  const char* name;    ///< what --printer takes
  const char* model;   ///< the printer's full name
  std::array<double, 3> volume_mm;  ///< x, y, z of the print bed and height
};

/// Every preset, in the order `--printer list` prints them.
const std::vector<PrinterPreset>& printer_presets();

/// The preset of that name (case-insensitive; "-" and "_" are the same), or nullptr.
const PrinterPreset* find_printer(const std::string& name);

/// The volume used when no printer and no build volume is given (and said so).
constexpr double kDefaultBuildVolumeMm = 180;
/// Kept free on every side of the bed and below the top by default (--margin).
constexpr double kDefaultMarginMm = 5;

/// Where a run's build volume came from (for the reports).
struct BuildVolumeSource {
  std::string printer;  ///< preset name, "custom" (--build-volume), "default", or "" (no limit)
  std::array<double, 3> printer_mm{0, 0, 0};  ///< before the margin
  double margin_mm = 0;                        ///< on each side: usable = printer - 2 margin
};

}  // namespace interlock
