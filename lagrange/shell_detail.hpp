#pragma once
// Inline kernels of the shell elements (lagrange/shell.hpp), shared by the set's step
// kernel and its test helpers: local frames, one-point strain operators and the rotation
// of local stresses (the plane-stress point updates are in lagrange/shell_plane_stress.hpp).
#include <cmath>

namespace plunge::shell_detail {

struct V3 {
  double x, y, z;
};
[[gnu::always_inline]] inline V3 operator-(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline V3 operator+(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[gnu::always_inline]] inline V3 operator*(double s, const V3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
[[gnu::always_inline]] inline double dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Orthonormal local frame; returns false for a degenerate element.
struct Frame {
  V3 e1, e2, e3;
};

// Quadrilateral: normal from the cross product of the diagonals, e1 along the bisector of
// the diagonals (d1 / |d1| - d2 / |d2|): both diagonals are normal to e3, so e1 is in the
// plane, and the frame does not depend on which node is first.
// Without a branch (the batched kernel computes it in SIMD lanes): a degenerate element
// gets a frame of infinities or NaNs, and false.
[[gnu::always_inline]] inline bool quad_frame(const V3 x[4], Frame& f) {
  const V3 d1 = x[2] - x[0], d2 = x[3] - x[1];
  const V3 n = cross(d1, d2);
  const double nn = std::sqrt(dot(n, n)), l1 = std::sqrt(dot(d1, d1)), l2 = std::sqrt(dot(d2, d2));
  f.e3 = (1.0 / nn) * n;
  const V3 b = (1.0 / l1) * d1 - (1.0 / l2) * d2;
  f.e1 = (1.0 / std::sqrt(dot(b, b))) * b;
  f.e2 = cross(f.e3, f.e1);
  return (nn > 0.0) & (l1 > 0.0) & (l2 > 0.0);
}

// Triangle: e1 along side 1-2, e3 the normal.
inline bool tri_frame(const V3 x[3], Frame& f) {
  const V3 a = x[1] - x[0], b = x[2] - x[0];
  const V3 n = cross(a, b);
  const double nn = std::sqrt(dot(n, n)), la = std::sqrt(dot(a, a));
  if (!(nn > 0.0) || !(la > 0.0)) return false;
  f.e3 = (1.0 / nn) * n;
  f.e1 = (1.0 / la) * a;
  f.e2 = cross(f.e3, f.e1);
  return true;
}

[[gnu::always_inline]] inline V3 to_local(const Frame& f, const V3& a) {
  return {dot(f.e1, a), dot(f.e2, a), dot(f.e3, a)};
}

// One-point derivatives of the bilinear quad at its centre in local coordinates
// (Belytschko-Lin-Tsay): B1 = dN/dx, B2 = dN/dy; exact mean gradient of linear fields on
// any quad. Returns the area.
[[gnu::always_inline]] inline double quad_b(const double x[4], const double y[4], double b1[4],
                                            double b2[4]) {
  const double area = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) + (x[1] - x[3]) * (y[2] - y[0]));
  const double s = 0.5 / area;
  b1[0] = s * (y[1] - y[3]);
  b1[1] = s * (y[2] - y[0]);
  b1[2] = s * (y[3] - y[1]);
  b1[3] = s * (y[0] - y[2]);
  b2[0] = s * (x[3] - x[1]);
  b2[1] = s * (x[0] - x[2]);
  b2[2] = s * (x[1] - x[3]);
  b2[3] = s * (x[2] - x[0]);
  return area;
}

// Belytschko-Wong-Chiang (1992) eq. 30: the curvature a warped element gets from its
// in-plane velocities, kappa_xx += Bc1 . vx, kappa_yy += Bc2 . vy,
// 2 kappa_xy += Bc2 . vx + Bc1 . vy, with Bc = 2 z_gamma / A^2 times the coordinate
// differences below; z_gamma = h . z / 4 is the warp of the nodes off the local plane (for
// the diagonal frame z = z_gamma h exactly, h = (1, -1, 1, -1)).
[[gnu::always_inline]] inline double quad_warp(const double z[4]) {
  return 0.25 * (z[0] - z[1] + z[2] - z[3]);
}
[[gnu::always_inline]] inline void quad_bc(const double x[4], const double y[4], double area,
                                           double zg, double c1[4], double c2[4]) {
  const double s = 2.0 * zg / (area * area);
  c1[0] = s * (x[0] - x[2]);
  c1[1] = s * (x[3] - x[1]);
  c1[2] = s * (x[2] - x[0]);
  c1[3] = s * (x[1] - x[3]);
  c2[0] = s * (y[0] - y[2]);
  c2[1] = s * (y[3] - y[1]);
  c2[2] = s * (y[2] - y[0]);
  c2[3] = s * (y[1] - y[3]);
}

// Constant-strain triangle derivatives in local coordinates. Returns the area.
inline double tri_b(const double x[3], const double y[3], double b1[3], double b2[3]) {
  const double area = 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
  const double s = 0.5 / area;
  b1[0] = s * (y[1] - y[2]);
  b1[1] = s * (y[2] - y[0]);
  b1[2] = s * (y[0] - y[1]);
  b2[0] = s * (x[2] - x[1]);
  b2[1] = s * (x[0] - x[2]);
  b2[2] = s * (x[1] - x[0]);
  return area;
}

// Edge-tangential transverse shear of the triangle: on side k from node i to node j
// (k = 0: 1-2, 1: 2-3, 2: 3-1) the tangential shear is
//   g_k = (w_j - w_i) / L_k + (beta_i + beta_j) / 2 . t_k,   beta = (theta_y, -theta_x),
// exact for linear w and constant beta and zero for every Kirchhoff field of constant
// curvature (w quadratic, beta = -grad w linear). The element's constant shear is their
// least-squares fit, gamma = sum_k a_k g_k with a_k = (sum_j t_j t_j^T)^-1 t_k.
struct TriShear {
  double inv_length[3];
  double tx[3], ty[3];  // unit tangents
  double ax[3], ay[3];  // a_k
};
inline constexpr int kTriEdge[3][2] = {{0, 1}, {1, 2}, {2, 0}};
inline void tri_shear(const double x[3], const double y[3], TriShear& s) {
  double mxx = 0.0, mxy = 0.0, myy = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double dx = x[kTriEdge[k][1]] - x[kTriEdge[k][0]];
    const double dy = y[kTriEdge[k][1]] - y[kTriEdge[k][0]];
    const double il = 1.0 / std::sqrt(dx * dx + dy * dy);
    s.inv_length[k] = il;
    s.tx[k] = dx * il;
    s.ty[k] = dy * il;
    mxx += s.tx[k] * s.tx[k];
    mxy += s.tx[k] * s.ty[k];
    myy += s.ty[k] * s.ty[k];
  }
  const double id = 1.0 / (mxx * myy - mxy * mxy);
  for (int k = 0; k < 3; ++k) {
    s.ax[k] = id * (myy * s.tx[k] - mxy * s.ty[k]);
    s.ay[k] = id * (mxx * s.ty[k] - mxy * s.tx[k]);
  }
}
inline void tri_shear_rates(const TriShear& s, const double vz[3], const double tx[3],
                            const double ty[3], double& gxz, double& gyz) {
  gxz = 0.0;
  gyz = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int i = kTriEdge[k][0], j = kTriEdge[k][1];
    const double g = (vz[j] - vz[i]) * s.inv_length[k] +
                     0.5 * ((ty[i] + ty[j]) * s.tx[k] - (tx[i] + tx[j]) * s.ty[k]);
    gxz += s.ax[k] * g;
    gyz += s.ay[k] * g;
  }
}

// In-plane rotation of a local tensor (Voigt xx, yy, zz, xy, yz, zx) by the angle with
// cosine c and sine s about the normal: sigma <- R sigma R^T; the transverse shear
// (zx, yz) turns as a vector.
[[gnu::always_inline]] inline void rotate_in_plane(double* t, double c, double s) {
  const double xx = t[0], yy = t[1], xy = t[3], zx = t[5], yz = t[4];
  const double cc = c * c, ss = s * s, cs = c * s;
  t[0] = cc * xx + ss * yy - 2.0 * cs * xy;
  t[1] = ss * xx + cc * yy + 2.0 * cs * xy;
  t[3] = cs * (xx - yy) + (cc - ss) * xy;
  t[5] = c * zx - s * yz;
  t[4] = s * zx + c * yz;
}

}  // namespace plunge::shell_detail
