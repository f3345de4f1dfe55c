#include "cli/print_report.h"

#include <cstdio>
#include <string>

namespace interlock::cli {
namespace {

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

void print_mesh_report(std::ostream& out, const MeshReport& r) {
  out << "input        " << r.path << (r.format.empty() ? "" : " (" + r.format + ")") << "\n";
  if (r.file_triangles > 0) {
    out << "vertices     " << r.vertices << "  (" << r.file_vertices << " in file";
    if (r.welded_vertices) out << ", " << r.welded_vertices << " welded";
    if (r.unreferenced_vertices) out << ", " << r.unreferenced_vertices << " unused";
    out << ")\n";
    out << "faces        " << r.triangles;
    if (r.triangles != r.input_triangles) out << "  (" << r.input_triangles << " before repair)";
    out << "\n";
    out << "components   " << r.components << "\n";
    out << "genus        " << (r.genus < 0 ? std::string("n/a (not a closed manifold)") : std::to_string(r.genus)) << "\n";
    out << "volume       " << fixed(r.volume_mm3) << " mm^3\n";
    const Vec3 s = r.bbox_mm.size();
    out << "bounding box " << fixed(s.x) << " x " << fixed(s.y) << " x " << fixed(s.z) << " mm  from ("
        << fixed(r.bbox_mm.min.x) << ", " << fixed(r.bbox_mm.min.y) << ", " << fixed(r.bbox_mm.min.z)
        << ") to (" << fixed(r.bbox_mm.max.x) << ", " << fixed(r.bbox_mm.max.y) << ", "
        << fixed(r.bbox_mm.max.z) << ")\n";
  }
  out << "verdict      " << r.verdict << "\n";
}

}  // namespace interlock::cli
