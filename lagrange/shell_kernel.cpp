// Step kernels of the shell elements (lagrange/shell.hpp): one loop over a set's elements
// (quadrilaterals in batches of SIMD lanes), templated on the material (homogeneous
// sections) so the loop makes no virtual call, and writing only the element's own entries,
// so results do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <variant>

#include "core/reduce.hpp"
#include "lagrange/shell.hpp"
#include "lagrange/shell_detail.hpp"

namespace plunge {

using namespace shell_detail;

namespace {

// One material for all points (homogeneous section): its plane-stress update U, chosen
// once per call outside the element loop.
template <class U>
struct OneMaterial {
  const U& u;
  template <class F>
  void with(int /*point*/, F&& f) const {
    f(u);
  }
};

// A material per ply (layered section).
struct PlyMaterials {
  const ShellSet& set;
  template <class F>
  void with(int p, F&& f) const {
    const int k = set.point_material[static_cast<std::size_t>(p)];
    std::visit(f, set.plane_stress[static_cast<std::size_t>(k)]);
  }
};

// Strain rates of the mid-surface in the local frame: membrane (xx, yy, 2 xy), curvature
// (xx, yy, 2 xy), transverse shear (xz, yz), all engineering shear.
struct Rates {
  double e[3], k[3], g[2];
};

struct Through {
  double n[3] = {0, 0, 0}, m[3] = {0, 0, 0}, q[2] = {0, 0};  // resultants per unit length
  double work = 0.0;                                         // per unit area
  bool all_failed = false;
};

// A point's share of the force and moment resultants (weight w, w zeta).
inline void add_resultants(double sn[3], double sm[3], double sq[2], double w, double wz,
                           const double* sg) {
  sn[0] += w * sg[0];
  sn[1] += w * sg[1];
  sn[2] += w * sg[3];
  sm[0] += wz * sg[0];
  sm[1] += wz * sg[1];
  sm[2] += wz * sg[3];
  sq[0] += w * sg[5];
  sq[1] += w * sg[4];
}

// The end of an element's through-thickness update, from the sums over its points (weights
// w, w zeta of the stresses, stress power, thickness strain, active weight): the failure of
// whole plies when a point failed in this step (their resultants summed again), the
// thickness change and the resultants on the updated thickness.
inline void through_tail(ShellSet& set, std::size_t ei, double sn[3], double sm[3], double sq[2],
                         double work, double dzz, double w_active, bool newly_failed,
                         Through& out) {
  const int np = set.points();
  const double t_old = set.thickness[ei];
  const std::size_t first = ei * static_cast<std::size_t>(np);
  bool all_failed = !(w_active > 0.0);
  if (newly_failed) {
    // A ply fails as a whole: its other points lose their stiffness too.
    for (int p = 0; p < np; ++p) {
      if (!set.point_failed[first + static_cast<std::size_t>(p)]) continue;
      for (int q = 0; q < np; ++q)
        if (set.point_group[static_cast<std::size_t>(q)] ==
            set.point_group[static_cast<std::size_t>(p)])
          set.point_failed[first + static_cast<std::size_t>(q)] = 1;
    }
    std::fill(sn, sn + 3, 0.0);
    std::fill(sm, sm + 3, 0.0);
    std::fill(sq, sq + 2, 0.0);
    all_failed = true;
    for (int p = 0; p < np; ++p) {
      const std::size_t ip = first + static_cast<std::size_t>(p);
      double* sg = &set.stress[6 * ip];
      if (set.point_failed[ip]) {
        std::fill(sg, sg + 6, 0.0);
        continue;
      }
      all_failed = false;
      const double w = set.weight[static_cast<std::size_t>(p)];
      add_resultants(sn, sm, sq, w, w * set.zeta[static_cast<std::size_t>(p)], sg);
    }
  }
  const double t_new =
      set.section.thickness_change && w_active > 0.0 ? t_old * (1.0 + dzz / w_active) : t_old;
  set.thickness[ei] = t_new;
  const double tm = 0.5 * t_new * t_new;
  for (int i = 0; i < 3; ++i) {
    out.n[i] = t_new * sn[i];
    out.m[i] = tm * sm[i];
  }
  out.q[0] = t_new * sq[0];
  out.q[1] = t_new * sq[1];
  out.work = 0.5 * (t_old + t_new) * work;
  out.all_failed = all_failed;
}

// Stress update at every integration point of element ei (rotation by the relative spin,
// plane-stress material update), failure of points and plies, thickness change, and the
// resultants N, M, Q on the updated thickness. The resultants are sums of w sigma and
// w zeta sigma taken as the points are updated, times t and t^2 / 2 of the updated
// thickness; only a step in which a point fails sums again (its ply's stresses go to zero).
template <class Policy>
void through_thickness(ShellSet& set, const Policy& pol, std::size_t ei, const Rates& rates,
                       double c, double s, double dt, Through& out) {
  const Rates r = rates;  // a local copy: the stores to the state need not reload it
  const int np = set.points();
  const int nh = set.history_stride();
  const double kappa = set.section.shear_factor;
  const double t_old = set.thickness[ei];
  const std::size_t first = ei * static_cast<std::size_t>(np);
  double dzz = 0.0, w_active = 0.0, work = 0.0;
  double sn[3] = {0, 0, 0}, sm[3] = {0, 0, 0}, sq[2] = {0, 0};
  bool newly_failed = false;
  for (int p = 0; p < np; ++p) {
    const std::size_t ip = first + static_cast<std::size_t>(p);
    if (set.point_failed[ip]) continue;
    double* sg = &set.stress[6 * ip];
    double* h = nh > 0 ? &set.history[static_cast<std::size_t>(nh) * ip] : nullptr;
    const double zeta = set.zeta[static_cast<std::size_t>(p)];
    const double z = 0.5 * t_old * zeta;
    const double w = set.weight[static_cast<std::size_t>(p)];
    pol.with(p, [&](const auto& m) {
      rotate_in_plane(sg, c, s);
      if (double* alpha = m.back_stress(h)) rotate_in_plane(alpha, c, s);
      double so[6];
      std::copy(sg, sg + 6, so);
      double de[6];
      de[0] = dt * (r.e[0] + z * r.k[0]);
      de[1] = dt * (r.e[1] + z * r.k[1]);
      de[2] = 0.0;
      de[3] = 0.5 * dt * (r.e[2] + z * r.k[2]);
      de[4] = 0.5 * dt * r.g[1];
      de[5] = 0.5 * dt * r.g[0];
      m.update(sg, h, de, dt);
      // Mid-step stress power; the transverse shear resultants carry the shear factor.
      work +=
          w * (0.5 * ((so[0] + sg[0]) * de[0] + (so[1] + sg[1]) * de[1]) + (so[3] + sg[3]) * de[3] +
               kappa * ((so[4] + sg[4]) * de[4] + (so[5] + sg[5]) * de[5]));
      dzz += w * de[2];
      w_active += w;
      add_resultants(sn, sm, sq, w, w * zeta, sg);
      if (m.failed(h)) {
        set.point_failed[ip] = 1;
        newly_failed = true;
      }
    });
  }
  through_tail(set, ei, sn, sm, sq, work, dzz, w_active, newly_failed, out);
}

// Rotation by the material spin about the normal relative to the frame's own spin over the
// step, alpha = (spin - frame spin) dt, both from the mid-step geometry and velocities, as
// a Cayley rotation (orthogonal exactly). A rigid motion gives alpha = 0 to round-off.
[[gnu::always_inline]] inline void relative_rotation(double spin, double frame_spin, double dt,
                                                     double& c, double& s) {
  const double a = 0.5 * (spin - frame_spin) * dt;
  const double d = 1.0 / (1.0 + a * a);
  c = (1.0 - a * a) * d;
  s = 2.0 * a * d;
}

// The rates come in the mid-step frame; the stress lives in the end-of-step frame, turned
// a little further about the normal: express the rates there, by the in-plane rotation
// between the two frames (so a uniform deformation gives the same global increment in
// every element, whatever its frame).
[[gnu::always_inline]] inline void rates_to_end_frame(Rates& r, double q[5], const Frame& mid,
                                                      const Frame& end) {
  double c = 0.5 * (dot(end.e1, mid.e1) + dot(end.e2, mid.e2));
  double s = 0.5 * (dot(end.e2, mid.e1) - dot(end.e1, mid.e2));
  const double n = 1.0 / std::sqrt(c * c + s * s);
  c *= n;
  s *= n;
  double e[6] = {r.e[0], r.e[1], 0.0, 0.5 * r.e[2], r.g[1], r.g[0]};
  double k[6] = {r.k[0], r.k[1], 0.0, 0.5 * r.k[2], 0.0, 0.0};
  rotate_in_plane(e, c, s);
  rotate_in_plane(k, c, s);
  r.e[0] = e[0];
  r.e[1] = e[1];
  r.e[2] = 2.0 * e[3];
  r.g[0] = e[5];
  r.g[1] = e[4];
  r.k[0] = k[0];
  r.k[1] = k[1];
  r.k[2] = 2.0 * k[3];
  if (q) {
    const double q0 = q[0], q1 = q[1], q3 = q[3], q4 = q[4];
    q[0] = c * q0 - s * q1;
    q[1] = s * q0 + c * q1;
    q[3] = c * q3 - s * q4;
    q[4] = s * q3 + c * q4;
  }
}

[[gnu::always_inline]] inline void store_frame(const Frame& f, double* out) {
  out[0] = f.e1.x;
  out[1] = f.e1.y;
  out[2] = f.e1.z;
  out[3] = f.e2.x;
  out[4] = f.e2.y;
  out[5] = f.e2.z;
}

// Local nodal forces and moments (fx, fy, fz, mx, my per node, internal, i.e. resisting)
// to global nodal forces on the nodes (6 per node).
template <int N>
[[gnu::always_inline]] inline void to_global(const Frame& fr, const double fx[N],
                                             const double fy[N], const double fz[N],
                                             const double mx[N], const double my[N], double* f,
                                             const double* mz = nullptr) {
  for (int i = 0; i < N; ++i) {
    double* o = f + 6 * i;
    o[0] = -(fx[i] * fr.e1.x + fy[i] * fr.e2.x + fz[i] * fr.e3.x);
    o[1] = -(fx[i] * fr.e1.y + fy[i] * fr.e2.y + fz[i] * fr.e3.y);
    o[2] = -(fx[i] * fr.e1.z + fy[i] * fr.e2.z + fz[i] * fr.e3.z);
    o[3] = -(mx[i] * fr.e1.x + my[i] * fr.e2.x);
    o[4] = -(mx[i] * fr.e1.y + my[i] * fr.e2.y);
    o[5] = -(mx[i] * fr.e1.z + my[i] * fr.e2.z);
    if (mz) {
      o[3] -= mz[i] * fr.e3.x;
      o[4] -= mz[i] * fr.e3.y;
      o[5] -= mz[i] * fr.e3.z;
    }
  }
}

// Nodes of an element in its local frame: coordinates about the centroid (place; all the
// force evaluation needs), and velocities and angular velocities (project; for the rates).
template <int N>
struct Local {
  double x[N], y[N], z[N], vx[N], vy[N], vz[N], tx[N], ty[N], tz[N];
  [[gnu::always_inline]] void place(const Frame& fr, const V3 X[N]) {
    V3 c{0, 0, 0};
    for (int i = 0; i < N; ++i)
      c = c + X[i];
    c = (1.0 / N) * c;
    for (int i = 0; i < N; ++i) {
      const V3 l = to_local(fr, X[i] - c);
      x[i] = l.x;
      y[i] = l.y;
      z[i] = l.z;
    }
  }
  [[gnu::always_inline]] void project(const Frame& fr, const V3 X[N], const V3 V[N],
                                      const V3 W[N]) {
    place(fr, X);
    for (int i = 0; i < N; ++i) {
      const V3 v = to_local(fr, V[i]);
      vx[i] = v.x;
      vy[i] = v.y;
      vz[i] = v.z;
      tx[i] = dot(fr.e1, W[i]);
      ty[i] = dot(fr.e2, W[i]);
      tz[i] = dot(fr.e3, W[i]);
    }
  }
};

constexpr double kH[4] = {1.0, -1.0, 1.0, -1.0};

// Coefficient of the quadrilateral's drilling stiffness (quad_element). Twisted beam
// (cases/twisted-beam) tip deflections at 1: -0.4 % (in-plane load) and -2.0 %
// (out-of-plane); at 0.3: +0.3 % and +1.9 %; at 3: -1.2 % and -8.7 %.
constexpr double kDrillStiffness = 1.0;

// The in-plane rigid rotation of a warped quad about its normal, r_I = (-y_I, x_I), and its
// dual rt_I = r_I - h_I (h . r) / 4: the drill rate rt . v / (rt . r) is exact for a rigid
// in-plane rotation and blind to translations and to the h-shaped in-plane velocities that
// a rigid rotation about an in-plane axis gives warped nodes (Belytschko & Leviathan's drill
// projection, made exact for warped elements).
struct Drill {
  double rx[4], ry[4], tx[4], ty[4], inv_norm;
  [[gnu::always_inline]] void set(const double x[4], const double y[4]) {
    double hx = 0.0, hy = 0.0;
    for (int i = 0; i < 4; ++i) {
      rx[i] = -y[i];
      ry[i] = x[i];
      hx += kH[i] * rx[i];
      hy += kH[i] * ry[i];
    }
    double n = 0.0;
    for (int i = 0; i < 4; ++i) {
      tx[i] = rx[i] - 0.25 * kH[i] * hx;
      ty[i] = ry[i] - 0.25 * kH[i] * hy;
      n += tx[i] * rx[i] + ty[i] * ry[i];
    }
    inv_norm = 1.0 / n;
  }
  // v <- v - r (rt . v) / (rt . r)
  [[gnu::always_inline]] void project(double vx[4], double vy[4]) const {
    double d = 0.0;
    for (int i = 0; i < 4; ++i)
      d += tx[i] * vx[i] + ty[i] * vy[i];
    d *= inv_norm;
    for (int i = 0; i < 4; ++i) {
      vx[i] -= d * rx[i];
      vy[i] -= d * ry[i];
    }
  }
  // The transpose, for forces: f <- f - rt (r . f) / (rt . r)
  [[gnu::always_inline]] void project_transpose(double fx[4], double fy[4]) const {
    double d = 0.0;
    for (int i = 0; i < 4; ++i)
      d += rx[i] * fx[i] + ry[i] * fy[i];
    d *= inv_norm;
    for (int i = 0; i < 4; ++i) {
      fx[i] -= d * tx[i];
      fy[i] -= d * ty[i];
    }
  }
};

// Flanagan-Belytschko hourglass shape vector tau = h - (h . x) B1 - (h . y) B2, orthogonal
// to linear fields; returns B . B (the sum of squared derivatives) for the scaling.
[[gnu::always_inline]] inline double quad_tau(const double x[4], const double y[4],
                                              const double b1[4], const double b2[4],
                                              double tau[4]) {
  double hx = 0.0, hy = 0.0, bb = 0.0;
  for (int i = 0; i < 4; ++i) {
    hx += kH[i] * x[i];
    hy += kH[i] * y[i];
    bb += b1[i] * b1[i] + b2[i] * b2[i];
  }
  for (int i = 0; i < 4; ++i)
    tau[i] = kH[i] - hx * b1[i] - hy * b2[i];
  return bb;
}

[[gnu::always_inline]] inline double longest_side(const V3* X, int n) {
  double side2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const V3 d = X[(i + 1) % n] - X[i];
    side2 = std::max(side2, dot(d, d));
  }
  return std::sqrt(side2);
}

// An element's nodal positions, velocities and angular velocities, and the mid-step
// positions x(n+1/2) = x(n+1) - dt/2 v(n+1/2).
template <int N>
void gather_element(const NodeData& nodes, const Index* conn, double dt, V3* X, V3* V, V3* W,
                    V3* Xm) {
  for (int i = 0; i < N; ++i) {
    const Index a = conn[i];
    X[i] = {nodes.x(0, a), nodes.x(1, a), nodes.x(2, a)};
    V[i] = {nodes.v(0, a), nodes.v(1, a), nodes.v(2, a)};
    W[i] = {nodes.w(0, a), nodes.w(1, a), nodes.w(2, a)};
    Xm[i] = X[i] - (0.5 * dt) * V[i];
  }
}

// Membrane strain and curvature rates (added to r) and twice the in-plane spin (added to
// spin) from the shape-function derivatives b1, b2 in the element frame.
template <int N>
[[gnu::always_inline]] inline void plate_rates(const Local<N>& m, const double* b1,
                                               const double* b2, Rates& r, double& spin) {
  for (int i = 0; i < N; ++i) {
    r.e[0] += b1[i] * m.vx[i];
    r.e[1] += b2[i] * m.vy[i];
    r.e[2] += b2[i] * m.vx[i] + b1[i] * m.vy[i];
    r.k[0] += b1[i] * m.ty[i];
    r.k[1] -= b2[i] * m.tx[i];
    r.k[2] += b2[i] * m.ty[i] - b1[i] * m.tx[i];
    spin += b1[i] * m.vy[i] - b2[i] * m.vx[i];
  }
}

// Erosion when every ply (homogeneous: every point) has failed.
inline bool erodes(const ShellSet& set, std::size_t ei) {
  const std::size_t np = static_cast<std::size_t>(set.points());
  bool all = true;
  for (std::size_t p = 0; p < np && all; ++p)
    all = set.point_failed[ei * np + p] != 0;
  return all;
}

// ---- Belytschko-Lin-Tsay quadrilateral, in batches of kLanes elements
//
// Strain, spin and hourglass rates on the mid-step geometry x(n+1/2) = x(n+1) - dt/2
// v(n+1/2) in its own frame; forces on the end-of-step geometry in its frame. The element
// is computed in three stages per batch, each a loop over the batch's elements that the
// compiler vectorises (one element per SIMD lane; the stages are straight-line code, a
// degenerate element only sets its flag): rates, the through-thickness update, forces.
// Every lane computes exactly what a scalar loop would (no contraction, no reassociation),
// so the results do not depend on the batching or the thread count.
constexpr int kLanes = 8;
// A lane's flag, as wide as its doubles (the vectoriser will not mix byte and double lanes).
using LaneFlag = std::int64_t;

// The nodal positions, velocities and angular velocities (x, y, z of each node in turn).
struct NodePointers {
  const double *x, *v, *w;
  // Indexed, not through a pointer to the node: so the vectoriser sees gathers.
  static V3 at(const double* a, std::int64_t n) { return {a[3 * n], a[3 * n + 1], a[3 * n + 2]}; }
};

// Section constants of the quad's hourglass, drilling and time-step terms (data computed
// once per call).
struct QuadConstants {
  double kappa;  // shear factor
  double qm_e;   // QM E
  double qw_kg;  // QW kappa G
  double qb_e;   // QB E
  double drill;  // drilling stiffness coefficient times G
  double wave;   // plate wave speed
  explicit QuadConstants(const ShellSet& set)
      : kappa(set.section.shear_factor),
        qm_e(set.section.hourglass_membrane * set.smeared_youngs()),
        qw_kg(set.section.hourglass_transverse * set.section.shear_factor * set.smeared_shear()),
        qb_e(set.section.hourglass_bending * set.smeared_youngs()),
        drill(kDrillStiffness * set.smeared_shear()),
        wave(set.plate_wave_speed()) {}
};

// What the rate stage hands on: the rates and hourglass rates in the end-of-step frame, the
// stress rotation (c, s), the in-plane spin and the nodal drill rates (for the drilling
// stiffness), the mid-step area and the end-of-step frame.
struct QuadRates {
  Rates r;
  double q[5];
  double c, s, spin, tz[4], area_mid;
  Frame fr;
  bool ok;  // both geometries regular
};

template <bool Warp>
[[gnu::always_inline]] inline void quad_rates(const NodePointers& nodes, const std::int64_t* conn,
                                              double dt, QuadRates& o) {
  V3 X[4], V[4], W[4], Xm[4];
  for (int i = 0; i < 4; ++i) {
    X[i] = nodes.at(nodes.x, conn[i]);
    V[i] = nodes.at(nodes.v, conn[i]);
    W[i] = nodes.at(nodes.w, conn[i]);
    Xm[i] = X[i] - (0.5 * dt) * V[i];
  }
  Frame fm;
  bool ok = quad_frame(Xm, fm);
  Local<4> m;
  m.project(fm, Xm, V, W);
  double b1[4], b2[4];
  const double area_mid = quad_b(m.x, m.y, b1, b2);
  ok = ok & (area_mid > 0.0);
  Rates r{};
  double spin = 0.0;
  plate_rates<4>(m, b1, b2, r, spin);
  for (int i = 0; i < 4; ++i) {
    r.g[0] += b1[i] * m.vz[i] + 0.25 * m.ty[i];
    r.g[1] += b2[i] * m.vz[i] - 0.25 * m.tx[i];
  }
  spin *= 0.5;
  // Spin of the frame: e1 bisects the diagonals, so it turns at the mean rate of the two.
  const double frame_spin =
      0.5 * ((m.x[2] - m.x[0]) * (m.vy[2] - m.vy[0]) - (m.y[2] - m.y[0]) * (m.vx[2] - m.vx[0])) /
          ((m.x[2] - m.x[0]) * (m.x[2] - m.x[0]) + (m.y[2] - m.y[0]) * (m.y[2] - m.y[0])) +
      0.5 * ((m.x[3] - m.x[1]) * (m.vy[3] - m.vy[1]) - (m.y[3] - m.y[1]) * (m.vx[3] - m.vx[1])) /
          ((m.x[3] - m.x[1]) * (m.x[3] - m.x[1]) + (m.y[3] - m.y[1]) * (m.y[3] - m.y[1]));
  double zgm = 0.0;
  if constexpr (Warp) {
    zgm = quad_warp(m.z);
    // BWC eq. 30 on the in-plane velocities without the rigid drill.
    double c1[4], c2[4], rx[4], ry[4];
    quad_bc(m.x, m.y, area_mid, zgm, c1, c2);
    Drill d;
    d.set(m.x, m.y);
    for (int i = 0; i < 4; ++i) {  // (std::copy would keep m in memory, unvectorised)
      rx[i] = m.vx[i];
      ry[i] = m.vy[i];
    }
    d.project(rx, ry);
    for (int i = 0; i < 4; ++i) {
      r.k[0] += c1[i] * rx[i];
      r.k[1] += c2[i] * ry[i];
      r.k[2] += c2[i] * rx[i] + c1[i] * ry[i];
    }
  }
  // Hourglass rates q = tau . (vx, vy, vz, theta_x, theta_y); the membrane ones carry the
  // warping term that cancels a rigid rotation of a warped element (Chiang 1992, eqs.
  // 47-48).
  double q[5] = {0, 0, 0, 0, 0};
  {
    double tau[4];
    quad_tau(m.x, m.y, b1, b2, tau);
    double sum_tx = 0.0, sum_ty = 0.0;
    for (int i = 0; i < 4; ++i) {
      q[0] += tau[i] * m.vx[i];
      q[1] += tau[i] * m.vy[i];
      q[2] += tau[i] * m.vz[i];
      q[3] += tau[i] * m.tx[i];
      q[4] += tau[i] * m.ty[i];
      sum_tx += m.tx[i];
      sum_ty += m.ty[i];
    }
    q[0] -= zgm * sum_ty;
    q[1] += zgm * sum_tx;
  }
  ok = ok & quad_frame(X, o.fr);
  relative_rotation(spin, frame_spin, dt, o.c, o.s);
  rates_to_end_frame(r, q, fm, o.fr);
  o.r = r;
  for (int j = 0; j < 5; ++j)
    o.q[j] = q[j];
  o.spin = spin;
  for (int i = 0; i < 4; ++i)
    o.tz[i] = m.tz[i];
  o.area_mid = area_mid;
  o.ok = ok;
}

// Forces of the end-of-step geometry X (frame fr) from the resultants th and the rates o,
// with the hourglass and drilling resultants Q (kQuadHourglass values, updated) and the
// element's hourglass energy (added to) and stable step (set). Returns false for a folded
// element.
template <bool Warp>
[[gnu::always_inline]] inline bool quad_forces(const QuadConstants& k, const V3 X[4],
                                               const QuadRates& o, const Through& th, double t,
                                               double dt, double* Q, double& hourglass_energy,
                                               double& element_dt, double* f) {
  const Frame& fr = o.fr;
  const double kappa = k.kappa;
  Local<4> l;
  l.place(fr, X);
  double b1[4], b2[4];
  const double area = quad_b(l.x, l.y, b1, b2);
  double fx[4], fy[4], fz[4], mx[4], my[4], mz[4];
  for (int i = 0; i < 4; ++i) {
    fx[i] = area * (b1[i] * th.n[0] + b2[i] * th.n[2]);
    fy[i] = area * (b2[i] * th.n[1] + b1[i] * th.n[2]);
    fz[i] = area * kappa * (b1[i] * th.q[0] + b2[i] * th.q[1]);
    mx[i] = area * (-b2[i] * th.m[1] - b1[i] * th.m[2] - 0.25 * kappa * th.q[1]);
    my[i] = area * (b1[i] * th.m[0] + b2[i] * th.m[2] + 0.25 * kappa * th.q[0]);
  }
  double zg = 0.0;
  if constexpr (Warp) {
    zg = quad_warp(l.z);
    // Transpose of the warping curvature, through the same drill projection.
    double c1[4], c2[4], gx[4], gy[4];
    quad_bc(l.x, l.y, area, zg, c1, c2);
    for (int i = 0; i < 4; ++i) {
      gx[i] = area * (c1[i] * th.m[0] + c2[i] * th.m[2]);
      gy[i] = area * (c2[i] * th.m[1] + c1[i] * th.m[2]);
    }
    Drill d;
    d.set(l.x, l.y);
    d.project_transpose(gx, gy);
    for (int i = 0; i < 4; ++i) {
      fx[i] += gx[i];
      fy[i] += gy[i];
    }
  }

  // Hourglass control, stiffness form with LS-DYNA's scaling of the Belytschko-Tsay shell.
  const double cr = o.c, sr = o.s;
  double tau[4];
  const double bb = quad_tau(l.x, l.y, b1, b2, tau);
  const double t3 = t * t * t;
  const double cm = k.qm_e * t * area * bb / 8.0;
  const double cw = k.qw_kg * t3 * bb / 12.0;
  const double cb = k.qb_e * t3 * area * bb / 192.0;
  const double kq[5] = {cm, cm, cw, cb, cb};
  const double old[5] = {cr * Q[0] - sr * Q[1], sr * Q[0] + cr * Q[1], Q[2], cr * Q[3] - sr * Q[4],
                         sr * Q[3] + cr * Q[4]};
  double power = 0.0;
  for (int j = 0; j < 5; ++j) {
    Q[j] = old[j] + kq[j] * o.q[j] * dt;
    power += 0.5 * (old[j] + Q[j]) * o.q[j];
  }
  for (int i = 0; i < 4; ++i) {
    fx[i] += Q[0] * tau[i];
    fy[i] += Q[1] * tau[i];
    fz[i] += Q[2] * tau[i];
    mx[i] += Q[3] * tau[i] + zg * Q[1];
    my[i] += Q[4] * tau[i] - zg * Q[0];
  }
  // Drilling stiffness: the nodal rotation about the normal against the element's
  // in-plane spin, omega_z,I - 1/2 (dvy/dx - dvx/dy) (the drilling penalty of Hughes &
  // Brezzi 1989, CMAME 72: 105-121, at one point), so a faceted mesh whose normals turn
  // about in-plane axes cannot hinge its elements rigidly on rotations that one element
  // sees as drill and its neighbour as bending. A flat mesh needs none (the drill is
  // then a null freedom), so the stiffness G t A scales with the warp angle
  // 2 |z_gamma| / sqrt(A), the local measure of the surface's twist, and vanishes in flat
  // elements. The moments rotate with the normal; the spin's transpose gives the
  // in-plane forces.
  const double cd = k.drill * t * area * 2.0 * std::abs(quad_warp(l.z)) / std::sqrt(area);
  // The stiffness follows the warp, so the spring must not create energy as it changes: it
  // stores D^2 / (2 cd). The moments are incremental (a rising stiffness then stores less
  // than it would release: dissipation) and fall in proportion when the stiffness falls
  // (kept, moments accumulated in a strongly warped element would give back more than they
  // stored as the warp unwinds: the full tube-crush run, cases/tube-crush, drew 1.8 kJ from
  // them so; an elastic spring in the accumulated angle, cd theta, creates energy instead
  // when the stiffness rises under load).
  double* D = Q + 5;
  const double ratio = cd / Q[9];  // divided always: a division in a branch stays scalar
  const double keep = cd < Q[9] ? ratio : 1.0;
  Q[9] = cd;
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double rate = o.tz[i] - o.spin, od = keep * D[i];
    D[i] = od + cd * rate * dt;
    power += 0.5 * (od + D[i]) * rate;
    mz[i] = D[i];
    sum += D[i];
  }
  hourglass_energy += power * dt;
  for (int i = 0; i < 4; ++i) {
    fx[i] += 0.5 * b2[i] * sum;
    fy[i] -= 0.5 * b1[i] * sum;
  }
  to_global<4>(fr, fx, fy, fz, mx, my, f, mz);

