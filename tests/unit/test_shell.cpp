// Shell elements (issue #3): patch tests to 1e-10 relative (membrane on a distorted flat
// mesh with only the boundary nodes prescribed, bending on a parallelogram mesh, both for
// quadrilaterals and triangles), rigid-body rotation without strain, energy of the stress
// update, plane stress after plastic flow, plies and erosion, the stable step covering
// every element mode, and the normal check of `plunge check`.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "core/mesh_generators.hpp"
#include "lagrange/build.hpp"
#include "lagrange/shell.hpp"
#include "run_helper.hpp"

namespace plunge {
namespace {

CaseTree tree_from(const std::string& yaml) {
  CaseTree tree;
  tree.path = "shell.yaml";
  const Config root(YAML::Load(yaml), std::make_shared<const std::string>("shell.yaml"), "");
  for (const auto& [key, where] : root.keys())
    tree.sections.emplace_back(key, root.at(key));
  return tree;
}

Structure build(const MeshData& mesh, const std::string& yaml) {
  CheckList checks;
  return build_structure(mesh, tree_from(yaml), *UnitSystem::find("SI"), checks);
}

// Each quad split into two triangles, the diagonal alternating, node order kept (normals
// unchanged).
MeshData triangulate(MeshData mesh) {
  ElementBlock& b = mesh.blocks.at(0);
  ElementBlock t;
  t.type = ElementType::kTri3;
  t.part = b.part;
  t.source = b.source;
  t.source_key = b.source_key;
  for (Index e = 0; e < b.size(); ++e) {
    const Index* n = b.nodes(e);
    const std::array<std::array<int, 3>, 2> split =
        e % 2 == 0 ? std::array<std::array<int, 3>, 2>{{{0, 1, 2}, {0, 2, 3}}}
                   : std::array<std::array<int, 3>, 2>{{{0, 1, 3}, {1, 2, 3}}};
    for (const auto& s : split) {
      for (int i : s)
        t.connectivity.push_back(n[i]);
      t.ids.push_back(static_cast<long long>(t.ids.size()) + 1);
    }
  }
  b = t;
  return mesh;
}

std::vector<char> edge_nodes(const MeshData& mesh, const std::string& name) {
  std::vector<char> on(static_cast<std::size_t>(mesh.node_count()), 0);
  for (const char* side : {"xmin", "xmax", "ymin", "ymax"})
    for (Index n : mesh.node_sets.at(name + "." + side))
      on[static_cast<std::size_t>(n)] = 1;
  return on;
}

const ShellSet& shell(const Structure& st, std::size_t i = 0) {
  return dynamic_cast<const ShellSet&>(*st.sets.at(i));
}

Sym6 voigt(const Mat3& m) {
  return (Sym6() << m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(1, 2), m(0, 2)).finished();
}

// ------------------------------------------------------------------ membrane patch test
struct PatchCase {
  const char* name;
  const char* materials;
  bool triangles;
};

class ShellMembranePatch : public ::testing::TestWithParam<PatchCase> {};

// Only the boundary nodes follow the linear velocity field v = A X (stretch, shear and
// spin in the plane, about 1 % strain); the interior nodes are free in all six degrees of
// freedom. The discrete solution must be the homogeneous deformation: interior nodes on
// x = (I + t A) X, the same stress in every element, the strain rate sym(A (I + t A)^-1).
// Reference: the exact homogeneous motion; tolerance 1e-10 relative (issue #3).
TEST_P(ShellMembranePatch, DistortedMeshReproducesHomogeneousMembraneStrain) {
  const PatchCase& pc = GetParam();
  MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 0.8, 0), {4, 4}, {1, 1}, "patch", "patch");
  const std::vector<char> boundary = edge_nodes(mesh, "patch");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);  // up to 20 % of the element size
  for (Index n = 0; n < mesh.node_count(); ++n)
    if (!boundary[static_cast<std::size_t>(n)]) mesh.x.col(n) += Vec3(u(rng), u(rng), 0.0);
  if (pc.triangles) mesh = triangulate(mesh);
  Structure st = build(mesh, std::string("parts: {patch: {material: m, section: s}}\n") +
                                 "materials: " + pc.materials +
                                 "\nsections: {s: {type: shell, thickness: 0.01}}\n");
  Mat3 A;
  A << 2.0, 0.7, 0.0, -0.3, -1.0, 0.0, 0.0, 0.0, 0.0;
  A *= 10.0;  // 1/s
  const double t_end = 1e-3;
  for (Index n = 0; n < st.nodes.size(); ++n) {
    const Vec3 v = A * st.nodes.x0.col(n);
    st.nodes.v.col(n) = v;
    if (boundary[static_cast<std::size_t>(n)])
      for (int i = 0; i < 3; ++i)
        st.constraints.prescribe(
            n, {Vec3::Unit(i), PrescribedQuantity::kVelocity, Curve::constant(v[i])});
  }
  st.constraints.finalize(st.nodes);
  st.compute_forces(0.0, 0.0);
  st.correct(0.0, 0.0);
  const double dt = 0.5 * st.stable_step(0.0).dt;
  const int steps = static_cast<int>(std::ceil(t_end / dt));
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double h = t_end / steps;
    st.predict(t, h);
    st.compute_forces(t + h, h);
    st.correct(t + h, h);
    t += h;
  }

  double max_u = 0.0, max_err = 0.0;
  for (Index n = 0; n < st.nodes.size(); ++n) {
    const Vec3 X = st.nodes.x0.col(n);
    max_u = std::max(max_u, (t * A * X).norm());
    if (!boundary[static_cast<std::size_t>(n)])
      max_err = std::max(max_err, (st.nodes.x.col(n) - (X + t * A * X)).norm());
  }
  EXPECT_LT(max_err / max_u, 1e-10) << "interior nodes leave the homogeneous deformation";

  const ShellSet& s = shell(st);
  const Sym6 s0 = s.mid_surface_stress(0);
  ASSERT_GT(s0.norm(), 0.0);
  const Mat3 L = A * (Mat3::Identity() + t * A).inverse();
  const Sym6 d_exact = voigt(0.5 * (L + L.transpose()));
  double stress_dev = 0.0, rate_err = 0.0, point_dev = 0.0;
  for (Index e = 0; e < s.size(); ++e) {
    stress_dev = std::max(stress_dev, (s.mid_surface_stress(e) - s0).norm());
    for (int p = 0; p < s.points(); ++p)  // membrane: the same at every point
      point_dev = std::max(point_dev, (s.global_stress(e, p) - s0).norm());
    const ShellRates r = shell_strain_rates(s, e, st.nodes.x, st.nodes.v, st.nodes.w);
    Sym6 d = r.membrane;
    d[kZZ] = d_exact[kZZ];  // the thickness rate is the material's (plane stress)
    rate_err = std::max(rate_err, (d - d_exact).norm());
  }
  EXPECT_LT(stress_dev / s0.norm(), 1e-10) << "element stresses differ";
  EXPECT_LT(point_dev / s0.norm(), 1e-10) << "stresses through the thickness differ";
  EXPECT_LT(rate_err / d_exact.norm(), 1e-10) << "strain rate differs from sym(A (I + tA)^-1)";
  EXPECT_LT(std::abs(s0[kZZ]), 1e-10 * s0.norm()) << "plane stress";
  double hg = 0.0, ie = 0.0, rot = 0.0;
  for (Index e = 0; e < s.size(); ++e) {
    hg += std::abs(s.hourglass_energy[static_cast<std::size_t>(e)]);
    ie += std::abs(s.internal_energy[static_cast<std::size_t>(e)]);
  }
  for (Index n = 0; n < st.nodes.size(); ++n)
    rot = std::max(rot, std::abs(st.nodes.x(2, n)));
  EXPECT_LT(hg, 1e-10 * ie) << "hourglass energy in a linear field";
  EXPECT_LT(rot, 1e-10 * max_u) << "the flat patch left its plane";
}

