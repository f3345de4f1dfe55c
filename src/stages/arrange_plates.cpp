// arrange_plates.cpp — shelf packing of the parts' footprints onto build plates.
#include "interlock/arrange_plates.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace interlock {

namespace {

PlateLayout pack(const std::vector<Box3>& boxes, const std::vector<size_t>& order, double bed_x, double bed_y);

}  // namespace

PlateLayout arrange_plates(const std::vector<Box3>& boxes, const std::array<double, 3>& bed) {
  if (boxes.empty()) return {};
  std::vector<size_t> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return boxes[a].size().y > boxes[b].size().y; });
  if (bed[0] > 0 && bed[1] > 0) return pack(boxes, order, bed[0], bed[1]);
  // No printer: one square plate, from about 1.5 times the footprints' area (at least the
  // widest part) up by a quarter until everything is on it.
  double area = 0, widest = 0;
  for (const Box3& b : boxes) {
    area += (b.size().x + kPlateGapMm) * (b.size().y + kPlateGapMm);
    widest = std::max({widest, b.size().x, b.size().y});
  }
  for (double side = std::max(widest, std::ceil(std::sqrt(1.5 * area)));; side = std::ceil(side * 1.25)) {
    PlateLayout one = pack(boxes, order, side, side);
    if (one.plates == 1) return one;
  }
}

namespace {

PlateLayout pack(const std::vector<Box3>& boxes, const std::vector<size_t>& order, double bed_x, double bed_y) {
  PlateLayout out;
  out.parts.resize(boxes.size());
  out.bed_x = bed_x;
  out.bed_y = bed_y;
  out.pitch_x = out.bed_x + kPlateSpacingMm;
  out.pitch_y = out.bed_y + kPlateSpacingMm;
  // Shelves per plate: a row at y0 of depth h, filled to x.
  struct Shelf {
    double y0, h, x;
  };
  std::vector<std::vector<Shelf>> plates;
  std::vector<double> plate_top;  // y where the next shelf would start
  for (size_t i : order) {
    const double w = boxes[i].size().x, h = boxes[i].size().y;
    bool placed = false;
    for (size_t p = 0; p <= plates.size() && !placed; ++p) {
      if (p == plates.size()) {
        plates.emplace_back();
        plate_top.push_back(0);
      }
      for (Shelf& s : plates[p]) {
        if (h <= s.h + 1e-9 && s.x + w <= out.bed_x + 1e-9) {
          out.parts[i] = {int(p), {s.x, s.y0, 0}};
          s.x += w + kPlateGapMm;
          placed = true;
          break;
        }
      }
      if (!placed && plate_top[p] + h <= out.bed_y + 1e-9 && w <= out.bed_x + 1e-9) {
        plates[p].push_back({plate_top[p], h, w + kPlateGapMm});
        out.parts[i] = {int(p), {0, plate_top[p], 0}};
        plate_top[p] += h + kPlateGapMm;
        placed = true;
      }
      if (!placed && plates[p].empty()) {  // larger than an empty plate: alone on it
        plates[p].push_back({0, h, out.bed_x});
        out.parts[i] = {int(p), {0, 0, 0}};
        plate_top[p] = out.bed_y;
        placed = true;
      }
    }
  }
  // The plates in a square (plate_origin); offsets move each box's minimum corner to its
  // place on its plate.
  out.plates = int(plates.size());
  out.columns = std::max(1, int(std::ceil(std::sqrt(double(out.plates)) - 1e-9)));
  for (size_t i = 0; i < boxes.size(); ++i) {
    out.parts[i].offset = out.parts[i].offset + out.plate_origin(out.parts[i].plate);
    out.parts[i].offset.x -= boxes[i].min.x;
    out.parts[i].offset.y -= boxes[i].min.y;
    out.parts[i].offset.z -= boxes[i].min.z;
  }
  return out;
}

}  // namespace

}  // namespace interlock
