#pragma once
// Exact squared distance from every cell centre of a 2-D grid to the nearest *source cell
// taken as a closed square* (not to its centre), by a separable Felzenszwalb-Huttenlocher
// transform. Occupancy maps need the distance to squares because FORMATS.md defines the
// obstacle as the union of occupied cells as closed squares.
//
// Why it stays exact and separable: the squared distance from a cell centre to a square
// offset by (i, j) cells is k(i) + k(j) (in cell units) with k(t) = max(|t| - 1/2, 0)^2.
// Per 1-D pass, out(q) = min(f(q), env(q - 1/2), env(q + 1/2)) where env(x) =
// min_p (x - p)^2 + f(p) is the ordinary lower envelope of parabolas evaluated at a real x:
// every source p's true kernel value k(q - p) + f(p) is one of the three terms and the other
// two only overestimate it, so the minimum is exact. All values are quarter-integers, which
// doubles hold exactly, and the envelope's breakpoints are never within rounding of the
// half-integer evaluation points, so the result is exact, not approximately so.
#include <cstdint>
#include <limits>
#include <vector>

namespace bowc {

inline constexpr double kEdtInfinity = std::numeric_limits<double>::infinity();

// source[j * nx + i] != 0 marks a source cell. Returns, per cell, the squared distance in
// cell units (multiply the square root by the resolution); kEdtInfinity when there is no
// source at all.
std::vector<double> square_edt(const std::vector<std::uint8_t>& source, int nx, int ny);

}  // namespace bowc