INSTANTIATE_TEST_SUITE_P(
    Shell, ShellMembranePatch,
    ::testing::Values(
        PatchCase{"ElasticQuads",
                  "{m: {model: elastic, density: 7850, youngs_modulus: 210.0e9, poissons_ratio: "
                  "0.3}}",
                  false},
        PatchCase{"PlasticQuads",
                  "{m: {model: elastic_plastic, density: 2700, youngs_modulus: 70.0e9, "
                  "poissons_ratio: 0.33, yield_stress: 50.0e6, hardening_modulus: 500.0e6, "
                  "hardening: mixed, beta: 0.5}}",
                  false},
        PatchCase{"ElasticTriangles",
                  "{m: {model: elastic, density: 7850, youngs_modulus: 210.0e9, poissons_ratio: "
                  "0.3}}",
                  true},
        PatchCase{"PlasticTriangles",
                  "{m: {model: elastic_plastic, density: 2700, youngs_modulus: 70.0e9, "
                  "poissons_ratio: 0.33, yield_stress: 50.0e6, hardening_modulus: 500.0e6}}",
                  true}),
    [](const ::testing::TestParamInfo<PatchCase>& p) { return std::string(p.param.name); });

// ------------------------------------------------------------------ bending patch test
class ShellBendingPatch : public ::testing::TestWithParam<bool> {};

// Constant curvature rates (kx, ky, kxy) on every node, w = (kx x^2 + ky y^2 + 2 kxy x y)
// / 2 with the Kirchhoff rotations: every element has the exact curvature and no
// transverse shear, every element the same moments, and the interior nodes are in
// equilibrium (their forces and moments vanish). Quadrilaterals on a mesh of equal
// parallelograms (the one-point quad is exact there), triangles on a distorted mesh (the
// edge-tangential shear is exact for any shape). Reference: the constant-curvature plate;
// tolerance 1e-10 relative (issue #3).
TEST_P(ShellBendingPatch, ConstantCurvature) {
  const bool triangles = GetParam();
  MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 0.8, 0), {4, 4}, {1, 1}, "patch", "patch");
  const std::vector<char> boundary = edge_nodes(mesh, "patch");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Index n = 0; n < mesh.node_count(); ++n) {
    mesh.x(0, n) += 0.35 * mesh.x(1, n);  // parallelograms
    if (triangles && !boundary[static_cast<std::size_t>(n)])
      mesh.x.col(n) += Vec3(u(rng), u(rng), 0.0);
  }
  if (triangles) mesh = triangulate(mesh);
  Structure st = build(mesh,
                       "parts: {patch: {material: m, section: s}}\n"
                       "materials: {m: {model: elastic, density: 7850, youngs_modulus: 210.0e9, "
                       "poissons_ratio: 0.3}}\n"
                       "sections: {s: {type: shell, thickness: 0.02}}\n");
  const double kx = 0.3, ky = -0.2, kxy = 0.15;
  // A step so short that the geometry change it makes is below the tolerance: the test is
  // of the linear response.
  const double dt = 1e-14;
  for (Index n = 0; n < st.nodes.size(); ++n) {
    const double x = st.nodes.x0(0, n), y = st.nodes.x0(1, n);
    st.nodes.v.col(n) = Vec3(0, 0, 0.5 * (kx * x * x + ky * y * y + 2.0 * kxy * x * y));
    st.nodes.w.col(n) = Vec3(ky * y + kxy * x, -(kx * x + kxy * y), 0.0);
    st.nodes.x.col(n) = st.nodes.x0.col(n) + dt * st.nodes.v.col(n);
  }
  st.compute_forces(dt, dt);

  const ShellSet& s = shell(st);
  Mat3 K;
  K << -kx, -kxy, 0, -kxy, -ky, 0, 0, 0, 0;  // curvature rate, d theta_y / dx = -kx
  const Sym6 k_exact = voigt(K);
  Sym6 n0, m0;
  s.resultants(0, n0, m0);
  ASSERT_GT(m0.norm(), 0.0);
  double k_err = 0.0, shear = 0.0, m_dev = 0.0, n_max = 0.0;
  for (Index e = 0; e < s.size(); ++e) {
    const ShellRates r = shell_strain_rates(s, e, st.nodes.x0, st.nodes.v, st.nodes.w);
    k_err = std::max(k_err, (r.curvature - k_exact).norm());
    shear = std::max(shear, r.transverse_shear.norm());
    Sym6 n, m;
    s.resultants(e, n, m);
    m_dev = std::max(m_dev, (m - m0).norm());
    n_max = std::max(n_max, n.norm());
  }
  EXPECT_LT(k_err / k_exact.norm(), 1e-10) << "curvature rate";
  EXPECT_LT(shear / k_exact.norm(), 1e-10) << "spurious transverse shear (per unit length)";
  EXPECT_LT(m_dev / m0.norm(), 1e-10) << "element moments differ";
  // Membrane and shear forces against the moments over the element size (0.2).
  EXPECT_LT(n_max * 0.2 / m0.norm(), 1e-10) << "membrane or shear forces in pure bending";

  double f_in = 0.0, m_in = 0.0, f_out = 0.0, m_out = 0.0;
  for (Index n = 0; n < st.nodes.size(); ++n) {
    const double f = st.nodes.f.col(n).norm(), m = st.nodes.moment.col(n).norm();
    if (boundary[static_cast<std::size_t>(n)]) {
      f_out = std::max(f_out, f);
      m_out = std::max(m_out, m);
    } else {
      f_in = std::max(f_in, f);
      m_in = std::max(m_in, m);
    }
  }
  ASSERT_GT(m_out, 0.0);
  EXPECT_LT(m_in / m_out, 1e-10) << "interior nodal moments";
  EXPECT_LT(f_in * 0.2 / m_out, 1e-10) << "interior nodal forces (times the element size)";
}

INSTANTIATE_TEST_SUITE_P(Shell, ShellBendingPatch, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return std::string(p.param ? "Triangles" : "ParallelogramQuads");
                         });

