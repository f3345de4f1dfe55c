// read_mesh_file.cpp — picks the reader by extension, after checks every reader needs.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "io/read_mesh_file.h"

namespace interlock::io {

const char* format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Stl: return "STL";
    case MeshFormat::Obj: return "OBJ";
    case MeshFormat::Off: return "OFF";
    case MeshFormat::Ply: return "PLY";
    case MeshFormat::Gltf: return "glTF";
    case MeshFormat::Glb: return "GLB";
  }
  return "?";
}

Result<ReadMesh> read_mesh_file(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string name = p.filename().string().empty() ? path : p.filename().string();
  std::error_code ec;
  fs::file_status st = fs::status(p, ec);
  if (ec || !fs::exists(st))
    return make_error(ErrorCode::InvalidInput, name + ": cannot open: no such file");
  if (fs::is_directory(st))
    return make_error(ErrorCode::InvalidInput, name + ": cannot open: is a directory");
  if (!fs::is_regular_file(st))
    return make_error(ErrorCode::InvalidInput, name + ": cannot open: not a regular file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return make_error(ErrorCode::InvalidInput, name + ": cannot open: permission denied");
  }
  const std::uintmax_t size = fs::file_size(p, ec);
  if (ec) return make_error(ErrorCode::InvalidInput, name + ": cannot open: " + ec.message());
  if (size == 0) return make_error(ErrorCode::InvalidInput, name + ": empty file");

  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  MeshFormat format;
  if (ext == ".stl") format = MeshFormat::Stl;
  else if (ext == ".obj") format = MeshFormat::Obj;
  else if (ext == ".off") format = MeshFormat::Off;
  else if (ext == ".ply") format = MeshFormat::Ply;
  else if (ext == ".gltf") format = MeshFormat::Gltf;
  else if (ext == ".glb") format = MeshFormat::Glb;
  else
    return make_error(ErrorCode::InvalidInput,
                      name + ": unsupported format '" + ext +
                          "' (expected .stl, .obj, .off, .ply, .gltf or .glb)");

  if (format == MeshFormat::Obj) return read_obj(path, name);  // its own checks, in its one pass
  Status pre = precheck_file(path, name, format, size);
  if (!pre) return pre.error();
  if (format == MeshFormat::Gltf || format == MeshFormat::Glb)
    return read_with_tinygltf(path, name, format);
  if (format == MeshFormat::Ply) return read_ply(path, name);
  if (format == MeshFormat::Stl && is_binary_stl(path, size)) return read_binary_stl(path, name);
  return read_with_openmesh(path, name, format);
}

}  // namespace interlock::io
