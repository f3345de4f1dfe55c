#include <nlohmann/json.hpp>

#include "interlock/assembly_file.h"
#include "interlock/assembly_steps.h"
#include "interlock/pipeline.h"
#include "stages/report_json.h"

namespace interlock {
namespace {

nlohmann::ordered_json counts(const VoxelCounts& c, bool classified) {
  nlohmann::ordered_json j = {{"total", c.total},   {"full", c.full},
                              {"partial", c.partial}, {"tiny", c.tiny},
                              {"disconnected", c.disconnected}};
  if (classified) {
    j["internal"] = c.internal;
    j["boundary"] = c.boundary;
    j["bridges"] = c.bridges;
  }
  return j;
}

nlohmann::ordered_json parts_object(const PipelineResult& r) {
  if (!r.has_parts) return nullptr;
  const PartLayout& layout = r.parts.layout;
  if (r.whole) {
    // The model as it is: no voxels, nothing interlocks, nothing to verify.
    const CutPart& cut = r.cut.parts.front();
    return {{"count", 1},
            {"whole_model", true},
            {"verified", nullptr},
            {"list",
             {{{"rank", 1},
               {"removal_direction", nullptr},
               {"file", r.part_files.front()},
               {"volume_mm3", cut.volume_mm3},
               {"bbox_mm", {{cut.bbox.min.x, cut.bbox.min.y, cut.bbox.min.z}, {cut.bbox.max.x, cut.bbox.max.y, cut.bbox.max.z}}},
               {"csg", cut.method}}}}};
  }
  std::vector<int64_t> size(size_t(layout.part_count) + 1, 0), internal(size_t(layout.part_count) + 1, 0);
  for (PartId l : layout.labels) ++size[size_t(l)];
  for (PartId l : r.initial_layout.labels) ++internal[size_t(l)];
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (int k = 1; k <= layout.part_count; ++k) {
    const int d = layout.directions[size_t(k - 1)];
    list.push_back({{"rank", k},
                    {"removal_direction", d >= 0 ? nlohmann::ordered_json(direction_name(d)) : nullptr},
                    {"voxel_count", size[size_t(k)]},
                    {"internal_voxel_count", internal[size_t(k)]}});
    if (r.has_geometry) {
      const CutPart& cut = r.cut.parts[size_t(k - 1)];
      list.back()["file"] = r.part_files[size_t(k - 1)];
      list.back()["volume_mm3"] = cut.volume_mm3;
      list.back()["bbox_mm"] = {{cut.bbox.min.x, cut.bbox.min.y, cut.bbox.min.z}, {cut.bbox.max.x, cut.bbox.max.y, cut.bbox.max.z}};
      list.back()["csg"] = cut.method;
    }
  }
  const AttachRejections& rej = r.attach.rejected;
  return {{"count", layout.part_count},
          {"verified", r.verification.ok},
          {"build_volume_voxels", r.build_volume_voxels},
          {"boundary_margin_voxels", r.boundary_margin_voxels},
          {"search_round", r.search_round == PipelineResult::SearchRound::FirstSet ? "first sets without a margin"
                           : r.search_round == PipelineResult::SearchRound::Reach  ? "reach"
                                                                                    : "margin"},
          {"restarts", r.parts.restarts},
          {"search_counted_s", r.search_counted_s},
          {"balance_moves", r.parts.balance_moves},
          {"internal_size_ratio", r.parts.size_ratio},
          {"size_ratio", size_ratio(layout)},
          {"unassigned_internal_voxels", r.parts.excluded_cells},
          {"attach",
           {{"tries", r.attach_tries},
            {"passes", r.attach.passes},
            {"attached", r.attach.attached},
            {"as_planned", r.attach.by_owner},
            {"in_sweep", r.attach.forced},
            {"room_made", r.attach.room_made},
            {"placed_by_moving_others", r.attach.unblocked},
            {"unattached", r.attach.unattached.size()},
            {"rejected",
             {{"weak_connection", rej.weak_connection},
              {"build_volume", rej.build_volume},
              {"blocks_earlier_part", rej.blocks_earlier},
              {"blocked_by_later_part", rej.blocked_ahead}}}}},
          {"seams",
           {{"score_before", r.seams.score_before},
            {"score_after", r.seams.score_after},
            {"moves", r.seams.moves},
            {"trials", r.seams.trials}}},
          {"list", list}};
}

nlohmann::ordered_json options_object(const PipelineOptions& o) {
  using nlohmann::ordered_json;
  return {{"unit", unit_name(o.load.unit)},
          {"scale", o.load.scale},
          {"longest_mm", o.load.fit_longest_mm > 0 ? nlohmann::ordered_json(o.load.fit_longest_mm) : nlohmann::ordered_json(nullptr)},
          {"repair", o.load.repair},
          {"resolution", o.grid.voxel_size_mm > 0 ? ordered_json(nullptr) : ordered_json(o.grid.resolution)},
          {"voxel_size_mm", o.grid.voxel_size_mm > 0 ? ordered_json(o.grid.voxel_size_mm) : ordered_json(nullptr)},
          {"subsamples", o.grid.subsamples_per_axis},
          {"size_trials", o.grid.size_trials},
          {"max_voxels", o.grid.max_voxels},
          {"seed", o.grid.seed},
          {"tiny_volume", o.grid.sample.tiny_volume},
          {"internal_min_volume", o.classify.internal_min_volume},
          {"tiny_contact", o.classify.tiny_contact},
          {"deform", o.deform.enabled},
          {"parts", o.auto_parts ? nlohmann::ordered_json("auto") : nlohmann::ordered_json(o.extraction.parts)},
          {"group_size", o.extraction.group_size},
          {"build_volume_mm", o.build_volume_mm},
          {"time_limit_s", o.extraction.time_limit_s},
          {"seams", o.seams.enabled},
          {"clearance_mm", o.solids.clearance_mm},
          {"csg", csg_method_name(o.csg)}};
}

nlohmann::ordered_json timings_object(const PipelineResult& r) {
  nlohmann::ordered_json timings = nlohmann::ordered_json::object();
  double total = 0;
  for (const StageTime& t : r.timings) {
    timings[t.stage] = timings.value(t.stage, 0.0) + t.seconds;  // a stage run twice adds up
    total += t.seconds;
  }
  timings["total"] = total;
  return timings;
}

nlohmann::ordered_json geometry_object(const PipelineResult& r) {
  if (!r.has_geometry) return nullptr;
  const double loss = r.cut.model_volume_mm3 - r.cut.parts_volume_mm3;
  return {{"model_volume_mm3", r.cut.model_volume_mm3},
          {"parts_volume_mm3", r.cut.parts_volume_mm3},
          {"clearance_loss_mm3", loss},
          {"clearance_loss_fraction", r.cut.model_volume_mm3 > 0 ? loss / r.cut.model_volume_mm3 : 0.0},
          {"mating_voxel_faces", r.mating_faces},
          {"split_vertices", r.split_vertices},
          {"csg_fallbacks", r.cut.fallbacks},
          {"slivers_dropped", r.cut.slivers},
          {"rounding_repairs", r.cut.rounding_repairs},
          {"sliver_volume_mm3", r.cut.sliver_volume_mm3}};
}

}  // namespace

nlohmann::ordered_json steps_array(const PipelineResult& r) {
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  if (!r.has_parts) return steps;
  int n = 0;
  for (const AssemblyStep& s : assembly_steps(r.parts.layout, part_file_names(r.parts.layout.part_count)))
    steps.push_back({{"step", ++n},
                     {"part", s.part},
                     {"file", part_file_name(s.part, r.parts.layout.part_count)},
                     {"action", s.direction < 0 ? "place" : "insert"},
                     {"direction", s.direction < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(direction_name(s.direction))},
                     {"touches", s.touches},
                     {"text", s.text}});
  return steps;
}

nlohmann::ordered_json part_count_object(const PipelineResult& r) {
  nlohmann::ordered_json tried = nlohmann::ordered_json::array();
  for (const auto& t : r.counts_tried)
    tried.push_back({{"parts", t.parts},
                     {"resolution", t.resolution > 0 ? nlohmann::ordered_json(t.resolution) : nlohmann::ordered_json(nullptr)},
                     {"outcome", t.outcome},
                     {"again", t.again}});
  return {{"automatic", !r.counts_tried.empty()},
          {"parts", r.has_parts ? r.parts.layout.part_count : 0},
          {"at_least", r.cells_apart},
          {"whole_model", r.whole},
          {"tried", tried}};
}

nlohmann::ordered_json build_volume_object(const PipelineResult& r) {
  const BuildVolumeSource& b = r.build_volume_source;
  return {{"usable_mm", r.build_volume_mm[0] > 0 ? nlohmann::ordered_json(r.build_volume_mm) : nlohmann::ordered_json(nullptr)},
          {"printer", b.printer.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(b.printer)},
          {"printer_mm", b.printer.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(b.printer_mm)},
          {"margin_mm", b.margin_mm}};
}

std::string assembly_document(const PipelineResult& r, const PipelineOptions& o) {
  using nlohmann::ordered_json;
  AssemblyFile core;
  core.layout = r.parts.layout;
  core.group_size = o.extraction.group_size;
  core.voxel_size_mm = r.grid.voxel_size;
  core.build_volume_mm = o.build_volume_mm;
  core.part_files = r.part_files;
  const ordered_json base = ordered_json::parse(assembly_json(core, {r.grid.origin.x, r.grid.origin.y, r.grid.origin.z}));
  ordered_json parts = ordered_json::array();
  std::vector<int64_t> voxels(size_t(core.layout.part_count) + 1, 0);
  for (PartId l : core.layout.labels) ++voxels[size_t(l)];
  for (int k = 1; k <= core.layout.part_count; ++k) {
    ordered_json p = base["parts"][size_t(k - 1)];
    p["voxel_count"] = voxels[size_t(k)];
    if (r.has_geometry) {
      const CutPart& cut = r.cut.parts[size_t(k - 1)];
      p["volume_mm3"] = cut.volume_mm3;
      p["bbox_mm"] = {{cut.bbox.min.x, cut.bbox.min.y, cut.bbox.min.z}, {cut.bbox.max.x, cut.bbox.max.y, cut.bbox.max.z}};
      p["triangles"] = cut.mesh.triangles.size();
      p["csg"] = cut.method;
      if (size_t(k - 1) < r.print_poses.size()) {
        const PrintPose& pose = r.print_poses[size_t(k - 1)];
        const Box3 pb = bounding_box(pose.mesh.vertices);
        p["print"] = {{"file", "print/" + r.part_files[size_t(k - 1)]},
                      {"rotation", pose.rotation},
                      {"translation_mm", {pose.translation.x, pose.translation.y, pose.translation.z}},
                      {"on_bed", direction_name(pose.down)},
                      {"bed_area_mm2", pose.bed_area_mm2},
                      {"size_mm", {pb.size().x, pb.size().y, pb.size().z}}};
        if (size_t(k - 1) < r.plates.parts.size()) {
          const PlatePlacement& at = r.plates.parts[size_t(k - 1)];
          p["print"]["plate"] = at.plate + 1;
          p["print"]["plate_offset_mm"] = {at.offset.x, at.offset.y, at.offset.z};
        }
      }
    }
    parts.push_back(p);
  }
  ordered_json j;
  j["format"] = base["format"];
  j["version"] = base["version"];
  j["input"] = {{"path", r.input.path}, {"sha256", r.input_sha256}, {"unit", unit_name(o.load.unit)}, {"scale", o.load.scale},
                {"mm_per_unit", r.input.unit_mm}};
  j["build_volume_mm"] = base["build_volume_mm"];
  j["build_volume"] = build_volume_object(r);
  j["part_count"] = part_count_object(r);
  // A whole model has no grid: one part, no cells (read_assembly knows the form).
  j["whole_model"] = r.whole;
  j["grid"] = r.whole ? ordered_json(nullptr) : base["grid"];
  j["labels"] = base["labels"];
  j["solid"] = base["solid"];
  j["parts"] = parts;
  if (r.has_geometry)
    j["plates"] = {{"file", "parts.3mf"},
                   {"count", r.plates.plates},
                   {"bed_mm", {r.plates.bed_x, r.plates.bed_y}},
                   {"columns", r.plates.columns},
                   {"pitch_x_mm", r.plates.pitch_x},
                   {"pitch_y_mm", r.plates.pitch_y}};
  j["assembly_steps"] = steps_array(r);
  j["group_size"] = base["group_size"];
  j["clearance_mm"] = o.solids.clearance_mm;
  j["seed"] = o.grid.seed;
  j["options"] = options_object(o);
  j["verified"] = r.whole ? ordered_json(nullptr) : ordered_json(r.verification.ok);
  j["geometry"] = geometry_object(r);
  if (o.write_timings) j["timings_s"] = timings_object(r);
  // One top-level field per line, each value compact: diffable, and the labels stay short.
  std::string text = "{\n";
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    text.append(" ").append(ordered_json(it.key()).dump()).append(": ").append(it.value().dump());
    text.append(i + 1 < j.size() ? ",\n" : "\n");
  }
  text.append("}");
  return text;
}