  // Stable step: area over the longest side, plate wave speed (LS-DYNA's default for
  // shells).
  element_dt = area / longest_side(X, 4) / k.wave;
  return area > 0.0;
}

// One batch's rate-stage results and resultants, a structure of arrays over its lanes.
struct QuadBatch {
  double r[8][kLanes], q[5][kLanes], c[kLanes], s[kLanes], spin[kLanes], tz[4][kLanes],
      area_mid[kLanes], fr[9][kLanes];
  double n[3][kLanes], m[3][kLanes], qs[2][kLanes];
  LaneFlag ok[kLanes], go[kLanes];  // rates computed; forces to compute
  void put(int l, const QuadRates& o) {
    for (int j = 0; j < 3; ++j) {
      r[j][l] = o.r.e[j];
      r[3 + j][l] = o.r.k[j];
    }
    r[6][l] = o.r.g[0];
    r[7][l] = o.r.g[1];
    for (int j = 0; j < 5; ++j)
      q[j][l] = o.q[j];
    c[l] = o.c;
    s[l] = o.s;
    spin[l] = o.spin;
    for (int i = 0; i < 4; ++i)
      tz[i][l] = o.tz[i];
    area_mid[l] = o.area_mid;
    const V3 e[3] = {o.fr.e1, o.fr.e2, o.fr.e3};
    for (int j = 0; j < 3; ++j) {
      fr[3 * j][l] = e[j].x;
      fr[3 * j + 1][l] = e[j].y;
      fr[3 * j + 2][l] = e[j].z;
    }
  }
  void get(int l, QuadRates& o) const {
    for (int j = 0; j < 3; ++j) {
      o.r.e[j] = r[j][l];
      o.r.k[j] = r[3 + j][l];
    }
    o.r.g[0] = r[6][l];
    o.r.g[1] = r[7][l];
    for (int j = 0; j < 5; ++j)
      o.q[j] = q[j][l];
    o.c = c[l];
    o.s = s[l];
    o.spin = spin[l];
    for (int i = 0; i < 4; ++i)
      o.tz[i] = tz[i][l];
    o.area_mid = area_mid[l];
    o.fr.e1 = {fr[0][l], fr[1][l], fr[2][l]};
    o.fr.e2 = {fr[3][l], fr[4][l], fr[5][l]};
    o.fr.e3 = {fr[6][l], fr[7][l], fr[8][l]};
    o.ok = ok[l] != 0;
  }
  void put(int l, const Through& th) {
    for (int j = 0; j < 3; ++j) {
      n[j][l] = th.n[j];
      m[j][l] = th.m[j];
    }
    qs[0][l] = th.q[0];
    qs[1][l] = th.q[1];
  }
  void get(int l, Through& th) const {
    for (int j = 0; j < 3; ++j) {
      th.n[j] = n[j][l];
      th.m[j] = m[j][l];
    }
    th.q[0] = qs[0][l];
    th.q[1] = qs[1][l];
  }
};

