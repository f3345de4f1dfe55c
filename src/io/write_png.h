// write_png.h — an RGB image as PNG bytes (libpng; fixed compression, so equal pixels give
// equal bytes).
#pragma once

#include <string>

#include "interlock/render_preview.h"
#include "interlock/result.h"

namespace interlock::io {

Result<std::string> png_bytes(const Image& image);

}  // namespace interlock::io
