#include "cli/parse_args.h"

namespace interlock::cli {

const char* help_text() {
  return R"(NAME
    interlock - split a 3D model into parts that hold together by interlocking

SYNOPSIS
    interlock INPUT [options]
    interlock --check INPUT [--json] [options]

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

OPTIONS
    INPUT
        The mesh file to read.

    --check
        Load and validate INPUT, print the input report (vertices, faces, components,
        genus, volume in mm^3, bounding box in mm, verdict) and stop.

    --json
        Print the report as one JSON object on stdout instead of text.

    --unit UNIT
        Unit of the input coordinates: mm, cm, m or in. Default: mm. Everything after
        loading is in mm.

    --scale FACTOR
        Uniform scale applied after the unit conversion. Positive number. Default: 1.

    --no-repair
        Treat self-intersections as errors instead of repairing small ones.

    -q, --quiet
        Print no warnings or progress on stderr (errors are still printed).

    -h, --help
        Print this text and exit.

    --version
        Print the version and exit.

OUTPUT
    Results go to stdout; diagnostics ("error: ...", "warning: ...") go to stderr.

EXIT STATUS
    0   success
    1   usage error: unknown option, bad option value, missing input
    2   bad input: unreadable file or a mesh that is not a valid solid
    3   no solution found, or a geometry step failed
    4   cannot write the output
    5   internal error (a bug; please report it)

EXAMPLES
    interlock --check model.stl
    interlock --check --json --unit in part.obj
)";
}

}  // namespace interlock::cli
