#include "euler/fill.hpp"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace plunge {

double Box3::volume() const {
  const Vec3 w = (max - min).cwiseMax(0.0);
  return w.x() * w.y() * w.z();
}

namespace {

// Clips a convex polygon by n . x <= d (Sutherland-Hodgman for one plane).
int clip_polygon(const std::array<Vec3, 12>& in, int count, const Vec3& n, double d,
                 std::array<Vec3, 12>& out) {
  int m = 0;
  for (int i = 0; i < count; ++i) {
    const Vec3& a = in[static_cast<std::size_t>(i)];
    const Vec3& b = in[static_cast<std::size_t>((i + 1) % count)];
    const double fa = n.dot(a) - d, fb = n.dot(b) - d;
    if (fa <= 0.0) out[static_cast<std::size_t>(m++)] = a;
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
      out[static_cast<std::size_t>(m++)] = a + (fa / (fa - fb)) * (b - a);
  }
  return m;
}

Vec3 area_vector(const std::array<Vec3, 12>& p, int count) {
  Vec3 s = Vec3::Zero();
  for (int i = 1; i + 1 < count; ++i)
    s += (p[static_cast<std::size_t>(i)] - p[0]).cross(p[static_cast<std::size_t>(i + 1)] - p[0]);
  return 0.5 * s;
}

}  // namespace

double clipped_volume(const Box3& b, const Vec3& n, double d) {
  const double vol = b.volume();
  if (vol <= 0.0) return 0.0;
  const double nn = n.squaredNorm();
  if (nn == 0.0) return d >= 0.0 ? vol : 0.0;
  // Coordinates about the box centre (round-off relative to the box, not the origin).
  const Vec3 c = 0.5 * (b.min + b.max), h = 0.5 * (b.max - b.min);
  const double dc = d - n.dot(c);
  // Support of the box along n: all inside or all outside without clipping.
  const double reach = std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
  if (dc >= reach) return vol;
  if (dc <= -reach) return 0.0;
  // Divergence theorem on the clipped polyhedron: V = (1/3) sum over faces of x_f . A_f, the
  // clipped box faces plus the cap on the plane, whose area vector closes the sum (sum A = 0)
  // and whose points all satisfy n . x = dc.
  double sum = 0.0;
  Vec3 area = Vec3::Zero();
  std::array<Vec3, 12> face{}, clipped{};
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int side = -1; side <= 1; side += 2) {
      // Corners in counter-clockwise order seen from outside (outward normal side * e_a).
      const double s = side;
      const std::array<std::array<double, 2>, 4> uv = {
          {{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}};
      for (int k = 0; k < 4; ++k) {
        Vec3 x;
        x[a] = s * h[a];
        x[u] = uv[static_cast<std::size_t>(k)][0] * h[u];
        x[v] = s * uv[static_cast<std::size_t>(k)][1] * h[v];
        face[static_cast<std::size_t>(k)] = x;
      }
      const int m = clip_polygon(face, 4, n, dc, clipped);
      if (m < 3) continue;
      const Vec3 af = area_vector(clipped, m);
      sum += clipped[0].dot(af);
      area += af;
    }
  }
  // Cap: area vector -area, every point at n . x = dc, so x . A_cap = -(dc / |n|^2) n . area.
  sum -= dc / nn * n.dot(area);
  return std::clamp(sum / 3.0, 0.0, vol);
}

