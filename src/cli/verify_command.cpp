#include "cli/verify_command.h"

#include <cmath>
#include <filesystem>
#include <ostream>

#include "interlock/assembly_file.h"
#include "interlock/cut_parts.h"
#include "interlock/format_mm.h"
#include "interlock/load_mesh.h"
#include "interlock/verify_interlocking.h"
#include "io/three_mf.h"

namespace interlock::cli {

int run_verify(const std::string& dir, bool json, std::ostream& out, std::ostream& err) {
  auto read = read_assembly(dir);
  if (!read) {
    err << "error: " << read.error().message << "\n";
    return exit_code(read.error().code);
  }
  const AssemblyFile& a = read.value();
  for (const std::string& f : a.part_files)
    if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / f)) {
      err << "error: " << dir << ": part file " << f << " named in assembly.json is missing\n";
      return exit_code(ErrorCode::InvalidInput);
    }
  VerifyOptions v;
  v.group_size = a.group_size;
  // A whole model (it fit the build volume as it was) has no assembly to verify; its part
  // file, the build volume and parts.3mf are checked like any other.
  VerifyReport report;
  report.ok = true;
  if (!a.whole) report = verify_interlocking(a.layout, v);
  // The build volume is checked on the part files themselves (what gets printed): a
  // part's voxel box may overhang the printer where its end voxels are partly empty.
  if (a.build_volume_mm[0] > 0)
    for (size_t k = 0; k < a.part_files.size(); ++k) {
      LoadOptions no_repair;
      no_repair.repair = false;
      const MeshCheck part = check_mesh_file((std::filesystem::path(dir) / a.part_files[k]).string(), no_repair);
      MaterialBox box;
      box.add(part.report.bbox_mm.min);
      box.add(part.report.bbox_mm.max);
      if (!part.mesh) {
        report.ok = false;
        report.failures.push_back({"part_file", a.part_files[k] + ": " + part.report.verdict, {int(k) + 1}, -1, {}});
      } else if (!fits_build_volume(box, a.build_volume_mm, -1e-4)) {
        const Vec3 e = part.report.bbox_mm.size();
        report.ok = false;
        report.failures.push_back({"build_volume", a.part_files[k] + " measures " + format_size(e) + " mm, more than the build volume (" +
                                                       format_size(a.build_volume_mm) + " mm)",
                                   {int(k) + 1}, -1, {}});
      }
    }
  // parts.3mf (folders written since it exists): one object per part file, named after
  // it, each a clean solid resting at z = 0, within the build volume as placed, no two
  // objects' boxes overlapping.
  const std::filesystem::path plates = std::filesystem::path(dir) / "parts.3mf";
  if (std::filesystem::exists(plates)) {
    auto fail = [&](const std::string& what) {
      report.ok = false;
      report.failures.push_back({"parts_3mf", what, {}, -1, {}});
    };
    auto objects = io::read_three_mf(plates.string());
    if (!objects) {
      fail(objects.error().message);
    } else if (objects.value().size() != a.part_files.size()) {
      fail("parts.3mf holds " + std::to_string(objects.value().size()) + " objects for " +
           std::to_string(a.part_files.size()) + " part files");
    } else {
      std::vector<Box3> placed;
      for (size_t k = 0; k < objects.value().size(); ++k) {
        const io::ThreeMfObject& o = objects.value()[k];
        const std::string stem = a.part_files[k].substr(0, a.part_files[k].rfind('.'));
        if (o.name != stem) fail("parts.3mf object " + std::to_string(k + 1) + " is named '" + o.name + "', not '" + stem + "'");
        if (const std::string defect = part_mesh_defect(o.mesh); !defect.empty()) fail(o.name + " in parts.3mf: " + defect);
        Box3 b = bounding_box(o.mesh.vertices);
        b.min = b.min + o.translation;
        b.max = b.max + o.translation;
        if (std::abs(b.min.z) > 1e-3) fail(o.name + " in parts.3mf does not rest on the plate (z from " + format_mm(b.min.z) + " mm)");
        const Vec3 e = b.size();
        if (a.build_volume_mm[0] > 0 && (e.x > a.build_volume_mm[0] + 1e-3 || e.y > a.build_volume_mm[1] + 1e-3 ||
                                         e.z > a.build_volume_mm[2] + 1e-3))
          fail(o.name + " in parts.3mf measures " + format_size(e) + " mm as placed, more than the build volume (" +
               format_size(a.build_volume_mm) + " mm)");
        for (size_t j = 0; j < placed.size(); ++j)
          if (b.min.x < placed[j].max.x && placed[j].min.x < b.max.x && b.min.y < placed[j].max.y && placed[j].min.y < b.max.y)
            fail(o.name + " overlaps " + objects.value()[j].name + " in parts.3mf");
        placed.push_back(b);
      }
    }
  }
  if (json) {
    out << "{\"format\": \"interlock-verify\", \"version\": 1, \"verified\": " << (report.ok ? "true" : "false")
        << ", \"parts\": " << a.layout.part_count << ", \"whole_model\": " << (a.whole ? "true" : "false") << ", \"group_size\": " << a.group_size << ", \"failures\": [";
    for (size_t i = 0; i < report.failures.size(); ++i) {
      std::string m = report.failures[i].message;
      for (char& ch : m)
        if (ch == '"' || ch == '\\') ch = '\'';
      out << (i ? ", " : "") << "{\"check\": \"" << report.failures[i].check << "\", \"message\": \"" << m << "\"}";
    }
    out << "]}\n";
  } else if (report.ok && a.whole) {
    out << dir << ": verified: 1 part, the model whole (it fits the build volume; nothing interlocks)\n";
  } else if (report.ok) {
    out << dir << ": verified: " << a.layout.part_count << " parts, group size " << a.group_size << ", disassembly";
    for (int k = 1; k < a.layout.part_count; ++k) out << " " << k << direction_name(a.layout.directions[size_t(k - 1)]);
    out << "\n";
  }
  if (!report.ok) {
    for (const VerifyFailure& f : report.failures) err << "error: " << dir << ": " << f.check << ": " << f.message << "\n";
    return exit_code(ErrorCode::NoSolution);
  }
  return 0;
}

}  // namespace interlock::cli
