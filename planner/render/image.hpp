#pragma once
// A small RGB raster with the few drawing primitives the map renderer needs, written as PNG
// with libpng (Debian's, the reference PNG codec; no image stack beyond it is warranted).
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

namespace bowc {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class Image {
 public:
  Image(int width, int height, Rgb fill = {255, 255, 255});
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, Rgb c);
  void blend(int x, int y, Rgb c, double alpha);
  Rgb get(int x, int y) const { return px_[static_cast<std::size_t>(y) * w_ + x]; }
  // Anti-aliasing is not worth its code here: these are diagnostic pictures.
  void line(double x0, double y0, double x1, double y1, Rgb c, double width = 1.0);
  void disc(double cx, double cy, double r, Rgb c, double alpha = 1.0);
  void circle(double cx, double cy, double r, Rgb c, double width = 1.0);
  // A convex polygon (pixel coordinates, either winding), filled; outline it with line().
  void convex_polygon(const std::vector<std::pair<double, double>>& pts, Rgb c, double alpha = 1.0);
  void write_png(const std::filesystem::path& path) const;  // throws std::runtime_error
  std::vector<std::uint8_t> encode_png() const;

 private:
  int w_, h_;
  std::vector<Rgb> px_;
};

// A perceptually ordered colour ramp (blue -> green -> yellow -> red) for t in [0, 1].
Rgb ramp(double t);

}  // namespace bowc
