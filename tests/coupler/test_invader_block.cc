// The invader block: balance of forces and moments, rigid limit, Schur
// complement against a directly assembled dense saddle-point solve, active-set
// release of tensile contacts.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "fakes.h"
#include "seiche/coupler/geometry.h"
#include "seiche/coupler/invader_block.h"
#include "seiche/coupler/rigid_wall.h"

using namespace seiche;
using namespace seiche::coupling;
using seiche::coupling::testing::SpringStructure;

namespace {

// A contact of particle i at trial position p against edge (na, nb) of s.
Contact make(std::size_t i, const Vec2& p, const Structure& s, int edge) {
  const auto& e = s.boundary_edges()[edge];
  Contact c;
  c.particle = i;
  c.edge = edge;
  c.node_a = e.a;
  c.node_b = e.b;
  const Overlap o = overlap(p, s.position(e.a), s.position(e.b));
  c.eta = o.eta;
  c.normal = o.normal;
  c.depth = o.depth;
  return c;
}

// Thin plate 20 mm x 3 mm as 4 boundary nodes on ground springs k_g plus
// springs k_c along the loop (isotropic in each node pair).
SpringStructure spring_plate(double k_g, double k_c) {
  std::vector<Vec2> nodes{{0.0, 0.0}, {0.02, 0.0}, {0.02, 0.003}, {0.0, 0.003}};
  const int n = 4;
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(2 * n, 2 * n) * k_g;
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    for (int d = 0; d < 2; ++d) {
      K(2 * k + d, 2 * k + d) += k_c;
      K(2 * l + d, 2 * l + d) += k_c;
      K(2 * k + d, 2 * l + d) -= k_c;
      K(2 * l + d, 2 * k + d) -= k_c;
    }
  }
  return SpringStructure(nodes, K);
}

// The saddle-point system of paper Eq. 14 written out in full, every contact
// active: unknowns [dx (2 per contact), du (2 per node), lambda].
//   k_i dx_i - n_i lambda_i = 0
//   K du - G_s^T lambda      = -f0
//   G_p dx + G_s du          = g
struct DenseSolution {
  Eigen::VectorXd lambda, du;
  std::vector<Vec2> dx;
};
DenseSolution dense_saddle_point(const std::vector<Contact>& cs, const std::vector<double>& m,
                                 double dt, const SpringStructure& s,
                                 const std::vector<NodalLoad>& f0) {
  const int nc = static_cast<int>(cs.size());
  const int nu = static_cast<int>(s.K.rows());
  const int N = 2 * nc + nu + nc;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N);
  M.block(2 * nc, 2 * nc, nu, nu) = s.K;
  rhs.segment(2 * nc, nu) = -s.to_vector(f0);
  for (int j = 0; j < nc; ++j) {
    const Contact& c = cs[j];
    const double k = invader_stiffness(m[c.particle], dt);
    const int row_l = 2 * nc + nu + j;
    for (int d = 0; d < 2; ++d) {
      M(2 * j + d, 2 * j + d) = k;
      M(2 * j + d, row_l) = -c.normal(d);
      M(row_l, 2 * j + d) = c.normal(d);
      const int ua = 2 * nc + 2 * c.node_a + d, ub = 2 * nc + 2 * c.node_b + d;
      M(ua, row_l) += (1.0 - c.eta) * c.normal(d);  // -G_s^T with G_s = -(1-eta) n
      M(ub, row_l) += c.eta * c.normal(d);
      M(row_l, ua) -= (1.0 - c.eta) * c.normal(d);
      M(row_l, ub) -= c.eta * c.normal(d);
    }
    rhs(row_l) = c.depth;
  }
  const Eigen::VectorXd z = M.fullPivLu().solve(rhs);
  DenseSolution out;
  out.lambda = z.tail(nc);
  out.du = z.segment(2 * nc, nu);
  for (int j = 0; j < nc; ++j) out.dx.push_back(z.segment<2>(2 * j));
  return out;
}

}  // namespace

TEST(InvaderBlock, ForcesAndMomentsOnParticleAndEdgeBalance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    if ((b - a).norm() < 0.1) continue;
    const Vec2 n = edge_normal(a, b);
    const double eta = 0.5 * (u(rng) + 1.0);
    const Vec2 p = (1 - eta) * a + eta * b - 0.01 * std::abs(u(rng)) * n;  // inside
    Contact c;
    c.node_a = 0;
    c.node_b = 1;
    const Overlap o = overlap(p, a, b);
    c.eta = o.eta;
    c.normal = o.normal;
    c.depth = o.depth;
    const double lambda = 3.7;
    const auto loads = contact_loads({c}, {lambda});
    ASSERT_EQ(loads.size(), 2u);
    const Vec2 f_particle = lambda * c.normal;
    const Vec2 sum = f_particle + loads[0].force + loads[1].force;
    EXPECT_NEAR(sum.norm(), 0.0, 1e-14);
    // Moments about the origin: the particle force acts along n through p,
    // the nodal forces at a and b.
    const double moment = cross(p, f_particle) + cross(a, loads[0].force) + cross(b, loads[1].force);
    EXPECT_NEAR(moment, 0.0, 1e-13) << "trial " << trial;
  }
}