// Points of a section that the lane path of the J2 return takes (more: the scalar path).
constexpr int kMaxLanePoints = 10;

// Sums over a lane's points (see through_tail), a structure of arrays over the lanes.
struct PointSums {
  double sn[3][kLanes], sm[3][kLanes], sq[2][kLanes], work[kLanes], dzz[kLanes], w_active[kLanes];
  LaneFlag newly[kLanes];  // a point failed in this step
};

// The point loop of quad_through_j2 in lanes, on the batch's stress, history and failure
// flags (every lane's state is stored, a lane without rates too: the caller puts its state
// back).
[[gnu::noinline, gnu::flatten, gnu::target_clones("avx2", "default")]] void quad_j2_lanes(
    const PlaneStressJ2 mat, const double* __restrict zetas, const double* __restrict weights,
    int np, std::size_t nh, double kappa, int count, double dt, double* __restrict stress,
    double* __restrict history, unsigned char* __restrict failed,
    const double* __restrict thickness, const QuadBatch* __restrict b, PointSums* __restrict sums) {
  PointSums& u = *sums;
  const double fail_strain = mat.failure_strain;
  double so[6][kLanes], de[6][kLanes], g[kLanes], low[kLanes], cp[kLanes], cd[kLanes], Y[kLanes];
  LaneFlag act[kLanes], fails[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    u.dzz[l] = u.w_active[l] = u.work[l] = 0.0;
    for (int j = 0; j < 3; ++j)
      u.sn[j][l] = u.sm[j][l] = 0.0;
    u.sq[0][l] = u.sq[1][l] = 0.0;
    u.newly[l] = 0;
  }
  const std::size_t pstride = static_cast<std::size_t>(np);
  for (int p = 0; p < np; ++p) {
    const double zeta = zetas[p];
    const double w = weights[p];
    for (int l = 0; l < count; ++l) {
      const std::size_t ip = static_cast<std::size_t>(l) * pstride + static_cast<std::size_t>(p);
      double s[6];
      for (int j = 0; j < 6; ++j)
        s[j] = stress[6 * ip + j];
      rotate_in_plane(s, b->c[l], b->s[l]);
      const double z = 0.5 * thickness[l] * zeta;
      double e[6];
      e[0] = dt * (b->r[0][l] + z * b->r[3][l]);
      e[1] = dt * (b->r[1][l] + z * b->r[4][l]);
      e[2] = 0.0;
      e[3] = 0.5 * dt * (b->r[2][l] + z * b->r[5][l]);
      e[4] = 0.5 * dt * b->r[7][l];
      e[5] = 0.5 * dt * b->r[6][l];
      for (int j = 0; j < 6; ++j) {
        so[j][l] = s[j];
        de[j][l] = e[j];
      }
      PlaneStressJ2::Trial t;
      const bool elastic = mat.trial<false>(s, &history[nh * ip], e, t);
      double gl, lowl;
      mat.start(t, gl, lowl);
      g[l] = gl;
      low[l] = lowl;
      cp[l] = t.cp;
      cd[l] = t.cd;
      Y[l] = t.Y;
      act[l] = b->ok[l] & static_cast<LaneFlag>(!elastic);
    }
    for (int it = 0; it < PlaneStressJ2::kNewtonLimit; ++it) {
      LaneFlag any = 0;
      for (int l = 0; l < count; ++l) {
        double gl = g[l];
        const bool more = mat.newton(cp[l], cd[l], Y[l], low[l], gl);
        g[l] = act[l] ? gl : g[l];
        act[l] = act[l] & static_cast<LaneFlag>(more);
        any |= act[l];
      }
      if (!any) break;
    }
    for (int l = 0; l < count; ++l) {
      const bool ok = b->ok[l] != 0;
      const std::size_t ip = static_cast<std::size_t>(l) * pstride + static_cast<std::size_t>(p);
      double s0[6], e[6];
      for (int j = 0; j < 6; ++j) {
        s0[j] = so[j][l];
        e[j] = de[j][l];
      }
      double* h = &history[nh * ip];
      PlaneStressJ2::Trial t;
      const bool elastic = mat.trial<false>(s0, h, e, t);
      double sg[6], ep[6], hp = h[0];
      for (int j = 0; j < 6; ++j)
        ep[j] = e[j];
      mat.finish<false>(t, g[l], sg, &hp, ep);
      if (elastic) {
        PlaneStressJ2::keep_trial(t, sg, e);
        hp = h[0];
      } else {
        e[2] = ep[2];
      }
      // Stored whatever ok (a conditional store would not vectorise): the caller puts back
      // the state of the lanes without rates.
      for (int j = 0; j < 6; ++j)
        stress[6 * ip + j] = sg[j];
      h[0] = hp;
      // Mid-step stress power; the transverse shear resultants carry the shear factor.
      u.work[l] +=
          w * (0.5 * ((s0[0] + sg[0]) * e[0] + (s0[1] + sg[1]) * e[1]) + (s0[3] + sg[3]) * e[3] +
               kappa * ((s0[4] + sg[4]) * e[4] + (s0[5] + sg[5]) * e[5]));
      u.dzz[l] += w * e[2];
      u.w_active[l] += w;
      const double wz = w * zeta;
      u.sn[0][l] += w * sg[0];
      u.sn[1][l] += w * sg[1];
      u.sn[2][l] += w * sg[3];
      u.sm[0][l] += wz * sg[0];
      u.sm[1][l] += wz * sg[1];
      u.sm[2][l] += wz * sg[3];
      u.sq[0][l] += w * sg[5];
      u.sq[1][l] += w * sg[4];
      fails[l] = static_cast<LaneFlag>(ok & (hp >= fail_strain));
      u.newly[l] = u.newly[l] | fails[l];
    }
    for (int l = 0; l < count; ++l)
      failed[static_cast<std::size_t>(l) * pstride + static_cast<std::size_t>(p)] =
          static_cast<unsigned char>(fails[l]);
  }
}

