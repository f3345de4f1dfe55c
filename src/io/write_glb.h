// write_glb.h — assembly.glb: the assembled parts, each in its own colour, and an
// animation that takes them out one by one along their removal directions (tinygltf; src/io
// is the only code that includes it).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock::io {

struct GlbPart {
  std::string name;              ///< node name ("part_01")
  const TriMesh* mesh = nullptr;  ///< assembled position, mm, z up
  std::array<float, 3> rgb{};     ///< linear base colour
  Vec3 exit;                      ///< the animation's displacement, mm (0: stays)
};

/// The file's bytes. The scene's root turns z-up millimetres into glTF's y-up metres; the
/// animation "disassembly" moves part k during [k-1, k] * `seconds_per_part` by its
/// `exit`, in part order. Deterministic.
Result<std::string> assembly_glb(const std::vector<GlbPart>& parts, double seconds_per_part = 1.0);

}  // namespace interlock::io