// ------------------------------------------------------------------ rigid-body rotation
// A warped quad and a triangle with a stress state (membrane, bending and hourglass from a
// first deformation) turn rigidly by 90 degrees about a skew axis in 400 steps: the chord
// velocities (x(n+1) - x(n)) / dt and the angular velocity that goes with them
// (2 tan(phi / 2) / dt about the axis). Nothing may change in the elements' frames: local
// stresses, hourglass resultants, thickness and internal energy stay as they were, so the
// global stresses turn with the body. Reference: objectivity; tolerance 1e-10 relative.
TEST(ShellRigidRotation, NoStrainAndStressesTurnWithTheBody) {
  MeshData mesh;
  mesh.x.resize(3, 7);
  mesh.x << 0.0, 1.0, 1.1, -0.1, 2.0, 3.0, 2.4,  //
      0.0, 0.0, 0.9, 1.0, 0.0, 0.2, 1.0,         //
      0.05, -0.04, 0.06, -0.05, 0.0, 0.1, -0.1;
  for (int i = 0; i < 7; ++i)
    mesh.node_ids.push_back(i + 1);
  ElementBlock q, t;
  q.type = ElementType::kQuad4;
  q.part = "p";
  q.connectivity = {0, 1, 2, 3};
  q.ids = {1};
  t.type = ElementType::kTri3;
  t.part = "p";
  t.connectivity = {4, 5, 6};
  t.ids = {2};
  mesh.blocks = {q, t};
  Structure st = build(mesh,
                       "parts: {p: {material: m, section: s}}\n"
                       "materials: {m: {model: elastic_plastic, density: 7850, youngs_modulus: "
                       "210.0e9, poissons_ratio: 0.3, yield_stress: 250.0e6, hardening_modulus: "
                       "1.0e9, hardening: kinematic}}\n"
                       "sections: {s: {type: shell, thickness: 0.02}}\n");
  NodeData& nd = st.nodes;
  const double dt = 1e-6;
  // Deformation: a 3-D linear velocity field and nodal rotations (into plasticity).
  Mat3 L;
  L << 300.0, 80.0, -40.0, 20.0, -150.0, 60.0, -30.0, 50.0, 100.0;
  for (int k = 0; k < 30; ++k) {
    for (Index n = 0; n < nd.size(); ++n) {
      nd.v.col(n) = L * nd.x.col(n);
      nd.w.col(n) = Vec3(40.0 * nd.x(1, n), -60.0 * nd.x(0, n), 0.0);
      nd.x.col(n) += dt * nd.v.col(n);
    }
    for (auto& set : st.sets)
      set->internal_forces(nd, dt);
  }
  struct Snapshot {
    std::vector<double> stress, hourglass, thickness;
    std::vector<Sym6> global;
    double energy;
  };
  const auto snapshot = [&](const ShellSet& s) {
    Snapshot out{s.stress, s.hourglass, s.thickness, {}, s.internal_energy[0]};
    for (int p = 0; p < s.points(); ++p)
      out.global.push_back(s.global_stress(0, p));
    return out;
  };
  std::vector<Snapshot> before;
  for (std::size_t i = 0; i < 2; ++i)
    before.push_back(snapshot(shell(st, i)));
  double plastic = 0.0;
  for (std::size_t i = 0; i < 2; ++i)
    plastic = std::max(plastic, shell(st, i).max_plastic_strain(0));
  ASSERT_GT(plastic, 0.0) << "the first deformation should reach plasticity";

  const Vec3 axis = Vec3(1.0, 2.0, 3.0).normalized();
  const int steps = 400;
  const double phi = 0.5 * std::numbers::pi / steps;
  const Mat3 R = Eigen::AngleAxisd(phi, axis).toRotationMatrix();
  const Vec3 centre = nd.x.rowwise().mean();
  for (int k = 0; k < steps; ++k) {
    for (Index n = 0; n < nd.size(); ++n) {
      const Vec3 x1 = centre + R * (nd.x.col(n) - centre);
      nd.v.col(n) = (x1 - nd.x.col(n)) / dt;
      nd.w.col(n) = axis * (2.0 * std::tan(0.5 * phi) / dt);
      nd.x.col(n) = x1;
    }
    for (auto& set : st.sets)
      set->internal_forces(nd, dt);
  }
  const Mat3 Rt = Eigen::AngleAxisd(0.5 * std::numbers::pi, axis).toRotationMatrix();
  for (std::size_t i = 0; i < 2; ++i) {
    const ShellSet& s = shell(st, i);
    const Snapshot& b = before[i];
    double scale = 0.0, err = 0.0;
    for (std::size_t j = 0; j < b.stress.size(); ++j) {
      scale = std::max(scale, std::abs(b.stress[j]));
      err = std::max(err, std::abs(s.stress[j] - b.stress[j]));
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(err / scale, 1e-10) << "local stresses changed, set " << i;
    for (int p = 0; p < s.points(); ++p) {
      Mat3 G;
      const Sym6& g = b.global[static_cast<std::size_t>(p)];
      G << g[kXX], g[kXY], g[kZX], g[kXY], g[kYY], g[kYZ], g[kZX], g[kYZ], g[kZZ];
      const Sym6 turned = voigt(Rt * G * Rt.transpose());
      EXPECT_LT((s.global_stress(0, p) - turned).norm() / scale, 1e-10)
          << "global stress did not turn with the body, set " << i << " point " << p;
    }
    double hscale = 0.0, herr = 0.0;
    for (std::size_t j = 0; j < b.hourglass.size(); ++j) {
      hscale = std::max(hscale, std::abs(b.hourglass[j]));
      herr = std::max(herr, std::abs(s.hourglass[j] - b.hourglass[j]));
    }
    if (!b.hourglass.empty()) {
      ASSERT_GT(hscale, 0.0);
      EXPECT_LT(herr / hscale, 1e-10) << "hourglass resultants changed";
    }
    EXPECT_LT(std::abs(s.thickness[0] - b.thickness[0]) / b.thickness[0], 1e-12);
    EXPECT_LT(std::abs(s.internal_energy[0] - b.energy) / b.energy, 1e-10)
        << "a rigid rotation did work";
  }
}

// ------------------------------------------------------------------ plane stress
// One element stretched (membrane) and bent well into plasticity by prescribed nodal
// velocities: at every point and step sigma_zz = 0 to the iteration's tolerance, and the
// stress stays on the hardened yield surface sigma_eq = sigma_y + H eps_p while it flows.
// Reference: plane stress and J2 consistency; tolerance 1e-10 relative (the plane-stress
// iteration converges to 1e-10 of the in-plane stresses).
TEST(ShellPlaneStress, SigmaZZVanishesAfterPlasticFlow) {
  for (const char* shape : {"quad", "tri"}) {
    MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 1, 0), {1, 1}, {1, 1}, "p", "p");
    if (std::string(shape) == "tri") mesh = triangulate(mesh);
    Structure st = build(mesh,
                         "parts: {p: {material: m, section: s}}\n"
                         "materials: {m: {model: elastic_plastic, density: 7850, "
                         "youngs_modulus: 200.0e9, poissons_ratio: 0.3, yield_stress: 250.0e6, "
                         "hardening_modulus: 1.0e9}}\n"
                         "sections: {s: {type: shell, thickness: 0.01, integration: lobatto}}\n");
    const ShellSet& s = shell(st);
    NodeData& nd = st.nodes;
    const double dt = 1e-6, sy = 250e6, H = 1e9;
    int flowing = 0;
    double worst_zz = 0.0, worst_yield = 0.0;
    const std::size_t nh = static_cast<std::size_t>(s.history_stride());
    std::vector<double> eps_old(s.history.size() / nh, 0.0);
    for (int k = 0; k < 400; ++k) {
      for (Index n = 0; n < nd.size(); ++n) {
        const double x = nd.x(0, n), y = nd.x(1, n);
        nd.v.col(n) = Vec3(20.0 * x + 5.0 * y, -8.0 * y, 0.0);
        nd.w.col(n) = Vec3(0.3 * y, -0.5 * x, 0.0);  // curvature rates 0.5 and -0.3 (1/(m s))
        nd.x.col(n) += dt * nd.v.col(n);
      }
      st.sets[0]->internal_forces(nd, dt);
      for (std::size_t p = 0; p < eps_old.size(); ++p) {
        const double* sg = &s.stress[6 * p];
        const double scale = std::abs(sg[0]) + std::abs(sg[1]) + std::abs(sg[3]);
        worst_zz = std::max(worst_zz, std::abs(sg[2]) / scale);
        const double eps = s.history[nh * p];
        if (eps > eps_old[p]) {
          ++flowing;
          const double pm = (sg[0] + sg[1] + sg[2]) / 3.0;
          const double d[6] = {sg[0] - pm, sg[1] - pm, sg[2] - pm, sg[3], sg[4], sg[5]};
          const double eq = std::sqrt(1.5 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] +
                                             2.0 * (d[3] * d[3] + d[4] * d[4] + d[5] * d[5])));
          worst_yield = std::max(worst_yield, std::abs(eq - (sy + H * eps)) / sy);
        }
        eps_old[p] = eps;
      }
    }
    EXPECT_GT(flowing, 100) << shape << ": the points should flow plastically";
    EXPECT_LT(worst_zz, 1e-10) << shape << ": sigma_zz after the plane-stress iteration";
    EXPECT_LT(worst_yield, 1e-10) << shape << ": flowing points off the yield surface";
    EXPECT_LT(s.thickness[0], 0.01) << shape << ": the sheet thins as it stretches";
  }
}