// The through-thickness update of a batch's lanes with the direct J2 return
// (PlaneStressJ2, isotropic hardening, no failed point in the batch), point by point in
// lanes: trial, Newton iterations (a lane stops when its own multiplier has converged, so
// it takes the steps the scalar update takes), return; then through_tail per element.
// Returns the resultants in b.
inline void quad_through_j2(ShellSet& set, const PlaneStressJ2& mat, std::size_t base, int count,
                            double dt, QuadBatch& b) {
  const std::size_t np = static_cast<std::size_t>(set.points());
  const std::size_t nh = static_cast<std::size_t>(set.history_stride());
  double* stress = &set.stress[6 * np * base];
  double* history = &set.history[nh * np * base];
  // The lanes store every lane's state: a lane without rates gets its old state back.
  const bool all_ok = std::all_of(b.ok, b.ok + count, [](LaneFlag f) { return f != 0; });
  double keep_stress[6 * kMaxLanePoints * kLanes], keep_history[kMaxLanePoints * kLanes];
  const std::size_t ns = 6 * np * static_cast<std::size_t>(count),
                    nhs = nh * np * static_cast<std::size_t>(count);
  if (!all_ok) {
    std::copy(stress, stress + ns, keep_stress);
    std::copy(history, history + nhs, keep_history);
  }
  PointSums u;
  quad_j2_lanes(mat, set.zeta.data(), set.weight.data(), set.points(), nh, set.section.shear_factor,
                count, dt, stress, history, &set.point_failed[np * base], &set.thickness[base], &b,
                &u);
  if (!all_ok)
    for (int l = 0; l < count; ++l) {
      if (b.ok[l]) continue;
      const std::size_t l0 = static_cast<std::size_t>(l) * np;
      std::copy(keep_stress + 6 * l0, keep_stress + 6 * (l0 + np), stress + 6 * l0);
      std::copy(keep_history + nh * l0, keep_history + nh * (l0 + np), history + nh * l0);
    }
  for (int l = 0; l < count; ++l) {
    if (!b.ok[l]) continue;
    const std::size_t ei = base + static_cast<std::size_t>(l);
    double sn[3] = {u.sn[0][l], u.sn[1][l], u.sn[2][l]},
           sm[3] = {u.sm[0][l], u.sm[1][l], u.sm[2][l]}, sq[2] = {u.sq[0][l], u.sq[1][l]};
    Through th;
    through_tail(set, ei, sn, sm, sq, u.work[l], u.dzz[l], u.w_active[l], u.newly[l] != 0, th);
    set.internal_energy[ei] += b.area_mid[l] * th.work;
    b.put(l, th);
    b.go[l] = !th.all_failed;
  }
}

