// deform_remesh.h — the remeshing that makes the surface around the voxels to fix fine and
// regular before Eq. (1) moves it (deform_fragments.cpp), and the cell marks it shares.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "cgal/surface_ops.h"
#include "interlock/grid.h"
#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock::detail {

/// Marks `cell` and its 26 neighbours.
void mark_around(const GridSpec& spec, int64_t cell, std::vector<uint8_t>& marks);

/// Faces whose bounding box meets a marked cell.
std::vector<int32_t> faces_in_marked_cells(const TriMesh& mesh, const GridSpec& spec, const std::vector<uint8_t>& marks);

/// Marks the cells met by every face of `after` that is not a face of `before` (the same
/// three points): what a remeshing changed, including the faces outside its patch that
/// its splits of the patch's border edges cut, or that moved with a border vertex.
void mark_new_faces(const TriMesh& before, const TriMesh& after, const GridSpec& spec, std::vector<uint8_t>& marks);

/// Every face that meets one of `cells` or their 26 neighbours, none of them in a cell
/// already `done` (marked done here); empty when there is none, or when the surface there
/// is already four times finer than `target_edge`.
std::vector<int32_t> faces_to_remesh(const TriMesh& mesh, const GridSpec& spec, const std::vector<CellIndex>& cells,
                                     std::vector<uint8_t>& done, double target_edge);

/// CGAL's isotropic remeshing of `faces`, where it refined a coarse patch (or `every` time)
/// checked for folds around `cells` and wherever it changed faces, and remeshed again where
/// it folded (at most `mendings` times; counted in `mended`). The cells of every face it
/// changed are marked in `changed_cells`. `checker` is left holding the result or reset.
/// Fails: GeometryFailure when a fold stays.
Result<TriMesh> remesh_without_folds(const TriMesh& mesh, const std::vector<int32_t>& faces, const GridSpec& spec,
                                     const std::vector<CellIndex>& cells, double target_edge, int iterations,
                                     int mendings, bool every, std::unique_ptr<cgal::SurfaceChecker>& checker,
                                     int64_t& mended, std::vector<uint8_t>& changed_cells);

}  // namespace interlock::detail
