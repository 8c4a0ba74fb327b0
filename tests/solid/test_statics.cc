// Static validation (docs/physics.md section 6): the cantilever under uniform
// pressure and the elastica under a dead tip load.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plate_fixtures.h"
#include "test_sinks.h"

using seiche::Vec2;

using namespace seiche::solid;
using namespace seiche::solid::testing;

// Tip deflection per Pa of pressure on one face, plane strain, small load:
// q L^4 / (8 E' I) = 2.071e-4 m/Pa. Biquadratic 2 x 40 is converged (the
// shear correction of the 3 mm x 80 mm plate is below 0.1 %).
TEST(SolidStatics, CantileverUnderUniformPressure) {
  SolidParams s = paper_params(2, 40, 2);
  const double p = 0.01;  // Pa: small, linear regime
  s.plates[0].tractions = {{PlateEdge::left, Vec2(p, 0.0)}};
  PlateSystem plate(s, 0, common_with_gravity(0.0));
  plate.solve_static(0.0);
  const double per_pa = plate.tip_displacement().x() / p;
  EXPECT_NEAR(per_pa, 2.071e-4, 0.01 * 2.071e-4);
  // And the tip line load: P L^3 / (3 E' I) = 6.903e-3 m per N/m.
  SolidParams s2 = paper_params(2, 40, 2);
  s2.plates[0].tip_load = Vec2(1e-4, 0.0);
  PlateSystem plate2(s2, 0, common_with_gravity(0.0));
  plate2.solve_static(0.0);
  EXPECT_NEAR(plate2.tip_displacement().x() / 1e-4, 6.903e-3, 0.01 * 6.903e-3);
}

// A horizontal cantilever (the paper's plate turned on its side, clamped at
// its left end): its tip is the middle of the right end, where the tip load
// acts, and a small downward tip load bends it by P L^3 / (3 E' I) there.
TEST(SolidStatics, HorizontalCantileverTipIsItsFreeEnd) {
  SolidParams s = paper_params(40, 2, 2);
  PlateParams& p = s.plates[0];
  p.thickness = 0.08;  // along x: the beam's length
  p.height = 0.003;
  p.base_center = Vec2(0.10, 0.05);
  p.clamped = {true, false, false, false};
  p.tip_edge = PlateEdge::right;
  p.tip_load = Vec2(0.0, -1e-4);
  PlateSystem plate(s, 0, common_with_gravity(0.0));
  const Vec2 tip = plate.tip_reference_position();
  EXPECT_NEAR(tip.x(), 0.10 + 0.04, 1e-12);
  EXPECT_NEAR(tip.y(), 0.05 + 0.0015, 1e-12);
  plate.solve_static(0.0);
  EXPECT_NEAR(-plate.tip_displacement().y() / 1e-4, 6.903e-3, 0.01 * 6.903e-3);
  EXPECT_LT(std::abs(plate.tip_displacement().x()), 1e-3 * std::abs(plate.tip_displacement().y()));
}

// Monitors on a cantilever under a small tip line load P: along the
// centreline the deflection is Euler-Bernoulli's P y^2 (3 L - y) / (6 E' I);
// a monitor at the tip is the tip; a quarter of the thickness off the
// centreline at mid-height the bending stress is sigma_yy = P (L - y) e / I,
// and with sigma_xx = 0 and plane strain's sigma_zz = nu sigma_yy the von
// Mises stress is |sigma_yy| sqrt(1 - nu + nu^2) (shear adds 0.15 %).
TEST(SolidStatics, MonitorsFollowTheCantileversDeflectionAndStress) {
  SolidParams s = paper_params(2, 40, 2);
  PlateParams& pl = s.plates[0];
  const double L = pl.height, t = pl.thickness, xc = pl.base_center.x();
  const double fractions[3] = {0.25, 0.5, 0.75};
  for (int k = 0; k < 3; ++k) pl.monitors.push_back({"y" + std::to_string(k), Vec2(xc, fractions[k] * L), false});
  pl.monitors.push_back({"tip", Vec2(xc, L), false});
  // Inside a cell, off every node (the 2 x 40 Q2 mesh has nodes every 0.75 mm
  // across and 1 mm along): the shape functions interpolate there.
  const double y_off = 0.3 * L + 0.0007;
  pl.monitors.push_back({"off", Vec2(xc + 0.1 * t, y_off), false});
  pl.monitors.push_back({"face", Vec2(xc + 0.25 * t, 0.5 * L), true});
  const double P = 1e-4;
  pl.tip_load = Vec2(P, 0.0);
  PlateSystem plate(s, 0, common_with_gravity(0.0));
  plate.solve_static(0.0);
  seiche::testing::LastRowSink row;
  plate.record(row);
  const double ei = bending_stiffness(s, t);
  for (int k = 0; k < 3; ++k) {
    const double y = fractions[k] * L;
    const double w = P * y * y * (3.0 * L - y) / (6.0 * ei);
    EXPECT_NEAR(row.at("displacement_x_y" + std::to_string(k)), w, 0.015 * w) << "y = " << y;
  }
  const double w_off = P * y_off * y_off * (3.0 * L - y_off) / (6.0 * ei);
  EXPECT_NEAR(row.at("displacement_x_off"), w_off, 0.015 * w_off);
  EXPECT_NEAR(row.at("displacement_x_tip"), plate.tip_displacement().x(), 1e-12 * plate.tip_displacement().x());
  EXPECT_NEAR(row.at("displacement_y_tip"), plate.tip_displacement().y(), 1e-9 * plate.tip_displacement().x());
  const double nu = s.material.poisson_ratio;
  const double sigma = P * 0.5 * L * (0.25 * t) / (t * t * t / 12.0);
  const double vm = sigma * std::sqrt(1.0 - nu + nu * nu);
  EXPECT_NEAR(row.at("von_mises_stress_face"), vm, 0.02 * vm);
  EXPECT_EQ(row.units.at("von_mises_stress_face"), "Pa");
  EXPECT_EQ(row.values.count("von_mises_stress_tip"), 0u);
}

// Elastica: dead horizontal tip load P on a slender cantilever (L/t = 100),
// P L^2 / EI = 1, 2, 5, 10; shortening u/L and deflection w/L within 1 %.
TEST(SolidStatics, ElasticaUnderDeadTipLoad) {
  SolidParams s = paper_params(2, 100, 2);
  s.plates[0].thickness = 0.0008;
  const double L = s.plates[0].height;
  const double ei = bending_stiffness(s, s.plates[0].thickness);
  PlateSystem plate(s, 0, common_with_gravity(0.0));
  const double k[4] = {1, 2, 5, 10};
  const double u_ref[4] = {0.05643, 0.16064, 0.38763, 0.55500};
  const double w_ref[4] = {0.30172, 0.49346, 0.71379, 0.81061};
  for (int i = 0; i < 4; ++i) {
    plate.set_tip_load(Vec2(k[i] * ei / (L * L), 0.0));
    plate.solve_static(0.0, Vec2::Zero(), 4);
    const Vec2 d = plate.tip_displacement();
    EXPECT_NEAR(d.x() / L, w_ref[i], 0.01 * w_ref[i]) << "P L^2/EI = " << k[i];
    EXPECT_NEAR(-d.y() / L, u_ref[i], 0.01 * u_ref[i]) << "P L^2/EI = " << k[i];
  }
}