double signed_distance(const Region& r, const Vec3& x) {
  switch (r.type) {
    case RegionType::kBox: {
      const Vec3 c = 0.5 * (r.box.min + r.box.max), h = 0.5 * (r.box.max - r.box.min);
      const Vec3 q = (x - c).cwiseAbs() - h;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case RegionType::kHalfSpace:
      return r.normal.normalized().dot(x - r.point);
    case RegionType::kSphere:
      return (x - r.centre).norm() - r.radius;
    case RegionType::kCylinder: {
      const Vec3 rel = x - r.centre;
      const double t = rel.dot(r.axis);
      const double radial = (rel - t * r.axis).norm() - r.radius;
      if (!r.length) return radial;
      const double axial = std::abs(t) - 0.5 * *r.length;
      return std::min(std::max(radial, axial), 0.0) +
             std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
    }
    case RegionType::kSurface:
      return r.surface->signed_distance(x);
  }
  return 0.0;
}

namespace {

// Curved regions: octree bisection of the cell; `levels` levels remain. Every axis is halved at
// every level, so the finest boxes are the cell's shape scaled by 2^-depth (a slab cell keeps
// its thin in-plane widths: its regions vary in the plane of the slab).
double curved_volume(const Region& r, const Box3& b, int levels) {
  const Vec3 c = 0.5 * (b.min + b.max);
  const double phi = signed_distance(r, c);
  const double half_diagonal = 0.5 * (b.max - b.min).norm();
  if (phi >= half_diagonal) return 0.0;
  if (phi <= -half_diagonal) return b.volume();
  if (levels == 0) {
    // Tangent plane at the centre: phi(c) + g . (x - c) <= 0, g by central differences over a
    // small fraction of the box (a kink of the distance, at an edge of a finite cylinder, gives
    // the gradient of one of its sides there), or for a surface mesh from its nearest point.
    Vec3 g;
    if (r.type == RegionType::kSurface) {
      r.surface->signed_distance(c, &g);  // the nearest point's direction: one query
    } else {
      const double step = 1e-4 * half_diagonal;
      for (int a = 0; a < 3; ++a) {
        Vec3 e = Vec3::Zero();
        e[a] = step;
        g[a] = (signed_distance(r, c + e) - signed_distance(r, c - e)) / (2.0 * step);
      }
    }
    return clipped_volume(b, g, g.dot(c) - phi);
  }
  double v = 0.0;
  for (int octant = 0; octant < 8; ++octant) {
    Box3 o;
    for (int a = 0; a < 3; ++a) {
      const bool hi = (octant >> a) & 1;
      o.min[a] = hi ? c[a] : b.min[a];
      o.max[a] = hi ? b.max[a] : c[a];
    }
    v += curved_volume(r, o, levels - 1);
  }
  return v;
}

}  // namespace

double inside_fraction(const Region& r, const Box3& c, int depth) {
  const double vol = c.volume();
  if (vol <= 0.0) return 0.0;
  if (r.type == RegionType::kSurface) {
    const Box3& b = r.surface->bounds();
    if ((c.min.array() >= b.max.array()).any() || (c.max.array() <= b.min.array()).any())
      return 0.0;  // away from the surface: no O(triangles) distance needed
  }
  double v = 0.0;
  switch (r.type) {
    case RegionType::kBox: {
      Box3 o{c.min.cwiseMax(r.box.min), c.max.cwiseMin(r.box.max)};
      v = o.volume();
      break;
    }
    case RegionType::kHalfSpace: {
      const Vec3 n = r.normal.normalized();
      v = clipped_volume(c, n, n.dot(r.point));
      break;
    }
    default:
      v = curved_volume(r, c, depth);
  }
  return std::clamp(v / vol, 0.0, 1.0);
}

TrianglePoint closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  using F = TriangleFeature;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, F::kVertexA};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, F::kVertexB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, F::kEdgeAB};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, F::kVertexC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, F::kEdgeAC};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), F::kEdgeBC};
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), F::kFace};
}

// One nearest-point search: the query point in double, the best squared distance so far, its
// triangle and feature, and the slack added to Embree's float search radius (the query point
// is rounded to float there).
struct ClosedSurface::Query {
  const ClosedSurface* surface;
  Vec3 p;
  double d2 = std::numeric_limits<double>::infinity();
  Vec3 nearest = Vec3::Zero();
  std::size_t triangle = 0;
  TriangleFeature feature = TriangleFeature::kFace;
  double slack = 0.0;

  static bool visit(RTCPointQueryFunctionArguments* args) {
    Query& q = *static_cast<Query*>(args->userPtr);
    const ClosedSurface& s = *q.surface;
    const std::size_t t = args->primID;
    const TrianglePoint tp = closest_on_triangle(q.p, s.a_[t], s.b_[t], s.c_[t]);
    const double e2 = (tp.point - q.p).squaredNorm();
    if (!(e2 < q.d2)) return false;
    q.d2 = e2;
    q.nearest = tp.point;
    q.triangle = t;
    q.feature = tp.feature;
    args->query->radius = static_cast<float>(std::sqrt(e2) + q.slack);
    return true;
  }
};

namespace {

// The float bounds of a triangle, rounded outward so that they hold the double triangle.
void triangle_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* corners = static_cast<const std::vector<Vec3>* const*>(args->geometryUserPtr);
  const std::size_t t = args->primID;
  const Vec3 &a = (*corners[0])[t], &b = (*corners[1])[t], &c = (*corners[2])[t];
  const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
  auto down = [](double v) {
    return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity());
  };
  auto up = [](double v) {
    return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity());
  };
  RTCBounds& o = *args->bounds_o;
  o.lower_x = down(lo.x());
  o.lower_y = down(lo.y());
  o.lower_z = down(lo.z());
  o.upper_x = up(hi.x());
  o.upper_y = up(hi.y());
  o.upper_z = up(hi.z());
}

[[noreturn]] void embree_failed(RTCDevice device, const char* what) {
  throw std::runtime_error(fmt::format("Embree: {} failed (error {})", what,
                                       static_cast<int>(rtcGetDeviceError(device))));
}

}  // namespace

