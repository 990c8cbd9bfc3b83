#pragma once
// Plane-stress point updates of the shell materials (lagrange/shell.hpp): each takes a
// point's stress (Voigt xx, yy, zz, xy, yz, zx, local frame), history and in-plane strain
// increment (de[2] ignored on entry) and returns the stress with sigma_zz = 0 and the
// thickness strain increment in de[2]. One update type per material model, chosen once per
// material when the section is set up (plane_stress_model), so the point loop makes no
// per-point choice of algorithm:
//   Elastic                            closed form (the elastic thickness strain);
//   ElasticPlastic, rate independent   direct plane-stress J2 return (PlaneStressJ2);
//   ElasticPlastic, Cowper-Symonds     the generic iteration over the 3-D update
//                                      (its yield stress depends on the thickness strain
//                                      rate, which the direct return does not know).
// The constants each update needs are computed once here, not per point.
#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "materials/registry.hpp"

namespace plunge {

// Linear elastic: the thickness strain that zeroes sigma_zz is explicit.
struct PlaneStressElastic {
  double mu = 0.0, lambda = 0.0, modulus = 0.0;  // modulus = lambda + 2 mu
  explicit PlaneStressElastic(const IsotropicElasticity& m)
      : mu(m.shear_modulus()), lambda(m.lame_lambda()), modulus(m.wave_modulus()) {}
  void update(double* s, double* /*h*/, double de[6], double /*dt*/) const {
    de[2] = -(s[2] + lambda * (de[0] + de[1])) / modulus;
    const double tr = de[0] + de[1] + de[2];
    for (int i = 0; i < 3; ++i)
      s[i] += lambda * tr + 2.0 * mu * de[i];
    for (int i = 3; i < 6; ++i)
      s[i] += 2.0 * mu * de[i];
  }
  int history_size() const { return 0; }
  double* back_stress(double* /*h*/) const { return nullptr; }
  bool failed(const double* /*h*/) const { return false; }
};

// Any 3-D material: the thickness strain increment de[2] is iterated until sigma_zz = 0.
// The first guess is exact for an elastic step (lambda, lambda + 2 mu of the material); a
// plastic step continues with secant steps on the monotone function sigma_zz(de_zz), kept
// inside the bracket found so far. Converged when |sigma_zz| is below
// kPlaneStressTolerance of the other stress components.
inline constexpr double kPlaneStressTolerance = 1e-10;
template <class M>
struct IteratedPlaneStress {
  M m;
  double lambda = 0.0, modulus = 0.0;
  explicit IteratedPlaneStress(const M& material)
      : m(material), lambda(material.lame_lambda()), modulus(material.wave_modulus()) {}
  void update(double* s, double* h, double de[6], double dt) const {
    constexpr int nh = M::kHistory;
    static_assert(nh > 0, "a material without history has a closed-form plane-stress update");
    double s0[6], h0[nh];
    std::copy(s, s + 6, s0);
    std::copy(h, h + nh, h0);
    double x = -(s[2] + lambda * (de[0] + de[1])) / modulus;
    de[2] = x;
    m.update(s, h, de, dt);
    const auto converged = [&](double f) {
      const double scale =
          std::abs(s[0]) + std::abs(s[1]) + std::abs(s[3]) + std::abs(s[4]) + std::abs(s[5]);
      return std::abs(f) <= kPlaneStressTolerance * scale;
    };
    double f = s[2];
    if (converged(f)) return;
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
    double x_prev = x, f_prev = f;
    (f > 0.0 ? hi : lo) = x;
    x = x - f / modulus;  // elastic slope first: the plastic one is a little below it
    for (int it = 0; it < 50; ++it) {
      std::copy(s0, s0 + 6, s);
      std::copy(h0, h0 + nh, h);
      de[2] = x;
      m.update(s, h, de, dt);
      f = s[2];
      if (converged(f)) break;
      (f > 0.0 ? hi : lo) = x;
      const double slope = (f - f_prev) / (x - x_prev);
      double next = slope > 0.0 && std::isfinite(slope) ? x - f / slope : x - f / modulus;
      if (!(next > lo && next < hi) && std::isfinite(lo) && std::isfinite(hi))
        next = 0.5 * (lo + hi);
      x_prev = x;
      f_prev = f;
      x = next;
    }
  }
  int history_size() const { return M::kHistory; }
  double* back_stress(double* h) const { return m.back_stress(h); }
  bool failed(const double* h) const { return m.failed(h); }
};

// Rate-independent ElasticPlastic (J2, linear mixed hardening) returned directly in plane
// stress (Simo & Taylor 1986, IJNME 22: 649-670; Simo & Hughes 1998, Computational
// Inelasticity, ch. 3): the backward-Euler equations the 3-D radial return solves, with
// sigma_zz = 0 imposed on the total thickness strain, reduce to one scalar equation for the
// plastic multiplier g (de_p = g xi, xi the deviator of the relative stress). In the
// in-plane relative stress eta = sigma - b (b = alpha - alpha_zz I, the plane-stress image
// of the deviatoric back stress alpha) the sum P = eta_xx + eta_yy scales by 1 / (1 + A g)
// and the difference D = eta_xx - eta_yy and the three shears by 1 / (1 + B g), with
// A = E / (3 (1 - nu)) + 2/3 Hk, B = 2 mu + 2/3 Hk, Hk = (1 - beta) H. With
// sigma_eq^2 = P^2 / 4 + 3 D^2 / 4 + 3 (xy^2 + yz^2 + zx^2) and the hardened yield stress
// Y + beta H (2/3) g sigma_eq the consistency condition is
//   F(g) = sigma_eq(g) (1 - k g) - Y = 0,   k = 2/3 beta H,
// convex and decreasing on [0, 1/k). The root of the same equation with one modulus M for
// A and B, g = (sigma_eq - Y) / (k sigma_eq + M Y), is a lower bound for M = B (the 3-D
// radial return's multiplier; A < B) and close to the root for M the mean of A and B
// weighted by the trial's P and D parts: Newton starts there and, on a convex decreasing
// function, lands between the lower bound and the root after its first step and then
// climbs monotonically. The result equals the converged generic iteration's to that
// iteration's tolerance.
struct PlaneStressJ2 {
  double mu = 0.0, lambda = 0.0, modulus = 0.0;  // modulus = lambda + 2 mu
  double a = 0.0, b = 0.0;                       // A and B above
  double hk = 0.0;                               // 2/3 Hk: back stress per multiplier
  double k = 0.0;                                // 2/3 beta H
  double yield = 0.0, beta_h = 0.0, failure_strain = 0.0;
  bool kinematic = false;
  static constexpr int kNewtonLimit = 30;
  // Newton stops after a step below this fraction of the multiplier: its quadratic
  // convergence leaves an error of about c 1e-14 g, c = |g F'' / (2 F')| (about 0.02 for
  // the plastic strain increments of explicit steps), far below kPlaneStressTolerance.
  static constexpr double kMultiplierTolerance = 1e-7;

