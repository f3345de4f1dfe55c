// assembly_file.cpp — reading assembly.json with every field checked.
#include "interlock/assembly_file.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace interlock {

int parse_direction(const std::string& name) {
  for (int d = 0; d < 6; ++d)
    if (name == direction_name(d)) return d;
  return -1;
}

std::string assembly_json(const AssemblyFile& a, const std::array<double, 3>& origin_mm) {
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (int k = 1; k <= a.layout.part_count; ++k) {
    const int d = a.layout.directions[size_t(k - 1)];
    parts.push_back({{"rank", k},
                     {"file", a.part_files[size_t(k - 1)]},
                     {"removal_direction", d >= 0 ? nlohmann::ordered_json(direction_name(d)) : nullptr}});
  }
  std::vector<int> labels(a.layout.labels.begin(), a.layout.labels.end());
  std::vector<int> solid(a.layout.solid.begin(), a.layout.solid.end());
  const nlohmann::ordered_json j = {{"format", "interlock-assembly"},
                                    {"version", 1},
                                    {"build_volume_mm", a.build_volume_mm},
                                    {"grid", {{"origin_mm", origin_mm}, {"voxel_size_mm", a.voxel_size_mm}, {"dims", a.layout.dims}}},
                                    {"labels", labels},
                                    {"solid", solid},
                                    {"parts", parts},
                                    {"group_size", a.group_size}};
  return j.dump();
}

Result<AssemblyFile> read_assembly(const std::string& dir) {
  const std::string path = dir + "/assembly.json";
  auto bad = [&](const std::string& what) { return make_error(ErrorCode::InvalidInput, path + ": " + what); };
  std::ifstream in(path);
  if (!in) return bad("cannot read it (is " + dir + " an interlock output folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return bad(std::string("not valid JSON: ") + e.what());
  }
  AssemblyFile a;
  try {
    if (j.value("format", "") != "interlock-assembly") return bad("not an interlock assembly (\"format\")");
    if (j.value("version", 0) != 1) return bad("unsupported version (this build reads version 1)");
    if (j.value("whole_model", false)) {
      // One part, the model whole: no grid, nothing interlocks.
      if (!j.at("grid").is_null()) return bad("a whole_model assembly has no grid (\"grid\" must be null)");
      const auto& parts = j.at("parts");
      if (parts.size() != 1) return bad("a whole_model assembly has exactly one part");
      if (j.contains("build_volume_mm") && !j["build_volume_mm"].is_null())
        for (int k = 0; k < 3; ++k) a.build_volume_mm[size_t(k)] = j["build_volume_mm"].at(size_t(k)).get<double>();
      a.whole = true;
      a.group_size = j.value("group_size", 3);
      a.layout.part_count = 1;
      a.layout.directions = {-1};
      a.part_files = {parts.at(0).value("file", std::string("part_01.stl"))};
      return a;
    }
    const auto& grid = j.at("grid");
    a.voxel_size_mm = grid.at("voxel_size_mm").get<double>();
    PartLayout& layout = a.layout;
    for (int k = 0; k < 3; ++k) {
      layout.dims[size_t(k)] = grid.at("dims").at(size_t(k)).get<int>();
      if (layout.dims[size_t(k)] < 1 || layout.dims[size_t(k)] > 4096) return bad("grid dims out of range");
    }
    if (!(a.voxel_size_mm > 0)) return bad("grid voxel_size_mm must be positive");
    if (j.contains("build_volume_mm") && !j["build_volume_mm"].is_null())
      for (int k = 0; k < 3; ++k) a.build_volume_mm[size_t(k)] = j["build_volume_mm"].at(size_t(k)).get<double>();
    a.group_size = j.value("group_size", 3);
    if (a.group_size < 3) return bad("group_size must be at least 3");
    const size_t cells = size_t(layout.cell_count());
    const auto& labels = j.at("labels");
    const auto& solid = j.at("solid");
    if (labels.size() != cells || solid.size() != cells)
      return bad("labels and solid must have nx*ny*nz = " + std::to_string(cells) + " entries");
    const auto& parts = j.at("parts");
    layout.part_count = int(parts.size());
    if (layout.part_count < 2 || layout.part_count > 32000) return bad("an assembly needs 2 or more parts");
    layout.labels.resize(cells);
    layout.solid.resize(cells);
    for (size_t c = 0; c < cells; ++c) {
      const int l = labels[c].get<int>(), s = solid[c].get<int>();
      if (l < 0 || l > layout.part_count) return bad("label " + std::to_string(l) + " at cell " + std::to_string(c) + " names no part");
      if (s != 0 && s != 1) return bad("solid must be 0 or 1");
      layout.labels[c] = PartId(l);
      layout.solid[c] = uint8_t(s);
    }
    layout.directions.assign(size_t(layout.part_count), -1);
    a.part_files.resize(size_t(layout.part_count));
    for (const auto& p : parts) {
      const int rank = p.at("rank").get<int>();
      if (rank < 1 || rank > layout.part_count || !a.part_files[size_t(rank - 1)].empty())
        return bad("part ranks must be 1.." + std::to_string(layout.part_count) + ", each once");
      a.part_files[size_t(rank - 1)] = p.value("file", std::string("part ") + std::to_string(rank));
      const auto& d = p.at("removal_direction");
      if (rank < layout.part_count) {
        const int d_index = d.is_string() ? parse_direction(d.get<std::string>()) : -1;
        if (d_index < 0) return bad("part " + std::to_string(rank) + ": removal_direction must be one of +x -x +y -y +z -z");
        layout.directions[size_t(rank - 1)] = int8_t(d_index);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    return bad(std::string("missing or mistyped field: ") + e.what());
  }
  return a;
}

}  // namespace interlock
