// verify_interlocking.cpp — ALGORITHM.md §3; shares nothing with the extractor but types.
#include "interlock/verify_interlocking.h"

#include <algorithm>
#include <functional>
#include <string>

#include "interlock/format_mm.h"

namespace interlock {

const char* direction_name(int d) {
  static const char* names[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return d >= 0 && d < 6 ? names[d] : "none";
}

namespace {

std::string list_parts(const std::vector<int>& parts) {
  std::string s = "{";
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + std::to_string(parts[i]);
  return s + "}";
}

/// Tarjan's SCCs of the members' induced subgraph; returns component id per member index.
int strongly_connected(const std::vector<std::vector<uint8_t>>& adj, const std::vector<int>& members,
                       std::vector<int>& comp) {
  const int m = int(members.size());
  comp.assign(size_t(m), -1);
  std::vector<int> index(size_t(m), -1), low(size_t(m), 0), stack;
  std::vector<uint8_t> on_stack(size_t(m), 0);
  int counter = 0, count = 0;
  std::function<void(int)> visit = [&](int v) {
    index[size_t(v)] = low[size_t(v)] = counter++;
    stack.push_back(v);
    on_stack[size_t(v)] = 1;
    for (int w = 0; w < m; ++w) {
      if (!adj[size_t(members[size_t(v)] - 1)][size_t(members[size_t(w)] - 1)]) continue;
      if (index[size_t(w)] < 0) {
        visit(w);
        low[size_t(v)] = std::min(low[size_t(v)], low[size_t(w)]);
      } else if (on_stack[size_t(w)]) {
        low[size_t(v)] = std::min(low[size_t(v)], index[size_t(w)]);
      }
    }
    if (low[size_t(v)] == index[size_t(v)]) {
      for (;;) {
        const int w = stack.back();
        stack.pop_back();
        on_stack[size_t(w)] = 0;
        comp[size_t(w)] = count;
        if (w == v) break;
      }
      ++count;
    }
  };
  for (int v = 0; v < m; ++v)
    if (index[size_t(v)] < 0) visit(v);
  return count;
}

}  // namespace

BlockingGraphs blocking_graphs(const PartLayout& layout) {
  BlockingGraphs g;
  g.n = layout.part_count;
  for (auto& a : g.adjacency) a.assign(size_t(g.n), std::vector<uint8_t>(size_t(g.n), 0));
  const auto& d = layout.dims;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const CellIndex c = layout.index(x, y, z);
        const int a = layout.labels[size_t(c)];
        if (a <= 0 || !layout.solid[size_t(c)]) continue;
        const int next[3][3] = {{x + 1, y, z}, {x, y + 1, z}, {x, y, z + 1}};
        for (int axis = 0; axis < 3; ++axis) {
          const auto& q = next[axis];
          if (q[axis] >= d[size_t(axis)]) continue;
          const CellIndex nc = layout.index(q[0], q[1], q[2]);
          const int b = layout.labels[size_t(nc)];
          if (b > 0 && b != a && layout.solid[size_t(nc)]) g.adjacency[size_t(axis)][size_t(a - 1)][size_t(b - 1)] = 1;
        }
      }
  return g;
}

bool is_interlocking(const BlockingGraphs& g, const std::vector<int>& members, int key, std::vector<int>* moving,
                     int* direction) {
  bool movable = false;
  const int m = int(members.size());
  const int key_index = int(std::find(members.begin(), members.end(), key) - members.begin());
  if (key_index >= m) return false;
  for (int axis = 0; axis < 3; ++axis) {
    const auto& adj = g.adjacency[size_t(axis)];
    std::vector<int> comp;
    const int count = strongly_connected(adj, members, comp);
    if (count == 1) continue;
    auto size_of = [&](int c) { return int(std::count(comp.begin(), comp.end(), c)); };
    if (count == 2 && size_of(comp[size_t(key_index)]) == 1) {
      movable = true;
      continue;
    }
    // Find a component that moves alone and is neither {key} nor the rest: a sink of
    // G(+axis) moves along +axis, a source along -axis.
    std::vector<uint8_t> has_out(size_t(count), 0), has_in(size_t(count), 0);
    for (int v = 0; v < m; ++v)
      for (int w = 0; w < m; ++w)
        if (comp[size_t(v)] != comp[size_t(w)] && adj[size_t(members[size_t(v)] - 1)][size_t(members[size_t(w)] - 1)]) {
          has_out[size_t(comp[size_t(v)])] = 1;
          has_in[size_t(comp[size_t(w)])] = 1;
        }
    auto allowed = [&](int c) {
      const int s = size_of(c);
      const bool is_key = comp[size_t(key_index)] == c && s == 1;
      const bool is_rest = comp[size_t(key_index)] != c && s == m - 1;
      return is_key || is_rest;
    };
    for (int pass = 0; pass < 2; ++pass)
      for (int c = 0; c < count; ++c) {
        const bool free = pass == 0 ? !has_out[size_t(c)] : !has_in[size_t(c)];
        if (!free || allowed(c)) continue;
        if (moving) {
          moving->clear();
          for (int v = 0; v < m; ++v)
            if (comp[size_t(v)] == c) moving->push_back(members[size_t(v)]);
        }
        if (direction) *direction = 2 * axis + (pass == 0 ? 0 : 1);
        return false;
      }
    // Unreachable for a valid graph (ALGORITHM.md §1.3); be safe.
    if (moving) moving->clear();
    if (direction) *direction = 2 * axis;
    return false;
  }
  if (!movable) {
    if (moving) moving->clear();
    if (direction) *direction = -1;
  }
  return movable;
}

VerifyReport verify_interlocking(const PartLayout& layout, const VerifyOptions& options) {
  VerifyReport r;
  const int n = layout.part_count;
  const auto& d = layout.dims;
  const int64_t cells = layout.cell_count();
  auto fail = [&](VerifyFailure f) { r.failures.push_back(std::move(f)); };
  if (int64_t(layout.labels.size()) != cells || int64_t(layout.solid.size()) != cells ||
      int(layout.directions.size()) != n) {
    fail({"labels", "layout arrays do not match the grid", {}, -1, {}});
    return r;
  }
  if (n < 2) {
    fail({"labels", "an interlocking assembly needs at least 2 parts", {}, -1, {}});
    return r;
  }
  // Labels and part sizes.
  std::vector<int64_t> size(size_t(n) + 1, 0);
  for (int64_t c = 0; c < cells; ++c) {
    const int l = layout.labels[size_t(c)];
    if (l < 0 || l > n) {
      fail({"labels", "cell " + std::to_string(c) + " has label " + std::to_string(l), {}, -1, {CellIndex(c)}});
      return r;
    }
    ++size[size_t(l)];
  }
  for (int k = 1; k <= n; ++k)
    if (size[size_t(k)] == 0) fail({"labels", "part " + std::to_string(k) + " is empty", {k}, -1, {}});
  if (!r.failures.empty()) return r;

  // Connectivity and boxes.
  std::vector<uint8_t> seen(size_t(cells), 0);
  std::vector<std::array<int, 6>> box(size_t(n) + 1, {d[0], d[1], d[2], -1, -1, -1});
  std::vector<int> pieces(size_t(n) + 1, 0);       // face-connected components per part
  std::vector<CellIndex> second(size_t(n) + 1, -1);  // a cell of a part's second component
  std::vector<CellIndex> queue;
  for (int64_t c0 = 0; c0 < cells; ++c0) {
    const int l = layout.labels[size_t(c0)];
    if (l == 0 || seen[size_t(c0)]) continue;
    if (++pieces[size_t(l)] == 2) second[size_t(l)] = CellIndex(c0);
    queue.assign(1, CellIndex(c0));
    seen[size_t(c0)] = 1;
    for (size_t h = 0; h < queue.size(); ++h) {
      const CellIndex c = queue[h];
      const int x = c % d[0], y = (c / d[0]) % d[1], z = c / (d[0] * d[1]);
      auto& b = box[size_t(l)];
      b[0] = std::min(b[0], x), b[1] = std::min(b[1], y), b[2] = std::min(b[2], z);
      b[3] = std::max(b[3], x), b[4] = std::max(b[4], y), b[5] = std::max(b[5], z);
      const int nb[6][3] = {{x + 1, y, z}, {x - 1, y, z}, {x, y + 1, z}, {x, y - 1, z}, {x, y, z + 1}, {x, y, z - 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= d[0] || q[1] >= d[1] || q[2] >= d[2]) continue;
        const CellIndex nc = layout.index(q[0], q[1], q[2]);
        if (!seen[size_t(nc)] && layout.labels[size_t(nc)] == l) {
          seen[size_t(nc)] = 1;
          queue.push_back(nc);
        }
      }
    }
  }
  for (int k = 1; k <= n; ++k)
    if (pieces[size_t(k)] > 1)
      fail({"connected",
            "part " + std::to_string(k) + " is not face-connected: " + std::to_string(pieces[size_t(k)]) + " pieces",
            {k}, -1, {second[size_t(k)]}});
  if (options.material && options.material->size() == size_t(cells) && options.build_volume_mm[0] > 0) {
    std::vector<MaterialBox> part_box(size_t(n) + 1);
    for (int64_t c = 0; c < cells; ++c)
      if (layout.labels[size_t(c)] > 0) part_box[size_t(layout.labels[size_t(c)])].add((*options.material)[size_t(c)]);
    for (int k = 1; k <= n; ++k)
      if (!fits_build_volume(part_box[size_t(k)], options.build_volume_mm)) {
        const Vec3 e = part_box[size_t(k)].hi - part_box[size_t(k)].lo;
        fail({"build_volume",
              "part " + std::to_string(k) + "'s material spans " + format_size(e) + " mm, more than the build volume (" +
                  format_size(options.build_volume_mm) + " mm)",
              {k}, -1, {}});
      }
  } else if (options.build_volume[0] > 0) {
    std::array<int, 3> w = options.build_volume;
    std::sort(w.begin(), w.end());
    for (int k = 1; k <= n; ++k) {
      std::array<int, 3> e = {box[size_t(k)][3] - box[size_t(k)][0] + 1, box[size_t(k)][4] - box[size_t(k)][1] + 1,
                              box[size_t(k)][5] - box[size_t(k)][2] + 1};
      std::sort(e.begin(), e.end());
      if (e[0] > w[0] || e[1] > w[1] || e[2] > w[2])
        fail({"build_volume",
              "part " + std::to_string(k) + " spans " + std::to_string(e[0]) + "x" + std::to_string(e[1]) + "x" +
                  std::to_string(e[2]) + " voxels, the build volume " + std::to_string(w[0]) + "x" +
                  std::to_string(w[1]) + "x" + std::to_string(w[2]),
              {k}, -1, {}});
    }
  }

  // Straight-line disassembly: sweep every column from its far end in each direction.
  r.removable_directions.assign(size_t(n), 0x3F);
  std::vector<int> blocker(size_t(n) * 6, 0);
  std::vector<CellIndex> blocked_at(size_t(n) * 6, -1);
  for (int dir = 0; dir < 6; ++dir) {
    const int axis = dir >> 1, u = (axis + 1) % 3, v = (axis + 2) % 3;
    const bool positive = (dir & 1) == 0;
    for (int b = 0; b < d[size_t(v)]; ++b)
      for (int a = 0; a < d[size_t(u)]; ++a) {
        int ahead = 0;  // the largest rank strictly ahead along dir
        for (int t = 0; t < d[size_t(axis)]; ++t) {
          int q[3];
          q[axis] = positive ? d[size_t(axis)] - 1 - t : t;
          q[u] = a;
          q[v] = b;
          const CellIndex c = layout.index(q[0], q[1], q[2]);
          const int k = layout.labels[size_t(c)];
          if (k == 0) continue;
          if (ahead > k && (r.removable_directions[size_t(k - 1)] >> dir & 1)) {
            r.removable_directions[size_t(k - 1)] &= uint8_t(~(1u << dir));
            blocker[size_t((k - 1) * 6 + dir)] = ahead;
            blocked_at[size_t((k - 1) * 6 + dir)] = c;
          }
          ahead = std::max(ahead, k);
        }
      }
  }
  for (int k = 1; k < n; ++k) {
    const int dir = layout.directions[size_t(k - 1)];
    if (dir < 0 || dir > 5) {
      fail({"disassembly", "part " + std::to_string(k) + " has no removal direction", {k}, -1, {}});
      continue;
    }
    if (!(r.removable_directions[size_t(k - 1)] >> dir & 1)) {
      const int by = blocker[size_t((k - 1) * 6 + dir)];
      fail({"disassembly",
            "part " + std::to_string(k) + " cannot leave along " + direction_name(dir) + ": part " + std::to_string(by) +
                " is in the way",
            {k, by}, dir, {blocked_at[size_t((k - 1) * 6 + dir)]}});
    }
  }

  // Interlocking of the whole, and of every intermediate assembly for group size 3.
  const BlockingGraphs g = blocking_graphs(layout);
  const int last_checked = options.group_size <= 3 ? n - 2 : 1;
  for (int k = 1; k <= std::max(1, last_checked); ++k) {
    std::vector<int> members;
    for (int p = k; p <= n; ++p) members.push_back(p);
    std::vector<int> moving;
    int dir = -1;
    if (members.size() >= 2 && !is_interlocking(g, members, k, &moving, &dir)) {
      const std::string what = k == 1 ? "interlocking" : "recursive";
      const std::string who = k == 1 ? "the assembly" : "the assembly of parts " + std::to_string(k) + ".." + std::to_string(n);
      if (moving.empty())
        fail({what, who + " is deadlocked: part " + std::to_string(k) + " cannot move", {k}, -1, {}});
      else
        fail({what,
              who + " is not interlocking with key " + std::to_string(k) + ": parts " + list_parts(moving) +
                  " can move along " + direction_name(dir),
              moving, dir, {}});
    }
  }
  r.ok = r.failures.empty();
  return r;
}

}  // namespace interlock
