// PGM (P2 ascii, P5 binary) to 8-bit grey as PIL reads it (see grey_image.hpp).
#include <cctype>
#include <cmath>

#include "util/input_error.hpp"
#include "world/grey_image_decoders.hpp"

namespace bowc::detail {
namespace {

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

GreyImage decode_pgm_grey(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& field, std::size_t max_pixels) {
  return PgmReader(bytes, name, field).read(max_pixels);
}

}  // namespace bowc::detail
