# Makris-Black type B pulse (one cosine), T_p = 0.6 s, a_p = 1.57 m/s^2
# The paper's experiment (Demir 2020, section 3): a rubber plate standing in
# water on a shake table. 0.30 x 0.25 m rigid tank, water 0.10 m deep.
# Plate: 3 mm x 80 mm, 4 x 40 bilinear quads, E = 10 MPa, nu = 0.3,
# rho = 2000 kg/m^3, 8 % damping in the dry plate's first mode, mass-proportional
# (the paper's Eq. 3, the same coefficient dry and wet; docs/reproduction.md
# section 4.5), clamped at the floor at
# x = 0.15 m. Water: WCSPH, dx = 1.5 mm, h = 1.33 dx, Monaghan viscosity
# alpha = 1, beta = 0.2, eta^2 = 0.001 h^2, XSPH eps = 0.005; the paper gives no
# sound speed: c0 = 10 sqrt(g H) = 9.9 m/s (auto). Coupling: node-to-line
# contact (paper section 2.3), coupler defaults. Tank frame: every body feels
# g - a_table(t) e_x; displacements are relative to the tank.
# Coarser and faster: --set fluid.dx=0.003 (see docs/reproduction.md).
# The pulse starts 1 us after t = 0: the table is at rest at t = 0 and the B/C1
# acceleration jumps to a_p cos(phi) at once; the plate's static start solves the
# equilibrium under the body force at t = 0, which must be gravity alone (a start
# at exactly 0 would pre-bend the plate by the pulse's first value; docs/reproduction.md).
name: pulse_b_wet
time: {end: 2.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.0005, snapshot_interval: 0.02}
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
fluid:
  density: 1000
  dx: 0.0015
  smoothing_ratio: 1.33
  sound_speed: auto
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water: {depth: 0.10}
coupling: {contact_passes: 3, active_set_max_iterations: 20, tunnelling_fraction: 0.25}
