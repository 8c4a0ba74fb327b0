# The paper's vibration test (Demir 2020, Fig. 2) on the paper's mesh: the
# 3 mm x 80 mm rubber plate (E = 10 MPa, nu = 0.3, rho = 2000 kg/m^3) stands
# in the empty tank, clamped at the floor at x = 0.15 m, in equilibrium under
# its own weight; it is released at t = 0 from a static tip deflection of
# 2 mm and decays with 8 % damping in its first mode (mass-proportional, the
# paper's Eq. 3; docs/reproduction.md section 4.5). The run reports the measured first period
# and damping ratio in /meta (measured_period_solid, measured_damping_ratio_solid).
# 160 bilinear quads (4 x 40, full 2 x 2 Gauss integration) as in the paper; they lock
# in bending and stiffen the plate (docs/solid.md compares with converged meshes);
# the paper reports 0.114 s (docs/physics.md section 2).
name: dry_vibration_paper_mesh
time: {end: 1.5, dt: 2.5e-4}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0, snapshot_interval: 0.01}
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
      degree: 1
      clamped: [bottom]
      initial: {static: true, release_tip_deflection: 0.002}
