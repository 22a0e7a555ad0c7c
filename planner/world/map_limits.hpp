#pragma once
// Sizes the map loaders refuse or aim for. A grid costs 4 bytes a cell; the hard cap keeps
// one map below ~200 MB, the automatic targets keep vector maps quick to build.
#include <cstddef>

namespace bowc {

inline constexpr std::size_t kMaxGridCells = 50'000'000;
inline constexpr std::size_t kAutoGridCells2d = 4'000'000;
inline constexpr std::size_t kAutoGridCells3d = 8'000'000;

}  // namespace bowc
