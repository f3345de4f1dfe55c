// pipeline_parts.cpp — stages 7-10 of the pipeline: the interlocking parts extracted in
// margin rounds (each part within the build volume with room for its boundary voxels),
// the boundary voxels attached (Algorithm 1), seams moved off salient regions, and the
// independent verifier on the layout the run keeps.
#include <algorithm>
#include <cmath>
#include <optional>

#include "detail/voxel_components.h"
#include "interlock/format_mm.h"
#include "interlock/pipeline.h"

namespace interlock {

namespace {

/// Folds a later attachment pass into the set's report: its leftovers replace the earlier ones.
void add_attach_report(AttachReport& into, const AttachReport& more) {
  into.attached += more.attached;
  into.weak += more.weak;
  into.forced += more.forced;
  into.by_owner += more.by_owner;
  into.passes += more.passes;
  into.rejected.weak_connection += more.rejected.weak_connection;
  into.rejected.build_volume += more.rejected.build_volume;
  into.rejected.blocks_earlier += more.rejected.blocks_earlier;
  into.rejected.blocked_ahead += more.rejected.blocked_ahead;
  into.unattached = more.unattached;
}

}  // namespace

Status make_parts(PipelineResult& r, const PipelineOptions& options, const std::function<void(const char*)>& done) {
  // 7. Interlocking parts from the internal voxels (paper section 5, step 1; Song 2012),
  //    each within the printer's volume less a margin for the boundary voxels added later;
  // 8. the boundary voxels attached to them (Algorithm 1). When some cannot be placed, the
  //    parts are made again with another seed (the paper's remedy), a few times.
  r.has_parts = false;  // until this count's parts are made (a failed count may leave none)
  ExtractOptions extract = options.extraction;
  SearchClock own_clock;  // a caller outside run_pipeline may give none
  if (!extract.clock) extract.clock = &own_clock;
  AttachOptions attach;
  attach.build_volume = full_build_volume(options.build_volume_mm, r.grid.voxel_size);
  attach.build_volume_mm = options.build_volume_mm;
  attach.material = &r.material;
  std::vector<uint8_t> internal(r.classes.roles.size());
  for (size_t c = 0; c < internal.size(); ++c) internal[c] = r.classes.roles[c] == CellRole::Internal;
  // A set of parts that attaches every voxel over normal or strong connections wins at
  // once; otherwise the best try (fewest left over, then fewest weak) is kept.
  auto worse = [](const AttachReport& a, const AttachReport& b) {
    return a.unattached.size() != b.unattached.size() ? a.unattached.size() > b.unattached.size() : a.weak > b.weak;
  };
  bool have = false;
  int made = 0;  // sets of parts made (and attached to)
  // The internal parts leave room for the boundary voxels around them: after the reach
  // round, no voxel per axis of the build volume, then one, then two when a round leaves no
  // layout or boundary voxels it cannot place (the attachment keeps every finished part
  // within the whole volume). The widest boxes come first: where the reach round fails
  // they found layouts most often (Table 1's Rabbit on 2 of 3 seeds; with two voxels first
  // it spent two rounds' shares before it got there). Without a build volume there is one
  // round. Each round gets its share of the time limit; the best set of parts is kept.
  const bool limited = attach.build_volume[0] > 0;
  // First round: each internal voxel brings the boundary voxels nearest to it into its
  // part's box (expected_reach_in_voxels); then the uniform margins.
  std::vector<MaterialBox> reach;
  // The internal voxels the parts are extracted from (extract_parts' domain).
  const std::vector<uint8_t> domain_cells = detail::largest_component(r.grid.dims, internal);
  std::vector<CellIndex> owners;  // which of them each boundary voxel was counted with
  // The material the parts are not made from, attached afterwards (boundary voxels,
  // internal voxels of the smaller regions): a key may not sweep over some of it that the
  // attachment then could not place, and other pieces that would are tried last.
  std::vector<uint8_t> attached_later(internal.size(), 0);
  for (size_t c = 0; c < internal.size(); ++c)
    attached_later[c] = r.classes.roles[c] != CellRole::Outside && !domain_cells[c];
  extract.attached_later = &attached_later;
  if (limited) {
    reach = expected_reach_in_voxels(r.voxels, r.material, domain_cells);
    owners = reach_owners(r.voxels, domain_cells);
    for (int a = 0; a < 3; ++a) extract.build_volume_reach[size_t(a)] = options.build_volume_mm[size_t(a)] / r.grid.voxel_size;
  }
  const int first_round = limited ? -1 : 0;
  const int rounds = limited ? kBoundaryMarginVoxels + 1 : 1;
  // A round whose boxes cannot hold the internal voxels (more cells than parts x box
  // cells) cannot extract: it is skipped. The time is shared among the rounds that can
  // extract at all (check_room_for_parts: a cover of the internal voxels by their boxes
  // within the count), each an equal share of what the earlier ones left: a round before
  // others that would fail at once gets their time too (Max Planck's 6 parts in the
  // default printer come from the round without a margin, the only one with room).
  const int64_t domain = limited ? std::count(domain_cells.begin(), domain_cells.end(), uint8_t(1)) : 0;
  const double rounds_started = extract.clock->seconds();
  extract.report_since_s = rounds_started;  // a count's "no layout" says all its rounds' work
  auto set_round = [&](int round) -> Result<std::array<int, 3>> {
    auto volume = build_volume_in_voxels(options.build_volume_mm, r.grid.voxel_size, round < 0 ? 0 : round);
    if (!volume) return volume.error();
    extract.build_volume = volume.value();
    extract.reach = round < 0 ? &reach : nullptr;
    return volume.value();
  };
  std::vector<uint8_t> can_extract(size_t(rounds - first_round), 1);
  if (limited)
    for (int round = first_round; round < rounds; ++round)
      can_extract[size_t(round - first_round)] =
          set_round(round) && static_cast<bool>(check_room_for_parts(r.grid.dims, internal, extract));
  const auto can = [&](int round) { return can_extract[size_t(round - first_round)] != 0; };
  // Before the reach round, sets without a margin on a short budget (kProbeShare of the
  // time, shared by the sets): the reach round's boxes are the tightest, and where the
  // volume is loose it can spend its whole share finding nothing that margin 0 finds at
  // once (Table 1's Bimba: the reach round failed its 5 s on 6 of 16 seeds, margin 0 then
  // found parts in 0.1-1.1 s). Only a set whose every voxel attaches over normal or strong
  // connections ends the rounds there; any other is kept as a candidate and the rounds go
  // on as without them, so a tight volume, where margin-0 layouts attach worse (the Duck in
  // a MINI at 300 mm), still gets the reach round, with its whole share. The margin-0 round
  // later goes on with the next seed.
  struct Step {
    int round;
    bool probe;
  };
  std::vector<Step> steps;
  const bool probe = limited && first_round < 0 && can(0);
  if (probe) steps.push_back({0, true});
  int probe_sets = 0;
  double probe_spent = 0;
  for (int round = first_round; round < rounds; ++round) steps.push_back({round, false});
  std::optional<Error> last_error;
  // Where margin-0 layouts crowd the boundary voxels out: when the reach round made no set
  // of parts (its boxes too tight to extract from), the margin-0 round after it knows
  // which voxels the earlier margin-0 sets left over, and around each (its owner in the
  // reach and the owner's face neighbours) a cell's box is its reach, elsewhere the cell
  // alone: the parts leave room there, and stay as loose as margin 0 elsewhere. Table 1's
  // Rabbit finds parts on 40 of seeds 1-48 instead of 35 (seeds 1-8: 8, not 6); Duck,
  // Bimba, Max Planck, Bunny and the Buddha head find all of seeds 1-24 as before, with
  // the same counted medians. Not in the first sets (the Duck's later ones took longer:
  // counted median 0.46 -> 0.72 s), nor after a reach round that made sets (the Buddha
  // head's seed 13 and the pumpkin's second try in the MINI then lost the plain set that
  // attached), nor on every other set only (the Rabbit 17 of 24).
  std::vector<MaterialBox> crowded;  // per cell, once a margin-0 set left voxels over
  bool reach_made_sets = false;
  auto note_crowded = [&](const PartLayout& layout, const std::vector<CellIndex>& left) {
    if (!limited) return;
    for (CellIndex v : left) {
      const CellIndex o = owners[size_t(v)];
      if (o < 0) continue;
      if (crowded.empty()) {
        crowded.resize(reach.size());
        for (size_t c = 0; c < crowded.size(); ++c) {
          const auto q = r.grid.cell_coords(CellIndex(c));
          const Vec3 lo{double(q[0]), double(q[1]), double(q[2])};
          crowded[c] = {lo, lo + Vec3{1, 1, 1}};
        }
      }
      crowded[size_t(o)] = reach[size_t(o)];
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = layout.neighbour(o, d);
        if (q >= 0 && domain_cells[size_t(q)]) crowded[size_t(q)] = reach[size_t(q)];
      }
    }
  };
  for (size_t k = 0; k < steps.size(); ++k) {
    const int round = steps[k].round;
    const bool last = k + 1 == steps.size();
    const int margin = round < 0 ? 0 : round;
    auto volume = set_round(round);
    if (!volume) {
      if (round <= first_round) return volume.error();
      continue;  // no room with this margin (nor with the later, larger ones)
    }
    attach.owner = round < 0 ? &owners : nullptr;  // attach as the reach round planned
    // The reach round gets the share it would have had without the first sets: in a tight
    // volume it can need nearly all of it (the Duck's 12 parts in the MINI at 300 mm: found
    // after 1.19 s of a 1.20 s share), and the last rounds have the least to lose.
    const double left = options.extraction.time_limit_s - (extract.clock->seconds() - rounds_started) +
                        (k == 1 && steps[0].probe ? probe_spent : 0.0);
    int64_t shares = 0;
    for (size_t j = k; j < steps.size(); ++j) shares += !steps[j].probe && can(steps[j].round);
    extract.time_limit_s = std::max(left, 0.01 * options.extraction.time_limit_s) / double(std::max<int64_t>(shares, 1));
    if (steps[k].probe) extract.time_limit_s = std::min(extract.time_limit_s, options.extraction.time_limit_s / kProbeShare);
    const double box_cells = double(volume.value()[0]) * volume.value()[1] * volume.value()[2];
    if (limited && round >= 0 && round + 1 < rounds && double(domain) > box_cells * extract.parts) continue;
    // The first sets are the margin-0 round's first seeds; that round goes on after them.
    const int first_try = !steps[k].probe && round == 0 && probe ? probe_sets + 1 : 1;
    const double step_started = extract.clock->seconds();
    const double probe_budget = extract.time_limit_s;
    for (int tries = first_try; tries <= kAttachTries; ++tries) {
      if (steps[k].probe) {  // the sets share the first sets' budget
        const double spent = extract.clock->seconds() - step_started;
        if (tries > 1 && spent >= probe_budget) break;
        extract.time_limit_s = probe_budget - spent;
      }
      // Each set of parts gets the round's whole share, but none starts once the count's
      // time is spent: eight sets could take the next counts' time too.
      if (tries > first_try && extract.clock->seconds() - rounds_started >= options.extraction.time_limit_s) break;
      extract.seed = options.grid.seed + uint64_t(tries - 1 + options.sets_before) * 0x9e3779b97f4a7c15ull;
      if (round == 0) extract.reach = !steps[k].probe && !reach_made_sets && !crowded.empty() ? &crowded : nullptr;
      auto extracted = extract_parts(r.grid.dims, internal, extract);
      if (!extracted) {
        // A round the check before the search refused says less than an earlier one whose
        // search ran and found nothing: "need more than 9 boxes" after margin 2 hid that
        // the round without a margin had room and searched (pumpkin at 300 mm).
        const bool refused = limited && !can(round);
        if (!last_error || !refused) last_error = extracted.error();
        if (!have && !last && limited) break;  // the next margin
        if (!have) return *last_error;
        break;  // keep the best set so far: its leftovers say more than "no layout"
      }
      if (steps[k].probe) ++probe_sets;  // a seed whose search ran out of that budget: the round's first
      ExtractResult parts = std::move(extracted.value());
      const PartLayout initial = parts.layout;
      // Normal and strong connections first; where the build volume leaves voxels over, their
      // neighbouring parts make room (make_room_for_unattached) and the attachment goes on.
      // Weak connections only after that: a voxel that could hang on by a weak face was
      // otherwise never given the room a normal connection needed (Table 1's Rabbit, seed
      // 2: its third set hung 14 voxels on weak faces; this way every voxel is placed over a
      // normal face, where the reach round took 2.1 counted s more). The weak pass is the
      // whole attachment again with the fallback on: its passes over normal faces place
      // nothing new (they stalled just before), a few milliseconds.
      AttachOptions normal = attach;
      normal.weak_fallback = false;
      AttachReport report = attach_boundary_voxels(parts.layout, r.voxels, r.classes, normal);
      auto whole_parts = [&](const PartLayout& l) {
        for (int p = 1; p <= l.part_count; ++p)
          if (material_pieces(l, r.voxels, PartId(p)) != 1) return false;
        return true;
      };
      // Room made for what is left (with at most kRoomRepairVoxels left), the attachment
      // again after it: the voxels placed.
      auto make_room = [&]() -> int64_t {
        if (!limited || report.ok() || int64_t(report.unattached.size()) > kRoomRepairVoxels) return 0;
        const int64_t placed = make_room_for_unattached(parts.layout, report.unattached, r.material, options.build_volume_mm,
                                                        extract.group_size, kRoomCells, whole_parts);
        if (placed == 0) return 0;
        report.attached += placed;
        report.room_made += placed;
        add_attach_report(report, attach_boundary_voxels(parts.layout, r.voxels, r.classes, normal));
        return placed;
      };
      for (int pass = 0; pass < 3; ++pass)
        if (make_room() == 0) break;
      // What the set leaves so far (with the weak faces, as below) marks the crowded cells
      // for the later margin-0 sets, as it did before the repair that follows: the later sets
      // search as they did without it, and a seed that found parts still does, at the same
      // set or an earlier one. (Noted after that repair, the pumpkin at 300 mm into the
      // MINI, seed 2, lost its split: the later sets searched elsewhere.)
      // Where the repair then places nothing, that weak pass is the set's own (below).
      std::vector<CellIndex> crowded_left = report.unattached;
      std::optional<std::pair<PartLayout, AttachReport>> weak_pass;
      if (!report.ok() && attach.weak_fallback) {
        weak_pass.emplace(parts.layout, AttachReport{});
        weak_pass->second = attach_boundary_voxels(weak_pass->first, r.voxels, r.classes, attach);
        crowded_left = weak_pass->second.unattached;
      }
      // Then the voxels in a leftover's way (in its sweeps, or outside its part's window)
      // move to other parts (move_blockers_for_unattached), room-making again after each
      // pass that placed some: most sets that leave a voxel or two leave it so (Table 1's
      // Buddha head and Rabbit, README).
      if (!report.ok()) {
        VerifyOptions moved_verify;
        moved_verify.group_size = extract.group_size;
        if (limited) {
          moved_verify.build_volume_mm = options.build_volume_mm;
          moved_verify.material = &r.material;
        }
        for (int pass = 0; pass < 3 && !report.ok(); ++pass) {
          const int64_t fewer =
              move_blockers_for_unattached(parts.layout, r.voxels, r.classes, normal, moved_verify, kMovedForUnattached,
                                           kSidewaysMoves, report.unattached, whole_parts);
          if (fewer == 0) break;
          report.attached += fewer;
          report.unblocked += fewer;
          make_room();
        }
      }
      if (!report.ok() && weak_pass && report.unblocked == 0) {  // the layout is the one weak_pass started from
        parts.layout = std::move(weak_pass->first);
        add_attach_report(report, weak_pass->second);
      } else if (!report.ok() && attach.weak_fallback) {
        add_attach_report(report, attach_boundary_voxels(parts.layout, r.voxels, r.classes, attach));
      }
      ++made;
      if (round == 0) note_crowded(initial, crowded_left);
      reach_made_sets = reach_made_sets || round < 0;
      if (!have || worse(r.attach, report)) {
        r.boundary_margin_voxels = margin;
        r.search_round = steps[k].probe ? PipelineResult::SearchRound::FirstSet
                         : round < 0    ? PipelineResult::SearchRound::Reach
                                        : PipelineResult::SearchRound::Margin;
        r.build_volume_voxels = volume.value();
        r.parts = std::move(parts);
        r.initial_layout = initial;
        r.attach = std::move(report);
        have = true;
      }
      if (r.attach.ok() && r.attach.weak == 0) break;
    }
    if (steps[k].probe) probe_spent = extract.clock->seconds() - step_started;
    if (have && r.attach.ok() && (!steps[k].probe || r.attach.weak == 0)) break;
  }
  // Every round skipped or without a layout (the last one's error returns above only when
  // it is the round that ran last): no parts to go on with.
  if (!have)
    return last_error ? *last_error
                      : Error{ErrorCode::NoSolution, "no margin round could hold the internal voxels in " +
                                                         std::to_string(extract.parts) + " parts of the build volume"};
  r.attach_tries = made;
  if (r.attach.ok() && r.attach.weak > 0)
    r.warnings.push_back(std::to_string(r.attach.weak) + " boundary voxels hang on their part by a weak connection " +
                         "(a face less than 5% inside the model): thin spots after CSG");
  r.has_parts = true;
  if (done) done("extract+attach");
  if (!r.attach.ok()) {
    const auto q = r.grid.cell_coords(r.attach.unattached.front());
    // Internal voxels outside the largest connected region (where the parts are made) are
    // attached like boundary voxels: on a thin model most of the leftovers can be those.
    int64_t internal_left = 0;
    for (CellIndex c : r.attach.unattached) internal_left += r.classes.roles[size_t(c)] == CellRole::Internal;
    const bool one = r.attach.unattached.size() == 1;
    const std::string what =
        internal_left == 0 ? (one ? " boundary voxel" : " boundary voxels")
                           : (one ? " voxel (" : " voxels (") + std::to_string(internal_left) +
                                 (one ? " internal voxel" : " of them internal voxels") + " outside the largest " +
                                 "connected region of internal voxels, where the parts are made: a finer --resolution may join them)";
    return make_error(ErrorCode::NoSolution,
                      std::to_string(r.attach.unattached.size()) + what + kUnattachedPhrase + " " +
                          "after " + std::to_string(r.attach_tries) + (r.attach_tries == 1 ? " set" : " sets") + " of parts (the first at voxel (" +
                          std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
                          "); candidate parts were passed over " + std::to_string(r.attach.rejected.build_volume) +
                          "x for the build volume, " +
                          std::to_string(r.attach.rejected.blocks_earlier + r.attach.rejected.blocked_ahead) +
                          "x for blocking, " + std::to_string(r.attach.rejected.weak_connection) +
                          "x for a weak connection; try fewer parts (--parts), a larger --build-volume, a finer grid (--resolution) or another --seed");
  }

