// print_report.h — the human-readable input report.
#pragma once

#include <ostream>

#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"

namespace interlock::cli {

void print_mesh_report(std::ostream& out, const MeshReport& report);
void print_pipeline_summary(std::ostream& out, const PipelineResult& result);

}  // namespace interlock::cli