  explicit PlaneStressJ2(const ElasticPlastic& m)
      : mu(m.shear_modulus()),
        lambda(m.lame_lambda()),
        modulus(m.wave_modulus()),
        hk(2.0 / 3.0 * (1.0 - m.beta) * m.hardening_modulus),
        k(2.0 / 3.0 * m.beta * m.hardening_modulus),
        yield(m.yield_stress),
        beta_h(m.beta * m.hardening_modulus),
        failure_strain(m.failure_strain),
        kinematic(m.beta < 1.0) {
    a = m.youngs_modulus / (3.0 * (1.0 - m.poissons_ratio)) + hk;
    b = 2.0 * mu + hk;
  }

  // History: [0] equivalent plastic strain, [1..6] back stress alpha (as ElasticPlastic);
  // isotropic hardening keeps no back stress, so its points store the plastic strain only.
  int history_size() const { return kinematic ? 7 : 1; }

  // The update in parts (the batched shell kernel runs each part for a batch of elements):
  // elastic trial, Newton start and steps on the multiplier g, and the return. The trial's
  // values are locals of the caller: stores through s and h could alias the members and
  // would force their reloads.
  struct Trial {
    double x;                             // elastic thickness strain increment
    double txx, tyy, tzz, txy, tyz, tzx;  // trial stress
    double bxx, byy, bxy, byz, bzx;       // plane-stress image of the back stress
    double P, D, exy, eyz, ezx;           // relative stress: sum, difference, shears
    double cp, cd, eq2, Y;                // P and D parts of sigma_eq^2, yield stress
  };
  // Elastic trial with the elastic thickness strain (sigma_zz = 0 to round-off); returns
  // true for an elastic step. Kinematic: whether there is a back stress (a parameter, so
  // that the lanes of the batched kernel need not branch on it).
  bool trial(const double* s, const double* h, const double de[6], Trial& t) const {
    return kinematic ? trial<true>(s, h, de, t) : trial<false>(s, h, de, t);
  }
  template <bool Kinematic>
  bool trial(const double* s, const double* h, const double de[6], Trial& t) const {
    const double mu2 = 2.0 * mu, lam = lambda;
    t.Y = yield + beta_h * h[0];
    t.x = -(s[2] + lam * (de[0] + de[1])) / modulus;
    const double ltr = lam * (de[0] + de[1] + t.x);
    t.txx = s[0] + (ltr + mu2 * de[0]);
    t.tyy = s[1] + (ltr + mu2 * de[1]);
    t.tzz = s[2] + (ltr + mu2 * t.x);
    t.txy = s[3] + mu2 * de[3];
    t.tyz = s[4] + mu2 * de[4];
    t.tzx = s[5] + mu2 * de[5];
    t.bxx = t.byy = t.bxy = t.byz = t.bzx = 0.0;
    if constexpr (Kinematic) {
      t.bxx = h[1] - h[3];
      t.byy = h[2] - h[3];
      t.bxy = h[4];
      t.byz = h[5];
      t.bzx = h[6];
    }
    const double exx = t.txx - t.bxx, eyy = t.tyy - t.byy;
    t.exy = t.txy - t.bxy;
    t.eyz = t.tyz - t.byz;
    t.ezx = t.tzx - t.bzx;
    t.P = exx + eyy;
    t.D = exx - eyy;
    t.cp = 0.25 * t.P * t.P;
    t.cd = 0.75 * t.D * t.D + 3.0 * (t.exy * t.exy + t.eyz * t.eyz + t.ezx * t.ezx);
    t.eq2 = t.cp + t.cd;
    return t.eq2 <= t.Y * t.Y;
  }
  // Newton's start g and the lower bound `low` of the multiplier.
  void start(const Trial& t, double& g, double& low) const {
    const double eq = std::sqrt(t.eq2);
    low = (eq - t.Y) / (k * eq + b * t.Y);
    g = (eq - t.Y) / (k * eq + (a * t.cp + b * t.cd) / t.eq2 * t.Y);
  }
  // One Newton step on g from the trial's cp, cd and Y; returns false once converged.
  bool newton(double cp, double cd, double Y, double low, double& g) const {
    const double A = a, B = b, K = k;
    const double fp = 1.0 / (1.0 + A * g), fd = 1.0 / (1.0 + B * g);
    const double sp = cp * fp * fp, sd = cd * fd * fd;
    const double se2 = sp + sd, se = std::sqrt(se2);
    // F / F' with F' = sigma_eq' (1 - k g) - k sigma_eq, sigma_eq sigma_eq' = -(A sp fp +
    // B sd fd), both taken times sigma_eq (one division less).
    const double step =
        (se * (1.0 - K * g) - Y) * se / (-(A * sp * fp + B * sd * fd) * (1.0 - K * g) - K * se2);
    g = std::max(g - step, low);
    return std::abs(step) > kMultiplierTolerance * g;
  }
  // The elastic step's stress (t the trial of an elastic step).
  static void keep_trial(const Trial& t, double* s, double de[6]) {
    s[0] = t.txx;
    s[1] = t.tyy;
    s[2] = t.tzz;
    s[3] = t.txy;
    s[4] = t.tyz;
    s[5] = t.tzx;
    de[2] = t.x;
  }
  // The return with the converged multiplier g: stress, history and thickness strain.
  void finish(const Trial& t, double g, double* s, double* h, double de[6]) const {
    if (kinematic)
      finish<true>(t, g, s, h, de);
    else
      finish<false>(t, g, s, h, de);
  }
  template <bool Kinematic>
  void finish(const Trial& t, double g, double* s, double* h, double de[6]) const {
    const double fp = 1.0 / (1.0 + a * g), fd = 1.0 / (1.0 + b * g);
    const double Pn = t.P * fp, Dn = t.D * fd;
    const double nxx = 0.5 * (Pn + Dn), nyy = 0.5 * (Pn - Dn);
    const double nxy = t.exy * fd, nyz = t.eyz * fd, nzx = t.ezx * fd;
    const double se = std::sqrt(t.cp * fp * fp + t.cd * fd * fd);
    const double pz = -Pn / 3.0;  // xi_zz
    h[0] += 2.0 / 3.0 * g * se;
    if constexpr (Kinematic) {
      // alpha grows by hk g dev(eta).
      const double c = hk * g;
      h[1] += c * (nxx + pz);
      h[2] += c * (nyy + pz);
      h[3] += c * pz;
      h[4] += c * nxy;
      h[5] += c * nyz;
      h[6] += c * nzx;
    }
    // sigma = eta + b, b grown by hk g eta.
    const double grow = 1.0 + hk * g;
    s[0] = grow * nxx + t.bxx;
    s[1] = grow * nyy + t.byy;
    s[2] = 0.0;
    s[3] = grow * nxy + t.bxy;
    s[4] = grow * nyz + t.byz;
    s[5] = grow * nzx + t.bzx;
    // Total thickness strain: the elastic one that balances the plastic de_p,zz = g xi_zz
    // (incompressible flow) plus that plastic one.
    de[2] = t.x + 2.0 * mu / modulus * g * pz;
  }
  void update(double* s, double* h, double de[6], double /*dt*/) const {
    Trial t;
    if (trial(s, h, de, t)) {
      keep_trial(t, s, de);
      return;
    }
    double g, low;
    start(t, g, low);
    for (int it = 0; it < kNewtonLimit; ++it)
      if (!newton(t.cp, t.cd, t.Y, low, g)) break;
    finish(t, g, s, h, de);
  }
  double* back_stress(double* h) const { return kinematic ? h + 1 : nullptr; }
  bool failed(const double* h) const { return h[0] >= failure_strain; }
};

using PlaneStressModel =
    std::variant<PlaneStressElastic, PlaneStressJ2, IteratedPlaneStress<ElasticPlastic>>;

inline PlaneStressModel plane_stress_model(const MaterialModel& model) {
  struct Choose {
    PlaneStressModel operator()(const Elastic& m) const { return PlaneStressElastic(m); }
    PlaneStressModel operator()(const ElasticPlastic& m) const {
      if (m.cowper_symonds_c > 0.0) return IteratedPlaneStress<ElasticPlastic>(m);
      return PlaneStressJ2(m);
    }
  };
  return std::visit(Choose{}, model);
}

}  // namespace plunge