// Whether a batch may take the lane path of the direct J2 return: no failed point yet.
inline bool batch_unfailed(const ShellSet& set, std::size_t base, int count) {
  const std::size_t np = static_cast<std::size_t>(set.points());
  const unsigned char* f = &set.point_failed[base * np];
  unsigned char any = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count) * np; ++i)
    any |= f[i];
  return any == 0;
}

// The stages as loops over a batch's lanes (and quad_j2_lanes above), in functions of their own so
// that the arrays they touch are known not to overlap (restrict): the compiler vectorises these
// loops. Each is compiled for AVX2 and for the build's own target, chosen when the program loads
// (target_clones): a baseline x86-64 build, whose SSE2 cannot select on 64-bit masks, still
// runs them vectorised on a machine with AVX2, with the same results.
template <bool Warp>
[[gnu::noinline, gnu::flatten, gnu::target_clones("avx2", "default")]] void quad_rates_lanes(
    const NodePointers nodes, const std::int64_t* __restrict conn,
    const LaneFlag* __restrict active, int count, double dt, QuadBatch* __restrict b) {
  for (int l = 0; l < count; ++l) {
    QuadRates o;
    quad_rates<Warp>(nodes, conn + 4 * l, dt, o);
    b->put(l, o);
    b->ok[l] = static_cast<LaneFlag>(o.ok) & active[l];
    b->go[l] = 0;
  }
}