// The direct plane-stress J2 return (PlaneStressJ2) against the generic iteration over the
// 3-D radial return (IteratedPlaneStress), which solve the same backward-Euler equations:
// from the same state, random membrane, shear and transverse-shear increments of up to
// 3 yield strains, isotropic, mixed and kinematic hardening and perfect plasticity.
// Reference: the converged iteration; tolerance 1e-9 of the yield stress for the stresses
// and back stresses and 1e-9 of the in-plane strain increment (|de_xx| + |de_yy|) for the
// plastic strain and the thickness strain increment (the iteration stops at sigma_zz
// below 1e-10 of the other stresses). The direct return's sigma_zz is exactly 0 after
// plastic flow.
TEST(ShellPlaneStress, DirectJ2ReturnMatchesTheIteration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int plastic = 0;
  for (const auto& [beta, h] :
       {std::pair{1.0, 2.0e9}, std::pair{0.5, 2.0e9}, std::pair{0.0, 2.0e9}, std::pair{1.0, 0.0}}) {
    ElasticPlastic m;
    m.density = 7850;
    m.youngs_modulus = 200e9;
    m.poissons_ratio = 0.3;
    m.yield_stress = 250e6;
    m.hardening_modulus = h;
    m.beta = beta;
    const PlaneStressJ2 direct(m);
    const IteratedPlaneStress<ElasticPlastic> iterated(m);
    const double ey = m.yield_stress / m.youngs_modulus;
    double s[6] = {0, 0, 0, 0, 0, 0}, hist[7] = {0, 0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 400; ++k) {
      double de[6];
      for (int i = 0; i < 6; ++i)
        de[i] = (i == 2 ? 0.0 : 1.5 * ey * u(rng)) * (i >= 4 ? 0.3 : 1.0);
      double s1[6], h1[7], d1[6], s2[6], h2[7], d2[6];
      std::copy(s, s + 6, s1);
      std::copy(s, s + 6, s2);
      std::copy(hist, hist + 7, h1);
      std::copy(hist, hist + 7, h2);
      std::copy(de, de + 6, d1);
      std::copy(de, de + 6, d2);
      direct.update(s1, h1, d1, 1e-6);
      iterated.update(s2, h2, d2, 1e-6);
      const double sy = m.yield_stress;
      for (int i = 0; i < 6; ++i) {
        EXPECT_LT(std::abs(s1[i] - s2[i]), 1e-9 * sy) << "beta " << beta << " step " << k;
        EXPECT_LT(std::abs(h1[1 + i] - h2[1 + i]), 1e-9 * sy) << "back stress " << i;
      }
      const double size = std::abs(de[0]) + std::abs(de[1]);
      if (h2[0] > hist[0]) {
        ++plastic;
        EXPECT_EQ(s1[2], 0.0);
      }
      EXPECT_LT(std::abs(h1[0] - h2[0]), 1e-9 * size) << "beta " << beta << " step " << k;
      EXPECT_LT(std::abs(d1[2] - d2[2]), 1e-9 * size) << "beta " << beta << " step " << k;
      std::copy(s1, s1 + 6, s);
      std::copy(h1, h1 + 7, hist);
    }
  }
  EXPECT_GT(plastic, 800) << "most increments should flow plastically";
}

// ------------------------------------------------------------------ stable step
// The rotary inertia must keep the rotations from setting the step: the element's largest
// frequency with its rotations free (stiffness from finite differences of the internal
// forces about the unstressed state, hourglass control included; lumped masses and rotary
// inertia) equals the largest with the rotations held, for thin and thick, regular and
// distorted, flat and warped elements at any Poisson's ratio. Reference: the
// translational (membrane) modes set the step; tolerance 1e-4 relative (in warped elements
// the warping terms couple rotations and membrane: +6e-6 at most here). (A single free
// element's top frequency exceeds 2 / dt, dt = area / longest side / plate wave speed, by
// up to sqrt(1 + nu): its uniform-dilatation mode, which a mesh cannot form in every
// element at once; the next test runs meshes at dt_scale 0.9.)
struct StepShape {
  const char* name;
  std::vector<Vec3> nodes;
};

