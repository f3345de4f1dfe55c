#include "cli/verify_command.h"

#include <cmath>
#include <filesystem>
#include <ostream>

#include "interlock/assembly_file.h"
#include "interlock/load_mesh.h"
#include "interlock/verify_interlocking.h"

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
  VerifyReport report = verify_interlocking(a.layout, v);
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
        report.failures.push_back({"build_volume", a.part_files[k] + " measures " + std::to_string(e.x) + " x " +
                                                       std::to_string(e.y) + " x " + std::to_string(e.z) +
                                                       " mm, more than the build volume",
                                   {int(k) + 1}, -1, {}});
      }
    }
  if (json) {
    out << "{\"format\": \"interlock-verify\", \"version\": 1, \"verified\": " << (report.ok ? "true" : "false")
        << ", \"parts\": " << a.layout.part_count << ", \"group_size\": " << a.group_size << ", \"failures\": [";
    for (size_t i = 0; i < report.failures.size(); ++i) {
      std::string m = report.failures[i].message;
      for (char& ch : m)
        if (ch == '"' || ch == '\\') ch = '\'';
      out << (i ? ", " : "") << "{\"check\": \"" << report.failures[i].check << "\", \"message\": \"" << m << "\"}";
    }
    out << "]}\n";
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
