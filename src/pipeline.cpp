// pipeline.cpp — the table of contents: reading it top to bottom is reading the method.
#include "interlock/pipeline.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>

#include "detail/voxel_components.h"
#include "interlock/format_mm.h"
#include "interlock/output_folder.h"
#include "interlock/parallel.h"
#include "interlock/timer.h"
#include "stages/dump_voxels.h"

namespace interlock {

int64_t peak_rss_kib() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return int64_t(usage.ru_maxrss);  // Linux: KiB
}

namespace {

VoxelCounts count(const VoxelGrid& grid) {
  VoxelCounts c;
  c.total = grid.count_nonempty();
  c.full = grid.count(VoxelType::Full);
  c.partial = grid.count(VoxelType::Partial);
  c.tiny = grid.count_tiny();
  c.disconnected = grid.count_disconnected();
  return c;
}

}  // namespace

namespace {
/// A stage's error message without its closing advice ("...; try ..." or "...; use ..."),
/// keeping a parenthesised note after it (the counts the automatic part count tried).
std::string without_advice(const std::string& message) {
  size_t cut = std::string::npos;
  for (const char* mark : {"; try ", "; use "}) cut = std::min(cut, message.find(mark));
  if (cut == std::string::npos) return message;
  const size_t note = message.rfind(" (automatic part count:");
  return message.substr(0, cut) + (note != std::string::npos && note > cut ? message.substr(note) : "");
}

/// The counts tried on one grid, in order: "4, 6, 9, 14, 11, 10".
std::string tried_counts(const std::vector<PipelineResult::CountTried>& tried) {
  std::string out;
  for (const auto& t : tried) out += (out.empty() ? "" : ", ") + std::to_string(t.parts);
  return out;
}

/// What a run on one grid leaves for the next: the counts the automatic part count tried
/// when it found none.
struct GridLog {
  std::vector<PipelineResult::CountTried> tried;
  /// Set for the closest attempt's second try: only its count, with all the time given and
  /// the seeds after its sets of parts.
  std::optional<PipelineResult::CountTried> again;
  /// The loaded model's box (the thin-wall grid, the error line), volume and area (the
  /// thin-wall grid).
  Vec3 size_mm{0, 0, 0};
  double volume_mm3 = 0, area_mm2 = 0;
};
Result<PipelineResult> run_pipeline_once(const PipelineOptions& options, const StageCallback& on_stage,
                                         GridLog* log = nullptr);
}

