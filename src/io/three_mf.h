// three_mf.h — 3MF files through Debian's lib3mf 1.8 (src/io is the only code that
// includes it): the print plate file parts.3mf, and reading one back (interlock verify,
// tests). Units are millimetres.
#pragma once

#include <string>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock::io {

struct ThreeMfObject {
  std::string name;   ///< shown by slicers ("part_01")
  TriMesh mesh;       ///< in the object's own coordinates
  Vec3 translation;   ///< where its build item puts it
};

/// The file's bytes: one mesh object and one build item (a translation) per object, in
/// order. Object and build UUIDs are derived from the index, so equal input gives equal
/// bytes. InternalError when lib3mf refuses.
Result<std::string> three_mf_bytes(const std::vector<ThreeMfObject>& objects);

/// Every build item of a 3MF file: its object's name and mesh, and the item's
/// translation (InvalidInput when it is not a translation or the object is not a mesh).
Result<std::vector<ThreeMfObject>> read_three_mf(const std::string& path);

}  // namespace interlock::io
