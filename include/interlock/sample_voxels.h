// sample_voxels.h — K-subdivided ray parity and the local shape of every voxel (paper §4).
//
// In:  a closed, outward-oriented TriMesh in mm (load_mesh's postcondition) and a GridSpec
//      whose xy extent contains the mesh.
// Out: the SampleLattice (every lattice point inside, outside or on the surface) and a
//      VoxelGrid: per voxel its volume fraction, type, contact area on each face, number of
//      connected local pieces, and the tiny flag.
// Definitions (each from the voxel's (K+1)^3 lattice points; a point is solid when inside
//      or on the surface):
//   volume     trapezoid-weighted fraction of solid points (face points weigh 1/2, edge
//              points 1/4, corners 1/8, so shared points add up to one sample's worth)
//   type       Empty when no point is strictly inside (a voxel that only touches the surface
//              is empty), Full when every point is solid, Partial otherwise
//   contact[d] fraction of the (K+1)^2 points of face d that are solid; 0 when either voxel
//              is empty
//   components connected pieces of the solid points, 6-connected on the lattice
//   tiny       Partial and volume < tiny_volume
// Cost: O(F * columns per face) for the rays plus O(lattice points).
#pragma once

#include "interlock/grid.h"
#include "interlock/mesh.h"

namespace interlock {

struct SampleOptions {
  double tiny_volume = 0.01;  ///< paper §4: "tiny" below 1% of a voxel
};

SampleLattice sample_lattice(const TriMesh& mesh, const GridSpec& spec);

/// Local shape of one voxel from the lattice.
VoxelShape analyze_voxel(const SampleLattice& lattice, int x, int y, int z, const SampleOptions& options);

/// Every voxel's local shape, with contacts cleared where a neighbour is empty.
VoxelGrid analyze_voxels(const SampleLattice& lattice, const SampleOptions& options);

/// sample_lattice + analyze_voxels.
VoxelGrid sample_voxels(const TriMesh& mesh, const GridSpec& spec, const SampleOptions& options);

}  // namespace interlock
