// Volume fractions of the initial fill (euler/fill.hpp): regions cut by a grid, summed over
// the cells, against their analytic volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "core/mesh_generators.hpp"
#include "euler/fill.hpp"

namespace plunge {
namespace {

// Sum of fraction x cell volume over a uniform grid of n^3 cells on [lo, hi]^3.
double grid_volume(const Region& r, double lo, double hi, int n, int depth = 4) {
  const double h = (hi - lo) / n;
  double v = 0.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Box3 c{Vec3(lo + i * h, lo + j * h, lo + k * h),
                     Vec3(lo + (i + 1) * h, lo + (j + 1) * h, lo + (k + 1) * h)};
        v += inside_fraction(r, c, depth) * c.volume();
      }
  return v;
}

TEST(EulerFill, HalfSpaceClipIsExact) {
  // A unit cube below x + y + z <= 1 is the corner tetrahedron of volume 1/6 (exact);
  // below x + y + z <= 1.5 it is half the cube by symmetry.
  const Box3 cube{Vec3::Zero(), Vec3::Ones()};
  EXPECT_NEAR(clipped_volume(cube, Vec3(1, 1, 1), 1.0), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(clipped_volume(cube, Vec3(1, 1, 1), 1.5), 0.5, 1e-15);
  EXPECT_NEAR(clipped_volume(cube, Vec3(1, 1, 1), 2.0), 5.0 / 6.0, 1e-15);
  // Axis-aligned plane: the slab below z = 0.3 of a 2 x 3 x 4 box.
  const Box3 b{Vec3(1, 1, 1), Vec3(3, 4, 5)};
  EXPECT_NEAR(clipped_volume(b, Vec3(0, 0, 1), 1.3), 2 * 3 * 0.3, 1e-14);
  EXPECT_NEAR(clipped_volume(b, Vec3(0, 0, -2), -2 * 1.3), 2 * 3 * 3.7, 1e-13);
  // Random planes: the two sides add up to the box (to round-off).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    const Vec3 n(u(rng), u(rng), u(rng));
    const Vec3 p(2 + u(rng), 2.5 + 1.5 * u(rng), 3 + 2 * u(rng));
    const double below = clipped_volume(b, n, n.dot(p));
    const double above = clipped_volume(b, -n, -n.dot(p));
    EXPECT_NEAR(below + above, b.volume(), 1e-13 * b.volume());
  }
}

TEST(EulerFill, HalfSpaceCutByGridIsExact) {
  // The region below a tilted plane through the middle of the cube [0, 1]^3: by symmetry about
  // the centre, exactly half of it, whatever the tilt (exact clip: round-off only).
  Region r;
  r.type = RegionType::kHalfSpace;
  r.point = Vec3::Constant(0.5);
  r.normal = Vec3(0.3, -0.7, 1.1);
  EXPECT_NEAR(grid_volume(r, 0.0, 1.0, 13), 0.5, 1e-13);
}

TEST(EulerFill, BoxCutByGridIsExact) {
  Region r;
  r.type = RegionType::kBox;
  r.box = {Vec3(0.113, 0.207, 0.05), Vec3(0.71, 0.9333, 0.61)};
  EXPECT_NEAR(grid_volume(r, 0.0, 1.0, 11), r.box.volume(), 1e-14);
}

// fill.hpp's stated bound for a sphere or an infinite cylinder: (d / R)^2 / 2, d the finest
// sub-box width (cell / 2^depth); a finite cylinder adds 4 d^2 / (R L) for its cap edges.
double smooth_bound(double d, double radius) {
  return 0.5 * (d / radius) * (d / radius);
}

TEST(EulerFill, SphereVolumeWithinStatedError) {
  // Sphere of radius 8 cells (cell 0.1) off the grid nodes: within the stated bound at the
  // default depth 4; second order: depth 2 (d four times larger) is at least 8 times worse
  // (16 for exact second order).
  Region r;
  r.type = RegionType::kSphere;
  r.centre = Vec3(0.0137, -0.021, 0.009);
  r.radius = 0.8;
  const double exact = sphere_volume(r.radius);
  const double err4 = std::abs(grid_volume(r, -1.0, 1.0, 20) - exact) / exact;
  const double err2 = std::abs(grid_volume(r, -1.0, 1.0, 20, 2) - exact) / exact;
  EXPECT_LT(err4, smooth_bound(0.1 / 16, r.radius));
  EXPECT_GT(err2, 8.0 * err4);
}

TEST(EulerFill, CylinderVolumeWithinStatedError) {
  // Finite cylinder along a tilted axis, radius 3 cells and length 6 cells (cell 0.1), and an
  // infinite one along z: within the stated bounds at depth 4.
  Region r;
  r.type = RegionType::kCylinder;
  r.centre = Vec3(0.01, -0.02, 0.015);
  r.axis = Vec3(1, 1, 0.5).normalized();
  r.radius = 0.3;
  r.length = 0.6;
  const double d = 0.1 / 16;
  const double exact = cylinder_volume(r.radius, *r.length);
  EXPECT_LT(std::abs(grid_volume(r, -1.0, 1.0, 20) - exact) / exact,
            2.0 * smooth_bound(d, r.radius) + 4.0 * d * d / (r.radius * *r.length));
  Region inf = r;
  inf.axis = Vec3::UnitZ();
  inf.length.reset();
  const double exact_inf = cylinder_volume(r.radius, 2.0);
  EXPECT_LT(std::abs(grid_volume(inf, -1.0, 1.0, 20) - exact_inf) / exact_inf,
            smooth_bound(d, r.radius));
}

TEST(EulerFill, SlabCellsKeepTheirInPlaneResolution) {
  // Pseudo-2D: cells of a one-cell-thick slab are 50 times thicker than wide; a cylinder across
  // the slab (radius 4 cells) still gets its disc area within the bound of the in-plane width.
  Region r;
  r.type = RegionType::kCylinder;
  r.centre = Vec3(0.013, 0.0, -0.011);
  r.axis = Vec3::UnitY();
  r.radius = 0.4;
  const int n = 20;
  const double h = 2.0 / n;
  double area = 0.0;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      const Box3 c{Vec3(-1 + i * h, 0.0, -1 + k * h),
                   Vec3(-1 + (i + 1) * h, 5.0, -1 + (k + 1) * h)};
      area += inside_fraction(r, c) * h * h;
    }
  const double exact = cylinder_volume(r.radius, 1.0);
  EXPECT_LT(std::abs(area - exact) / exact, smooth_bound(h / 16, r.radius));
}