// Forces of a batch's lanes, all of them computed, on the lanes' state in structures of
// arrays (the caller gathers and scatters it: strided groups of 10 or 24 values would not
// vectorise): hourglass resultants Q (in and out), hourglass energy (added to), stable
// step and nodal forces (out); folded[l] is set for a lane whose end-of-step geometry
// folded.
template <bool Warp>
[[gnu::noinline, gnu::flatten, gnu::target_clones("avx2", "default")]] void quad_forces_lanes(
    const QuadConstants k, const NodePointers nodes, const std::int64_t* __restrict conn, int count,
    double dt, const QuadBatch* __restrict b, const double* __restrict thickness,
    double (*__restrict hg)[kLanes], double* __restrict energy, double* __restrict edt,
    double (*__restrict force)[kLanes], LaneFlag* __restrict folded) {
  for (int l = 0; l < count; ++l) {
    QuadRates o;
    b->get(l, o);
    Through th;
    b->get(l, th);
    V3 X[4];
    for (int i = 0; i < 4; ++i)
      X[i] = nodes.at(nodes.x, conn[4 * l + i]);
    double Q[kQuadHourglass], f[24];
    for (int j = 0; j < kQuadHourglass; ++j)
      Q[j] = hg[j][l];
    double e = energy[l], dtl = 0.0;
    const bool area_ok = quad_forces<Warp>(k, X, o, th, thickness[l], dt, Q, e, dtl, f);
    folded[l] = b->go[l] & static_cast<LaneFlag>(!area_ok);
    for (int j = 0; j < kQuadHourglass; ++j)
      hg[j][l] = Q[j];
    energy[l] = e;
    edt[l] = dtl;
#pragma GCC unroll 24
    for (int j = 0; j < 24; ++j)
      force[j][l] = f[j];
  }
}

