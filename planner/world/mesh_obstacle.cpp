#include "world/mesh_obstacle.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bowc {

double point_triangle_distance_sq(const Vec3& p, const Triangle& t) {
  const Vec3 &a = t[0], &b = t[1], &c = t[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  auto seg2 = [&](const Vec3& u, const Vec3& v) {
    const Vec3 e = v - u;
    const double l2 = e.squaredNorm();
    const double s = l2 > 0.0 ? std::clamp((p - u).dot(e) / l2, 0.0, 1.0) : 0.0;
    return (p - (u + s * e)).squaredNorm();
  };
  const double area2 = ab.cross(ac).squaredNorm();
  if (!(area2 > 1e-24 * ab.squaredNorm() * ac.squaredNorm()))
    return std::min({seg2(a, b), seg2(b, c), seg2(c, a)});  // degenerate: a segment or a point
  // Ericson, Real-Time Collision Detection 5.1.5: find the Voronoi region of p.
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return seg2(a, b);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return seg2(a, c);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return seg2(b, c);
  // Inside the face: the distance to the plane, computed directly (more accurate than
  // rebuilding the closest point from barycentrics).
  const Vec3 n = ab.cross(ac);
  const double h = ap.dot(n);
  return h * h / area2;
}

namespace {

void embree_error(void* user, RTCError, const char* msg) {
  *static_cast<std::string*>(user) = msg ? msg : "unknown Embree error";
}

struct ClosestQuery {
  const std::vector<Triangle>* tris;
  Vec3 p;
  double best2;
  double slack;
};

bool closest_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<ClosestQuery*>(args->userPtr);
  const double d2 = point_triangle_distance_sq(q->p, (*q->tris)[args->primID]);
  if (d2 >= q->best2) return false;
  q->best2 = d2;
  // Embree culls with float boxes around a float query point; keeping the sphere a little
  // larger than the true best makes that culling conservative.
  const float r = static_cast<float>(std::sqrt(d2) + q->slack);
  if (r < args->query->radius) {
    args->query->radius = r;
    return true;
  }
  return false;
}

// Embree passes our context back to the filter; the RTCIntersectContext must come first.
struct ParityContext {
  RTCIntersectContext ctx;
  const std::vector<Triangle>* tris;
  Vec3 p;
  Vec3 dir;
  int crossings;
};

// Generic directions: no two components alike, far from the axes, diagonals and each other.
const Vec3 kRayDirections[3] = {Vec3(0.3202, 0.5604, 0.7636).normalized(),
                                Vec3(-0.6549, 0.7071, -0.2666).normalized(),
                                Vec3(0.5934, -0.1523, -0.7903).normalized()};

// Every hit is counted and rejected, so traversal goes on and meets every crossing once.
// Embree's watertight float test picks the triangles; whether a crossing lies ahead of p is
// decided in double from the original point (the float ray starts a little behind it).
void parity_filter(const RTCFilterFunctionNArguments* args) {
  auto* pc = reinterpret_cast<ParityContext*>(args->context);
  const Vec3& dir = pc->dir;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const Triangle& t = (*pc->tris)[RTCHitN_primID(args->hit, args->N, i)];
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    const double den = n.dot(dir);
    if (den != 0.0 && n.dot(t[0] - pc->p) / den > 0.0) ++pc->crossings;
    args->valid[i] = 0;
  }
}

// Moller-Trumbore against every triangle, for Embree builds without filter support or with
// back-face culling.
bool brute_force_odd(const std::vector<Triangle>& tris, const Vec3& p, const Vec3& dir) {
  int hits = 0;
  for (const Triangle& t : tris) {
    const Vec3 ab = t[1] - t[0], ac = t[2] - t[0];
    const Vec3 h = dir.cross(ac);
    const double det = ab.dot(h);
    if (std::abs(det) <= 1e-14) continue;
    const double inv = 1.0 / det;
    const Vec3 s = p - t[0];
    const double u = s.dot(h) * inv;
    const Vec3 q = s.cross(ab);
    const double v = dir.dot(q) * inv;
    const double tt = ac.dot(q) * inv;
    if (u >= 0 && v >= 0 && u + v <= 1 && tt > 0) ++hits;
  }
  return hits % 2 == 1;
}

}  // namespace

