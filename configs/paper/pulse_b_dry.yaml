# Makris-Black type B pulse (one cosine), T_p = 0.6 s, a_p = 1.57 m/s^2
# The paper's plate alone in the empty tank (Demir 2020, section 3.1, Fig. 9 / 3.2, Fig. 14):
# 3 mm x 80 mm rubber, 4 x 40 bilinear quads, E = 10 MPa, nu = 0.3, rho = 2000 kg/m^3,
# 8 % damping in the plate's first mode, mass-proportional (the paper's Eq. 3,
# C = int mu N^T N dV; docs/reproduction.md section 4.5), clamped at the floor at x = 0.15 m, in a 0.30 x 0.25 m tank.
# Tank frame: the plate feels g - a_table(t) e_x; the tip displacement is relative to the tank.
# The pulse starts 1 us after t = 0: the table is at rest at t = 0 and the B/C1
# acceleration jumps to a_p cos(phi) at once; the plate's static start solves the
# equilibrium under the body force at t = 0, which must be gravity alone (a start
# at exactly 0 would pre-bend the plate by the pulse's first value; docs/reproduction.md).
name: pulse_b_dry
time: {end: 2.0, dt: 5.0e-4}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0, snapshot_interval: 0.05}
excitation: {type: pulse_b, period: 0.6, amplitude: 1.57, start: 1.0e-6}
solid:
  plane: strain   # the plate spans the tank's width: docs/solid.md, "Plane strain or plane stress"
  material: {model: saint_venant_kirchhoff, youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}
  integrator: {type: wilson_theta, theta: 1.42}
  damping: {ratio: 0.08, proportional_to: mass}
  plates:
    - name: plate
      thickness: 0.003
      height: 0.08
      base_center: [0.15, 0.0]
      elements: [4, 40]
      clamped: [bottom]