// Stiffness of one element about its unstressed state by finite differences of the
// internal forces (6 freedoms per node, hourglass and drilling terms included); `st`
// receives the structure (for masses and the element's step).
Eigen::MatrixXd element_stiffness(const std::vector<Vec3>& xs, double t, double nu,
                                  std::optional<Structure>& st) {
  MeshData mesh;
  const int nn = static_cast<int>(xs.size());
  mesh.x.resize(3, nn);
  for (int i = 0; i < nn; ++i) {
    mesh.x.col(i) = xs[static_cast<std::size_t>(i)];
    mesh.node_ids.push_back(i + 1);
  }
  ElementBlock b;
  b.type = nn == 4 ? ElementType::kQuad4 : ElementType::kTri3;
  b.part = "p";
  for (int i = 0; i < nn; ++i)
    b.connectivity.push_back(i);
  b.ids = {1};
  mesh.blocks = {b};
  st.emplace(build(mesh, fmt::format("parts: {{p: {{material: m, section: s}}}}\n"
                                     "materials: {{m: {{model: elastic, density: 1000, "
                                     "youngs_modulus: 1.0e9, poissons_ratio: {}}}}}\n"
                                     "sections: {{s: {{type: shell, thickness: {}}}}}\n",
                                     nu, t)));
  ShellSet& s = dynamic_cast<ShellSet&>(*st->sets[0]);
  const int n = 6 * nn;
  const double h = 1e-9;
  Eigen::MatrixXd K(n, n);
  for (int j = 0; j < n; ++j) {
    s.compute_mass(st->nodes.x0);  // fresh state
    st->nodes.v.setZero();
    st->nodes.w.setZero();
    (j % 6 < 3 ? st->nodes.v : st->nodes.w)(j % 3, j / 6) = 1.0;
    st->nodes.x = st->nodes.x0 + h * st->nodes.v;
    s.internal_forces(st->nodes, h);
    for (int i = 0; i < n; ++i)
      K(i, j) = -s.force[static_cast<std::size_t>(i)] / h;
  }
  return K;
}

double max_frequency_times_step(const std::vector<Vec3>& xs, double t, double nu,
                                double* translational) {
  std::optional<Structure> holder;
  const Eigen::MatrixXd K = element_stiffness(xs, t, nu, holder);
  Structure& st = *holder;
  const ShellSet& s = dynamic_cast<const ShellSet&>(*st.sets[0]);
  const int nn = static_cast<int>(xs.size());
  const int n = 6 * nn;
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  Eigen::VectorXd inv_sqrt_m(n);
  for (int i = 0; i < n; ++i) {
    const std::size_t a = static_cast<std::size_t>(i / 6);
    inv_sqrt_m[i] = 1.0 / std::sqrt(i % 6 < 3 ? st.nodes.mass[a] : st.nodes.rotary[a]);
  }
  const Eigen::MatrixXd A = inv_sqrt_m.asDiagonal() * Ks * inv_sqrt_m.asDiagonal();
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff();
  // Translations alone (rotations held), for comparison.
  Eigen::MatrixXd T(3 * nn, 3 * nn);
  for (int i = 0; i < 3 * nn; ++i)
    for (int j = 0; j < 3 * nn; ++j)
      T(i, j) = A(6 * (i / 3) + i % 3, 6 * (j / 3) + j % 3);
  const double dt = s.element_dt[0];
  *translational =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T).eigenvalues().maxCoeff()) * dt;
  return std::sqrt(lambda) * dt;
}

TEST(ShellStableStep, CoversEveryElementMode) {
  const double r3 = std::sqrt(3.0);
  const std::vector<StepShape> shapes = {
      {"square", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
      {"rectangle 4:1", {{0, 0, 0}, {1, 0, 0}, {1, 0.25, 0}, {0, 0.25, 0}}},
      {"parallelogram 30 deg", {{0, 0, 0}, {1, 0, 0}, {1.5, 0.87, 0}, {0.5, 0.87, 0}}},
      {"trapezoid", {{0, 0, 0}, {1, 0, 0}, {0.8, 0.6, 0}, {0.2, 0.6, 0}}},
      {"warped", {{0, 0, 0.08}, {1, 0, -0.08}, {1, 1, 0.08}, {0, 1, -0.08}}},
      {"equilateral", {{0, 0, 0}, {1, 0, 0}, {0.5, 0.5 * r3, 0}}},
      {"right triangle", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
      {"obtuse triangle", {{0, 0, 0}, {1, 0, 0}, {1.3, 0.4, 0}}}};
  for (const StepShape& sh : shapes)
    for (double t : {0.005, 0.05, 0.3})
      for (double nu : {0.0, 0.3, 0.49}) {
        double translational = 0.0;
        const double w = max_frequency_times_step(sh.nodes, t, nu, &translational);
        EXPECT_LE(w, translational * (1.0 + 1e-4))
            << sh.name << ", t " << t << ", nu " << nu << ": omega_max dt " << w
            << " with rotations, " << translational << " with the rotations held";
      }
}

// Rigid modes and rank of one element's stiffness (finite differences, as above): the six
// rigid motions of a warped element (v = a + omega x (x - c), angular velocity omega at
// every node) give no force, and the stiffness has no other zero-energy mode but the one
// of one-point Mindlin quadrilaterals (nodal rotations turning about the normal with
// position, grad w = 0, which no neighbour shares) and, in a flat element, the four
// drilling rotations (a null freedom of a flat mesh). Warped: a unit square with corners
// off its plane by 0.08, and an element of the twisted beam (1 x 0.55, twisted by 7.5
// degrees, cases/twisted-beam). Reference: rigid-body invariance, the count of
// constraints; tolerance: forces of the rigid modes below 1e-5 of |K| (finite-difference
// round-off, about 1e-7); a zero mode has a singular value below 1e-8 of the largest (the
// zero ones are below 1e-10, the smallest others, bending hourglass, above 2e-6).
TEST(ShellStiffness, RigidModesAndNoSpuriousZeroEnergyModes) {
  const double a = 7.5 * std::numbers::pi / 180.0;
  const struct {
    const char* name;
    std::vector<Vec3> nodes;
    int zero_modes;
  } shapes[] = {{"flat trapezoid", {{0, 0, 0}, {1, 0, 0}, {0.8, 0.6, 0}, {0.2, 0.6, 0}}, 11},
                {"warped square", {{0, 0, 0.08}, {1, 0, -0.08}, {1, 1, 0.08}, {0, 1, -0.08}}, 7},
                {"twisted-beam element",
                 {{0, 0, 0}, {1, 0, 0}, {1, 0.55 * std::cos(a), 0.55 * std::sin(a)}, {0, 0.55, 0}},
                 7}};
  for (const auto& sh : shapes) {
    std::optional<Structure> holder;
    const Eigen::MatrixXd K = element_stiffness(sh.nodes, 0.05, 0.3, holder);
    const double scale = K.cwiseAbs().maxCoeff();
    Vec3 c = Vec3::Zero();
    for (const Vec3& x : sh.nodes)
      c += 0.25 * x;
    for (int m = 0; m < 6; ++m) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(24);
      for (int i = 0; i < 4; ++i) {
        const Vec3 v = m < 3 ? Vec3(Vec3::Unit(m)) : Vec3(Vec3::Unit(m - 3).cross(sh.nodes[i] - c));
        r.segment<3>(6 * i) = v;
        if (m >= 3) r.segment<3>(6 * i + 3) = Vec3::Unit(m - 3);
      }
      EXPECT_LT((K * r).norm(), 1e-5 * scale * r.norm()) << sh.name << ", rigid mode " << m;
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(K).singularValues();
    int zero = 0;
    for (int i = 0; i < sv.size(); ++i)
      if (sv[i] < 1e-8 * sv[0]) ++zero;
    EXPECT_EQ(zero, sh.zero_modes) << sh.name << ": smallest nonzero singular value / largest "
                                   << sv[sv.size() - 1 - zero] / sv[0];
  }
}

// A free mesh with random nodal velocities and angular velocities (every mode excited) run
// at dt_scale 0.9 of the stable step for 3000 steps: an unstable mode would grow without
// bound (by orders of magnitude within a few hundred steps); the leapfrog's measured energy
// of modes near the limit oscillates but stays bounded. Reference: stability of central
// differences; tolerance: the largest energy of the last 1000 steps within 1.2 times the
// largest of the first 1000.
TEST(ShellStableStep, RandomVibrationOfAMeshStaysBounded) {
  for (bool triangles : {false, true})
    for (double nu : {0.0, 0.3, 0.45}) {
      MeshData mesh =
          quad_plate(Vec3(0, 0, 0), Vec3(0.2, 0.2, 0), {8, 8}, {1, 1}, "plate", "plate");
      if (triangles) mesh = triangulate(mesh);
      Structure st = build(mesh, fmt::format("parts: {{plate: {{material: m, section: s}}}}\n"
                                             "materials: {{m: {{model: elastic, density: 1000, "
                                             "youngs_modulus: 1.0e9, poissons_ratio: {}}}}}\n"
                                             "sections: {{s: {{type: shell, thickness: 0.01}}}}\n",
                                             nu));
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (Index n = 0; n < st.nodes.size(); ++n) {
        st.nodes.v.col(n) = Vec3(u(rng), u(rng), u(rng));
        st.nodes.w.col(n) = Vec3(u(rng), u(rng), u(rng)) * 10.0;
      }
      st.compute_forces(0.0, 0.0);
      st.correct(0.0, 0.0);
      const double e0 = st.energies().kinetic;
      double t = 0.0, first = 0.0, last = 0.0;
      for (int k = 0; k < 3000; ++k) {
        const double dt = 0.9 * st.stable_step(0.0).dt;
        st.predict(t, dt);
        st.compute_forces(t + dt, dt);
        st.correct(t + dt, dt);
        t += dt;
        const StructureEnergies e = st.energies();
        const double total = e.kinetic + e.internal + e.hourglass;
        if (k < 1000) first = std::max(first, total);
        if (k >= 2000) last = std::max(last, total);
      }
      ASSERT_GT(e0, 0.0);
      EXPECT_LT(last, 1.2 * first) << (triangles ? "triangles" : "quads") << ", nu " << nu
                                   << ": energy grows, first " << first << ", last " << last;
    }
}

// ------------------------------------------------------------------ plies and erosion
// Layup, bottom to top: a (elastic-plastic, fails at plastic strain 0.01), b (elastic), c
// (elastic-plastic, fails at 0.05); 1, 2 and 1 mm, two Gauss points per ply.
const char* kPlyMaterials =
    "materials:\n"
    "  a: {model: elastic_plastic, density: 2700, youngs_modulus: 70.0e9, poissons_ratio: 0.3, "
    "yield_stress: 200.0e6, hardening_modulus: 0, failure_strain: 0.01}\n"
    "  b: {model: elastic, density: 1500, youngs_modulus: 10.0e9, poissons_ratio: 0.2}\n"
    "  c: {model: elastic_plastic, density: 7850, youngs_modulus: 200.0e9, poissons_ratio: 0.3, "
    "yield_stress: 500.0e6, hardening_modulus: 1.0e9, failure_strain: 0.05}\n";

Structure ply_structure(const std::string& plies) {
  const MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 1, 0), {1, 1}, {1, 1}, "p", "p");
  return build(mesh, std::string("parts: {p: {material: b, section: s}}\n") + kPlyMaterials +
                         "sections: {s: {type: shell, thickness_change: false, plies: " + plies +
                         "}}\n");
}

