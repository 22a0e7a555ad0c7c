// PNG to 8-bit grey as PIL's convert("L") does it (see grey_image.hpp for the rules).
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>

#include "util/input_error.hpp"
#include "world/grey_image_decoders.hpp"

namespace bowc::detail {
namespace {

std::uint8_t luma(unsigned r, unsigned g, unsigned b) {
  return static_cast<std::uint8_t>((r * 19595u + g * 38470u + b * 7471u + 0x8000u) >> 16);
}

// libpng reports errors by longjmp. Everything the jump must not skip lives in the
// caller's frame (PngState), so no C++ object is abandoned half-built.
struct PngState {
  const std::vector<std::uint8_t>* bytes = nullptr;
  std::size_t pos = 0;
  std::string error;
  std::vector<std::uint8_t> raw;
  std::vector<png_bytep> rows;
  std::vector<png_color> palette;
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  bool too_large = false;
};

void png_read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (s->pos + n > s->bytes->size()) png_error(png, "the file ends early (truncated?)");
  std::memcpy(out, s->bytes->data() + s->pos, n);
  s->pos += n;
}

void png_on_error(png_structp png, png_const_charp msg) {
  static_cast<PngState*>(png_get_error_ptr(png))->error = msg;
  png_longjmp(png, 1);
}

void png_on_warning(png_structp, png_const_charp) {}

bool run_libpng(PngState& s, std::size_t max_pixels) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, png_on_error, png_on_warning);
  if (!png) {
    s.error = "out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &s, png_read_bytes);
  png_read_info(png, info);
  int interlace = 0;
  png_get_IHDR(png, info, &s.width, &s.height, &s.bit_depth, &s.color_type, &interlace, nullptr,
               nullptr);
  if (static_cast<double>(s.width) * s.height > static_cast<double>(max_pixels)) {
    s.too_large = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (s.color_type == PNG_COLOR_TYPE_PALETTE) {
    png_colorp pal = nullptr;
    int n = 0;
    if (png_get_PLTE(png, info, &pal, &n) & PNG_INFO_PLTE) s.palette.assign(pal, pal + n);
  }
  // Only unpack sub-byte samples (no scaling, no expansion): the conversion to grey is ours,
  // so that it follows PIL rather than libpng's gamma-aware transforms.
  if (s.bit_depth < 8) png_set_packing(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const std::size_t rowbytes = png_get_rowbytes(png, info);
  s.raw.resize(rowbytes * s.height);
  s.rows.resize(s.height);
  for (png_uint_32 r = 0; r < s.height; ++r) s.rows[r] = s.raw.data() + r * rowbytes;
  png_read_image(png, s.rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

GreyImage decode_png_grey(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& field, std::size_t max_pixels) {
  PngState s;
  s.bytes = &bytes;
  if (!run_libpng(s, max_pixels)) {
    if (s.too_large)
      throw InputError(field, "map image '" + name + "' is " + std::to_string(s.width) + "x" +
                                  std::to_string(s.height) + " pixels, more than the limit of " +
                                  std::to_string(max_pixels) + "; use a smaller image");
    throw InputError(field, "map image '" + name + "' is not a readable PNG: " + s.error);
  }
  GreyImage img;
  img.width = static_cast<int>(s.width);
  img.height = static_cast<int>(s.height);
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  const int wide = s.bit_depth == 16 ? 2 : 1;
  int channels = 1;
  switch (s.color_type) {
    case PNG_COLOR_TYPE_GRAY_ALPHA: channels = 2; break;
    case PNG_COLOR_TYPE_RGB: channels = 3; break;
    case PNG_COLOR_TYPE_RGB_ALPHA: channels = 4; break;
    default: channels = 1;
  }
  const unsigned sub_scale = s.bit_depth == 1 ? 255 : s.bit_depth == 2 ? 85 : s.bit_depth == 4 ? 17 : 1;
  for (int r = 0; r < img.height; ++r) {
    const std::uint8_t* in = s.rows[r];
    std::uint8_t* out = img.pixels.data() + static_cast<std::size_t>(r) * img.width;
    for (int c = 0; c < img.width; ++c, in += channels * wide) {
      // The high byte of a 16-bit sample, as PIL keeps for every mode but plain grey.
      auto sample = [&](int ch) -> unsigned { return in[ch * wide]; };
      switch (s.color_type) {
        case PNG_COLOR_TYPE_GRAY:
          if (s.bit_depth == 16)
            out[c] = static_cast<std::uint8_t>(std::min(255u, (unsigned(in[0]) << 8) | in[1]));
          else
            out[c] = static_cast<std::uint8_t>(in[0] * sub_scale);
          break;
        case PNG_COLOR_TYPE_GRAY_ALPHA: out[c] = static_cast<std::uint8_t>(sample(0)); break;
        case PNG_COLOR_TYPE_PALETTE: {
          const unsigned i = in[0];
          if (i < s.palette.size())
            out[c] = luma(s.palette[i].red, s.palette[i].green, s.palette[i].blue);
          else
            out[c] = 0;
          break;
        }
        default: out[c] = luma(sample(0), sample(1), sample(2));
      }
    }
  }
  return img;
}

}  // namespace bowc::detail
