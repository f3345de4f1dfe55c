#include "interlock/mesh_report_json.h"

#include "stages/report_json.h"

namespace interlock {

nlohmann::ordered_json mesh_report_object(const MeshReport& r) {
  using nlohmann::ordered_json;
  const MeshDefects& d = r.defects;
  ordered_json defects = {
      {"nonfinite_vertices", d.nonfinite_vertices},
      {"bad_indices", d.bad_indices},
      {"short_polygons", d.short_polygons},
      {"degenerate_faces", d.degenerate_faces},
      {"boundary_edges", d.boundary_edges},
      {"holes", d.holes},
      {"nonmanifold_edges", d.nonmanifold_edges},
      {"nonmanifold_vertices", d.nonmanifold_vertices},
      {"inconsistent_edges", d.inconsistent_edges},
      {"self_intersecting_pairs", d.self_intersecting_pairs < 0 ? ordered_json(nullptr)
                                                                : ordered_json(d.self_intersecting_pairs)},
      {"zero_volume", d.zero_volume},
  };
  ordered_json j = {
      {"path", r.path},
      {"format", r.format},
      {"file_vertices", r.file_vertices},
      {"file_triangles", r.file_triangles},
      {"welded_vertices", r.welded_vertices},
      {"unreferenced_vertices", r.unreferenced_vertices},
      {"input_vertices", r.input_vertices},
      {"input_triangles", r.input_triangles},
      {"vertices", r.vertices},
      {"triangles", r.triangles},
      {"components", r.components},
      {"solids", r.solids.size()},
      {"genus", r.genus < 0 ? ordered_json(nullptr) : ordered_json(r.genus)},
      {"volume_mm3", r.volume_mm3},
      {"bbox_mm", {{r.bbox_mm.min.x, r.bbox_mm.min.y, r.bbox_mm.min.z},
                   {r.bbox_mm.max.x, r.bbox_mm.max.y, r.bbox_mm.max.z}}},
      {"mm_per_unit", r.unit_mm},
      {"flipped_components", r.flipped_components},
      {"repaired_faces_removed", r.repaired_faces_removed},
      {"repaired_faces_added", r.repaired_faces_added},
      {"defects", defects},
      {"warnings", r.warnings},
      {"valid", r.valid},
      {"verdict", r.verdict},
  };
  return j;
}

std::string mesh_report_json(const MeshReport& r, int indent) { return mesh_report_object(r).dump(indent); }

}  // namespace interlock