std::string pipeline_error_json(const Error& error, const PipelineOptions& o) {
  const nlohmann::ordered_json j = {{"format", "interlock-report"},
                                    {"version", 1},
                                    {"input", {{"path", o.input}}},
                                    {"options", options_object(o)},
                                    {"error", {{"exit_status", exit_code(error.code)}, {"message", error.message}}}};
  return j.dump(2);
}

std::string pipeline_report_json(const PipelineResult& r, const PipelineOptions& o) {
  using nlohmann::ordered_json;
  const DeformReport& d = r.deformation;
  ordered_json j = {
      {"format", "interlock-report"},
      {"version", 1},
      {"input", mesh_report_object(r.input)},
      {"options", options_object(o)},
      {"grid", r.whole ? ordered_json(nullptr) : ordered_json{
       {"origin_mm", {r.grid.origin.x, r.grid.origin.y, r.grid.origin.z}},
        {"voxel_size_mm", r.grid.voxel_size},
        {"dims", r.grid.dims},
        {"subsamples", r.grid.subsamples_per_axis},
        {"trials", r.grid_trials},
        {"chosen_trial", r.chosen_trial}}},
      {"voxels_before_deformation", counts(r.before_deformation, false)},
      {"voxels", counts(r.after_deformation, true)},
      {"shape_connections",
       {{"none", r.shape_edges[0]}, {"weak", r.shape_edges[1]}, {"normal", r.shape_edges[2]}, {"strong", r.shape_edges[3]}}},
      {"saliency",
       {{"epsilon_mm", r.saliency.epsilon_mm},
        {"evaluated_vertices", r.saliency.evaluated_vertices},
        {"mean_neighbours", r.saliency.mean_neighbours},
        {"voxel_edges", r.saliency_edges},
        {"strong_voxel_edges", r.strong_saliency_edges}}},
      {"deformation",
       {{"fragments_moved", d.fragments_moved},
        {"iterations", d.iterations},
        {"rounds", d.rounds},
        {"remesh", remesh_method_name(d.remesh)},
        {"faces_remeshed", d.faces_remeshed},
        {"folds_remeshed", d.folds_remeshed},
        {"faces_after", d.faces_after},
        {"max_displacement_mm", d.max_displacement_mm},
        {"max_displacement_voxels", d.max_displacement_voxels}}},
      {"build_volume", build_volume_object(r)},
      {"part_count", part_count_object(r)},
      {"parts", parts_object(r)},
      {"assembly_steps", steps_array(r)},
      {"geometry", geometry_object(r)},
      {"output", o.output_dir.empty() || !r.written ? ordered_json(nullptr) : ordered_json(o.output_dir)},
      {"timings_s", timings_object(r)},
      {"peak_rss_kib", r.peak_rss_kib},
      {"warnings", r.warnings},
  };
  // Where the deformation's time goes (wall seconds, beside the stages').
  j["timings_s"]["deform_steps"] = {{"remesh", d.seconds_remesh},
                                    {"move", d.seconds_deform},
                                    {"resample", d.seconds_resample},
                                    {"check", d.seconds_check}};
  return j.dump(2);
}

}  // namespace interlock
