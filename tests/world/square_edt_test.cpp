#include "world/square_edt.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace bowc {
namespace {

// k(i) + k(j) with k(t) = max(|t| - 1/2, 0)^2, minimised over all sources by brute force.
std::vector<double> brute(const std::vector<std::uint8_t>& src, int nx, int ny) {
  auto k = [](int t) { const double a = std::max(std::abs(t) - 0.5, 0.0); return a * a; };
  std::vector<double> out(src.size(), kEdtInfinity);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          if (src[j * nx + i]) out[y * nx + x] = std::min(out[y * nx + x], k(x - i) + k(y - j));
  return out;
}

TEST(SdfSquareEdt, MatchesBruteForceExactly) {
  std::mt19937 rng(3);
  const int shapes[][2] = {{1, 1}, {1, 17}, {23, 1}, {8, 8}, {31, 19}, {40, 41}};
  for (const auto& s : shapes)
    for (double density : {0.0, 0.01, 0.1, 0.5, 0.95}) {
      const int nx = s[0], ny = s[1];
      std::vector<std::uint8_t> src(nx * ny);
      std::bernoulli_distribution b(density);
      for (auto& v : src) v = b(rng);
      const auto got = square_edt(src, nx, ny);
      const auto want = brute(src, nx, ny);
      for (std::size_t i = 0; i < src.size(); ++i)
        ASSERT_EQ(got[i], want[i]) << nx << "x" << ny << " density " << density << " cell " << i;
    }
}

TEST(SdfSquareEdt, NeighbourIsHalfACellAway) {
  std::vector<std::uint8_t> src(5 * 5, 0);
  src[2 * 5 + 2] = 1;
  const auto d = square_edt(src, 5, 5);
  EXPECT_EQ(d[2 * 5 + 2], 0.0);
  EXPECT_EQ(d[2 * 5 + 3], 0.25);        // side neighbour: 0.5 cells
  EXPECT_EQ(d[3 * 5 + 3], 0.5);         // diagonal: (0.5, 0.5)
  EXPECT_EQ(d[2 * 5 + 4], 2.25);        // two cells right: 1.5 cells
  EXPECT_EQ(d[0 * 5 + 0], 2.25 + 2.25);
}

}  // namespace
}  // namespace bowc
