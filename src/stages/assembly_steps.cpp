// assembly_steps.cpp — the reverse of the disassembly order, with each part's neighbours.
#include "interlock/assembly_steps.h"

#include <algorithm>

namespace interlock {

std::vector<AssemblyStep> assembly_steps(const PartLayout& layout, const std::vector<std::string>& files) {
  const int n = layout.part_count;
  // Face contacts between parts.
  std::vector<std::vector<uint8_t>> adjacent(size_t(n) + 1, std::vector<uint8_t>(size_t(n) + 1, 0));
  for (CellIndex c = 0; c < CellIndex(layout.labels.size()); ++c) {
    const PartId a = layout.labels[size_t(c)];
    if (a <= 0) continue;
    for (int d = 0; d < 6; d += 2) {
      const CellIndex q = layout.neighbour(c, d);
      const PartId b = q >= 0 ? layout.labels[size_t(q)] : 0;
      if (b > 0 && b != a) adjacent[size_t(a)][size_t(b)] = adjacent[size_t(b)][size_t(a)] = 1;
    }
  }
  auto name = [&](int k) {
    return size_t(k - 1) < files.size() ? files[size_t(k - 1)] : "part " + std::to_string(k);
  };
  std::vector<AssemblyStep> steps;
  for (int k = n; k >= 1; --k) {
    AssemblyStep s;
    s.part = k;
    for (int j = k + 1; j <= n; ++j)
      if (adjacent[size_t(k)][size_t(j)]) s.touches.push_back(j);
    if (n == 1) {
      s.text = "place " + name(k) + " (the whole model: nothing to assemble)";
    } else if (k == n) {
      s.text = "place " + name(k) + " (the base)";
    } else {
      const int removal = layout.directions[size_t(k - 1)];
      s.direction = removal ^ 1;
      s.text = "insert " + name(k) + " moving " + direction_name(s.direction);
      if (!s.touches.empty()) {
        s.text += " against ";
        for (size_t i = 0; i < s.touches.size(); ++i)
          s.text += (i == 0 ? "" : i + 1 == s.touches.size() ? " and " : ", ") + name(s.touches[i]);
      }
      if (k == 1) s.text += " (the key: it locks the whole)";
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

}  // namespace interlock
