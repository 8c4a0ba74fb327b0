// The consistent tangent (material + geometric part) against central finite
// differences of the internal force, and a patch test: an affine
// displacement gives a uniform stress, so the internal force vanishes at every
// interior node and the top-edge forces add up to the traction P N.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plate_fixtures.h"

using seiche::Vec2;

using namespace seiche::solid;
using namespace seiche::solid::testing;

namespace {

struct Case {
  MaterialModel model;
  PlaneMode plane;
  int degree;
};

class Tangent : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Tangent, MatchesFiniteDifferencesOfTheResidual) {
  const Case c = GetParam();
  SolidParams s = paper_params(2, 5, c.degree);
  s.material.model = c.model;
  s.plane = c.plane;
  s.plates[0].height = 0.01;
  const seiche::SceneCommon common = common_with_gravity(0.0);
  PlateSystem plate(s, 0, common);
  const int n = static_cast<int>(plate.n_dofs());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  // Finite strains (~5 %), so the geometric part matters.
  std::vector<Eigen::Vector2d> pos;
  std::vector<int> comp;
  plate.free_dof_coordinates(pos, comp);
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i) u[i] = 2e-4 * uni(rng) + (comp[i] == 0 ? 0.05 * (pos[i].y()) : 0.0);
  std::vector<double> f, K, fp, fm, Kd;
  plate.internal_force_and_tangent(u, f, K);
  double max_err = 0, max_k = 0;
  const double h = 1e-8;
  for (int j = 0; j < n; ++j) {
    std::vector<double> up = u, um = u;
    up[j] += h;
    um[j] -= h;
    plate.internal_force_and_tangent(up, fp, Kd);
    plate.internal_force_and_tangent(um, fm, Kd);
    for (int i = 0; i < n; ++i) {
      const double fd = (fp[i] - fm[i]) / (2 * h);
      max_err = std::max(max_err, std::abs(fd - K[static_cast<size_t>(i) * n + j]));
      max_k = std::max(max_k, std::abs(K[static_cast<size_t>(i) * n + j]));
    }
  }
  EXPECT_LT(max_err / max_k, 1e-6);
  // Symmetric (hyperelastic).
  double asym = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      asym = std::max(asym, std::abs(K[static_cast<size_t>(i) * n + j] - K[static_cast<size_t>(j) * n + i]));
  EXPECT_LT(asym / max_k, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Solid, Tangent,
    ::testing::Values(Case{MaterialModel::saint_venant_kirchhoff, PlaneMode::strain, 1},
                      Case{MaterialModel::saint_venant_kirchhoff, PlaneMode::strain, 2},
                      Case{MaterialModel::saint_venant_kirchhoff, PlaneMode::stress, 1},
                      Case{MaterialModel::neo_hookean, PlaneMode::strain, 1},
                      Case{MaterialModel::neo_hookean, PlaneMode::strain, 2}),
    [](const auto& info) {
      const Case& c = info.param;
      return std::string(c.model == MaterialModel::neo_hookean ? "NeoHookean" : "SVK") +
             (c.plane == PlaneMode::strain ? "PlaneStrain" : "PlaneStress") + "Q" + std::to_string(c.degree);
    });

TEST(SolidPatch, AffineFieldGivesUniformStressAndNoInteriorForce) {
  for (int degree : {1, 2}) {
    SolidParams s = paper_params(3, 7, degree);
    s.plates[0].height = 0.02;
    const seiche::SceneCommon common = common_with_gravity(0.0);
    PlateSystem plate(s, 0, common);
    std::vector<Eigen::Vector2d> pos;
    std::vector<int> comp;
    plate.free_dof_coordinates(pos, comp);
    // u = G (X - X0) with G's first column zero, so u = 0 on the clamped bottom.
    const double gxy = 0.02, gyy = -0.01, y0 = 0.0;
    const int n = static_cast<int>(plate.n_dofs());
    std::vector<double> u(n);
    for (int i = 0; i < n; ++i) u[i] = (comp[i] == 0 ? gxy : gyy) * (pos[i].y() - y0);
    std::vector<double> f, K;
    plate.internal_force_and_tangent(u, f, K);
    const double x0 = 0.15 - 0.0015, x1 = 0.15 + 0.0015, ytop = 0.02, tol = 1e-12;
    double fmax = 0, interior_max = 0;
    Eigen::Vector2d top_sum = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) {
      fmax = std::max(fmax, std::abs(f[i]));
      const bool boundary = std::abs(pos[i].x() - x0) < tol || std::abs(pos[i].x() - x1) < tol ||
                            std::abs(pos[i].y() - ytop) < tol;
      if (!boundary) interior_max = std::max(interior_max, std::abs(f[i]));
      if (std::abs(pos[i].y() - ytop) < tol) top_sum[comp[i]] += f[i];
    }
    EXPECT_LT(interior_max, 1e-10 * fmax) << "degree " << degree;
    // Traction on the top edge: P N with P = F S, N = e_y, times the width.
    const double F[2][2] = {{1.0, gxy}, {0.0, 1.0 + gyy}};
    const double E11 = 0.5 * (F[0][0] * F[0][0] + F[1][0] * F[1][0] - 1);
    const double E22 = 0.5 * (F[0][1] * F[0][1] + F[1][1] * F[1][1] - 1);
    const double E12 = 0.5 * (F[0][0] * F[0][1] + F[1][0] * F[1][1]);
    const double E = 1e7, nu = 0.3, mu = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu));
    const double S11 = lam * (E11 + E22) + 2 * mu * E11, S22 = lam * (E11 + E22) + 2 * mu * E22,
                 S12 = 2 * mu * E12;
    // Sum over all free nodes: the side-edge tractions (+-P e_x) cancel, the
    // clamped bottom is not among the free dofs, so the total is P e_y times the width.
    const double width = 0.003;
    const double Px = F[0][0] * S12 + F[0][1] * S22, Py = F[1][0] * S12 + F[1][1] * S22;
    Eigen::Vector2d total = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) total[comp[i]] += f[i];
    EXPECT_NEAR(total.x(), Px * width, 1e-9 * std::abs(Py * width)) << "degree " << degree;
    EXPECT_NEAR(total.y(), Py * width, 1e-9 * std::abs(Py * width)) << "degree " << degree;
    (void)S11;
    (void)top_sum;
  }
}
