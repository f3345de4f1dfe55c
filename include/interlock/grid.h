// grid.h — the voxel grid, its sample lattice, and the per-voxel local shape (paper §4).
//
// Cells are indexed (z*ny + y)*nx + x, x fastest (ALGORITHM.md §0.2). The sample lattice
// has K+1 points along each voxel edge, K = subsamples_per_axis, shared between
// neighbouring voxels: (K*nx+1) x (K*ny+1) x (K*nz+1) points, also x fastest.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/vec3.h"

namespace interlock {

using CellIndex = int32_t;

/// Where the grid is and how finely each voxel is sampled.
struct GridSpec {
  Vec3 origin;                       ///< mm, the min corner of cell (0,0,0)
  double voxel_size = 1;             ///< mm, edge length h
  std::array<int, 3> dims{0, 0, 0};  ///< cells along x, y, z
  int subsamples_per_axis = 8;       ///< K: sample intervals per voxel edge

  int64_t cell_count() const { return int64_t(dims[0]) * dims[1] * dims[2]; }
  CellIndex cell_index(int x, int y, int z) const { return (z * dims[1] + y) * dims[0] + x; }
  std::array<int, 3> cell_coords(CellIndex c) const {
    return {c % dims[0], (c / dims[0]) % dims[1], c / (dims[0] * dims[1])};
  }
  std::array<int64_t, 3> lattice_dims() const {
    const int k = subsamples_per_axis;
    return {int64_t(k) * dims[0] + 1, int64_t(k) * dims[1] + 1, int64_t(k) * dims[2] + 1};
  }
  double sample_spacing() const { return voxel_size / subsamples_per_axis; }
  Vec3 cell_min(int x, int y, int z) const {
    return origin + Vec3{x * voxel_size, y * voxel_size, z * voxel_size};
  }
};

/// The six face directions +x, -x, +y, -y, +z, -z encoded 0..5 (ALGORITHM.md §0.2).
enum Direction : int { kPosX = 0, kNegX, kPosY, kNegY, kPosZ, kNegZ };
constexpr int axis_of(int d) { return d >> 1; }
constexpr int sign_of(int d) { return (d & 1) ? -1 : 1; }
constexpr int opposite(int d) { return d ^ 1; }

/// Tri-state classification of a lattice point.
enum class SampleState : uint8_t {
  Outside = 0,
  Inside = 1,
  OnSurface = 2,  ///< exactly on the surface (only in aligned, measure-zero cases)
};

/// Inside/outside of every lattice point.
struct SampleLattice {
  GridSpec spec;
  std::vector<SampleState> states;  ///< lattice_dims() product, x fastest
  int64_t index(int64_t i, int64_t j, int64_t k) const {
    const auto d = spec.lattice_dims();
    return (k * d[1] + j) * d[0] + i;
  }
  /// Solid = inside or on the surface (the closed solid).
  bool solid(int64_t i, int64_t j, int64_t k) const { return states[size_t(index(i, j, k))] != SampleState::Outside; }
};

enum class VoxelType : uint8_t { Empty = 0, Partial = 1, Full = 2 };

/// Local shape of one voxel, estimated from its (K+1)^3 lattice points.
struct VoxelShape {
  float volume = 0;                 ///< fraction of the voxel inside the model, [0, 1]
  std::array<float, 6> contact{};   ///< per face direction: fraction of the face's points inside
  VoxelType type = VoxelType::Empty;
  uint8_t components = 0;           ///< connected pieces of the local shape (6-connected samples)
  uint8_t corners = 0;              ///< bit i + 2j + 4k: the corner at (x+i, y+j, z+k) h is solid
  bool tiny = false;                ///< partial with volume < the tiny threshold
  bool disconnected() const { return components > 1; }
  bool undesired() const { return tiny || disconnected(); }
};

/// The voxelized model: the lattice and every voxel's local shape.
struct VoxelGrid {
  GridSpec spec;
  std::vector<VoxelShape> cells;  ///< cell_count(), x fastest

  int64_t count(VoxelType t) const;
  int64_t count_tiny() const;
  int64_t count_disconnected() const;
  int64_t count_nonempty() const { return count(VoxelType::Partial) + count(VoxelType::Full); }
  /// Sum of volume fractions times h^3 (mm^3).
  double volume_mm3() const;
};

}  // namespace interlock