// Smeared section: mass sum rho_k t_k A, membrane force sum t_k E_k / (1 - nu_k^2)
// (eps_x + nu_k eps_y) and bending moment sum E_k / (1 - nu_k^2) kappa (z_top^3 - z_bot^3)
// / 3 of the plies. Reference: laminate theory; tolerance 1e-10 relative (two Gauss points
// per ply integrate z^2 exactly).
TEST(ShellLayup, SmearedMassMembraneAndBendingStiffness) {
  const std::string plies =
      "[{material: a, thickness: 1.0e-3}, {material: b, thickness: 2.0e-3, angle: 45}, "
      "{material: c, thickness: 1.0e-3}]";
  struct Ply {
    double e, nu, rho, bottom, top;
  };
  const Ply p[3] = {{70e9, 0.3, 2700, -2e-3, -1e-3},
                    {10e9, 0.2, 1500, -1e-3, 1e-3},
                    {200e9, 0.3, 7850, 1e-3, 2e-3}};
  {
    Structure st = ply_structure(plies);
    const ShellSet& s = shell(st);
    double mass = 0.0;
    for (const Ply& k : p)
      mass += k.rho * (k.top - k.bottom);
    EXPECT_NEAR(s.mass[0], mass, 1e-12 * mass);  // unit square
    // One membrane step: eps_x = rate dt, eps_y = 0.4 eps_x, the rates on the mid-step
    // geometry x = X (1 + dt rate / 2).
    const double dt = 1e-6, rate = 1.0;
    NodeData& nd = st.nodes;
    for (Index n = 0; n < nd.size(); ++n) {
      nd.v.col(n) = Vec3(rate * nd.x0(0, n), 0.4 * rate * nd.x0(1, n), 0.0);
      nd.x.col(n) = nd.x0.col(n) + dt * nd.v.col(n);
    }
    st.sets[0]->internal_forces(nd, dt);
    const double ex = rate * dt / (1.0 + 0.5 * dt * rate),
                 ey = 0.4 * rate * dt / (1.0 + 0.5 * dt * 0.4 * rate);
    double nxx = 0.0;
    for (const Ply& k : p)
      nxx += (k.top - k.bottom) * k.e / (1.0 - k.nu * k.nu) * (ex + k.nu * ey);
    Sym6 n, m;
    s.resultants(0, n, m);
    EXPECT_NEAR(n[kXX], nxx, 1e-10 * nxx) << "smeared membrane stiffness";
  }
  {
    Structure st = ply_structure(plies);
    const ShellSet& s = shell(st);
    // One bending step: theta_y = k x, w = -k x^2 / 2 (no transverse shear), curvature k.
    const double dt = 1e-9, k = 2.0;
    NodeData& nd = st.nodes;
    for (Index n = 0; n < nd.size(); ++n) {
      const double x = nd.x0(0, n) - 0.5;
      nd.v.col(n) = Vec3(0, 0, -0.5 * k * x * x);
      nd.w.col(n) = Vec3(0, k * x, 0);
      nd.x.col(n) = nd.x0.col(n) + dt * nd.v.col(n);
    }
    st.sets[0]->internal_forces(nd, dt);
    double mxx = 0.0;
    for (const Ply& q : p)
      mxx +=
          q.e / (1.0 - q.nu * q.nu) * k * dt * (std::pow(q.top, 3) - std::pow(q.bottom, 3)) / 3.0;
    Sym6 n, m;
    s.resultants(0, n, m);
    EXPECT_NEAR(m[kXX], mxx, 1e-8 * mxx) << "smeared bending stiffness (geometric terms O(dt))";
  }
}

