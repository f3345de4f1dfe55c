// render_preview.h — preview.png: the parts drawn apart (each moved along its removal
// direction), each in its own colour, by a small z-buffer rasterizer: orthographic view
// from the front-right-above, flat Lambert shading, back faces culled (the parts are
// closed). A rasterizer of our own rather than OSMesa: it is ~100 lines, has no GL state
// to set up, runs headless everywhere and gives the same pixels on every machine.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/mesh.h"

namespace interlock {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  ///< row-major from the top, 3 bytes per pixel
};

struct PreviewPart {
  const TriMesh* mesh = nullptr;
  std::array<float, 3> rgb{};  ///< 0..1
  Vec3 offset;                 ///< added to every vertex (the exploded position)
};

/// A distinct colour for part k (1-based), 0..1 sRGB; repeats after 12.
std::array<float, 3> part_colour(int k);

/// The parts drawn into a width x height image on white, the whole scene fitted in.
Image render_preview(const std::vector<PreviewPart>& parts, int width = 960, int height = 720);

}  // namespace interlock
