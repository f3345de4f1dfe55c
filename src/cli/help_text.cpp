#include "cli/parse_args.h"

namespace interlock::cli {

const char* help_text() {
  return R"(NAME
    interlock - split a 3D model into parts that hold together by interlocking

SYNOPSIS
    interlock INPUT -o DIR [options]
    interlock INPUT [options]
    interlock --check INPUT [--json] [options]
    interlock verify DIR [--json]

DESCRIPTION
    interlock takes a closed triangle mesh that is too large for a 3D printer and splits it
    into parts that each fit the printer and hold together by their own geometry, after
    Song, Fu et al., "Printing 3D Objects with Interlocking Parts" (2015).

    Every run first loads and checks the input. The mesh must be a closed, oriented,
    non-self-intersecting solid; several components are allowed. A globally inverted
    mesh is turned outward with a warning. Small local self-intersections (a few folded
    triangles) are repaired by CGAL's remove_self_intersections unless --no-repair is
    given. Anything else is an error that names the file and the defect with its counts.

    Input formats, by extension: .stl (binary or ASCII), .obj, .off, .ply (ASCII or binary),
    .gltf and .glb (every mesh node, node transforms applied, triangle primitives only).
    STL and glTF vertices are welded by exact position.

    interlock verify DIR reads DIR/assembly.json (the voxel layout of an output folder),
    checks that every part file it names is there, and runs the exact interlocking
    verifier on it: every part one face-connected piece, straight removal in the recorded
    order, part 1 the only key, and for group size 3 every intermediate assembly locked by
    its first part; with a build volume, every part file is read and must be a clean solid
    that fits it; parts.3mf, when there, must hold one clean solid per part, named after
    its file, resting at z = 0, within the build volume as placed, none overlapping
    another. Exit status 0 when verified, 2 when the
    folder cannot be read, 3 when the layout fails (each failure on stderr, with the parts
    and direction involved).

OPTIONS
    INPUT
        The mesh file to read.

    --check
        Load and validate INPUT, print the input report (vertices, faces, components,
        genus, volume in mm^3, bounding box in mm, verdict) and stop.

    --json
        Print the report (the input report with --check, the run report otherwise) as one
        JSON object on stdout instead of text. A run that fails prints one too, with its
        input, options and "error": {"exit_status", "message"} (the message stderr gets).

    --unit UNIT
        Unit of the input coordinates: mm, cm, m or in. Default: mm. Everything after
        loading is in mm.

    --scale FACTOR
        Uniform scale applied after the unit conversion. Positive number. Default: 1.

    --longest MM
        Scale the model so that its longest bounding-box side is MM millimetres (instead
        of --unit and --scale): "--longest 300" makes any model 300 mm long.

    --no-repair
        Treat self-intersections as errors instead of repairing small ones.

  Voxelization (paper section 4)
    --resolution N
        Voxels along the longest side of the model. Default: 12, the middle of the
        paper's range (7 to 16): a voxel is then about 8% of the model's length, enough for
        parts of a few voxels to interlock, and the search stays fast. Larger values give
        smaller parts and more cutting seams. Without --resolution and --voxel-size, a
        model for which no layout is found at 12 (no part count, with the automatic
        count) is tried again at 18 and 24 (a thin model has too few internal voxels at
        12), each grid with an equal share of what is left of --time-limit (a grid
        that ends early hands its time on); then, for a thin-walled model, once more
        with voxels as long as its volume over its surface area (half the thickness of
        a plate), when that grid is finer, with all the time left. With the automatic
        part count, a fifth of --time-limit is held back from these shares: when no
        grid gives a layout, the count and grid whose parts left the fewest voxels
        unattached (40 at most) are tried once more with it and the next seeds (the
        report marks it "again"); when no attempt came that close, the thin-wall grid
        gets it, and without one the grid of 18 goes on to its next count.

    --voxel-size MM
        Use this voxel edge length in mm instead of --resolution.

    --subsamples K
        Sample intervals along each voxel edge for the ray-parity voxelization ((K+1)^3
        sample points per voxel). 1 to 16. Default: 8.

    --size-trials N
        Random voxel sizes (within 0.1 to 0.9 of a voxel of the exact resolution) and grid
        placements tried; the one with the fewest tiny or disconnected partial voxels wins.
        Default: 16.

    --max-voxels N
        Refuse a grid of more than N voxels (exit status 1), before anything is
        allocated: the part search and the per-voxel data grow with the grid. Default:
        2000000 (about 126 voxels per side).

    --seed N
        Seed of every random choice, a whole number from 0 to 18446744073709551615
        (2^64 - 1). Same input, options and seed give the same output. Default: 1.

    --tiny-volume F
        A partial voxel whose local shape fills less than this fraction is "tiny".
        Default: 0.01 (the paper's threshold).

    --no-deform
        Do not deform the model to remove tiny and disconnected fragments.

    --internal-min-volume F
        A partial voxel joins the internal volume only if it is at least this full (and has
        no tiny contact face and a full neighbour). Default: 0.6.

    --tiny-contact F
        A voxel face whose contact area is in (0, F] is tiny: such a voxel is not internal.
        Default: 0.05 (the paper's bound of a weak connection).

  Output
    -o, --output DIR
        Write the parts there: part_01.stl, part_02.stl, ... (binary STL in mm, in
        assembled position, numbered in disassembly order: part_01 is the key),
        print/part_01.stl, ... (each turned to lie on its largest flat face at z = 0, at
        the bed's corner, within the build volume; the rotation is in assembly.json),
        parts.3mf (those print poses as objects part_01, ... on as few build plates as
        hold them, 6 mm apart; the plates 20 mm apart in a square of rows along +x,
        plate 1 at the origin; the plate of each part is in assembly.json),
        assembly.glb (the parts assembled, one colour each, with an animation
        "disassembly" that takes them out one by one along their removal directions),
        preview.png (the parts drawn apart along their removal directions, 960 x 720) and
        assembly.json (the voxel layout, removal directions, per-part volume and bounding
        box, the input's SHA-256, every option; no timings, see --timings). The same
        input, options and seed give byte-identical folders. The folder is written under a
        temporary name and renamed when complete: a failed run leaves nothing behind.
        Missing parent folders are made.
        Without -o the whole run is made and checked, and nothing is written.

    --force
        Replace DIR if it exists (only after the new folder is complete).

    --timings
        Also write the wall seconds of every stage into assembly.json ("timings_s"). They
        differ from run to run, so the folders do too; the run's report (stdout, --json)
        has them either way.

    --reproducible
        The default: accepted so that scripts which pass it keep working. It cannot be
        given with --timings.

    --clearance MM
        The total gap between two mating faces. Each part gives up half of it on every
        face it shares with another part (and along edges where parts meet), never on the
        model's outer surface. Default: 0.2 (the middle of the FDM sliding-fit range).
        Must be below half a voxel; above 10% of a voxel it warns.

    --csg METHOD
        How each part's voxel solid is intersected with the model: auto (default: CGAL
        corefinement with the Epick kernel of the part and the model's faces near it,
        each patch kept by a point test; then of the whole model; then Epeck, then Nef
        polyhedra for a part whose result is not clean), epick (the first two only),
        epeck or nef (only that method). Every result is
        rounded to float32 as STL stores it and must be closed, 2-manifold, free of
        self-intersections and degenerate faces, one piece, of positive volume; otherwise
        the run fails with exit status 3.

  Interlocking parts (paper section 5, after Song, Fu, Cohen-Or 2012)
    --parts N
        Number of parts. 2 to 1000. Default: automatic: the smallest count for which every
        part fits the build volume, tried from a lower bound (the volume of the model's box
        over the printer's, at least 2) upwards by half as many again each time (4, 6, 9,
        14, 21, 32) to 45 (or two internal voxels per part); a count found after a skipped
        range is bisected down while time is left (14 works: 11, then 10 or 12). Each
        count gets a quarter of its grid's share of --time-limit and all of them fit
        within it, then finer grids are tried (see --resolution); the report lists the
        counts and grids tried, in order. Counts below the number of voxels of the model
        that lie pairwise too far apart for one part to hold two of them (found by
        sweeps, reported as "at least") cannot fit: they are skipped, and a --parts
        below it fails at once (exit status 3) with the count that could.
        A model that fits the build volume as it is stays whole: one part, the checked
        model itself (no voxels, no CSG; assembly.json says "whole_model"). Without a
        build volume (--printer none): 6. The parts are made from the internal voxels
        and numbered in disassembly order: part 1 (the key) comes out first, then part 2,
        and so on; each leaves in one straight move along its own direction.

    --group-size K
        Size of the local interlocking group checked while each part is made. 3 (default)
        gives recursive interlocking: after removing parts 1..k-1, the rest is still locked
        with part k as its only key. K > 3 allows more shapes (general interlocking): the
        whole assembly is still locked by part 1 alone, but later steps may have several
        movable parts. Every layout is checked by the exact verifier before it is used.

    --printer NAME
        Take the build volume from a printer preset (sizes from the makers' slicer
        profiles): mk4 (250x210x220), mk3s (250x210x210), mini (180^3), core-one
        (250x220x270), xl (360^3), a1-mini (180^3), a1 (256^3), x1c and p1s (256x256x250),
        ender3 (220x220x250). "--printer list" prints them; "--printer none" sets no
        limit. Without --printer and --build-volume the build volume is a 180 mm cube
        (the smallest common bed), and the report says so.

    --margin MM
        Kept free on every side of the build volume, from --printer or --build-volume: a
        part must fit the volume less twice the margin (a 180 mm cube with the default
        margin holds parts up to 170 mm). Default: 5.

    --build-volume XxYxZ
        A printer's build volume in mm, e.g. 250x210x220. Every part must fit it in some
        axis-aligned orientation. What is measured is the part's material (the model inside
        its voxels, exactly), not its voxel box: a part whose end voxels are half empty may
        span more voxels than the printer holds. The parts made from internal voxels are
        first sized with the boundary voxels nearest to them, then with two, one and no
        voxels per axis kept free for them. Default: see --printer.

    --no-seams
        Keep the cutting seams where attachment left them. By default boundary voxels move
        between parts where that takes a seam off a salient region (mesh saliency), each
        move kept only if the layout still verifies; the report gives the seam score (sum
        of saliency products across part boundaries) before and after.

    --time-limit S
        The part search's budget before it gives up (exit status 3). With the automatic
        part count this bounds all counts and grids tried together. Default: 60; 75 with
        the automatic part count and grid (60 for the grids, 15 held back for the
        closest attempt's second try: see --resolution).
        The budget is counted work (cells visited by the search), not the wall clock, so
        that the same input, options and seed give the same parts on any machine and under
        any load; one second of it took about a second of wall clock on the 2-core machine
        it was measured on. Each search also stops at 8 times its share of S plus a
        second of wall clock (4 times per lane; its two lanes share the cores): a safety
        net for a far slower machine; then the message says so.

    --threads N
        At most N threads working at once, 1 to 64; with 1 every step runs on the run's
        own thread, one after another. Default: the cores the process may run on (its CPU
        affinity, which taskset and container cpusets narrow), at most 8. The output
        folder is the same byte for byte with any N: only the wall time changes.

    --dump-dir DIR
        Write files a person can open: voxels_before.ply and voxels.ply (one coloured cube
        per voxel: full green, internal light green, boundary orange, tiny blue,
        disconnected red), deformed_model.ply, and saliency.ply (the input coloured by mesh
        saliency, blue low to red high), and parts.ply (one colour per part).

    -q, --quiet
        Print no warnings or progress on stderr (errors are still printed).

    -h, --help
        Print this text and exit.

    --version
        Print the version and exit.

OUTPUT
    Results go to stdout; diagnostics ("error: ...", "warning: ...") go to stderr, with a
    progress line for every stage that takes more than a second and, once the run has
    taken a second, one for every count the automatic part count tries (e.g.
    "interlock: resolution 12, 9 parts: no layout", then the seconds so far). --quiet
    turns them off.

EXIT STATUS
    0   success
    1   usage error: unknown option, bad option value, missing input
    2   bad input: unreadable file, a mesh that is not a valid solid, or a
        model of several separate solids to split (one file per solid)
    3   no solution found, or a geometry step failed
    4   cannot write the output
    5   internal error (a bug; please report it)

EXAMPLES
    interlock model.stl --parts 8 --build-volume 250x210x220 -o out/
    interlock model.stl --resolution 11 --parts 8 --dump-dir dump/
    interlock bunny.obj --resolution 12 --parts 12 --build-volume 180x180x180
    interlock --check model.stl
    interlock --check --json --unit in part.obj
)";
}

}  // namespace interlock::cli
