// assembly_steps.h — how to put the parts together: the disassembly order reversed. The
// base goes down first; then each part, last removed first, is inserted moving against
// its removal direction until it rests against the parts already placed.
#pragma once

#include <string>
#include <vector>

#include "interlock/parts.h"

namespace interlock {

struct AssemblyStep {
  int part = 0;              ///< rank (1 = the key, inserted last)
  int direction = -1;        ///< insertion direction 0..5 (the opposite of removal); -1 for the base
  std::vector<int> touches;  ///< parts already placed that it shares a voxel face with
  std::string text;          ///< "insert part_05.stl moving -x against part_06.stl"
};

/// One step per part, in assembly order. `files` names the parts (index rank - 1).
std::vector<AssemblyStep> assembly_steps(const PartLayout& layout, const std::vector<std::string>& files);

}  // namespace interlock