namespace {

/// run_pipeline with the search clock set.
Result<PipelineResult> run_pipeline_grids(const PipelineOptions& options, const StageCallback& on_stage) {
  SearchClock& search_clock = *options.extraction.clock;
  if (!options.auto_resolution || options.grid.voxel_size_mm > 0) return run_pipeline_once(options, on_stage);
  // Finer and finer grids when no layout is found: a thin model has too few internal
  // voxels at the default resolution for any count, a large one needs more, smaller voxels
  // to give parts that fit. Each grid gets its share of the time limit.
  GridLog log;
  std::string why;
  const size_t grids = std::size(kAutoResolutionFactors);
  const double started = search_clock.seconds();
  const double limit = options.extraction.time_limit_s;
  const auto time_left = [&] { return limit - (search_clock.seconds() - started); };
  // Held back for the closest attempt's second try (only the automatic count knows one).
  const double held = options.auto_parts ? limit / kClosestRetryShare : 0;
  const auto close_attempt = [&]() -> const PipelineResult::CountTried* {
    const PipelineResult::CountTried* c = closest_attempt(log.tried);
    return c && c->unattached <= kRoomVoxels ? c : nullptr;
  };
  // The grids that found nothing took time too: it goes first in the report's timings, so
  // that they add up to the run (the ball at 300 mm into the MINI: 10 of its 15 s).
  const Stopwatch wall;
  int last_resolution = 0;
  for (size_t g = 0; g <= grids; ++g) {
    PipelineOptions o = options;
    // Each grid gets an equal share of the time left (less what is held back): a grid that
    // ends early (too few internal voxels for any count, say) hands its time on to the
    // finer ones.
    double share = std::max(time_left() - held, 0.05 * limit) / double(std::max<size_t>(grids - g, 1));
    if (g < grids) {
      o.grid.resolution = int(std::lround(options.grid.resolution * kAutoResolutionFactors[g]));
    } else {
      // The thin-wall grid, when finer than the last: it gets all the time left, less the
      // held share when an attempt came close enough for its second try.
      o.grid.resolution = thin_wall_resolution(std::max({log.size_mm.x, log.size_mm.y, log.size_mm.z}), log.volume_mm3,
                                                log.area_mm2);
      if (o.grid.resolution <= last_resolution) break;
      share = std::max(time_left() - (close_attempt() ? held : 0.0), 0.05 * limit);
    }
    last_resolution = o.grid.resolution;
    o.extraction.time_limit_s = share;
    o.earlier_grids_s = g == 0 ? 0 : wall.seconds();
    auto r = run_pipeline_once(o, on_stage, &log);
    if (r) return r;  // its counts_tried has the coarser grids' counts first
    // Only "no layout" makes a finer grid worth a try; a finer grid that breaks another
    // limit (the clearance, the lattice) ends the search with what the coarser one said.
    // An internal error is a bug and says so, whichever grid met it.
    if (r.error().code != ErrorCode::NoSolution) {
      if (g == 0 || r.error().code == ErrorCode::Internal) return r.error();
      break;
    }
    why += (why.empty() ? "" : "; ") + ("resolution " + std::to_string(o.grid.resolution) + ": " + without_advice(r.error().message));
  }
  // The closest attempt once more, with the time held back: the same grid and count, the
  // next seeds. When no attempt came close (and no thin-wall grid took the time), the
  // middle grid's climb goes on: its next count (kClosestRetryShare).
  const PipelineResult::CountTried* c = held > 0 ? close_attempt() : nullptr;
  PipelineResult::CountTried climb;
  if (!c && held > 0 && time_left() >= held / 2) {
    const int middle = int(std::lround(options.grid.resolution * kAutoResolutionFactors[1]));
    for (const auto& t : log.tried)
      if (t.resolution == middle && t.parts > climb.parts) climb = {t.parts, t.resolution, t.outcome};
    climb.parts = next_auto_count(climb.parts, options.max_auto_parts);
    if (climb.resolution > 0) c = &climb;
  }
  if (c) {
    PipelineOptions o = options;
    o.grid.resolution = c->resolution;
    o.extraction.time_limit_s = std::max(time_left(), 0.05 * limit);
    log.again = *c;
    o.earlier_grids_s = wall.seconds();
    auto r = run_pipeline_once(o, on_stage, &log);
    if (r) return r;
    if (r.error().code != ErrorCode::NoSolution) return r.error();
    why += "; resolution " + std::to_string(o.grid.resolution) + ", " + std::to_string(log.again->parts) +
           " parts again: " + without_advice(r.error().message);
  }
  // One line: what each grid ended with, then the advice once (each grid's message carries
  // its own, the same every time).
  const bool fit = options.auto_parts && options.build_volume_mm[0] > 0;
  const std::string closest = closest_attempt_note(log.tried);
  const std::string size_note = size_over_volume_note(log.size_mm, options.build_volume_mm);
  return make_error(ErrorCode::NoSolution,
                    std::string(fit ? "no part count fits the build volume" : "no interlocking layout") +
                        " on any grid tried (" + why + ")" + (closest.empty() ? "" : "; " + closest) +
                        (fit && !size_note.empty() ? "; " + size_note : "") + "; try " +
                        (fit ? "a larger build volume (--printer, --build-volume) or a smaller --margin, "
                             : "fewer parts (--parts), a larger --group-size, ") +
                        "a longer --time-limit, or another --seed");
}

}  // namespace

Result<PipelineResult> run_pipeline(const PipelineOptions& given, const StageCallback& on_stage) {
  // The part search runs on counted work (search_clock.h): its budgets, and so its
  // results, are the same on every machine.
  SearchClock clock;
  PipelineOptions options = given;
  if (!options.extraction.clock) options.extraction.clock = &clock;
  const double entered = options.extraction.clock->seconds();
  auto r = run_pipeline_grids(options, on_stage);
  if (r) r.value().search_counted_s = options.extraction.clock->seconds() - entered;
  return r;
}

