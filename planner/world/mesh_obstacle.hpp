#pragma once
// A closed triangle mesh obstacle ("mesh" in a 3-D vector map).
//
// Why Embree: the signed distance needs, per query, the nearest of possibly many thousand
// triangles and the parity of a ray's crossings. Embree gives both over one BVH:
// rtcPointQuery walks the BVH with a shrinking sphere and calls back for the candidate
// triangles (we compute the point-triangle distance ourselves, in double), and rtcIntersect1
// with a filter that rejects every hit enumerates all crossings of the parity ray. Building
// the SDF makes millions of such queries, which brute force could not afford.
// Why not FCL: it could give the unsigned point-mesh distance (a zero-radius sphere against a
// BVHModel), but through its GJK-based narrow phase with tolerances, and with no inside/outside
// test; Embree's point query is the direct, exact-in-double tool, and it also casts the rays.
#include <memory>
#include <vector>

#include "world/mesh_io.hpp"
#include "world/world.hpp"

namespace bowc {

class MeshObstacle : public ExactGeometry {
 public:
  explicit MeshObstacle(std::vector<Triangle> triangles);
  ~MeshObstacle() override;
  MeshObstacle(const MeshObstacle&) = delete;
  MeshObstacle& operator=(const MeshObstacle&) = delete;

  // Distance to the nearest triangle; negative inside. Thread-safe.
  //
  // Inside is decided by the parity of a ray's crossings, as in the checker, but not along
  // the checker's direction: (0.5773502691, 0.5773502692, 0.5773502693) rounds to exactly
  // (1, 1, 1) in Embree's float rays, which then run exactly through the edges and corners
  // of any axis-aligned mesh seen from grid points and count one crossing twice. Instead
  // three unrelated generic directions vote: for a closed mesh every ray gives the same
  // parity, and a wrong vote needs two rays to be degenerate at once.
  double signed_distance(const Vec3& p) const override;
  Aabb bounds() const override { return box_; }

  double unsigned_distance(const Vec3& p) const;
  bool inside(const Vec3& p) const;
  const std::vector<Triangle>& triangles() const { return tris_; }

 private:
  bool odd_crossings(const Vec3& p, const Vec3& dir) const;

  struct Embree;
  std::vector<Triangle> tris_;
  Aabb box_;
  double slack_;  // covers Embree's float vertices and query point
  std::unique_ptr<Embree> rt_;
};

// Exact squared distance from p to the closed triangle (a, b, c), in double (Ericson's
// region test; degenerate triangles fall back to their edges).
double point_triangle_distance_sq(const Vec3& p, const Triangle& t);

}  // namespace bowc
