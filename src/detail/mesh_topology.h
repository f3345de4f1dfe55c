// mesh_topology.h — combinatorial checks of a triangle mesh (no geometry library needed).
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/mesh.h"

namespace interlock::detail {

/// Counts of everything that keeps a soup from being a closed, oriented 2-manifold.
/// Edges are undirected vertex pairs; a face with a repeated corner is degenerate and
/// takes no part in the edge counts.
struct Topology {
  int64_t degenerate_faces = 0;      ///< repeated corner or zero area (collinear corners)
  int64_t edges = 0;                 ///< distinct undirected edges
  int64_t boundary_edges = 0;        ///< used by one face
  int64_t holes = 0;                 ///< closed loops of boundary edges
  int64_t nonmanifold_edges = 0;     ///< used by more than two faces
  int64_t nonmanifold_vertices = 0;  ///< faces around the vertex form more than one fan
  int64_t inconsistent_edges = 0;    ///< two faces traverse the edge in the same direction
  int64_t unreferenced_vertices = 0;
  int64_t components = 0;            ///< face sets connected through shared vertices
  int64_t genus = 0;                 ///< sum over components; meaningful when closed manifold
  std::vector<int32_t> face_component;  ///< #F component id per face (-1 for degenerate faces)

  bool is_closed_manifold_oriented() const {
    return degenerate_faces == 0 && boundary_edges == 0 && nonmanifold_edges == 0 &&
           nonmanifold_vertices == 0 && inconsistent_edges == 0;
  }
};

/// Analyses connectivity; O(F log F). Requires every index in range (TriMesh's invariant).
Topology analyze_topology(const TriMesh& mesh);

/// Whether the corners of a face are collinear or repeated (relative test, scale-free).
bool is_degenerate_triangle(const TriMesh& mesh, int64_t face);

}  // namespace interlock::detail
