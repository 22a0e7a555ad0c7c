#include "render/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <png.h>

namespace bowc {

Image::Image(int width, int height, Rgb fill)
    : w_(width), h_(height), px_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

void Image::set(int x, int y, Rgb c) {
  if (x >= 0 && y >= 0 && x < w_ && y < h_) px_[static_cast<std::size_t>(y) * w_ + x] = c;
}

void Image::blend(int x, int y, Rgb c, double a) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  Rgb& p = px_[static_cast<std::size_t>(y) * w_ + x];
  auto mix = [a](std::uint8_t o, std::uint8_t n) {
    return static_cast<std::uint8_t>(std::lround(o * (1.0 - a) + n * a));
  };
  p = {mix(p.r, c.r), mix(p.g, c.g), mix(p.b, c.b)};
}

void Image::disc(double cx, double cy, double r, Rgb c, double alpha) {
  const int x0 = static_cast<int>(std::floor(cx - r)), x1 = static_cast<int>(std::ceil(cx + r));
  const int y0 = static_cast<int>(std::floor(cy - r)), y1 = static_cast<int>(std::ceil(cy + r));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r) blend(x, y, c, alpha);
}

void Image::convex_polygon(const std::vector<std::pair<double, double>>& pts, Rgb c, double alpha) {
  if (pts.size() < 3) return;
  double x0 = pts[0].first, x1 = x0, y0 = pts[0].second, y1 = y0;
  for (const auto& [x, y] : pts) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  // A pixel centre is inside when it lies on the same side of every edge.
  auto inside = [&](double px, double py) {
    int sign = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& [ax, ay] = pts[i];
      const auto& [bx, by] = pts[(i + 1) % pts.size()];
      const double cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
      const int s = cross > 0 ? 1 : (cross < 0 ? -1 : 0);
      if (s == 0) continue;
      if (sign == 0) sign = s;
      if (s != sign) return false;
    }
    return true;
  };
  const int ya = std::max(0, static_cast<int>(std::floor(y0))), yb = std::min(h_ - 1, static_cast<int>(std::ceil(y1)));
  const int xa = std::max(0, static_cast<int>(std::floor(x0))), xb = std::min(w_ - 1, static_cast<int>(std::ceil(x1)));
  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x)
      if (inside(x + 0.5, y + 0.5)) blend(x, y, c, alpha);
}

void Image::circle(double cx, double cy, double r, Rgb c, double width) {
  const int n = std::max(16, static_cast<int>(r * 6.3));
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    line(cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1), cy + r * std::sin(a1), c, width);
  }
}

void Image::line(double x0, double y0, double x1, double y1, Rgb c, double width) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(len * 2)));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    disc(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, std::max(0.5, width / 2), c);
  }
}

namespace {
void png_append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void png_no_flush(png_structp) {}
}  // namespace

std::vector<std::uint8_t> Image::encode_png() const {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed encoding an image");
  }
  png_set_write_fn(png, &out, &png_append, &png_no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w_), static_cast<png_uint_32>(h_), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < h_; ++y)
    png_write_row(png, reinterpret_cast<png_const_bytep>(&px_[static_cast<std::size_t>(y) * w_]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void Image::write_png(const std::filesystem::path& path) const {
  const std::vector<std::uint8_t> bytes = encode_png();
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    throw std::runtime_error("cannot write '" + path.string() + "'");
}

Rgb ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Piecewise-linear through blue, cyan, green, yellow, red.
  static const double stops[5][3] = {{40, 70, 200}, {30, 170, 210}, {60, 180, 75}, {240, 200, 40}, {215, 40, 40}};
  const double x = t * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  auto c = [&](int k) { return static_cast<std::uint8_t>(std::lround(stops[i][k] * (1 - f) + stops[i + 1][k] * f)); };
  return {c(0), c(1), c(2)};
}

}  // namespace bowc
