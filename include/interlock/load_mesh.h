// load_mesh.h — stage 1: read a mesh file, convert to mm, validate, repair what is safe.
//
// In:  a path to STL (binary/ASCII), OBJ, OFF, PLY (ASCII/binary), glTF or GLB.
// Out: a TriMesh in mm that is closed, edge- and vertex-manifold, consistently and
//      outward oriented, free of degenerate faces and self-intersections, with positive
//      volume; plus a MeshReport of what was found and changed. Several components are
//      allowed (reported, with the separate solids among them).
// Fails: ErrorCode::InvalidInput, with a one-line message "FILE: defect: counts[; …]".
// Cost:  O(F log F) for topology; self-intersection check O(F log F) (CGAL box tree).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock {

enum class LengthUnit { Millimetre, Centimetre, Metre, Inch };

/// mm per unit (1, 10, 1000, 25.4).
double millimetres_per(LengthUnit unit);
const char* unit_name(LengthUnit unit);
std::optional<LengthUnit> parse_unit(const std::string& text);

/// From this many faces on, LoadOptions::defer_self_intersections leaves the test in the
/// load: on one core it takes longer than the deformation leaves idle beside the saliency (the
/// 1M-triangle Buddha head: 3.5 s beside a 4.6 s deformation; the run waited for it and
/// took up to 1.6 s longer than with the test in the load in two halves); Table 1's models
/// have 900-63,000.
constexpr size_t kDeferSelfIntersectionsBelow = 100000;

struct LoadOptions {
  LengthUnit unit = LengthUnit::Millimetre;  ///< the unit the file's coordinates are in
  double scale = 1.0;                        ///< extra uniform factor applied after the unit
  /// When > 0: instead of unit and scale, scale the model so that its longest bounding-box
  /// side is this many mm (--longest).
  double fit_longest_mm = 0;
  bool repair = true;                        ///< repair small local self-intersections
  /// Repair only when the self-intersecting faces are at most this fraction of all faces
  /// (and at most kMaxRepairFaces): a fold of a few triangles is a local accident worth
  /// mending; anything larger is a broken model that a repair would silently reshape.
  double max_repair_face_fraction = 0.005;
  /// Leaves the self-intersection test to the caller (self_intersecting_pairs), who runs
  /// it beside other work (below defer_below_faces faces; larger meshes are tested here as
  /// without it): a mesh is returned only when every other check passes, with
  /// defects.self_intersecting_pairs -1 (not yet checked); any other defect is reported as
  /// without this (the file is then checked again in full). The caller must treat a mesh
  /// whose test finds pairs as one this option did not return: load it again without.
  bool defer_self_intersections = false;
  size_t defer_below_faces = kDeferSelfIntersectionsBelow;
};

constexpr int64_t kMaxRepairFaces = 200;

/// Everything the input check found. Counts are of the welded mesh.
struct MeshDefects {
  int64_t nonfinite_vertices = 0;
  int64_t bad_indices = 0;  ///< negative or out-of-range face indices
  int64_t short_polygons = 0;
  int64_t degenerate_faces = 0;
  int64_t boundary_edges = 0;
  int64_t holes = 0;
  int64_t nonmanifold_edges = 0;
  int64_t nonmanifold_vertices = 0;
  int64_t inconsistent_edges = 0;
  int64_t self_intersecting_pairs = -1;  ///< -1: not checked (topology already broken)
  bool zero_volume = false;
};

struct MeshReport {
  std::string path;
  std::string format;
  int64_t file_vertices = 0;  ///< as the reader delivered them
  int64_t file_triangles = 0;
  int64_t welded_vertices = 0;       ///< merged because they shared a position
  int64_t unreferenced_vertices = 0; ///< dropped: no face used them
  int64_t input_vertices = 0;   ///< after welding, before any repair
  int64_t input_triangles = 0;
  int64_t vertices = 0;         ///< of the mesh the pipeline uses
  int64_t triangles = 0;
  int64_t components = 0;
  /// The separate solids: components enclosing material (positive volume once oriented;
  /// a cavity's shell is negative), each with its volume and box, the largest first. Set
  /// for a valid mesh only.
  struct Solid {
    double volume_mm3 = 0;
    Box3 bbox_mm;
  };
  std::vector<Solid> solids;
  int64_t genus = -1;  ///< -1 unless closed and manifold
  double volume_mm3 = 0;
  Box3 bbox_mm;
  double unit_mm = 1.0;  ///< mm per file unit including --scale
  MeshDefects defects;
  int64_t flipped_components = 0;  ///< inverted components turned outward
  int64_t repaired_faces_removed = 0;
  int64_t repaired_faces_added = 0;
  std::vector<std::string> warnings;
  bool valid = false;
  std::string verdict;  ///< "ok", "ok (repaired)", or the defect list
};

struct MeshCheck {
  MeshReport report;
  std::optional<TriMesh> mesh;  ///< set when the input is valid
  std::optional<Error> error;   ///< set when it is not
  /// LoadOptions::defer_self_intersections left the test out: every check before it passed.
  bool self_intersections_deferred = false;
};

/// Loads and checks; always returns a report, even for unreadable files.
MeshCheck check_mesh_file(const std::string& path, const LoadOptions& options);

/// The stage: the checked mesh or the error.
struct LoadedMesh {
  TriMesh mesh;
  MeshReport report;
};
Result<LoadedMesh> load_mesh(const std::string& path, const LoadOptions& options);

/// The test LoadOptions::defer_self_intersections leaves out: the face pairs of `mesh` that
/// intersect (0 for a mesh without self-intersections); `one_thread` keeps it on the calling
/// thread (beside other work), else large meshes are checked in two halves side by side.
Result<int64_t> self_intersecting_pairs(const TriMesh& mesh, bool one_thread);

/// Validates a soup as check_mesh_file does after reading it: converts units, welds by
/// position when asked, checks, repairs. `name` starts every message. Exposed so tests can
/// check constructed meshes without files.
MeshCheck check_mesh(RawMesh mesh, bool weld_by_position, const std::string& name,
                     const LoadOptions& options);

}  // namespace interlock
