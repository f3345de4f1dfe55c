// pipeline.h — the whole run, stage by stage, as the paper's Figure 2 lays it out.
//
//   load -> choose voxel size -> sample -> deform -> classify, shape graph -> saliency and
//   saliency graph -> extract interlocking parts on the internal voxels -> attach the
//   boundary voxels (Algorithm 1) -> seams off salient regions -> verify -> clearance and
//   part solids -> CSG with the model -> write the output folder
//
// Stages never print; the caller gets a StageEvent after each stage (for progress) and the
// PipelineResult at the end.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "interlock/arrange_plates.h"
#include "interlock/attach_boundary.h"
#include "interlock/choose_grid.h"
#include "interlock/classify_voxels.h"
#include "interlock/cut_parts.h"
#include "interlock/deform_fragments.h"
#include "interlock/extract_parts.h"
#include "interlock/load_mesh.h"
#include "interlock/material_boxes.h"
#include "interlock/mesh_saliency.h"
#include "interlock/print_orientation.h"
#include "interlock/printers.h"
#include "interlock/part_solids.h"
#include "interlock/refine_seams.h"
#include "interlock/saliency_graph.h"
#include "interlock/verify_interlocking.h"
#include "interlock/result.h"

namespace interlock {

struct PipelineOptions {
  std::string input;
  LoadOptions load;
  GridOptions grid;
  DeformOptions deform;
  ClassifyOptions classify;
  SaliencyOptions saliency;
  ExtractOptions extraction;  ///< parts, group size, time limit (seed: grid.seed; build volume: below)
  std::array<double, 3> build_volume_mm{0, 0, 0};  ///< usable per part, any orientation; 0 = none
  BuildVolumeSource build_volume_source;  ///< which printer and margin it came from (reports)
  SeamOptions seams;
  SolidOptions solids;               ///< clearance
  CsgMethod csg = CsgMethod::Auto;
  std::string output_dir;            ///< -o: where the parts and assembly.json go; empty = write nothing
  bool force = false;                ///< replace an existing output folder (after success)
  /// Wall seconds per stage in assembly.json (`timings_s`). Off by default: they are the one
  /// thing a run cannot repeat, and the same input, options and seed give byte-identical
  /// folders without them. The run report (stdout, --json) always has them.
  bool write_timings = false;
  /// No --parts: the smallest part count from a lower bound up to max_auto_parts for which
  /// every part fits the build volume (extraction.parts is then ignored).
  bool auto_parts = false;
  int max_auto_parts = 45;
  /// No --resolution / --voxel-size: when no layout is found at the resolution (no count
  /// with auto_parts), the run is made again on finer grids (kAutoResolutionFactors), each
  /// with an equal share of the time limit left (less kClosestRetryShare's, with auto_parts).
  bool auto_resolution = false;
  /// Sets of parts an earlier attempt made at this grid and count: make_parts' seeds go on
  /// from there (the closest attempt's second try, kClosestRetryShare).
  int sets_before = 0;
  bool stop_before_extraction = false;  ///< voxelize and analyse only (tests, benchmarks)
  bool stop_before_csg = false;         ///< parts only, no geometry (tests of the voxel stages)
  std::string dump_dir;  ///< when set, voxel classification and meshes are written there
  /// The load's self-intersection test on a thread beside the deformation, the input run
  /// again with it in the load when it finds one (the same outputs, report and errors;
  /// false: in the load, as `interlock --check` does it).
  bool self_check_beside = true;
  /// Called with a line for a person as each automatic part count is tried ("resolution
  /// 12, 6 parts: no layout"), so that a long climb is not silent (the CLI prints them on
  /// stderr once the run has taken a second).
  std::function<void(const std::string&)> on_progress;
  /// Wall seconds the coarser grids took before this one (run_pipeline sets it): the
  /// report's first timing, "earlier grids", so that its timings add up to the run.
  double earlier_grids_s = 0;
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

/// Voxel counts at one point of the pipeline (the columns of the paper's Table 2).
struct VoxelCounts {
  int64_t total = 0, full = 0, partial = 0, tiny = 0, disconnected = 0;
  int64_t internal = 0, boundary = 0;  ///< only after classification
  int64_t bridges = 0;                 ///< of the internal: voxels that join internal regions
};

struct PipelineResult {
  MeshReport input;
  std::array<double, 3> build_volume_mm{0, 0, 0};  ///< what every part had to fit (options')
  BuildVolumeSource build_volume_source;
  GridSpec grid;
  int grid_trials = 0, chosen_trial = 0;
  VoxelCounts before_deformation, after_deformation;
  DeformReport deformation;
  int64_t shape_edges[4] = {0, 0, 0, 0};  ///< none, weak, normal, strong
  MeshSaliency saliency;                   ///< per input vertex
  int64_t saliency_edges = 0, strong_saliency_edges = 0;  ///< strong: product > 0.25
  std::vector<StageTime> timings;
  int64_t peak_rss_kib = 0;
  std::vector<std::string> warnings;  ///< things the user should know (printed on stderr)
  // The data the next stages consume.
  TriMesh model;  ///< the deformed model, in mm
  VoxelGrid voxels;
  VoxelClasses classes;
  std::vector<MaterialBox> material;  ///< per cell: where the model's material can reach (build-volume tests)
  SaliencyGraph saliency_graph;
  TriMesh input_mesh;  ///< the checked input, in mm (what saliency was computed on)
  // Extraction (absent with stop_before_extraction).
  bool has_parts = false;
  std::array<int, 3> build_volume_voxels{0, 0, 0};  ///< what the internal parts must fit
  ExtractResult parts;          ///< the final layout (internal parts + attached voxels)
  /// The part search's counted work over the whole run, every grid, count and round tried,
  /// in search seconds (search_clock.h): the same on every machine, so the measure to
  /// compare changes to the search by (the report's parts.search_counted_s).
  double search_counted_s = 0;
  PartLayout initial_layout;    ///< the internal parts as extracted
  AttachReport attach;
  SeamReport seams;
  int attach_tries = 0;         ///< sets of parts made until every boundary voxel was placed
  struct CountTried {
    int parts = 0;
    int resolution = 0;   ///< voxels along the longest side
    std::string outcome;  ///< "ok" or the reason it failed
    int64_t unattached = -1;  ///< voxels its best set of parts left unattached (-1: no set got that far)
    int sets = 0;             ///< sets of parts it made (with unattached >= 0)
    bool again = false;       ///< tried with the time held back: the closest attempt once more, or the middle grid's next count (kClosestRetryShare)
  };
  std::vector<CountTried> counts_tried;  ///< the automatic part count's attempts, in order
  /// Cells of the model no two of which one part could hold (cells_pairwise_apart): the
  /// parts needed at least on this grid, 0 without a build volume. The automatic count
  /// starts there; a --parts below it fails at once.
  int cells_apart = 0;
  int boundary_margin_voxels = 0;  ///< room per axis the internal parts left for boundary voxels
  /// Which of make_parts' rounds made the parts kept: the sets without a margin tried
  /// first (kProbeShare), the reach round, or a uniform margin (boundary_margin_voxels).
  enum class SearchRound { FirstSet, Reach, Margin };
  SearchRound search_round = SearchRound::Margin;
  VerifyReport verification;  ///< the independent check of the layout the run keeps
  // Geometry (absent with stop_before_csg).
  bool has_geometry = false;
  CutReport cut;               ///< one checked mesh per part, index k-1
  int64_t mating_faces = 0;    ///< voxel faces shared by two parts (where the clearance goes)
  int64_t split_vertices = 0;  ///< diagonal contacts split in the part solids
  std::string input_sha256;
  std::vector<std::string> part_files;  ///< names in the output folder, index k-1
  std::vector<PrintPose> print_poses;   ///< each part turned for printing (print/part_NN.stl), index k-1
  PlateLayout plates;                   ///< the print poses on build plates (parts.3mf)
  bool written = false;        ///< the output folder was written
  std::string output_dir;      ///< where
  /// The model fit the build volume as it is and no --parts was given: one part, the
  /// checked model itself; no voxels, no CSG, nothing to interlock (verification stays
  /// false: there is no assembly to verify).
  bool whole = false;
};

using StageCallback = std::function<void(const StageTime&)>;

Result<PipelineResult> run_pipeline(const PipelineOptions& options, const StageCallback& on_stage = {});

/// Stages 7-9 on a result that has been voxelized and analysed (run_pipeline with
/// stop_before_extraction): extraction, attachment (with new seeds when voxels are left),
/// verification; `done` is called after each stage. Fails like run_pipeline.
Status make_parts(PipelineResult& r, const PipelineOptions& options, const std::function<void(const char*)>& done = {});

/// Stages 11-12 on a result with parts: clearance, part solids, CSG, the checks (every
/// part clean, within the build volume). Fails like run_pipeline.
Status make_geometry(PipelineResult& r, const PipelineOptions& options, const std::function<void(const char*)>& done = {});

/// Stage 13 on a result with geometry: the output folder (options.output_dir; nothing
/// without one), written to a temporary folder and renamed into place; `done("write")`.
Status write_outputs(PipelineResult& r, const PipelineOptions& options, const std::function<void(const char*)>& done);

/// Whether a box of this size fits the build volume in some axis-aligned orientation
/// (false without a build volume).
bool fits_build_volume_whole(const Vec3& size, const std::array<double, 3>& build_volume_mm);

/// After CSG (or make_whole_part): every part checked against the build volume, named,
/// turned to its print pose and placed on the build plates. Fails like run_pipeline.
Status place_parts_for_print(PipelineResult& r, const PipelineOptions& options);
/// The model (checked, in mm) as the one part of a run whose model fits the build volume
/// as it is: r.whole, a layout of one part without cells, the print pose and plate.
Status make_whole_part(PipelineResult& r, const TriMesh& model, const PipelineOptions& options);

/// The run report as JSON (what `interlock --json` prints).
std::string pipeline_report_json(const PipelineResult& result, const PipelineOptions& options);
/// What `interlock --json` prints for a run that failed: the same format and version, the
/// input and options, and "error": {"exit_status", "message"} (the line stderr gets), so
/// that a batch reading stdout sees why.
std::string pipeline_error_json(const Error& error, const PipelineOptions& options);
/// The output folder's assembly.json (assembly_file.h's core plus provenance, per-part
/// geometry, options, timings).
std::string assembly_document(const PipelineResult& result, const PipelineOptions& options);
/// The parts' file names ("part_01.stl" ...), whether written or not.
std::vector<std::string> part_file_names(int part_count);
/// "part_01.stl" ... (three digits from 100 parts on).
std::string part_file_name(int rank, int part_count);

/// Voxels along each axis a part made of internal voxels may span: the build volume in
/// voxels less `margin` (room for the boundary voxels attached later); all 0
/// when there is no build volume. InvalidArgument when the volume holds too few voxels.
constexpr int kBoundaryMarginVoxels = 2;
Result<std::array<int, 3>> build_volume_in_voxels(const std::array<double, 3>& mm, double voxel_size,
                                                  int margin = kBoundaryMarginVoxels);
/// The whole build volume in voxels (what a finished part must fit); all 0 when none.
std::array<int, 3> full_build_volume(const std::array<double, 3>& mm, double voxel_size);
/// The longest side a model may have, in mm after --unit and --scale (else exit 2).
constexpr double kMinModelMm = 1;
constexpr double kMaxModelMm = 1e5;
/// Below this longest side (mm) the run warns that the file's unit may not be mm.
constexpr double kSmallModelMm = 10;
/// A separate solid of at least this fraction of the model's volume cannot become part of
/// any part (its voxels touch no other solid's, or a part's material would fall in two),
/// so a model of several is refused before the search (exit 2). Smaller specks are left
/// to the run: the deformation and the crumb check drop them, with a warning.
constexpr double kSeparateSolidFraction = 1e-3;
/// The solids of `input` that kSeparateSolidFraction counts (input.solids is largest first).
size_t separate_solids(const MeshReport& input);
/// The error for a model of several: their sizes and which fit the build volume whole.
std::string separate_solids_message(const MeshReport& input, const std::array<double, 3>& build_volume_mm);
/// The automatic part count's first guess (a lower bound from the boxes' volumes).
int smallest_part_count(const PipelineResult& r, const PipelineOptions& options);
/// The automatic part count's next count after `n` failed: half as many again (at least
/// one more), never above `cap`; `n` itself when there is no next count.
int next_auto_count(int n, int cap);
/// Sets r.cells_apart (cells_pairwise_apart: the parts needed at least, 0 without a build
/// volume or with one too small for a voxel, which make_parts reports) and fails, with
/// NoSolution, a --parts below it or an automatic count whose bound is over max_auto_parts.
Status bound_part_count(PipelineResult& r, const PipelineOptions& options);
/// The automatic count's first count when the counts below `bound` are ruled out: the
/// climb from `first` (next_auto_count, within `cap` or the bound) up to the bound, so that
/// the counts after it are those tried without the bound. (Starting the climb at the bound
/// itself moved every later count: the ball at 300 mm into the MINI then tried 8, 12, 18,
/// 27 on each grid and found none.)
int first_count_from(int first, int bound, int cap);
/// Each count the automatic part count tries gets time_limit / this, and all counts at one
/// resolution together at most time_limit (divided among the resolutions tried).
constexpr double kAutoPartsShare = 4;
/// The command line's --time-limit (search seconds, search_clock.h). Max Planck at its own
/// 340 mm in the default 180 mm printer needs 2.5 for its 7 parts at resolution 12, after
/// 4, 5 and 6 have had theirs; the torus at 200 mm gets its 3 parts only at resolution 24.
/// With 20 (a twelfth per count) the first failed; a quarter per count on the first grid
/// would starve the finer grids and the second.
constexpr double kDefaultTimeLimitS = 60;
/// The default with the automatic part count and grid: the grids get the 60 s above, the
/// closest attempt's second try the fifth held back (kClosestRetryShare). Taken out of 60,
/// that fifth cost the grids' counts: Duck.obj found no count at 300 mm into the MINI,
/// bimba, bunny, ring, torus and vase got 2-3 parts more.
constexpr double kDefaultAutoTimeLimitS = 75;
/// The automatic grid: the resolution given (12 by default) times these.
constexpr double kAutoResolutionFactors[] = {1.0, 1.5, 2.0};
/// After those, one grid for a thin-walled model: voxels as long as the model's volume over
/// its surface area (half a slab's thickness, a quarter of a square bar's width), when that
/// is finer than the last grid above. fixed_top at 300 mm (a ring 10 x 25 mm in section, 300
/// mm across) has 0-7 internal voxels up to resolution 24; V/A = 5.0 mm gives resolution 60,
/// where the ring has 2,500 internal voxels. A chunky model never gets there (a ball's V/A
/// is a sixth of its diameter: resolution 6).
int thin_wall_resolution(double longest_mm, double volume_mm3, double area_mm2);
/// make_parts' error when the attachment leaves voxels: "N boundary voxels" + this + ...
inline constexpr const char* kUnattachedPhrase = " could not be attached to any part";
/// The attempt that came closest: the set of parts whose attachment left the fewest voxels
/// (the first of equals); null when no attempt got as far as the attachment.
const PipelineResult::CountTried* closest_attempt(const std::vector<PipelineResult::CountTried>& tried);
/// When no count fits on any grid: the closest attempt as advice for the error line: "the
/// closest: 27 parts at resolution 12 left 1 voxel unattached (--parts 27 --resolution 12
/// with a longer --time-limit may split it)". Empty when no attempt got that far.
std::string closest_attempt_note(const std::vector<PipelineResult::CountTried>& tried);
/// When no count fits on any grid: how far the model is from fitting, for the error line:
/// "the model's sides are up to 2.5 times the build volume's (420 mm against 170 mm)", the
/// worst of its box's sides over the volume's, both sorted (a part is turned to fit). At
/// 420 mm into 170 mm 25 of 28 runs of the shared models found no parts (README, "What it
/// does not do well yet"). Empty without a size or a volume.
std::string size_over_volume_note(const Vec3& size, const std::array<double, 3>& volume);
/// With the automatic part count and grid, --time-limit / this is held back from the
/// grids' shares for a second try of the closest attempt, when its attachment left at most
/// kRoomVoxels (with the seeds after its sets of parts). The pumpkin at 300 mm into the
/// MINI: its 27 parts at resolution 12 left 1 voxel in the quarter of the first grid's
/// share they had, and split with 12 s more; no finer grid comes near. When no attempt
/// came that close, the thin-wall grid (if any) gets the share; without one, the middle
/// grid (kAutoResolutionFactors[1]) goes on climbing: the count after its largest
/// (next_auto_count; the cap again, with new seeds, when that was the cap). The ball at
/// 300 mm into the MINI: every grid's climb spends its time on 6 to 32 (the slab cover
/// lets 6 and 9 through the check; the look-ahead then prunes every key) and no attempt
/// comes within 40 voxels; 45 parts at resolution 18 with 15 s split it (2 of 2 seeds;
/// 0 of 2 at 12 and at 24: the coarsest grid leaves the parts the least room in voxels,
/// the finest searches slowest).
constexpr double kClosestRetryShare = 5;
/// Times the parts are made again when their CSG results fail the checks.
constexpr int kGeometryRetries = 2;
/// Sets of parts made before the run gives up on attaching the boundary voxels.
constexpr int kAttachTries = 8;

/// A part's cut may fall apart into one piece and crumbs of at most this many voxel
/// volumes (dropped, reported): below half a sample cell ((h/8)^3 = 0.002 h^3 at the default
/// K = 8), where the sampling need not see them. Table 1's rabbit (h = 12.5 mm): crumbs of
/// 0.41 and 1.17 mm^3 (0.0002-0.0006 h^3, a few dozen faces, about 1 x 1 x 2 and 3.4 x 3.3
/// x 0.6 mm) failed the parts of seeds 6 and 11 under 1e-5 h^3, and the parts were made
/// again: seed 6 then found none.
constexpr double kCrumbVoxels = 1e-3;
/// kCrumbVoxels in mm^3 for voxels of `voxel_size` mm: the `sliver_mm3` the pipeline gives
/// cut_parts (and anything that cuts a layout again, as the Table 1 bench does).
constexpr double crumb_volume_mm3(double voxel_size) { return kCrumbVoxels * voxel_size * voxel_size * voxel_size; }
/// Where a build volume limits the parts, sets without a margin are tried before the
/// reach round on this fraction of the time limit, all of them together (make_parts).
constexpr double kProbeShare = 16;
/// An attempt whose attachment left at most this many voxels is close enough for the
/// automatic count's second try (kClosestRetryShare).
constexpr int64_t kRoomVoxels = 40;
/// At most this many boundary voxels left over are placed by making room in their
/// neighbouring parts (make_room_for_unattached), each repair moving at most kRoomCells.
/// Table 1's volumes, seeds 1-24 (40 and 12 before): the Duck's sets without a margin
/// leave 2-75 voxels, mostly for the volume; with 80 and 30 its runs need fewer sets
/// (counted search median 0.63 -> 0.46 s, extract+attach wall 0.167 -> 0.133 s), the
/// Rabbit finds 16 of 24 instead of 15 (counted median 11.5 -> 10.8 s), Bimba, Max Planck,
/// Bunny and the Buddha head the same counted medians. 60 cells added nothing to 30.
constexpr int64_t kRoomRepairVoxels = 80;
constexpr int64_t kRoomCells = 30;
/// A leftover voxel is placed by moving the voxels in its way only when at most this many
/// are (move_blockers_for_unattached). Table 1, seeds 1-24, counted search summed: 6 moved
/// voxels Buddha head 89.8 -> 67.3 s, 30 -> 40.0 s, 100 the same as 30.
constexpr int kMovedForUnattached = 30;
/// Where those moves are stuck, one may leave as many voxels as before but others
/// (move_blockers_for_unattached's `sideways`), kept when the moves after it place more.
/// Table 1, counted search summed: the Rabbit, seeds 1-24, 87.3 -> 69.1 s (seeds 1-48:
/// 219.0 -> 200.8), the Duck 9.5 -> 9.2, the other four the same; 2 or 4 the same as 1.
/// About a millisecond a run.
constexpr int kSidewaysMoves = 1;
/// Peak resident set size of this process so far, KiB (0 where unknown).
int64_t peak_rss_kib();

}  // namespace interlock
