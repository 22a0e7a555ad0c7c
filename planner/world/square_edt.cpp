#include "world/square_edt.hpp"

#include <algorithm>
#include <cmath>

namespace bowc {
namespace {

// Scratch space for one line, reused across the lines of a pass.
struct Envelope {
  std::vector<int> v;      // sources of the parabolas on the envelope
  std::vector<double> z;   // breakpoints between them
  std::vector<double> at;  // env at the half-integers -1/2, 1/2, ..., n - 1/2
  explicit Envelope(int n) : v(n), z(n + 1), at(n + 1) {}
};

// One 1-D pass of the square-kernel transform over n values read/written with a stride.
void pass(const double* f, double* out, int n, std::ptrdiff_t stride, Envelope& e) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = f[q * stride];
    if (fq == kEdtInfinity) continue;  // no parabola: keeps the arithmetic finite and exact
    if (k < 0) {
      k = 0;
      e.v[0] = q;
      e.z[0] = -kEdtInfinity;
      e.z[1] = kEdtInfinity;
      continue;
    }
    double s;
    for (;;) {
      const int p = e.v[k];
      s = ((fq + double(q) * q) - (f[p * stride] + double(p) * p)) / (2.0 * (q - p));
      if (s <= e.z[k]) {
        --k;  // z[0] = -inf, so k never drops below 0 here
        continue;
      }
      break;
    }
    ++k;
    e.v[k] = q;
    e.z[k] = s;
    e.z[k + 1] = kEdtInfinity;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[q * stride] = kEdtInfinity;
    return;
  }
  int j = 0;
  for (int m = 0; m <= n; ++m) {
    const double x = m - 0.5;
    while (e.z[j + 1] < x) ++j;
    const double d = x - e.v[j];
    e.at[m] = d * d + f[e.v[j] * stride];
  }
  for (int q = 0; q < n; ++q) {
    out[q * stride] = std::min(f[q * stride], std::min(e.at[q], e.at[q + 1]));
  }
}

}  // namespace

std::vector<double> square_edt(const std::vector<std::uint8_t>& source, int nx, int ny) {
  std::vector<double> g(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) g[i] = source[i] ? 0.0 : kEdtInfinity;
  std::vector<double> h(source.size());
  Envelope ex(nx), ey(ny);
  for (int j = 0; j < ny; ++j) {
    const std::size_t row = static_cast<std::size_t>(j) * nx;
    pass(g.data() + row, h.data() + row, nx, 1, ex);
  }
  // Columns are strided; copying each into a contiguous buffer keeps the pass cache-friendly.
  std::vector<double> col(ny), colout(ny);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) col[j] = h[static_cast<std::size_t>(j) * nx + i];
    pass(col.data(), colout.data(), ny, 1, ey);
    for (int j = 0; j < ny; ++j) g[static_cast<std::size_t>(j) * nx + i] = colout[j];
  }
  return g;
}

}  // namespace bowc
