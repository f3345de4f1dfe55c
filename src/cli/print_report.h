// print_report.h — the human-readable input report.
#pragma once

#include <ostream>
#include <string>

#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"

namespace interlock::cli {

void print_mesh_report(std::ostream& out, const MeshReport& report);
void print_pipeline_summary(std::ostream& out, const PipelineResult& result);
/// The summary's account of the boundary voxels attached ("... in 2 passes").
std::string attached_phrase(const AttachReport& attach);

}  // namespace interlock::cli
