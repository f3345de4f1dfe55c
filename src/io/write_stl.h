// write_stl.h — binary STL (little-endian float32), the format every slicer reads.
#pragma once

#include <string>

#include "interlock/mesh.h"

namespace interlock::io {

/// The file's bytes: an 80-byte header (`name`, space padded), the triangle count, then per
/// triangle its unit normal, three corners, and a zero attribute word. Deterministic.
std::string binary_stl(const TriMesh& mesh, const std::string& name);

}  // namespace interlock::io
