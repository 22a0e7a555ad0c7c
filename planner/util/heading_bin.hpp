#pragma once
// Which of `bins` equal sectors of the circle a heading falls in, 0 at heading 0 and counting
// anticlockwise; headings are not wrapped inside the integration (MODELS.md), so any real
// angle is accepted. The lattice's state bins and the tree's per-heading cell room share it.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bowc {

inline int heading_bin(double heading, int bins) {
  double a = std::fmod(heading, 2.0 * std::numbers::pi);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  return std::min(bins - 1, static_cast<int>(a * (bins / (2.0 * std::numbers::pi))));
}

}  // namespace bowc
