// print_report.h — the human-readable input report.
#pragma once

#include <ostream>

#include "interlock/load_mesh.h"

namespace interlock::cli {

void print_mesh_report(std::ostream& out, const MeshReport& report);

}  // namespace interlock::cli
