// ray_parity.h — inside/outside of lattice points by signed ray crossings along +z.
//
// Rays run through the lattice columns (x_i, y_j). Vertex x, y are snapped to a fixed-point
// grid 2^20 times finer than the sample spacing, so every point-in-triangle test in the
// projection is exact integer arithmetic. Ties (a ray through an edge or a vertex) follow
// one global symbolic perturbation of the ray, the point (x + e, y + e^2): every ray then
// crosses each sheet of a closed surface exactly once, so no hit is lost or counted twice,
// whatever the alignment (TOOLCHAIN.md 5.4: plain parity fails on grid-aligned meshes).
// A crossing counts for the lattice points at or above it, so a closed solid is sampled
// half-open, [lo, hi) along every axis; points exactly on an axis-aligned face of the
// surface are reported as OnSurface so aligned solids come out exact.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/grid.h"
#include "interlock/mesh.h"

namespace interlock::detail {

/// Lattice index ranges, inclusive.
struct LatticeBlock {
  std::array<int64_t, 2> i{0, 0}, j{0, 0}, k{0, 0};
  int64_t size() const { return (i[1] - i[0] + 1) * (j[1] - j[0] + 1) * (k[1] - k[0] + 1); }
};

/// Classifies the points of `block` (x fastest within the block). `triangles` lists the
/// faces to use; nullptr means all. The caller guarantees that every face whose xy
/// projection touches the block's columns is listed; of a list, the faces wholly above or
/// wholly below the block, whichever are more, are left out, which relies on the surface
/// being closed (every column's crossing weights summing to 0) as the parity itself does.
/// Precondition: every vertex lies inside the grid's xy extent extended by one voxel.
std::vector<SampleState> sample_lattice_block(const TriMesh& mesh, const std::vector<int32_t>* triangles,
                                              const GridSpec& spec, const LatticeBlock& block);

}  // namespace interlock::detail