// Stretching the layup: ply a fails first (its points carry no stress, the others keep
// theirs), then ply c; b is elastic, so the element stays. With plies a and c only, the
// element erodes when the second fails, and its energy is booked as eroded. Reference: the
// failure rule of issue #3 (ply failure removes the ply's stiffness; erosion when all
// plies failed); exact flags.
TEST(ShellLayup, PlyFailureAndErosion) {
  const auto stretch = [](Structure& st, double strain, SetStepReport* report) {
    NodeData& nd = st.nodes;
    const double dt = 1e-5, rate = 100.0;  // 1e-3 strain per step
    const int steps = static_cast<int>(strain / (rate * dt));
    for (int k = 0; k < steps; ++k) {
      for (Index n = 0; n < nd.size(); ++n) {
        nd.v.col(n) = Vec3(rate * nd.x0(0, n), 0.0, 0.0);
        nd.x.col(n) += dt * nd.v.col(n);
      }
      const SetStepReport r = st.sets[0]->internal_forces(nd, dt);
      if (report && r.eroded > 0) *report = r;
    }
  };
  {
    Structure st = ply_structure(
        "[{material: a, thickness: 1.0e-3}, {material: b, thickness: 2.0e-3}, "
        "{material: c, thickness: 1.0e-3}]");
    const ShellSet& s = shell(st);
    ASSERT_EQ(s.points(), 6);
    const auto failed = [&] {
      std::vector<int> f;
      for (int q = 0; q < 6; ++q)
        f.push_back(s.point_failed[static_cast<std::size_t>(q)]);
      return f;
    };
    stretch(st, 0.004, nullptr);
    EXPECT_EQ(failed(), (std::vector<int>{0, 0, 0, 0, 0, 0})) << "nothing fails below 1 %";
    stretch(st, 0.012, nullptr);
    EXPECT_EQ(failed(), (std::vector<int>{1, 1, 0, 0, 0, 0})) << "ply a fails as a whole";
    for (int q = 0; q < 2; ++q)
      for (int c = 0; c < 6; ++c)
        EXPECT_EQ(s.stress[static_cast<std::size_t>(6 * q + c)], 0.0) << "a failed ply's stress";
    EXPECT_GT(s.stress[6 * 2], 0.0) << "ply b still carries load";
    stretch(st, 0.06, nullptr);
    EXPECT_EQ(failed(), (std::vector<int>{1, 1, 0, 0, 1, 1})) << "then ply c";
    EXPECT_EQ(s.active[0], 1) << "the elastic ply holds the element";
  }
  {
    Structure st =
        ply_structure("[{material: a, thickness: 1.0e-3}, {material: c, thickness: 1.0e-3}]");
    const ShellSet& s = shell(st);
    SetStepReport report;
    stretch(st, 0.08, &report);
    EXPECT_EQ(s.active[0], 0) << "all plies failed: eroded";
    EXPECT_EQ(report.eroded, 1);
    EXPECT_GT(report.eroded_energy, 0.0);
    EXPECT_EQ(report.eroded_energy, s.internal_energy[0] + s.hourglass_energy[0]);
    for (std::size_t i = 0; i < s.force.size(); ++i)
      EXPECT_EQ(s.force[i], 0.0) << "an eroded element has no forces";
  }
}

// ------------------------------------------------------------------ thickness per element
TEST(ShellSection, ThicknessPerElement) {
  const MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 1, 0), {2, 2}, {1, 1}, "p", "p");
  Structure st = build(mesh,
                       "parts: {p: {material: m, section: s}}\n"
                       "materials: {m: {model: elastic, density: 1000, youngs_modulus: 1.0e9, "
                       "poissons_ratio: 0.3}}\n"
                       "sections: {s: {type: shell, thickness: 0.01, element_thickness: [{ids: "
                       "[2], thickness: 0.02}, {range: [3, 4], thickness: 0.03}]}}\n");
  const ShellSet& s = shell(st);
  EXPECT_EQ(s.thickness0, (std::vector<double>{0.01, 0.02, 0.03, 0.03}));
  for (Index e = 0; e < 4; ++e)  // mass = rho t A, A = 0.25 (exact)
    EXPECT_DOUBLE_EQ(s.mass[static_cast<std::size_t>(e)],
                     1000.0 * s.thickness0[static_cast<std::size_t>(e)] * 0.25);
}

// ------------------------------------------------------------------ energy
// Elastic bending of one element by prescribed rotations (theta_y = k x t, w = -k x^2 t / 2):
// the internal energy, the integrated stress power, equals the strain energy of the final
// stresses, sum_points w_p t A sigma : C^-1 : sigma / 2 (plane stress). Reference: the
// midpoint rule integrates a linear elastic path exactly; tolerance 1e-6 relative (the
// element turns by 1e-3: geometric terms of that square).
TEST(ShellEnergy, StressUpdateWorkEqualsStrainEnergy) {
  const MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 1, 0), {1, 1}, {1, 1}, "p", "p");
  const double E = 70e9, nu = 0.3;
  Structure st = build(mesh,
                       "parts: {p: {material: m, section: s}}\n"
                       "materials: {m: {model: elastic, density: 2700, youngs_modulus: 70.0e9, "
                       "poissons_ratio: 0.3}}\n"
                       "sections: {s: {type: shell, thickness: 0.01, thickness_change: false}}\n");
  const ShellSet& s = shell(st);
  NodeData& nd = st.nodes;
  const double dt = 1e-6, k = 2.0, ky = -0.7;
  for (int step = 0; step < 1000; ++step) {
    for (Index n = 0; n < nd.size(); ++n) {
      const double x = nd.x0(0, n) - 0.5, y = nd.x0(1, n) - 0.5;
      nd.v.col(n) = Vec3(0, 0, -0.5 * (k * x * x + ky * y * y));
      nd.w.col(n) = Vec3(-ky * y, k * x, 0);
      nd.x.col(n) += dt * nd.v.col(n);
    }
    st.sets[0]->internal_forces(nd, dt);
  }
  const double G = E / (2.0 * (1.0 + nu)), t = 0.01;
  double u = 0.0;
  for (int p = 0; p < s.points(); ++p) {
    const double* sg = &s.stress[6 * static_cast<std::size_t>(p)];
    const double density =
        (sg[0] * sg[0] + sg[1] * sg[1] - 2.0 * nu * sg[0] * sg[1]) / (2.0 * E) +
        (sg[3] * sg[3] + s.section.shear_factor * (sg[4] * sg[4] + sg[5] * sg[5])) / (2.0 * G);
    u += s.weight[static_cast<std::size_t>(p)] * t * s.area0[0] * density;
  }
  ASSERT_GT(u, 0.0);
  EXPECT_NEAR(s.internal_energy[0], u, 1e-6 * u);
}

