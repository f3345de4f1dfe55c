#include "detail/voxel_components.h"

namespace interlock::detail {

int label_components(const std::vector<uint8_t>& solid, int n, std::vector<int32_t>& label) {
  label.assign(solid.size(), -1);
  thread_local std::vector<int32_t> queue;
  int count = 0;
  for (size_t start = 0; start < solid.size(); ++start) {
    if (!solid[start] || label[start] >= 0) continue;
    label[start] = count;
    queue.clear();
    queue.push_back(int32_t(start));
    for (size_t h = 0; h < queue.size(); ++h) {
      const int32_t p = queue[h];
      const int a = p % n, b = (p / n) % n, c = p / (n * n);
      const int nb[6][3] = {{a + 1, b, c}, {a - 1, b, c}, {a, b + 1, c}, {a, b - 1, c}, {a, b, c + 1}, {a, b, c - 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n || q[2] < 0 || q[2] >= n) continue;
        const size_t qi = size_t((q[2] * n + q[1]) * n + q[0]);
        if (solid[qi] && label[qi] < 0) {
          label[qi] = count;
          queue.push_back(int32_t(qi));
        }
      }
    }
    ++count;
  }
  return count;
}

}  // namespace interlock::detail
