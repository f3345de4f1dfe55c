// printers.cpp — the preset table (volumes in mm from the vendors' slicer profiles).
#include "interlock/printers.h"

#include <cctype>

namespace interlock {

const std::vector<PrinterPreset>& printer_presets() {
  static const std::vector<PrinterPreset> presets = {
      {"mk4", "Prusa MK4 / MK4S", {250, 210, 220}},
      {"mk3s", "Prusa MK3S / MK3S+", {250, 210, 210}},
      {"mini", "Prusa MINI / MINI+", {180, 180, 180}},
      {"core-one", "Prusa CORE One", {250, 220, 270}},
      {"xl", "Prusa XL", {360, 360, 360}},
      {"a1-mini", "Bambu Lab A1 mini", {180, 180, 180}},
      {"a1", "Bambu Lab A1", {256, 256, 256}},
      {"x1c", "Bambu Lab X1 Carbon", {256, 256, 250}},
      {"p1s", "Bambu Lab P1S", {256, 256, 250}},
      {"ender3", "Creality Ender-3 / Ender-3 V2", {220, 220, 250}},
  };
  return presets;
}

const PrinterPreset* find_printer(const std::string& name) {
  auto norm = [](std::string s) {
    for (char& c : s) c = c == '_' ? '-' : char(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string want = norm(name);
  for (const PrinterPreset& p : printer_presets())
    if (want == p.name) return &p;
  return nullptr;
}

}  // namespace interlock
