#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "world/conservative_advance.hpp"

namespace bowc {

World::World(int dimension, Aabb bounds, std::vector<std::unique_ptr<ExactGeometry>> sources,
             std::unique_ptr<SdfGrid> sdf, std::string name)
    : dimension_(dimension),
      bounds_(bounds),
      sources_(std::move(sources)),
      sdf_(std::move(sdf)),
      name_(std::move(name)) {
  if (dimension_ != 2 && dimension_ != 3) throw std::logic_error("World: dimension must be 2 or 3");
  if (!sdf_ || sdf_->dimension() != dimension_)
    throw std::logic_error("World: the SDF grid is missing or of the wrong dimension");
  source_boxes_.reserve(sources_.size());
  for (const auto& s : sources_) source_boxes_.push_back(s->bounds());
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

std::string World::summary() const {
  std::ostringstream os;
  os << (name_.empty() ? "unnamed map" : name_) << ": " << dimension_ << "-D, ";
  for (int a = 0; a < dimension_; ++a)
    os << (a ? " x " : "") << "[" << bounds_.min[a] << ", " << bounds_.max[a] << "]";
  os << " m, SDF " << sdf_->nx() << "x" << sdf_->ny();
  if (dimension_ == 3) os << "x" << sdf_->nz();
  os << " cells at " << sdf_->resolution() << " m, " << sources_.size() << " obstacle source"
     << (sources_.size() == 1 ? "" : "s");
  return os.str();
}

namespace {
// The squared distance from p to an axis-aligned box over its first `dims` axes (0 inside).
double squared_gap(const Aabb& box, const Vec3& p, int dims) {
  double gap2 = 0.0;
  for (int a = 0; a < dims; ++a) {
    const double g = std::max({box.min[a] - p[a], 0.0, p[a] - box.max[a]});
    gap2 += g * g;
  }
  return gap2;
}
}  // namespace

double World::clearance_exact(const Vec3& p) const {
  for (int a = 0; a < dimension_; ++a)
    if (std::isnan(p[a])) return std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < sources_.size(); ++s) {
    // A source's distance is at least the distance to its box; inside the box it can be
    // anything, so only an outside gap may prune.
    const double gap2 = squared_gap(source_boxes_[s], p, dimension_);
    if (gap2 > 0.0 && (best <= 0.0 || gap2 >= best * best)) continue;
    best = std::min(best, sources_[s]->signed_distance(p));
  }
  return best;
}

double World::free_margin(const Vec3& p, double r) const {
  const SdfGrid::Probe pr = sdf_->probe(p);
  const double bound = static_cast<double>(pr.value) - pr.distance - r;
  if (bound >= kContactMargin) return bound;
  // Below the cap the cell holds sd(c) rounded down by less than the slack, so
  // sd(p) <= value + slack + |p - c|. When even that leaves no margin, the exact query
  // would refuse too: skip it (it is the slow part, and the common one in collision).
  const double value = pr.value;
  if (pr.value < sdf_->cap()) {
    const double slack = std::abs(value) * 0x1p-22 + 1e-8;
    if (value + slack + pr.distance - r < kContactMargin) return -1.0;
  }
  return clearance_exact(p) - r;
}

double World::box_clearance_exact(const PosedBox& posed) const {
  const OrientedBox& box = posed.box;
  double best = std::numeric_limits<double>::infinity();
  if (dimension_ != 2) return std::numeric_limits<double>::quiet_NaN();
  // Every point of the rectangle is within its half-diagonal of its centre, so a source whose
  // box is farther than that plus the best so far cannot be nearer (as in clearance_exact).
  const double reach = std::hypot(box.half_length, box.half_width);
  const Vec3 centre(box.centre[0], box.centre[1], 0.0);
  for (std::size_t s = 0; s < sources_.size(); ++s) {
    const double gap = std::sqrt(squared_gap(source_boxes_[s], centre, 2)) - reach;
    if (gap > 0.0 && gap >= best) continue;
    const double d = sources_[s]->box_signed_distance(posed);
    if (std::isnan(d)) return d;
    best = std::min(best, d);
  }
  return best;
}

bool World::point_free(const Vec3& p, double r) const {
  if (!(r >= 0.0) || !std::isfinite(r)) return false;
  for (int a = 0; a < dimension_; ++a)
    if (!std::isfinite(p[a])) return false;
  return free_margin(p, r) >= kContactMargin;
}

bool World::motion_free(const Vec3& a, const Vec3& b, double r) const {
  if (!(r >= 0.0) || !std::isfinite(r)) return false;
  for (int k = 0; k < dimension_; ++k)
    if (!std::isfinite(a[k]) || !std::isfinite(b[k])) return false;
  Vec3 d = b - a;
  if (dimension_ == 2) d.z() = 0.0;
  const double len = d.norm();
  // Conservative advancement: at p the ball of radius sd(p) is obstacle-free, so the disc of
  // radius r can move sd(p) - r along the segment before it could touch anything. Each step
  // uses a lower bound of sd(p), so no obstacle, however thin, is stepped over.
  return advance_from_both_ends(
      len, kContactMargin, [&](double t) { return free_margin(len > 0.0 ? Vec3(a + d * (t / len)) : a, r); },
      [](double margin) { return margin; });
}

}  // namespace bowc
