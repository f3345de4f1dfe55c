// cut_parts.h — stage 11: each part's solid intersected with the (deformed) model (CSG).
//
// Method "auto": CGAL corefinement with the Epick kernel and throw_on_self_intersection;
// a part whose result fails the checks is cut again with Epeck, then with Nef polyhedra.
// "nef" uses only Nef (the design card's path, for comparison); "epick" / "epeck" only that
// kernel. Parts are cut in parallel. Every result is rounded to float32 and welded (exactly
// what its STL file will hold) and then checked: closed, 2-manifold, consistently oriented,
// no degenerate or self-intersecting faces, one component, positive volume. A fold that
// the rounding made (a micrometre needle triangle) is repaired locally and checked again.
// Fails: ErrorCode::Internal naming the part and its defect when no method gives a clean
// result for it.
#pragma once

#include <string>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/part_solids.h"
#include "interlock/result.h"

namespace interlock {

enum class CsgMethod { Auto, Epick, Epeck, Nef };
const char* csg_method_name(CsgMethod m);
/// "auto", "epick", "epeck", "nef"; false when unknown.
bool parse_csg_method(const std::string& name, CsgMethod& out);

struct CutPart {
  TriMesh mesh;          ///< float32-exact coordinates, welded, checked
  double volume_mm3 = 0;
  Box3 bbox;
  std::string method;    ///< what produced it: "epick", "epeck" or "nef"
};

struct CutReport {
  std::vector<CutPart> parts;  ///< index k-1 for part k
  double model_volume_mm3 = 0;
  double parts_volume_mm3 = 0;  ///< their sum (the model less the clearance)
  int fallbacks = 0;            ///< parts that needed a method after the first
  int slivers = 0;              ///< loose crumbs dropped (see cut_parts)
  int rounding_repairs = 0;     ///< folds and flat faces from float32 rounding repaired locally
  double sliver_volume_mm3 = 0;
};

/// What is wrong with a part mesh as a printable solid; empty when nothing.
std::string part_mesh_defect(const TriMesh& mesh);

/// How a file stores one coordinate. nullptr: float32 (STL). A rounding must give float32
/// values it maps to themselves (io::three_mf_coordinate: what parts.3mf stores).
using CoordinateRounding = float (*)(double);

/// Rounds every coordinate (float32 unless `round` says otherwise) and merges vertices that
/// then coincide; drops faces that lose a corner in the merge.
TriMesh round_to_float(const TriMesh& mesh, CoordinateRounding round = nullptr);

/// A rounded mesh made fit for its file: checked (part_mesh_defect), folds and flat faces
/// the rounding made repaired locally (counted in `repairs`), rounded the same way and
/// checked again; a clean mesh's vertices are then numbered by first use
/// (renumber_by_first_use). The remaining defect, empty when clean.
std::string settle_rounded_mesh(TriMesh& mesh, int& repairs, CoordinateRounding round = nullptr);

/// `sliver_mm3`: a cut that falls apart into one piece and crumbs smaller than this (a thin
/// fin of the model clipped at a seam) keeps the piece; the crumbs are counted in the
/// report. A second piece any larger fails the part.
Result<CutReport> cut_parts(const TriMesh& model, const std::vector<PartSolid>& solids, CsgMethod method,
                            double sliver_mm3 = 0);

}  // namespace interlock