namespace {

/// The load's self-intersection test, run beside the deformation (run_pipeline_checked).
struct SelfCheck {
  bool deferred = false;
  /// Set once the test ran: whether the mesh is free of self-intersections (false also when
  /// the test itself failed).
  std::optional<bool> clean;
  std::promise<void> done;  // set by the saliency's job once the test ran (or was not needed)
};

Result<PipelineResult> run_pipeline_checked(const PipelineOptions& options, const StageCallback& on_stage, GridLog* log,
                                            SelfCheck& self_check);

// The load leaves its self-intersection test (CGAL's box tree, the Bunny's 30k faces 0.03 s
// on two cores, the Buddha head's 63k 0.06 s) to a thread beside the deformation, where
// the saliency alone leaves a core idle; the rest of the run waits for it only after the
// deformation. A mesh that fails it is run again from the start with the test in the
// load, which then repairs it or reports it exactly as it would have: the outputs, the
// report and every error are the same as with the test in the load.
Result<PipelineResult> run_pipeline_once(const PipelineOptions& options, const StageCallback& on_stage,
                                         GridLog* log) {
  Stopwatch discarded;
  if (options.self_check_beside) {
    SelfCheck beside;
    beside.deferred = true;
    auto r = run_pipeline_checked(options, on_stage, log, beside);
    if (!beside.clean || *beside.clean) return r;
  }
  const double spent = discarded.seconds();
  SelfCheck in_load;
  auto r = run_pipeline_checked(options, on_stage, log, in_load);
  // The run that found the self-intersection late is part of the load's time.
  if (r && options.self_check_beside)
    for (StageTime& t : r.value().timings)
      if (t.stage == "load") {
        t.seconds += spent;
        break;
      }
  return r;
}

Result<PipelineResult> run_pipeline_checked(const PipelineOptions& options, const StageCallback& on_stage, GridLog* log,
                                            SelfCheck& self_check) {
  PipelineResult r;
  r.build_volume_mm = options.build_volume_mm;
  r.build_volume_source = options.build_volume_source;
  if (options.earlier_grids_s > 0) r.timings.push_back({"earlier grids", options.earlier_grids_s});
  Stopwatch watch;
  const std::function<void(const char*)> done = [&](const char* stage) {
    r.timings.push_back({stage, watch.lap()});
    if (on_stage) on_stage(r.timings.back());
  };

  // 0. An output folder that cannot be written fails now, not after the work.
  if (!options.output_dir.empty())
    if (Status st = check_output_folder(options.output_dir, options.force); !st) return st.error();

  // 1. Load and check the input (closed, oriented, no self-intersections; mm).
  LoadOptions load = options.load;
  load.defer_self_intersections = self_check.deferred;
  INTERLOCK_TRY(LoadedMesh loaded, load_mesh(options.input, load));
  r.input = loaded.report;
  if (r.input.defects.self_intersecting_pairs >= 0) self_check.deferred = false;  // a large mesh: tested in the load
  // Found beside: run_pipeline_once runs the input again with the test in the load and
  // drops this (never `r`, which the saliency's job may still read until it is joined).
  const Error self_intersecting{ErrorCode::InvalidInput, r.input.path + ": self-intersections"};
  // Before anything the run could report or write without the deformation: the test now.
  auto check_now = [&]() -> bool {
    if (!self_check.deferred || self_check.clean) return !self_check.clean || *self_check.clean;
    auto pairs = self_intersecting_pairs(loaded.mesh, false);
    self_check.clean = pairs && pairs.value() == 0;
    if (*self_check.clean) r.input.defects.self_intersecting_pairs = 0;
    return *self_check.clean;
  };
  if (log) {
    log->size_mm = r.input.bbox_mm.size();
    log->volume_mm3 = r.input.volume_mm3;
    log->area_mm2 = surface_area(loaded.mesh);
  }
  // A size no printer has: a unit or scale mistake (float32 STL coordinates lose the
  // geometry far beyond 100 m; below 1 mm no voxel holds a clearance).
  {
    const Vec3 s = r.input.bbox_mm.size();
    const double longest = std::max({s.x, s.y, s.z});
    if (!(longest >= kMinModelMm && longest <= kMaxModelMm)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g", longest);
      if (!check_now()) return self_intersecting;  // run again: the load reports it first
      return make_error(ErrorCode::InvalidInput,
                        r.input.path + ": the model is " + buf + " mm across after --unit and --scale; interlock works on " +
                            "models from 1 mm to 100 m (check --unit and --scale)");
    }
  }
  // A model a few millimetres long is most often a file in other units (the tool reads mm).
  if (const Vec3 s = r.input.bbox_mm.size(); std::max({s.x, s.y, s.z}) < kSmallModelMm) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the model is only %.3g mm long; if its file is not in millimetres, give --unit or --longest MM",
                  std::max({s.x, s.y, s.z}));
    r.warnings.push_back(buf);
  }
  done("load");

  // 1'. Without --parts, a model that fits the build volume as it is stays whole: the
  //     smallest part count is 1, and the run writes the checked model as its one part.
  if (options.auto_parts && !options.stop_before_extraction && !options.stop_before_csg &&
      fits_build_volume_whole(r.input.bbox_mm.size(), options.build_volume_mm)) {
    if (!check_now()) return self_intersecting;
    r.input_mesh = loaded.mesh;
    if (Status st = make_whole_part(r, loaded.mesh, options); !st) return st.error();
    r.model = std::move(loaded.mesh);
    r.counts_tried.push_back({1, 0, "ok"});
    done("whole");
    if (Status st = write_outputs(r, options, done); !st) return st.error();
    return r;
  }

  // 1''. Interlocking parts are made of one solid: several separate ones (each more than a
  //      speck) would only fail after the whole search, so they are refused now.
  if (!options.stop_before_extraction && separate_solids(r.input) > 1) {
    if (!check_now()) return self_intersecting;
    return make_error(ErrorCode::InvalidInput, separate_solids_message(r.input, options.build_volume_mm));
  }

  // 2-3. Voxel size and placement with the fewest undesired partial voxels; K-subdivided
  //      ray parity and the local shape of every voxel.
  auto choice_or = choose_grid(loaded.mesh, options.grid);
  if (!choice_or && !check_now()) return self_intersecting;
  if (!choice_or) return choice_or.error();
  GridChoice choice = std::move(choice_or).value();
  r.grid = choice.spec;
  r.grid_trials = int(choice.trials.size());
  r.chosen_trial = choice.chosen_trial;
  r.before_deformation = count(choice.grid);
  if (!options.stop_before_extraction && !options.stop_before_csg && !(options.solids.clearance_mm < 0.5 * r.grid.voxel_size)) {
    if (!check_now()) return self_intersecting;
    return make_error(ErrorCode::InvalidArgument,
                      "--clearance " + format_mm(options.solids.clearance_mm) + " mm is not below half the voxel size (" +
                          format_mm(r.grid.voxel_size) + " mm); use a smaller clearance, a lower --resolution or --scale");
  }
  done("voxelize");
  if (!options.dump_dir.empty()) {
    if (!check_now()) return self_intersecting;
    std::error_code ec;
    std::filesystem::create_directories(options.dump_dir, ec);
    if (ec) return make_error(ErrorCode::OutputFailure, "cannot create --dump-dir " + options.dump_dir + ": " + ec.message());
    Status st = dump_voxels(options.dump_dir + "/voxels_before.ply", choice.grid, nullptr);
    if (!st) return st.error();
  }

  // 4. Remesh and deform tiny and disconnected fragments out of their voxels (Eq. 1).
  //    A placement whose deformation would fold the surface is replaced by the next
  //    seed's grid (twice at most), with a warning.
  r.input_mesh = loaded.mesh;
  // 6, begun now: mesh saliency reads only the checked input (r.input_mesh, unchanged from
  // here on), so it runs beside the deformation, which is mostly one core's work; step 6
  // waits for it. (The future's destructor waits too, on every early return.)
  // It leaves the deformation a core of its own: two saliency threads beside it made three
  // on the two cores of the machine Table 1 is measured on.
  // When the deformation is done first, this thread joins the saliency's loops (step 6).
  SaliencyOptions beside = options.saliency;
  if (beside.max_threads == 0) beside.max_threads = std::max(1u, worker_count() - 1);
  SharedLoops saliency_loops;  // outlives the job: the future's destructor waits for it
  beside.loops = &saliency_loops;
  // The load's self-intersection test first, when the load left it (run_pipeline_once).
  std::future<void> self_checked = self_check.done.get_future();
  // With one worker (--threads 1) the job runs here and now, before the deformation.
  const bool one_worker = worker_count() <= 1;
  std::future<MeshSaliency> saliency_job = std::async(one_worker ? std::launch::deferred : std::launch::async,
                                                      [&r, beside, &saliency_loops, &self_check] {
    struct Finish {
      SharedLoops& loops;
      ~Finish() { loops.finish(); }
    } finish{saliency_loops};
    if (self_check.deferred && !self_check.clean) {
      try {  // the deformation waits for done: set it on every path
        auto pairs = self_intersecting_pairs(r.input_mesh, true);
        self_check.clean = pairs && pairs.value() == 0;
      } catch (...) {
        self_check.clean = false;  // the run again meets it in the load
      }
    }
    self_check.done.set_value();
    return compute_mesh_saliency(r.input_mesh, beside);
  });
  if (one_worker) saliency_job.wait();
  // CGAL's isotropic remeshing can fold a coarse input at a sharp crease (Table 1's
  // low-poly rabbit): where remeshing the folded cells again does not mend it, the same
  // grid is deformed again on split edges, which cannot fold, before another placement is
  // tried. A fold only the final check found (where the remeshing coarsened the surface,
  // which is not checked right away) is first deformed again with every remeshing checked
  // and mended (Max Planck at its Table 1 grid, seeds 21 and 37 of 1-40: then no tiny voxel
  // left, where split edges left one or two).
  // (`mesh` is the input, r.input_mesh, or a copy of it.)
  auto deform_on = [&](TriMesh mesh, const VoxelGrid& grid) {
    auto d = deform_fragments(std::move(mesh), grid, options.deform, options.grid.sample);
    if (d || d.error().code != ErrorCode::GeometryFailure || options.deform.remesh != RemeshMethod::Isotropic) return d;
    if (d.error().message == kDeformationFolded && !options.deform.check_every_remesh) {
      DeformOptions every = options.deform;
      every.check_every_remesh = true;
      d = deform_fragments(TriMesh(r.input_mesh), grid, every, options.grid.sample);
      if (d || d.error().code != ErrorCode::GeometryFailure) return d;
    }
    DeformOptions split = options.deform;
    split.remesh = RemeshMethod::Split;
    return deform_fragments(TriMesh(r.input_mesh), grid, split, options.grid.sample);
  };
  auto deformed_or = deform_on(std::move(loaded.mesh), choice.grid);
  GridOptions grid_options = options.grid;
  for (int retry = 1; retry <= 2 && !deformed_or && deformed_or.error().code == ErrorCode::GeometryFailure; ++retry) {
    grid_options.seed += 0x2545f4914f6cdd1dull;
    INTERLOCK_TRY(GridChoice again, choose_grid(r.input_mesh, grid_options));
    r.warnings.push_back("the grid chosen for --seed " + std::to_string(options.grid.seed) + ": " +
                         deformed_or.error().message.substr(0, deformed_or.error().message.find(" (")) +
                         "; used another placement (" + std::to_string(retry) + ")");
    choice = std::move(again);
    r.grid = choice.spec;
    r.grid_trials = int(choice.trials.size());
    r.chosen_trial = choice.chosen_trial;
    r.before_deformation = count(choice.grid);
    deformed_or = deform_on(TriMesh(r.input_mesh), choice.grid);
  }
  self_checked.wait();
  if (self_check.clean && !*self_check.clean) return self_intersecting;
  if (self_check.deferred) r.input.defects.self_intersecting_pairs = 0;
  if (!deformed_or) return deformed_or.error();
  DeformedModel deformed = std::move(deformed_or.value());
  r.deformation = deformed.report;
  r.after_deformation = count(deformed.grid);
  if (r.after_deformation.tiny || r.after_deformation.disconnected)
    r.warnings.push_back("deformation left " + std::to_string(r.after_deformation.tiny) + " tiny and " +
                         std::to_string(r.after_deformation.disconnected) +
                         " disconnected voxels (they become boundary voxels); another --seed or --resolution may clear them");
  done("deform");

  // 5. Internal and boundary voxels, shape connection graph.
  r.classes = classify_voxels(deformed.grid, options.classify);
  r.after_deformation.internal = r.classes.internal;
  r.after_deformation.boundary = r.classes.boundary;
  r.after_deformation.bridges = r.classes.bridges;
  for (const ShapeEdge& e : r.classes.shape_graph) ++r.shape_edges[int(e.strength)];
  r.model = std::move(deformed.mesh);
  r.voxels = std::move(deformed.grid);
  // Where the material lies in each voxel: a part fits the printer when its material does.
  r.material = material_reach_boxes(r.model, r.voxels);
  done("classify");

  // 6. Mesh saliency (Lee et al. 2005) on the input, and the saliency connection graph.
  //    The stage's time is what the run waits for it here.
  saliency_loops.help();
  r.saliency = saliency_job.get();
  r.saliency_graph = build_saliency_graph(r.grid, r.classes, r.input_mesh.vertices, r.saliency.per_vertex);
  r.saliency_edges = int64_t(r.saliency_graph.edges.size());
  for (const SaliencyEdge& e : r.saliency_graph.edges) r.strong_saliency_edges += e.strength > 0.25f;
  done("saliency");
  if (!options.dump_dir.empty()) {
    Status st = dump_voxels(options.dump_dir + "/voxels.ply", r.voxels, &r.classes);
    if (st) st = dump_mesh(options.dump_dir + "/deformed_model.ply", r.model);
    if (st) st = dump_saliency(options.dump_dir + "/saliency.ply", r.input_mesh, r.saliency.per_vertex);
    if (!st) return st.error();
  }
  if (options.stop_before_extraction) {
    r.peak_rss_kib = peak_rss_kib();
    return r;
  }

  // 7-9. Interlocking parts, boundary voxels attached, verified (make_parts below).
  // 11-12. Clearance on the voxel solids, CSG with the deformed model, every part checked.
  //    A part whose CSG result is not clean (two pieces where a thin neck of the model
  //    crossed its voxels, say) sends the run back to make other parts, twice at most.
  PipelineOptions attempt = options;
  // Fewer parts than cells no part can hold two of cannot fit (part_count.cpp).
  if (Status st = bound_part_count(r, options); !st) return st.error();
  if (options.auto_parts) attempt.extraction.parts = smallest_part_count(r, options);
  // The closest attempt's second try: its count only, with all the time, the next seeds.
  const bool again = options.auto_parts && log && log->again;
  if (again) {
    attempt.extraction.parts = log->again->parts;
    attempt.sets_before = std::max(log->again->sets, 1);  // a search that made no set: new seeds all the same
  }
  // A count needs two internal voxels per part at least (extract_parts): more parts than
  // that cannot be tried on this grid.
  int64_t domain = 0;
  {
    std::vector<uint8_t> internal(r.classes.roles.size());
    for (size_t c = 0; c < internal.size(); ++c) internal[c] = r.classes.roles[c] == CellRole::Internal;
    const std::vector<uint8_t> largest = detail::largest_component(r.grid.dims, internal);
    domain = std::count(largest.begin(), largest.end(), uint8_t(1));
  }
  for (int retry = 0;; ++retry) {
    // 7'. Without --parts: the smallest count (from the build volume's lower bound up) for
    //     which every part fits; each count gets a share of the time limit, all of them
    //     together the time limit. The counts climb in growing steps (next_auto_count): a
    //     tight volume may need three times the lower bound, and one count at a time would
    //     spend the grid's time before it got there. A count found after a skipped range
    //     is then bisected down while time is left: the smallest count that works is kept.
    const double started = options.extraction.clock->seconds();
    const auto spent = [&] { return options.extraction.clock->seconds() - started; };
    const int cap = int(std::min<int64_t>(options.max_auto_parts, domain / 2));
    auto try_count = [&](int n) {
      PipelineOptions try_n = attempt;
      try_n.extraction.parts = n;
      const double left = options.extraction.time_limit_s - spent();
      if (options.auto_parts)
        try_n.extraction.time_limit_s = again ? left : std::min(options.extraction.time_limit_s / kAutoPartsShare, left);
      const size_t warnings = r.warnings.size();
      Status st = make_parts(r, try_n, done);
      if (!st) r.warnings.resize(warnings);  // a failed count's warnings are not the result's
      if (options.auto_parts) {
        // With --voxel-size the grid's own voxels along the longest side (--resolution's
        // default 12 is not what it used).
        const int resolution = options.grid.voxel_size_mm > 0 ? *std::max_element(r.grid.dims.begin(), r.grid.dims.end())
                                                               : options.grid.resolution;
        PipelineResult::CountTried t{n, resolution, st ? "ok" : st.error().message};
        if (!st && r.has_parts && !r.attach.ok()) t.unattached = int64_t(r.attach.unattached.size()), t.sets = r.attach_tries;
        t.again = again;
        if (options.on_progress)
          options.on_progress("resolution " + std::to_string(t.resolution) + ", " + std::to_string(n) + " parts: " +
                              (st ? std::string("found")
                                  : t.unattached >= 0 ? std::to_string(t.unattached) +
                                                            (t.unattached == 1 ? " voxel" : " voxels") + " left unattached"
                                                      : std::string("no layout")) +
                              (again ? ", with the time held back" : ""));
        r.counts_tried.push_back(std::move(t));
      }
      return st;
    };
    int failed = 0;  // the largest count that failed below the one found (0: none)
    // The counts the bound rules out are skipped as if they had failed (they would).
    if (options.auto_parts && !again && r.cells_apart > attempt.extraction.parts) {
      failed = r.cells_apart - 1;
      attempt.extraction.parts = first_count_from(attempt.extraction.parts, r.cells_apart, cap);
    }
    for (;;) {
      Status st = try_count(attempt.extraction.parts);
      if (st) break;
      const int next = next_auto_count(attempt.extraction.parts, cap);
      const bool more = options.auto_parts && !again && st.error().code == ErrorCode::NoSolution && next > attempt.extraction.parts &&
                        options.extraction.time_limit_s - spent() > 0.05;
      if (!more && log) log->tried.insert(log->tried.end(), r.counts_tried.begin(), r.counts_tried.end());
      if (!more)
        return options.auto_parts
                   ? make_error(st.error().code, st.error().message + " (automatic part count: tried " +
                                                     tried_counts(r.counts_tried) + ")")
                   : st.error();
      failed = attempt.extraction.parts;
      attempt.extraction.parts = next;
    }
    // Bisection between the largest count that failed and the one found: what make_parts
    // set for the count found is kept aside while a smaller count is tried.
    while (options.auto_parts && failed > 0 && attempt.extraction.parts - failed > 1 &&
           options.extraction.time_limit_s - spent() > 0.05) {
      const int mid = (failed + attempt.extraction.parts) / 2;
      PipelineResult found = r;
      if (try_count(mid)) {
        attempt.extraction.parts = mid;
        continue;
      }
      found.counts_tried = std::move(r.counts_tried);
      found.timings = std::move(r.timings);
      r = std::move(found);
      failed = mid;
      // The failed count's search is the extraction's time (a failure calls no done()):
      // left on the clock, the next stage got it (a 240 mm bar's clearance "took" 3.4 s).
      for (auto t = r.timings.rbegin(); t != r.timings.rend(); ++t)
        if (t->stage == "extract+attach") {
          t->seconds += watch.lap();
          break;
        }
    }
    if (!options.dump_dir.empty()) {
      Status st = dump_parts(options.dump_dir + "/parts.ply", r.grid, r.parts.layout);
      if (!st) return st.error();
    }
    if (options.stop_before_csg) {
      r.peak_rss_kib = peak_rss_kib();
      return r;
    }
    const size_t warnings = r.warnings.size();
    Status st = make_geometry(r, attempt, done);
    if (st) break;
    if (retry == kGeometryRetries || st.error().code != ErrorCode::GeometryFailure) return st.error();
    r.warnings.resize(warnings);
    r.part_files.clear();
    r.counts_tried.clear();  // the next set of parts reports its own counts (the warning says why)
    r.warnings.push_back("the parts made first failed the CSG checks (" + st.error().message +
                         "); made other parts (" + std::to_string(retry + 1) + ")");
    attempt.grid.seed += 0x51ed270b27e4d1a5ull;  // only the part search uses the seed from here on
  }

  // The counts the coarser grids tried come first in the report and assembly.json.
  if (log) r.counts_tried.insert(r.counts_tried.begin(), log->tried.begin(), log->tried.end());
  if (Status st = write_outputs(r, options, done); !st) return st.error();
  return r;
}

}  // namespace

}  // namespace interlock
