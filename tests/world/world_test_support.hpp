#pragma once
// Test-side geometry written independently of planner/world: brute-force signed distances
// in the style of verify_traj.py (centre +- res/2 boxes, Moller-Trumbore parity, plane
// projection for triangles), plus writers for the files the loaders read (PGM, PNG with a
// stored-deflate encoder of our own, STL, OBJ, JSON).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"
#include "util/types.hpp"
#include "world/occupancy_grid.hpp"

namespace bowc::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- occupancy ---------------------------------------------------------------------------
// Exact signed distance to the grid's occupied squares, scanning every cell within `window`
// cells of p's cell (the caller makes the window large enough to contain the answer).
// Returns NaN when the window holds no square of the sought kind.
inline double brute_occupancy_sd(const OccupancyGrid& g, const Vec3& p, int window) {
  const double res = g.resolution;
  const long long ci = static_cast<long long>(std::floor((p.x() - g.origin.x()) / res));
  const long long cj = static_cast<long long>(std::floor((p.y() - g.origin.y()) / res));
  const bool inside = g.occupied(ci, cj);
  double best = kInf;
  for (long long j = cj - window; j <= cj + window; ++j)
    for (long long i = ci - window; i <= ci + window; ++i) {
      if (g.occupied(i, j) == inside) continue;
      const double cx = g.origin.x() + (i + 0.5) * res, cy = g.origin.y() + (j + 0.5) * res;
      const double dx = std::max(std::abs(p.x() - cx) - res / 2, 0.0);
      const double dy = std::max(std::abs(p.y() - cy) - res / 2, 0.0);
      best = std::min(best, std::hypot(dx, dy));
    }
  if (best == kInf) return std::numeric_limits<double>::quiet_NaN();
  return inside ? -best : best;
}

// ---- analytic primitives -------------------------------------------------------------------
inline double box_sd(const Vec3& p, const Vec3& lo, const Vec3& hi, int dim) {
  bool in = true;
  double out2 = 0, depth = kInf;
  for (int a = 0; a < dim; ++a) {
    if (p[a] < lo[a]) { in = false; out2 += (lo[a] - p[a]) * (lo[a] - p[a]); }
    else if (p[a] > hi[a]) { in = false; out2 += (p[a] - hi[a]) * (p[a] - hi[a]); }
    depth = std::min(depth, std::min(p[a] - lo[a], hi[a] - p[a]));
  }
  return in ? -depth : std::sqrt(out2);
}

// The complement of the open box: positive inside the box.
inline double walls_sd(const Vec3& p, const Vec3& lo, const Vec3& hi, int dim) {
  return -box_sd(p, lo, hi, dim);
}

inline double ball_sd(const Vec3& p, const Vec3& c, double r, int dim) {
  double s = 0;
  for (int a = 0; a < dim; ++a) s += (p[a] - c[a]) * (p[a] - c[a]);
  return std::sqrt(s) - r;
}

// Even-odd by counting crossings of a ray towards +x.
inline double polygon_sd(const Vec3& p, const std::vector<std::array<double, 2>>& pts) {
  double best = kInf;
  int crossings = 0;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % n];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    double t = ((p.x() - a[0]) * ex + (p.y() - a[1]) * ey) / (ex * ex + ey * ey);
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p.x() - (a[0] + t * ex), p.y() - (a[1] + t * ey)));
    const bool up = a[1] <= p.y() && b[1] > p.y(), down = b[1] <= p.y() && a[1] > p.y();
    if (up || down) {
      const double x_at = a[0] + (p.y() - a[1]) / ey * ex;
      if (x_at > p.x()) ++crossings;
    }
  }
  return crossings % 2 ? -best : best;
}

// ---- meshes ------------------------------------------------------------------------------
using Tri = std::array<Vec3, 3>;

inline double brute_mesh_sd(const Vec3& p, const std::vector<Tri>& tris) {
  double best = kInf;
  int hits = 0;
  const Vec3 dir(0.5773502691, 0.5773502692, 0.5773502693);
  for (const Tri& t : tris) {
    const Vec3 a = t[0], b = t[1], c = t[2];
    const Vec3 n = (b - a).cross(c - a);
    const double nn = n.squaredNorm();
    // the foot of the perpendicular, when it falls inside the triangle
    const double h = (p - a).dot(n) / nn;
    const Vec3 q = p - h * n;
    const bool in = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                    (a - c).cross(q - c).dot(n) >= 0;
    if (in) best = std::min(best, std::abs(h) * std::sqrt(nn));
    for (int e = 0; e < 3; ++e) {
      const Vec3 u = t[e], v = t[(e + 1) % 3], ev = v - u;
      const double s = std::clamp((p - u).dot(ev) / ev.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - (u + s * ev)).norm());
    }
    const Vec3 ab = b - a, ac = c - a, hv = dir.cross(ac);
    const double det = ab.dot(hv);
    if (std::abs(det) > 1e-14) {
      const Vec3 s = p - a, qv = s.cross(ab);
      const double uu = s.dot(hv) / det, vv = dir.dot(qv) / det, tt = ac.dot(qv) / det;
      if (uu >= 0 && vv >= 0 && uu + vv <= 1 && tt > 0) ++hits;
    }
  }
  return hits % 2 ? -best : best;
}

