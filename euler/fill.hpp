#pragma once
// Geometry of the initial fill of an Euler grid: the fraction of a cell (an axis-aligned box)
// that lies inside a region. Pure functions, no solver state.
// - box (axis-aligned) and half-space: exact (the half-space by clipping the cell's faces with
//   the plane and closing the polyhedron by the divergence theorem, to round-off);
// - sphere, cylinder (finite, any axis) and the inside of a closed surface mesh:
//   octree bisection of the cell to `depth` levels; a sub-box whose centre is farther from the
//   surface than its half-diagonal lies on one side (the distance is 1-Lipschitz), the
//   sub-boxes still cut at the finest level are clipped exactly by the tangent plane of the
//   surface at their centre. The error is that of the tangent planes: second order in the
//   finest width d = cell / 2^depth. Stated and tested (tests/unit/test_euler_fill.cpp): a
//   sphere or an infinite cylinder of radius R is within (d / R)^2 / 2 of its volume (at the
//   default depth 4 and R = 8 cells: 3e-5); a finite cylinder of length L adds the kinks of its
//   cap edges, within (d / R)^2 + 4 d^2 / (R L); a closed polyhedral surface is exact on its
//   flat faces and errs at its edges and corners like the cylinder's caps.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/types.hpp"

namespace plunge {

struct Box3 {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  double volume() const;
};

// Volume of box b inside the half-space n . x <= d (n need not be unit; n = 0 gives the whole
// box when 0 <= d, else nothing).
double clipped_volume(const Box3& b, const Vec3& n, double d);

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5) and the
// feature it lies on (the order of the features indexes ClosedSurface's pseudo-normals).
enum class TriangleFeature { kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeAC, kEdgeBC, kFace };
struct TrianglePoint {
  Vec3 point;
  TriangleFeature feature;
};
TrianglePoint closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// A closed surface mesh (faces outward, watertight: every edge in exactly two faces) as a
// region. The signed distance is the distance to the nearest triangle (quads split along their
// first diagonal), found by an Embree point query over a bounding-volume hierarchy of the
// triangles (O(log triangles) per query; the bounds are rounded outward to float, the distances
// computed in double), and its sign is that of (p - nearest) . n with n the angle-weighted
// pseudo-normal of the nearest feature (face, edge or vertex; Baerentzen & Aanaes 2005, IEEE
// TVCG 11:243), which is exact for a watertight surface. Data computed once; queries are
// thread-safe.
class ClosedSurface {
 public:
  // Throws std::invalid_argument naming an edge that is not shared by exactly two faces.
  ClosedSurface(const Vec3Array& x, const std::vector<Face>& faces);
  ~ClosedSurface();
  ClosedSurface(const ClosedSurface&) = delete;
  ClosedSurface& operator=(const ClosedSurface&) = delete;
  // With `gradient`: the unit gradient of the distance there, (p - nearest point) / distance
  // with the sign of the distance (the tangent plane of the leaves, without more queries).
  double signed_distance(const Vec3& p, Vec3* gradient = nullptr) const;
  const Box3& bounds() const { return bounds_; }
  std::size_t triangles() const { return a_.size(); }
  // Triangle t's corners (for brute-force checks).
  const Vec3& corner(std::size_t t, int k) const {
    return k == 0 ? a_[t] : (k == 1 ? b_[t] : c_[t]);
  }

  struct Query;  // one nearest-point search (fill.cpp)

 private:
  std::vector<Vec3> a_, b_, c_;
  // Pseudo-normals per triangle, indexed by TriangleFeature: of its corners a, b, c, its edges
  // ab, ac, bc, and its face.
  std::vector<std::array<Vec3, 7>> normal_;
  Box3 bounds_;
  std::array<const std::vector<Vec3>*, 3> corners_{};  // a_, b_, c_ for the bounds callback
  void* device_ = nullptr;                             // RTCDevice
  void* scene_ = nullptr;                              // RTCScene
};

enum class RegionType { kBox, kHalfSpace, kSphere, kCylinder, kSurface };

// A region of the fill. Which members count depends on the type:
// box: min, max; half_space: point, normal (pointing out of the region); sphere: centre,
// radius; cylinder: centre (of the axis segment), axis (unit), radius, length (infinite when
// absent); surface: distance (signed: negative inside), bounds (a box holding the surface).
struct Region {
  RegionType type = RegionType::kBox;
  Box3 box;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double radius = 0.0;
  std::optional<double> length;
  std::shared_ptr<const ClosedSurface> surface;
};

// Signed distance to the region's boundary (negative inside), exact for every type.
double signed_distance(const Region& r, const Vec3& x);

// Fraction of cell c inside region r, in [0, 1]. `depth` levels of bisection for the curved
// regions (each level halves the sub-box widths).
double inside_fraction(const Region& r, const Box3& c, int depth = 4);

// Analytic volumes for the tests and the reports.
double sphere_volume(double radius);
double cylinder_volume(double radius, double length);

}  // namespace plunge