TEST(EulerFill, ClosedSurfaceFillsItsEnclosedVolume) {
  // A cube-sphere surface (8 x 8 quads per cube face, radius 0.8 = 4.8 cells of 1/6): inside
  // and outside, distance to the facets, and the filled volume at depth 3 against the
  // polyhedron's own enclosed volume (divergence theorem, core/mesh.hpp) within the smooth bound
  // of fill.hpp, d = cell / 8 (the facets meet at dihedral angles of about 10 degrees: their
  // kinks add little).
  const MeshData m = sphere_surface(Vec3(0.0137, -0.021, 0.009), 0.8, 8, "", "ball");
  Region r;
  r.type = RegionType::kSurface;
  r.surface = std::make_shared<const ClosedSurface>(m.x, m.surfaces.at("ball"));
  EXPECT_LT(signed_distance(r, Vec3(0.0137, -0.021, 0.009)), -0.75);
  const Vec3 corner = Vec3(0.0137, -0.021, 0.009) + Vec3::Constant(2.0 / std::sqrt(3.0));
  EXPECT_NEAR(signed_distance(r, corner), 1.2, 1e-12);  // beyond a vertex of the cube-sphere
  const double exact = enclosed_volume(m.x, m.surfaces.at("ball"));
  const double err = std::abs(grid_volume(r, -1.0, 1.0, 12, 3) - exact) / exact;
  EXPECT_LT(err, smooth_bound(2.0 / 12 / 8, 0.8));
}