  // 9. Cutting seams moved off salient regions (paper step 3): verified voxel moves.
  VerifyOptions verify;
  verify.group_size = extract.group_size;
  verify.build_volume = attach.build_volume;
  verify.build_volume_mm = attach.build_volume_mm;
  verify.material = &r.material;
  r.seams = refine_seams(r.parts.layout, r.voxels, r.saliency_graph, verify, options.seams);
  if (done) done("seams");

  // 10. The independent verifier, on every run: nothing unverified goes further. Blocking
  //     counts internal contacts only; removal and the build volume all cells.
  r.verification = verify_interlocking(r.parts.layout, verify);
  if (!r.verification.ok)
    return make_error(ErrorCode::Internal, "the part layout failed verification: " +
                                               r.verification.failures.front().message);
  // A part whose voxels join only across faces without material would fall apart in CSG.
  for (int k = 1; k <= r.parts.layout.part_count; ++k)
    if (const int pieces = material_pieces(r.parts.layout, r.voxels, PartId(k)); pieces != 1)
      return make_error(ErrorCode::NoSolution, "part " + std::to_string(k) + " is " + std::to_string(pieces) +
                                                   " pieces of the model joined only by empty voxel faces; try another --seed");
  if (done) done("verify");
  return Ok{};
}

std::array<int, 3> full_build_volume(const std::array<double, 3>& mm, double voxel_size) {
  std::array<int, 3> v{0, 0, 0};
  if (mm[0] <= 0 && mm[1] <= 0 && mm[2] <= 0) return v;
  for (int a = 0; a < 3; ++a) v[size_t(a)] = int(std::floor(mm[size_t(a)] / voxel_size + 1e-9));
  return v;
}

Result<std::array<int, 3>> build_volume_in_voxels(const std::array<double, 3>& mm, double voxel_size, int margin) {
  std::array<int, 3> v{0, 0, 0};
  if (mm[0] <= 0 && mm[1] <= 0 && mm[2] <= 0) return v;
  for (int a = 0; a < 3; ++a) {
    // Two voxels per axis stay free for the boundary voxels attached around the parts.
    v[size_t(a)] = int(std::floor(mm[size_t(a)] / voxel_size + 1e-9)) - margin;
    if (v[size_t(a)] < 1)
      return make_error(ErrorCode::InvalidArgument,
                        "the build volume is too small for the voxel size: " + format_mm(mm[size_t(a)]) +
                            (margin == 0 ? " mm holds not one voxel of "
                                         : " mm holds fewer than " + std::to_string(margin + 1) + " voxels of ") +
                            format_mm(voxel_size) + " mm; use a larger --resolution or a smaller --voxel-size");
  }
  return v;
}

}  // namespace interlock