struct MeshObstacle::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  bool parity_by_filter = true;
  std::string error;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

MeshObstacle::MeshObstacle(std::vector<Triangle> triangles)
    : tris_(std::move(triangles)), rt_(std::make_unique<Embree>()) {
  if (tris_.empty()) throw std::invalid_argument("MeshObstacle: no triangles");
  box_.min = Vec3::Constant(std::numeric_limits<double>::infinity());
  box_.max = -box_.min;
  double scale = 0.0;
  for (const Triangle& t : tris_)
    for (const Vec3& v : t) {
      box_.min = box_.min.cwiseMin(v);
      box_.max = box_.max.cwiseMax(v);
      scale = std::max(scale, v.cwiseAbs().maxCoeff());
    }
  // Float carries 24 bits: 1e-6 relative is ~16 float ulps of the largest coordinate.
  slack_ = 1e-6 * (1.0 + scale);

  rt_->device = rtcNewDevice(nullptr);
  if (!rt_->device) throw std::runtime_error("Embree: cannot create a device");
  rtcSetDeviceErrorFunction(rt_->device, embree_error, &rt_->error);
  rt_->parity_by_filter =
      rtcGetDeviceProperty(rt_->device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) != 0 &&
      rtcGetDeviceProperty(rt_->device, RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED) == 0;
  rt_->scene = rtcNewScene(rt_->device);
  rtcSetSceneFlags(rt_->scene, RTC_SCENE_FLAG_ROBUST);
  // Not HIGH: its spatial splits may report one triangle twice to a filter, which would
  // spoil the parity count.
  rtcSetSceneBuildQuality(rt_->scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geom = rtcNewGeometry(rt_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const std::size_t n = tris_.size();
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), 3 * n));
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), n));
  if (!v || !idx) {
    rtcReleaseGeometry(geom);
    throw std::runtime_error("Embree: cannot allocate mesh buffers: " + rt_->error);
  }
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a) v[9 * t + 3 * k + a] = static_cast<float>(tris_[t][k][a]);
      idx[3 * t + k] = static_cast<unsigned>(3 * t + k);
    }
  if (rt_->parity_by_filter) rtcSetGeometryIntersectFilterFunction(geom, parity_filter);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(rt_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(rt_->scene);
  if (rtcGetDeviceError(rt_->device) != RTC_ERROR_NONE || !rt_->error.empty())
    throw std::runtime_error("Embree: cannot build the mesh BVH: " + rt_->error);
}

MeshObstacle::~MeshObstacle() = default;

double MeshObstacle::unsigned_distance(const Vec3& p) const {
  ClosestQuery q{&tris_, p, std::numeric_limits<double>::infinity(), slack_};
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(rt_->scene, &query, &ctx, closest_callback, &q);
  return std::sqrt(q.best2);
}

bool MeshObstacle::inside(const Vec3& p) const {
  if ((p.array() < box_.min.array()).any() || (p.array() > box_.max.array()).any()) return false;
  int votes = 0;
  for (const Vec3& dir : kRayDirections) {
    votes += rt_->parity_by_filter ? odd_crossings(p, dir) : brute_force_odd(tris_, p, dir);
    if (votes == 2) return true;
  }
  return false;
}

bool MeshObstacle::odd_crossings(const Vec3& p, const Vec3& dir) const {
  const Vec3 org = p - dir * (64.0 * slack_);  // behind p, so float rounding drops no crossing
  ParityContext pc;
  rtcInitIntersectContext(&pc.ctx);
  pc.tris = &tris_;
  pc.p = p;
  pc.dir = dir;
  pc.crossings = 0;
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(org.x());
  rh.ray.org_y = static_cast<float>(org.y());
  rh.ray.org_z = static_cast<float>(org.z());
  rh.ray.dir_x = static_cast<float>(dir.x());
  rh.ray.dir_y = static_cast<float>(dir.y());
  rh.ray.dir_z = static_cast<float>(dir.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(rt_->scene, &pc.ctx, &rh);
  return pc.crossings % 2 == 1;
}

double MeshObstacle::signed_distance(const Vec3& p) const {
  const double d = unsigned_distance(p);
  return inside(p) ? -d : d;
}

}  // namespace bowc
