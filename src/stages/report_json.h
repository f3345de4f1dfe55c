// report_json.h — JSON objects of the reports (private: nlohmann stays out of include/).
#pragma once

#include <nlohmann/json.hpp>

#include "interlock/load_mesh.h"

namespace interlock {

nlohmann::ordered_json mesh_report_object(const MeshReport& report);

}  // namespace interlock
