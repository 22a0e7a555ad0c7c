#include "world/grey_image.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <fstream>
#include <iterator>

#include "util/input_error.hpp"

namespace bowc {
namespace {

std::uint8_t luma(unsigned r, unsigned g, unsigned b) {
  return static_cast<std::uint8_t>((r * 19595u + g * 38470u + b * 7471u + 0x8000u) >> 16);
}

// ---- PNG -------------------------------------------------------------------------------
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

GreyImage decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name,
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

// ---- PGM -------------------------------------------------------------------------------
class PgmReader {
 public:
  PgmReader(const std::vector<std::uint8_t>& b, std::string name, std::string field)
      : b_(b), name_(std::move(name)), field_(std::move(field)) {}

  GreyImage read(std::size_t max_pixels) {
    const bool ascii = b_[1] == '2';
    pos_ = 2;
    const long w = header_number("width");
    const long h = header_number("height");
    const long maxval = header_number("maxval");
    if (w < 1 || h < 1) fail("has a non-positive size " + std::to_string(w) + "x" + std::to_string(h));
    if (maxval < 1 || maxval > 65535) fail("has maxval " + std::to_string(maxval) + ": expected 1..65535");
    if (static_cast<double>(w) * h > static_cast<double>(max_pixels))
      throw InputError(field_, "map image '" + name_ + "' is " + std::to_string(w) + "x" +
                                   std::to_string(h) + " pixels, more than the limit of " +
                                   std::to_string(max_pixels) + "; use a smaller image");
    GreyImage img;
    img.width = static_cast<int>(w);
    img.height = static_cast<int>(h);
    img.pixels.resize(static_cast<std::size_t>(w) * h);
    if (!ascii) ++pos_;  // exactly one whitespace byte separates the header from binary data
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
      long v;
      if (ascii) {
        v = header_number("pixel value");
      } else if (maxval < 256) {
        need(1);
        v = b_[pos_++];
      } else {
        need(2);
        v = (long(b_[pos_]) << 8) | b_[pos_ + 1];
        pos_ += 2;
      }
      if (v > maxval)
        fail("has pixel value " + std::to_string(v) + " above its maxval " + std::to_string(maxval));
      img.pixels[i] = grey(v, maxval);
    }
    return img;
  }

 private:
  // PIL: round(v / maxval * 255) (ties to even); above 255 levels it decodes to 0..65535 and
  // convert("L") then clips at 255.
  static std::uint8_t grey(long v, long maxval) {
    if (maxval == 255) return static_cast<std::uint8_t>(v);
    if (maxval < 256) return static_cast<std::uint8_t>(std::nearbyint(double(v) / double(maxval) * 255.0));
    const double wide = std::nearbyint(double(v) / double(maxval) * 65535.0);
    return static_cast<std::uint8_t>(std::min(wide, 255.0));
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(field_, "map image '" + name_ + "' (PGM) " + what);
  }
  void need(std::size_t n) const {
    if (pos_ + n > b_.size()) fail("ends early: fewer pixels than its header promises");
  }
  long header_number(const char* what) {
    for (;;) {
      while (pos_ < b_.size() && std::isspace(b_[pos_])) ++pos_;
      if (pos_ < b_.size() && b_[pos_] == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n' && b_[pos_] != '\r') ++pos_;
        continue;
      }
      break;
    }
    if (pos_ >= b_.size()) fail(std::string("ends before its ") + what);
    if (!std::isdigit(b_[pos_])) fail(std::string("has a malformed ") + what);
    long v = 0;
    while (pos_ < b_.size() && std::isdigit(b_[pos_])) {
      v = v * 10 + (b_[pos_++] - '0');
      if (v > 100000000) fail(std::string("has an absurd ") + what);
    }
    return v;
  }

  const std::vector<std::uint8_t>& b_;
  std::string name_, field_;
  std::size_t pos_ = 0;
};

}  // namespace

GreyImage decode_grey_image(const std::vector<std::uint8_t>& bytes, const std::string& name,
                            const std::string& field, std::size_t max_pixels) {
  static const std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::equal(kPngSignature, kPngSignature + 8, bytes.begin()))
    return decode_png(bytes, name, field, max_pixels);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5'))
    return PgmReader(bytes, name, field).read(max_pixels);
  throw InputError(field, "map image '" + name + "' is neither a PNG nor a PGM (P2/P5) file");
}

GreyImage read_grey_image(const std::filesystem::path& path, const std::string& field,
                          std::size_t max_pixels) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(field, "map image '" + path.filename().string() + "' cannot be read (" +
                                path.string() + ")");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_grey_image(bytes, path.filename().string(), field, max_pixels);
}

}  // namespace bowc