// A clamped plate given a velocity bends well into plasticity and rings: the energy
// balance (kinetic + internal + hourglass against the work done, largest error over the run
// relative to the largest kinetic + internal) closes. Reference: DESIGN.md energy.balance;
// tolerance 0.1 % (the project's default limit is 1 %).
TEST(ShellEnergy, BalanceOfAPlasticPlateVibration) {
  for (bool triangles : {false, true}) {
    MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(0.2, 0.1, 0), {10, 5}, {1, 1}, "plate", "plate");
    if (triangles) mesh = triangulate(mesh);
    Structure st =
        build(mesh,
              "parts: {plate: {material: m, section: s}}\n"
              "materials: {m: {model: elastic_plastic, density: 7850, youngs_modulus: "
              "210.0e9, poissons_ratio: 0.3, yield_stress: 250.0e6, tangent_modulus: "
              "2.0e9}}\n"
              "sections: {s: {type: shell, thickness: 2.0e-3}}\n"
              "boundary: [{type: fixed, nodes: plate.xmin, dofs: [x, y, z, rx, ry, rz]}]\n"
              "initial: [{type: velocity, parts: [plate], velocity: [0, 0, 30.0]}]\n");
    st.compute_forces(0.0, 0.0);
    st.correct(0.0, 0.0);
    const StructureEnergies e0 = st.energies();
    const double total0 = e0.kinetic + e0.internal + e0.hourglass;
    double t = 0.0, worst = 0.0, scale = 0.0;
    while (t < 2e-3) {
      const double dt = 0.9 * st.stable_step(0.0).dt;
      st.predict(t, dt);
      st.compute_forces(t + dt, dt);
      st.correct(t + dt, dt);
      t += dt;
      const StructureEnergies e = st.energies();
      worst = std::max(worst, std::abs(e.kinetic + e.internal + e.hourglass - total0 -
                                       (e.external_work - e0.external_work)));
      scale = std::max(scale, e.kinetic + e.internal);
    }
    const ShellSet& s = shell(st);
    double plastic = 0.0;
    for (Index e = 0; e < s.size(); ++e)
      plastic = std::max(plastic, s.max_plastic_strain(e));
    EXPECT_GT(plastic, 1e-3) << "the plate should yield";
    EXPECT_LT(worst / scale, 1e-3) << (triangles ? "triangles" : "quads") << ": energy balance";
  }
}

// ------------------------------------------------------------------ batched kernel
// The quadrilaterals are computed in batches of SIMD lanes (lagrange/shell_kernel.cpp); a
// batch with a failed point takes the per-element path instead. Reference: that path;
// tolerance: none (the kernel promises the same bits whatever the batching). Two copies of
// a plate under the same prescribed stretching, bending and twisting motion (plastic,
// warped), one with a point of element 0 marked failed so that its first batch (elements
// 0-7) takes the per-element path, compared on every other element after 40 steps.
TEST(ShellKernel, LanesEqualThePerElementPath) {
  const MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(0.016, 0.004, 0), {8, 2}, {1, 1}, "p", "p");
  const std::string yaml =
      "parts: {p: {material: m, section: s}}\n"
      "materials: {m: {model: elastic_plastic, density: 7850, youngs_modulus: 210.0e9, "
      "poissons_ratio: 0.3, yield_stress: 250.0e6, tangent_modulus: 2.0e9}}\n"
      "sections: {s: {type: shell, thickness: 1.0e-3, integration_points: 5}}\n";
  Structure a = build(mesh, yaml), b = build(mesh, yaml);
  ShellSet& sb = dynamic_cast<ShellSet&>(*b.sets[0]);
  sb.point_failed[0] = 1;
  const double dt = 2e-7, k = 2.0 * std::numbers::pi / 0.01;
  for (int step = 0; step < 40; ++step)
    for (Structure* st : {&a, &b}) {
      NodeData& nd = st->nodes;
      for (Index n = 0; n < nd.size(); ++n) {
        const double x = nd.x(0, n), y = nd.x(1, n);
        nd.v.col(n) = Vec3(1e3 * (x - 0.008), -5e2 * (y - 0.002),
                           std::sin(k * x) * std::cos(k * y) + 4e2 * x * y);
        nd.w.col(n) = Vec3(30.0 * std::cos(k * x), -20.0 * std::sin(k * y), 5.0 * x);
        nd.x.col(n) += dt * nd.v.col(n);
      }
      ASSERT_EQ(st->sets[0]->internal_forces(nd, dt).failed, -1);
    }
  const ShellSet& sa = shell(a);
  EXPECT_GT(sa.max_plastic_strain(1), 1e-3) << "the plate should yield";
  const std::size_t np = static_cast<std::size_t>(sa.points());
  const std::size_t nh = static_cast<std::size_t>(sa.history_stride());
  for (std::size_t e = 1; e < static_cast<std::size_t>(sa.size()); ++e) {
    const auto same = [&](const std::vector<double>& va, const std::vector<double>& vb,
                          std::size_t per, const char* what) {
      for (std::size_t i = e * per; i < (e + 1) * per; ++i)
        EXPECT_EQ(va[i], vb[i]) << what << " of element " << e;
    };
    same(sa.stress, sb.stress, 6 * np, "stress");
    same(sa.history, sb.history, nh * np, "history");
    same(sa.thickness, sb.thickness, 1, "thickness");
    same(sa.frame, sb.frame, 6, "frame");
    same(sa.hourglass, sb.hourglass, kQuadHourglass, "hourglass resultants");
    same(sa.internal_energy, sb.internal_energy, 1, "internal energy");
    same(sa.hourglass_energy, sb.hourglass_energy, 1, "hourglass energy");
    same(sa.element_dt, sb.element_dt, 1, "stable step");
    same(sa.force, sb.force, 24, "nodal forces");
  }
}

// ------------------------------------------------------------------ normals
TEST(ShellNormals, FlippedElementIsFound) {
  MeshData mesh = quad_plate(Vec3(0, 0, 0), Vec3(1, 1, 0), {3, 3}, {1, 1}, "p", "p");
  const std::string yaml =
      "parts: {p: {material: m, section: s}}\n"
      "materials: {m: {model: elastic, density: 1000, youngs_modulus: 1.0e9, poissons_ratio: "
      "0.3}}\n"
      "sections: {s: {type: shell, thickness: 0.01}}\n";
  {
    const Structure st = build(mesh, yaml);
    EXPECT_FALSE(find_normal_conflict({st.sets[0].get()}).has_value()) << "a consistent plate";
  }
  {
    const Structure st = build(triangulate(mesh), yaml);
    EXPECT_FALSE(find_normal_conflict({st.sets[0].get()}).has_value()) << "consistent triangles";
  }
  // Element 5 (the middle one) reversed: each of its four neighbours disagrees with it.
  Index* n = mesh.blocks[0].connectivity.data() + 4 * 4;
  std::reverse(n, n + 4);
  const Structure st = build(mesh, yaml);
  const auto c = find_normal_conflict({st.sets[0].get()});
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->element == 5 || c->neighbour == 5) << c->element << " " << c->neighbour;
}

}  // namespace
}  // namespace plunge
