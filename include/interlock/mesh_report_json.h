// mesh_report_json.h — the input report as JSON (what `interlock --check --json` prints).
#pragma once

#include <string>

#include "interlock/load_mesh.h"

namespace interlock {

/// One JSON object: path, format, counts, genus, volume_mm3, bbox_mm, defects, warnings,
/// valid, verdict. Keys are stable; numbers are exact integers or doubles.
std::string mesh_report_json(const MeshReport& report, int indent = 2);

}  // namespace interlock