TEST(InvaderBlock, RigidStructurePutsTheParticleBackOnTheEdge) {
  RigidWall wall("floor", RigidWall::rectangle(Vec2(0.0, -0.01), Vec2(0.1, 0.01)));
  wall.solve_step(0.0, 1e-4, {});
  const double m = 1e-3, dt = 1e-4;
  const Vec2 p(0.05, -2e-6);
  const Contact c = make(0, p, wall, 2);  // top edge, normal +y
  ASSERT_NEAR(c.normal.y(), 1.0, 1e-15);
  const auto sol = solve_invader_block({c}, {m}, dt, wall, {});
  ASSERT_EQ(sol.lambda.size(), 1u);
  EXPECT_NEAR(sol.lambda[0], invader_stiffness(m, dt) * 2e-6, 1e-12);
  EXPECT_NEAR((p + sol.particle_dx[0]).y(), 0.0, 1e-18);
  EXPECT_EQ(sol.n_active, 1);
}

TEST(InvaderBlock, SchurComplementEqualsDenseSaddlePoint) {
  SpringStructure s = spring_plate(1e5, 5e4);
  const double dt = 1e-4;
  std::vector<double> m{1e-3, 2e-3, 1.5e-3};
  // The structure's trial state is solved under a predictor load f0.
  const std::vector<NodalLoad> f0{{2, Vec2(0.0, -3.0)}, {3, Vec2(0.5, -2.0)}};
  s.solve_step(0.0, dt, f0);
  const Vec2 top_a = s.position(2), top_b = s.position(3);  // top edge runs 2 -> 3
  const Vec2 n_top = edge_normal(top_a, top_b);
  const Vec2 right_a = s.position(1), right_b = s.position(2);
  const Vec2 n_right = edge_normal(right_a, right_b);
  std::vector<Contact> cs{
      make(0, 0.7 * top_a + 0.3 * top_b - 4e-5 * n_top, s, 2),
      make(1, 0.2 * top_a + 0.8 * top_b - 6e-5 * n_top, s, 2),
      make(2, 0.5 * right_a + 0.5 * right_b - 2e-5 * n_right, s, 1),
  };
  const auto sol = solve_invader_block(cs, m, dt, s, f0);
  const DenseSolution ref = dense_saddle_point(cs, m, dt, s, f0);
  ASSERT_EQ(sol.n_active, 3) << "the test needs every contact compressive";
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(sol.lambda[j], ref.lambda(j), 1e-9 * ref.lambda.cwiseAbs().maxCoeff());
    EXPECT_NEAR((sol.particle_dx[j] - ref.dx[j]).norm(), 0.0, 1e-15);
  }
  // The structure re-solved with the block's loads lands where the dense
  // solve puts it, and every constraint row is closed.
  const Eigen::VectorXd u_trial = s.u_new;
  s.solve_step(0.0, dt, sol.loads);
  EXPECT_NEAR((s.u_new - u_trial - ref.du).norm(), 0.0, 1e-14);
  for (int j = 0; j < 3; ++j) {
    const Contact& c = cs[j];
    const Vec2 foot_trial = (1 - c.eta) * (s.reference[c.node_a] + u_trial.segment<2>(2 * c.node_a)) +
                            c.eta * (s.reference[c.node_b] + u_trial.segment<2>(2 * c.node_b));
    const Vec2 p_trial = foot_trial - c.depth * c.normal;
    const Vec2 foot_new = (1 - c.eta) * s.position(c.node_a) + c.eta * s.position(c.node_b);
    // Linearised gap (fixed n, eta): zero to rounding.
    EXPECT_NEAR(c.normal.dot(p_trial + sol.particle_dx[j] - foot_new), 0.0, 1e-15);
  }
}

TEST(InvaderBlock, ActiveSetReleasesTensileContacts) {
  // Two invaders at the same point of a soft edge: the deep one pushes the
  // edge away from the shallow one, whose multiplier with both active would be
  // tensile. The active set releases it and the deep one alone closes its gap.
  SpringStructure s = spring_plate(2e4, 1e4);
  const double dt = 1e-4;
  std::vector<double> m{1e-3, 1e-3};
  s.solve_step(0.0, dt, {});
  const Vec2 a = s.position(2), b = s.position(3), n = edge_normal(a, b);
  const Vec2 foot = 0.5 * (a + b);
  std::vector<Contact> both{make(0, foot - 1e-5 * n, s, 2), make(1, foot - 1e-7 * n, s, 2)};
  const DenseSolution all_active = dense_saddle_point(both, m, dt, s, {});
  ASSERT_LT(all_active.lambda(1), 0.0) << "the test needs a tensile multiplier";
  const auto sol = solve_invader_block(both, m, dt, s, {});
  EXPECT_GT(sol.lambda[0], 0.0);
  EXPECT_EQ(sol.lambda[1], 0.0);
  EXPECT_EQ(sol.n_active, 1);
  EXPECT_GE(sol.active_set_iterations, 2);
  const DenseSolution deep_only = dense_saddle_point({both[0]}, m, dt, s, {});
  EXPECT_NEAR(sol.lambda[0], deep_only.lambda(0), 1e-9 * deep_only.lambda(0));
  // The released particle is no longer inside the moved edge.
  s.solve_step(0.0, dt, sol.loads);
  const Vec2 foot_new = 0.5 * (s.position(2) + s.position(3));
  EXPECT_GE(n.dot((foot - 1e-7 * n) - foot_new), 0.0);
}