// Brute force over the triangles: the nearest distance, and inside where the generalised
// winding number (solid angle over 4 pi; Van Oosterom & Strackee 1983) is above 1/2.
double brute_signed_distance(const ClosedSurface& s, const Vec3& p) {
  double d2 = std::numeric_limits<double>::infinity(), solid = 0.0;
  for (std::size_t t = 0; t < s.triangles(); ++t) {
    const Vec3 &ta = s.corner(t, 0), &tb = s.corner(t, 1), &tc = s.corner(t, 2);
    d2 = std::min(d2, (closest_on_triangle(p, ta, tb, tc).point - p).squaredNorm());
    const Vec3 a = ta - p, b = tb - p, c = tc - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    solid += 2.0 * std::atan2(a.dot(b.cross(c)),
                              la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return solid > 2.0 * std::numbers::pi ? -std::sqrt(d2) : std::sqrt(d2);
}

TEST(EulerFill, ClosedSurfaceQueryMatchesBruteForce) {
  // The Embree point query and the pseudo-normal sign (fill.hpp) against the brute-force
  // nearest distance and winding number, at random points and at points near the edges and
  // corners of a box (where a face normal alone would give the wrong side) and of a cube-sphere.
  // Reference: brute force; tolerance: the same distance to the last bit (both take the
  // minimum of the same double distances), the same side everywhere.
  const MeshData box = box_surface(Vec3(-0.3, -0.2, -0.1), Vec3(0.5, 0.4, 0.3), {4, 3, 2}, "", "s");
  const MeshData ball = sphere_surface(Vec3(0.1, 0.05, -0.02), 0.6, 6, "", "s");
  std::mt19937 rng(7);
  for (const MeshData* m : {&box, &ball}) {
    const ClosedSurface s(m->x, m->surfaces.at("s"));
    const Box3& b = s.bounds();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int mismatched = 0, inside = 0, n = 0;
    auto check = [&](const Vec3& p) {
      const double e = s.signed_distance(p), ref = brute_signed_distance(s, p);
      if (e != ref && mismatched++ < 5)
        std::printf("  differs at (%.6f %.6f %.6f): query %.17g brute force %.17g\n", p.x(), p.y(),
                    p.z(), e, ref);
      inside += e < 0.0 ? 1 : 0;
      ++n;
    };
    for (int i = 0; i < 2000; ++i) {  // the bounds widened by 30 % each way
      const Vec3 w(u(rng), u(rng), u(rng));
      check(b.min + (1.6 * w.array() - 0.3).matrix().cwiseProduct(b.max - b.min));
    }
    for (Index v = 0; v < m->x.cols(); ++v)  // about every node, within 1 % of the size
      for (int k = 0; k < 4; ++k) {
        const Vec3 w(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        check(Vec3(m->x.col(v)) + 0.02 * (b.max - b.min).norm() * w);
      }
    std::printf(
        "closed surface of %zu triangles: %d points (%d inside), %d differ from brute "
        "force\n",
        s.triangles(), n, inside, mismatched);
    EXPECT_EQ(mismatched, 0);
    EXPECT_GT(inside, n / 10);
  }
}

TEST(EulerFill, OpenSurfaceIsRefusedNamingAnEdge) {
  // The pseudo-normal sign needs every edge in two faces: a box with one face removed is
  // refused, naming an edge of the hole (1-based node numbers).
  MeshData m = box_surface(Vec3::Zero(), Vec3::Ones(), {1, 1, 1}, "", "s");
  std::vector<Face> faces = m.surfaces.at("s");
  faces.pop_back();
  try {
    const ClosedSurface s(m.x, faces);
    FAIL() << "an open surface was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lies in 1 face(s)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace plunge
