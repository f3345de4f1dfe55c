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

/// The float32 that parts.3mf holds for a coordinate `v`. lib3mf 1.8 writes a vertex
/// coordinate f = float(v) as the integer trunc(f * 1e6f) (a float32 product) with six
/// decimals, and reads it back with strtof; at 100 mm that is a step of 8e-6 mm. A value
/// this returns is returned again for itself, so a mesh rounded with it is written and
/// read back bit for bit.
float three_mf_coordinate(double v);

/// The float32 that parts.3mf holds for a build item's translation `t`: lib3mf writes the
/// transform's numbers as C++ streams do (six significant digits: 1052.986 becomes
/// 1052.99) and reads them with strtof. Returned again for itself.
float three_mf_translation(double t);

/// The file's bytes: one mesh object and one build item (a translation) per object, in
/// order. Object and build UUIDs are derived from the index, so equal input gives equal
/// bytes. The bytes are read back before they are returned: every object must come back
/// with the same name, the same triangles and bit-identical vertices (which holds for
/// coordinates from three_mf_coordinate) and translation (from three_mf_translation). Internal
/// error when lib3mf refuses or the file does not read back so.
Result<std::string> three_mf_bytes(const std::vector<ThreeMfObject>& objects);

/// Every build item of a 3MF file: its object's name and mesh, and the item's
/// translation (InvalidInput when it is not a translation or the object is not a mesh).
Result<std::vector<ThreeMfObject>> read_three_mf(const std::string& path);

/// The same for a file's bytes in memory; `source` names it in messages.
Result<std::vector<ThreeMfObject>> read_three_mf_bytes(const std::string& bytes, const std::string& source);

}  // namespace interlock::io
