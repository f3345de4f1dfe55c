#include "cli/verify_command.h"

#include <cmath>
#include <filesystem>
#include <ostream>

#include "interlock/assembly_file.h"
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
  if (a.build_volume_mm[0] > 0)
    for (int k = 0; k < 3; ++k) v.build_volume[size_t(k)] = int(std::floor(a.build_volume_mm[size_t(k)] / a.voxel_size_mm + 1e-9));
  const VerifyReport report = verify_interlocking(a.layout, v);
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
