// read_mesh_file.h — the only door from files into the program (src/io is the only code
// that includes OpenMesh or tinygltf). Returns a raw soup; validation happens in load_mesh.
#pragma once

#include <string>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock::io {

enum class MeshFormat { Stl, Obj, Off, Ply, Gltf, Glb };

const char* format_name(MeshFormat format);

struct ReadMesh {
  RawMesh mesh;
  MeshFormat format = MeshFormat::Stl;
  /// True when the format has no shared vertex indexing worth keeping (STL) or splits
  /// vertices at attribute seams (glTF): the caller welds by position.
  bool weld_by_position = false;
  std::vector<std::string> warnings;
};

/// Reads ASCII STL and OFF through OpenMesh, binary STL, OBJ and PLY (ASCII, binary) by
/// our own readers and glTF/GLB
/// through tinygltf (node transforms applied, all triangle primitives). Polygons are
/// fan-triangulated. Errors (ErrorCode::InvalidInput) start with the file's name.
Result<ReadMesh> read_mesh_file(const std::string& path);

// The per-library halves (each in its own .cpp).
Result<ReadMesh> read_with_openmesh(const std::string& path, const std::string& display_name,
                                    MeshFormat format);
Result<ReadMesh> read_with_tinygltf(const std::string& path, const std::string& display_name,
                                    MeshFormat format);
/// Binary STL (the file's size is 84 + 50 × its triangle count) by our own reader: the
/// soup OpenMesh's reader gives (corners welded by position in order of first use, facets
/// whose corners weld together skipped), without its std::map.
Result<ReadMesh> read_binary_stl(const std::string& path, const std::string& display_name);
/// OBJ in one pass by our own reader: the soup OpenMesh's reader gives (see obj_reader.cpp),
/// with the defects it passed over silently named.
Result<ReadMesh> read_obj(const std::string& path, const std::string& display_name);
/// PLY (ASCII, binary either endianness) by our own bounds-checked reader.
Result<ReadMesh> read_ply(const std::string& path, const std::string& display_name);
/// True when the file's size is 84 + 50 × the triangle count in its header: binary STL,
/// whatever the header's text says (precheck_file and read_mesh_file decide by this).
bool is_binary_stl(const std::string& path, std::uintmax_t size);
/// Cheap structural checks before a library parser sees the bytes: declared counts against
/// the file size, so a lying header is a clear error rather than a huge allocation or a hang.
Status precheck_file(const std::string& path, const std::string& display_name, MeshFormat format,
                     std::uintmax_t size);

}  // namespace interlock::io
