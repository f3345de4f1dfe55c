// write_png.cpp — libpng into memory.
#include "io/write_png.h"

#include <png.h>

namespace interlock::io {
namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}
void flush(png_structp) {}

}  // namespace

Result<std::string> png_bytes(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != size_t(image.width) * size_t(image.height) * 3)
    return make_error(ErrorCode::Internal, "PNG: the image has no pixels");
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return make_error(ErrorCode::Internal, "PNG: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return make_error(ErrorCode::Internal, "PNG: libpng could not write the image");
  }
  png_set_write_fn(png, &out, append, flush);
  // zlib's default level: 9 took 166 ms for the bunny's 960 x 720 preview (its filtered
  // rows, best of 5), 6 takes 17 ms for a file 4% larger (98 -> 102 KB).
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.rgb.data() + size_t(y) * size_t(image.width) * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace interlock::io