template <class Policy, bool Warp>
void quad_block(ShellSet& set, const Policy& pol, const NodeData& nodes, double dt,
                Index& first_bad, Index& eroded_count) {
  const Index n = set.size();
  const Index batches = (n + kLanes - 1) / kLanes;
  const QuadConstants k(set);
  const NodePointers np{nodes.x.data(), nodes.v.data(), nodes.w.data()};
  Index bad = std::numeric_limits<Index>::max(), eroded = 0;
#pragma omp parallel for schedule(static) if (n > kParallelElements) reduction(min : bad) \
    reduction(+ : eroded)
  for (Index bi = 0; bi < batches; ++bi) {
    const std::size_t base = static_cast<std::size_t>(bi) * kLanes;
    const int count = static_cast<int>(std::min<Index>(kLanes, n - bi * kLanes));
    // Node numbers as wide as the doubles (the vectoriser takes one lane width per loop).
    std::int64_t conn[4 * kLanes];
    std::copy(&set.connectivity[4 * base], &set.connectivity[4 * base] + 4 * count, conn);
    QuadBatch b;
    // Rates (mid-step geometry) of the active elements.
    LaneFlag active[kLanes];
    for (int l = 0; l < count; ++l)
      active[l] = set.active[base + static_cast<std::size_t>(l)] != 0;
    quad_rates_lanes<Warp>(np, conn, active, count, dt, &b);
    // Through the thickness.
    bool lanes = false;
    if constexpr (std::is_same_v<Policy, OneMaterial<PlaneStressJ2>>) {
      lanes =
          !pol.u.kinematic && set.points() <= kMaxLanePoints && batch_unfailed(set, base, count);
      if (lanes) quad_through_j2(set, pol.u, base, count, dt, b);
    }
    if (!lanes) {
      for (int l = 0; l < count; ++l) {
        if (!b.ok[l]) continue;
        const std::size_t ei = base + static_cast<std::size_t>(l);
        QuadRates o;
        b.get(l, o);
        Through th;
        through_thickness(set, pol, ei, o.r, o.c, o.s, dt, th);
        set.internal_energy[ei] += o.area_mid * th.work;
        b.put(l, th);
        b.go[l] = !th.all_failed;
      }
    }
    // Forces (end-of-step geometry).
    LaneFlag folded[kLanes];
    double hg[kQuadHourglass][kLanes], energy[kLanes], edt[kLanes], force[24][kLanes];
    for (int l = 0; l < count; ++l) {
      const std::size_t ei = base + static_cast<std::size_t>(l);
      for (int j = 0; j < kQuadHourglass; ++j)
        hg[j][l] = set.hourglass[kQuadHourglass * ei + static_cast<std::size_t>(j)];
      energy[l] = set.hourglass_energy[ei];
    }
    quad_forces_lanes<Warp>(k, np, conn, count, dt, &b, &set.thickness[base], hg, energy, edt,
                            force, folded);
    // The state of a lane with forces, and the frame of a lane with rates.
    for (int l = 0; l < count; ++l) {
      const std::size_t ei = base + static_cast<std::size_t>(l);
      const bool go = b.go[l] && !folded[l];
      double* f = &set.force[24 * ei];
      for (int j = 0; j < 24; ++j)
        f[j] = go ? force[j][l] : 0.0;
      if (b.ok[l])
        for (int j = 0; j < 6; ++j)
          set.frame[6 * ei + static_cast<std::size_t>(j)] = b.fr[j][l];
      if (!go) continue;
      for (int j = 0; j < kQuadHourglass; ++j)
        set.hourglass[kQuadHourglass * ei + static_cast<std::size_t>(j)] = hg[j][l];
      set.hourglass_energy[ei] = energy[l];
      set.element_dt[ei] = edt[l];
    }
    for (int l = 0; l < count; ++l) {
      const std::size_t ei = base + static_cast<std::size_t>(l);
      if (!set.active[ei]) continue;
      if (!b.ok[l] || folded[l]) {
        bad = std::min(bad, static_cast<Index>(ei));
        continue;
      }
      // Erosion when every ply (homogeneous: every point) has failed.
      if (erodes(set, ei)) {
        set.active[ei] = 2;
        std::fill(&set.force[24 * ei], &set.force[24 * ei] + 24, 0.0);
        ++eroded;
      }
    }
  }
  first_bad = bad;
  eroded_count = eroded;
}

// Belytschko-Stolarski-Carpenter C0 triangle.
template <class Policy>
bool tri_element(ShellSet& set, const Policy& pol, const NodeData& nodes, std::size_t ei, double dt,
                 double* f) {
  const Index* conn = &set.connectivity[3 * ei];
  V3 X[3], V[3], W[3], Xm[3];
  gather_element<3>(nodes, conn, dt, X, V, W, Xm);
  Frame fm;
  if (!tri_frame(Xm, fm)) return false;
  Local<3> m;
  m.project(fm, Xm, V, W);
  double b1[3], b2[3];
  const double area_mid = tri_b(m.x, m.y, b1, b2);
  if (!(area_mid > 0.0)) return false;
  Rates r{};
  double spin = 0.0;
  plate_rates<3>(m, b1, b2, r, spin);
  spin *= 0.5;
  // e1 runs along side 1-2: the frame turns with it.
  const double sx = m.x[1] - m.x[0], sy = m.y[1] - m.y[0];
  const double frame_spin =
      (sx * (m.vy[1] - m.vy[0]) - sy * (m.vx[1] - m.vx[0])) / (sx * sx + sy * sy);
  TriShear sh;
  tri_shear(m.x, m.y, sh);
  tri_shear_rates(sh, m.vz, m.tx, m.ty, r.g[0], r.g[1]);

  Frame fr;
  if (!tri_frame(X, fr)) return false;
  double cr, sr;
  relative_rotation(spin, frame_spin, dt, cr, sr);
  rates_to_end_frame(r, nullptr, fm, fr);
  Through th;
  through_thickness(set, pol, ei, r, cr, sr, dt, th);
  set.internal_energy[ei] += area_mid * th.work;

  store_frame(fr, &set.frame[6 * ei]);
  if (th.all_failed) return true;
  Local<3> l;
  l.place(fr, X);
  const double area = tri_b(l.x, l.y, b1, b2);
  if (!(area > 0.0)) return false;
  tri_shear(l.x, l.y, sh);
  const double kappa = set.section.shear_factor;
  double fx[3], fy[3], fz[3] = {0, 0, 0}, mx[3], my[3];
  for (int i = 0; i < 3; ++i) {
    fx[i] = area * (b1[i] * th.n[0] + b2[i] * th.n[2]);
    fy[i] = area * (b2[i] * th.n[1] + b1[i] * th.n[2]);
    mx[i] = area * (-b2[i] * th.m[1] - b1[i] * th.m[2]);
    my[i] = area * (b1[i] * th.m[0] + b2[i] * th.m[2]);
  }
  // Transpose of the edge-tangential shear.
  const double qx = area * kappa * th.q[0], qy = area * kappa * th.q[1];
  for (int k = 0; k < 3; ++k) {
    const int i = kTriEdge[k][0], j = kTriEdge[k][1];
    const double sk = qx * sh.ax[k] + qy * sh.ay[k];
    fz[j] += sk * sh.inv_length[k];
    fz[i] -= sk * sh.inv_length[k];
    const double mxk = -0.5 * sh.ty[k] * sk, myk = 0.5 * sh.tx[k] * sk;
    mx[i] += mxk;
    mx[j] += mxk;
    my[i] += myk;
    my[j] += myk;
  }
  to_global<3>(fr, fx, fy, fz, mx, my, f);

  // Stable step: twice the area over the longest side (the smallest altitude).
  set.element_dt[ei] = 2.0 * area / longest_side(X, 3) / set.plate_wave_speed();
  return true;
}