ClosedSurface::ClosedSurface(const Vec3Array& x, const std::vector<Face>& faces) {
  auto node = [&](Index n) { return Vec3(x.col(n)); };
  std::vector<std::array<Index, 3>> tri;
  for (const Face& f : faces) {
    tri.push_back({f[0], f[1], f[2]});
    if (f[3] >= 0) tri.push_back({f[0], f[2], f[3]});
  }
  for (const auto& t : tri) {
    a_.push_back(node(t[0]));
    b_.push_back(node(t[1]));
    c_.push_back(node(t[2]));
  }
  bounds_ = {Vec3::Constant(std::numeric_limits<double>::infinity()),
             Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (std::size_t t = 0; t < a_.size(); ++t)
    for (const Vec3* v : {&a_[t], &b_[t], &c_[t]}) {
      bounds_.min = bounds_.min.cwiseMin(*v);
      bounds_.max = bounds_.max.cwiseMax(*v);
    }

  // Pseudo-normals: a face's unit normal; an edge's, the sum of its two faces' normals; a
  // vertex's, its faces' normals weighted by the face angles at it.
  const std::size_t nt = tri.size();
  std::vector<Vec3> face(nt);
  std::map<Index, Vec3> vertex;
  std::map<std::pair<Index, Index>, std::pair<Vec3, int>> edge;
  auto key = [](Index u, Index v) { return std::make_pair(std::min(u, v), std::max(u, v)); };
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3 n = (b_[t] - a_[t]).cross(c_[t] - a_[t]);
    face[t] = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
    const Vec3 p[3] = {a_[t], b_[t], c_[t]};
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double angle = std::atan2(u.cross(v).norm(), u.dot(v));
      auto [it, fresh] = vertex.try_emplace(tri[t][static_cast<std::size_t>(k)], Vec3::Zero());
      it->second += angle * face[t];
      auto& e = edge.try_emplace(key(tri[t][static_cast<std::size_t>(k)],
                                     tri[t][static_cast<std::size_t>((k + 1) % 3)]),
                                 Vec3::Zero(), 0)
                    .first->second;
      e.first += face[t];
      ++e.second;
    }
  }
  for (const auto& [nodes, e] : edge)
    if (e.second != 2)
      throw std::invalid_argument(
          fmt::format("the surface is not closed: edge of nodes {} and {} lies in {} face(s) (a "
                      "closed surface has every edge in exactly two)",
                      nodes.first + 1, nodes.second + 1, e.second));
  normal_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& v = tri[t];
    normal_[t] = {vertex.at(v[0]),
                  vertex.at(v[1]),
                  vertex.at(v[2]),
                  edge.at(key(v[0], v[1])).first,
                  edge.at(key(v[0], v[2])).first,
                  edge.at(key(v[1], v[2])).first,
                  face[t]};
  }

  // The hierarchy: a user geometry of the triangles (bounds rounded outward), one build thread
  // so that the tree, and with it every result, is the same on every run.
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device) throw std::runtime_error("Embree: rtcNewDevice failed");
  device_ = device;
  RTCScene scene = rtcNewScene(device);
  if (!scene) embree_failed(device, "rtcNewScene");
  scene_ = scene;
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  if (!geometry) embree_failed(device, "rtcNewGeometry");
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(nt));
  corners_ = {&a_, &b_, &c_};
  rtcSetGeometryUserData(geometry, corners_.data());
  rtcSetGeometryBoundsFunction(geometry, triangle_bounds, nullptr);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) embree_failed(device, "the scene build");
}

ClosedSurface::~ClosedSurface() {
  if (scene_) rtcReleaseScene(static_cast<RTCScene>(scene_));
  if (device_) rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

double ClosedSurface::signed_distance(const Vec3& p, Vec3* gradient) const {
  Query q{this, p};
  // Embree searches about the float point within a float radius: the slack covers both
  // roundings, so that no triangle nearer than the best in double is culled.
  q.slack = 4.0 * static_cast<double>(std::numeric_limits<float>::epsilon()) *
            (p.cwiseAbs().maxCoeff() +
             bounds_.min.cwiseAbs().cwiseMax(bounds_.max.cwiseAbs()).maxCoeff());
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(static_cast<RTCScene>(scene_), &query, &context, &Query::visit, &q);
  const double d = std::sqrt(q.d2);
  const Vec3& pseudo = normal_[q.triangle][static_cast<std::size_t>(q.feature)];
  const bool inside = (p - q.nearest).dot(pseudo) < 0.0;
  if (gradient)
    *gradient = d > 0.0 ? Vec3((inside ? -1.0 : 1.0) * (p - q.nearest) / d) : Vec3::Zero();
  return inside ? -d : d;
}

double sphere_volume(double radius) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}
double cylinder_volume(double radius, double length) {
  return std::numbers::pi * radius * radius * length;
}

}  // namespace plunge