// A cube [lo, hi]^3 as 12 outward-facing triangles.
inline std::vector<Tri> cube_triangles(const Vec3& lo, const Vec3& hi) {
  auto v = [&](int i) { return Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()); };
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  std::vector<Tri> t;
  for (const auto& q : f) t.push_back({v(q[0]), v(q[1]), v(q[2])});
  return t;
}

// ---- files -------------------------------------------------------------------------------
inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

inline void write_bytes(const std::filesystem::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

inline void write_binary_stl(const std::filesystem::path& p, const std::vector<Tri>& tris) {
  std::vector<std::uint8_t> b(80, 0);
  const char* head = "solid binary header that must not fool the reader";
  std::copy(head, head + std::strlen(head), b.begin());
  auto put32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i))); };
  auto putf = [&](double d) { float f = static_cast<float>(d); std::uint32_t u; std::memcpy(&u, &f, 4); put32(u); };
  put32(static_cast<std::uint32_t>(tris.size()));
  for (const Tri& t : tris) {
    for (int i = 0; i < 3; ++i) putf(0.0);
    for (const Vec3& v : t) for (int a = 0; a < 3; ++a) putf(v[a]);
    b.push_back(0);
    b.push_back(0);
  }
  write_bytes(p, b);
}

inline void write_ascii_stl(const std::filesystem::path& p, const std::vector<Tri>& tris) {
  std::ofstream o(p);
  o.precision(17);
  o << "solid test\n";
  for (const Tri& t : tris) {
    o << "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3& v : t) o << "      vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid test\n";
}

inline void write_json(const std::filesystem::path& p, const nlohmann::json& j) { write_text(p, j.dump(2)); }

// A P5 PGM; rows top first.
inline void write_pgm(const std::filesystem::path& p, int w, int h, const std::vector<std::uint8_t>& px) {
  std::string s = "P5\n# written by a test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(px.begin(), px.end());
  write_text(p, s);
}

// PNG with an uncompressed (stored) zlib stream: a decoder test independent of libpng's
// encoder. `rows` are the raw scanlines without filter bytes.
inline std::uint32_t crc32(const std::uint8_t* d, std::size_t n, std::uint32_t c = 0xffffffffu) {
  for (std::size_t i = 0; i < n; ++i) {
    c ^= d[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c;
}

inline std::vector<std::uint8_t> png_bytes(int w, int h, int bit_depth, int color_type,
                                           const std::vector<std::vector<std::uint8_t>>& rows,
                                           const std::vector<std::uint8_t>& plte = {},
                                           const std::vector<std::uint8_t>& trns = {}) {
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  auto be32 = [](std::vector<std::uint8_t>& v, std::uint32_t x) {
    for (int i = 3; i >= 0; --i) v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
  };
  auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
    be32(out, static_cast<std::uint32_t>(data.size()));
    std::vector<std::uint8_t> td(type, type + 4);
    td.insert(td.end(), data.begin(), data.end());
    out.insert(out.end(), td.begin(), td.end());
    be32(out, crc32(td.data(), td.size()) ^ 0xffffffffu);
  };
  std::vector<std::uint8_t> ihdr;
  be32(ihdr, static_cast<std::uint32_t>(w));
  be32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {static_cast<std::uint8_t>(bit_depth), static_cast<std::uint8_t>(color_type), 0, 0, 0});
  chunk("IHDR", ihdr);
  if (!plte.empty()) chunk("PLTE", plte);
  if (!trns.empty()) chunk("tRNS", trns);
  std::vector<std::uint8_t> raw;
  for (const auto& r : rows) {
    raw.push_back(0);
    raw.insert(raw.end(), r.begin(), r.end());
  }
  std::vector<std::uint8_t> z = {0x78, 0x01};
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    z.push_back(pos + n == raw.size() ? 1 : 0);
    z.push_back(static_cast<std::uint8_t>(n));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n));
    z.push_back(static_cast<std::uint8_t>(~n >> 8));
    z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos), raw.begin() + static_cast<std::ptrdiff_t>(pos + n));
    pos += n;
  } while (pos < raw.size());
  std::uint32_t s1 = 1, s2 = 0;
  for (std::uint8_t c : raw) {
    s1 = (s1 + c) % 65521;
    s2 = (s2 + s1) % 65521;
  }
  be32(z, (s2 << 16) | s1);
  chunk("IDAT", z);
  chunk("IEND", {});
  return out;
}

// An 8-bit grey PNG from top-first pixels.
inline void write_grey_png(const std::filesystem::path& p, int w, int h, const std::vector<std::uint8_t>& px) {
  std::vector<std::vector<std::uint8_t>> rows;
  for (int r = 0; r < h; ++r) rows.emplace_back(px.begin() + r * w, px.begin() + (r + 1) * w);
  write_bytes(p, png_bytes(w, h, 8, 0, rows));
}

inline void write_ros_yaml(const std::filesystem::path& p, const std::string& image, double res,
                           double ox, double oy, const std::string& extra = "") {
  std::ostringstream o;
  o.precision(17);
  o << "image: " << image << "\nresolution: " << res << "\norigin: [" << ox << ", " << oy
    << ", 0.0]\n" << extra;
  write_text(p, o.str());
}

}  // namespace bowc::test