template <class Policy>
void shell_block(ShellSet& set, const Policy& pol, const NodeData& nodes, double dt,
                 SetStepReport& report) {
  const Index n = set.size();
  Index first_bad = std::numeric_limits<Index>::max();
  Index eroded = 0;
  if (set.type == ElementType::kQuad4) {
    if (set.section.warping_correction)
      quad_block<Policy, true>(set, pol, nodes, dt, first_bad, eroded);
    else
      quad_block<Policy, false>(set, pol, nodes, dt, first_bad, eroded);
  } else {
#pragma omp parallel for schedule(static) if (n > kParallelElements) \
    reduction(min : first_bad) reduction(+ : eroded)
    for (Index e = 0; e < n; ++e) {
      const std::size_t ei = static_cast<std::size_t>(e);
      double* f = &set.force[18 * ei];
      if (!set.active[ei]) {
        std::fill(f, f + 18, 0.0);
        continue;
      }
      if (!tri_element(set, pol, nodes, ei, dt, f)) {
        first_bad = std::min(first_bad, e);
        std::fill(f, f + 18, 0.0);
        continue;
      }
      if (erodes(set, ei)) {
        set.active[ei] = 2;
        std::fill(f, f + 18, 0.0);
        ++eroded;
      }
    }
  }
  report.failed = first_bad == std::numeric_limits<Index>::max() ? -1 : first_bad;
  report.eroded = eroded;
  if (eroded > 0) {
    // Serial and in element order, so the booked energy does not depend on threads.
    for (Index e = 0; e < n; ++e) {
      const std::size_t ei = static_cast<std::size_t>(e);
      if (set.active[ei] != 2) continue;
      set.active[ei] = 0;
      set.element_dt[ei] = std::numeric_limits<double>::infinity();
      report.eroded_energy += set.internal_energy[ei] + set.hourglass_energy[ei];
    }
  }
}

}  // namespace

SetStepReport ShellSet::internal_forces(const NodeData& nd, double dt) {
  SetStepReport report;
  if (!layered()) {
    std::visit(
        [&](const auto& u) {
          using U = std::decay_t<decltype(u)>;
          const OneMaterial<U> pol{u};
          shell_block(*this, pol, nd, dt, report);
        },
        plane_stress[0]);
  } else {
    const PlyMaterials pol{*this};
    shell_block(*this, pol, nd, dt, report);
  }
  if (report.failed >= 0) {
    // A NaN position or velocity shows in the element's nodes.
    const Index* conn = nodes(report.failed);
    bool nan = false;
    for (int i = 0; i < nodes_per_element(); ++i)
      for (int d = 0; d < 3; ++d)
        nan = nan || std::isnan(nd.x(d, conn[i])) || std::isnan(nd.v(d, conn[i])) ||
              std::isnan(nd.w(d, conn[i]));
    report.nan = nan;
  }
  return report;
}

ShellRates shell_strain_rates(const ShellSet& set, Index e, const Vec3Array& xs,
                              const Vec3Array& vs, const Vec3Array& ws) {
  const int nn = set.nodes_per_element();
  const Index* conn = set.nodes(e);
  V3 X[4], V[4], W[4];
  for (int i = 0; i < nn; ++i) {
    X[i] = {xs(0, conn[i]), xs(1, conn[i]), xs(2, conn[i])};
    V[i] = {vs(0, conn[i]), vs(1, conn[i]), vs(2, conn[i])};
    W[i] = {ws(0, conn[i]), ws(1, conn[i]), ws(2, conn[i])};
  }
  Frame fr;
  const bool quad = nn == 4;
  if (!(quad ? quad_frame(X, fr) : tri_frame(X, fr))) return {};
  V3 c{0, 0, 0};
  for (int i = 0; i < nn; ++i)
    c = c + (1.0 / nn) * X[i];
  double x[4], y[4], z[4], vx[4], vy[4], vz[4], tx[4], ty[4];
  for (int i = 0; i < nn; ++i) {
    const V3 l = to_local(fr, X[i] - c), v = to_local(fr, V[i]);
    x[i] = l.x;
    y[i] = l.y;
    z[i] = l.z;
    vx[i] = v.x;
    vy[i] = v.y;
    vz[i] = v.z;
    tx[i] = dot(fr.e1, W[i]);
    ty[i] = dot(fr.e2, W[i]);
  }
  double b1[4], b2[4];
  const double area = quad ? quad_b(x, y, b1, b2) : tri_b(x, y, b1, b2);
  double em[3] = {0, 0, 0}, k[3] = {0, 0, 0}, g[2] = {0, 0};
  for (int i = 0; i < nn; ++i) {
    em[0] += b1[i] * vx[i];
    em[1] += b2[i] * vy[i];
    em[2] += b2[i] * vx[i] + b1[i] * vy[i];
    k[0] += b1[i] * ty[i];
    k[1] -= b2[i] * tx[i];
    k[2] += b2[i] * ty[i] - b1[i] * tx[i];
    if (quad) {
      g[0] += b1[i] * vz[i] + 0.25 * ty[i];
      g[1] += b2[i] * vz[i] - 0.25 * tx[i];
    }
  }
  if (quad && set.section.warping_correction) {
    double c1[4], c2[4], rx[4], ry[4];
    quad_bc(x, y, area, quad_warp(z), c1, c2);
    Drill d;
    d.set(x, y);
    std::copy(vx, vx + 4, rx);
    std::copy(vy, vy + 4, ry);
    d.project(rx, ry);
    for (int i = 0; i < 4; ++i) {
      k[0] += c1[i] * rx[i];
      k[1] += c2[i] * ry[i];
      k[2] += c2[i] * rx[i] + c1[i] * ry[i];
    }
  }
  if (!quad) {
    TriShear sh;
    tri_shear(x, y, sh);
    tri_shear_rates(sh, vz, tx, ty, g[0], g[1]);
  }
  Mat3 F;
  F << fr.e1.x, fr.e2.x, fr.e3.x, fr.e1.y, fr.e2.y, fr.e3.y, fr.e1.z, fr.e2.z, fr.e3.z;
  const auto global = [&](double xx, double yy, double xy) {
    Mat3 L;
    L << xx, xy, 0, xy, yy, 0, 0, 0, 0;
    const Mat3 G = F * L * F.transpose();
    Sym6 s;
    s << G(0, 0), G(1, 1), G(2, 2), G(0, 1), G(1, 2), G(0, 2);
    return s;
  };
  ShellRates out;
  out.membrane = global(em[0], em[1], 0.5 * em[2]);
  out.curvature = global(k[0], k[1], 0.5 * k[2]);
  out.transverse_shear = Vec3(g[0] * fr.e1.x + g[1] * fr.e2.x, g[0] * fr.e1.y + g[1] * fr.e2.y,
                              g[0] * fr.e1.z + g[1] * fr.e2.z);
  return out;
}

}  // namespace plunge
