#include "world/sdf_grid.hpp"

#include <stdexcept>
#include <string>

namespace bowc {

SdfGrid::SdfGrid(int dimension, const Vec3& origin, double resolution, int nx, int ny, int nz,
                 float initial)
    : dimension_(dimension), origin_(origin), res_(resolution), inv_res_(1.0 / resolution) {
  // Callers validate user input; reaching here with a bad shape is a programming error.
  if (dimension != 2 && dimension != 3) throw std::logic_error("SdfGrid: dimension must be 2 or 3");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::logic_error("SdfGrid: resolution must be positive");
  if (nx < 1 || ny < 1 || nz < 1 || (dimension == 2 && nz != 1))
    throw std::logic_error("SdfGrid: bad cell counts " + std::to_string(nx) + "x" +
                           std::to_string(ny) + "x" + std::to_string(nz));
  if (dimension == 2) origin_.z() = 0.0;
  n_[0] = nx;
  n_[1] = ny;
  n_[2] = nz;
  for (int a = 0; a < 3; ++a) last_[a] = static_cast<double>(n_[a] - 1);
  data_.assign(static_cast<std::size_t>(nx) * ny * nz, initial);
}

}  // namespace bowc
