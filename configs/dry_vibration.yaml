# The paper's vibration test (Demir 2020, Fig. 2) on a converged mesh: the
# 3 mm x 80 mm rubber plate (E = 10 MPa, nu = 0.3, rho = 2000 kg/m^3) stands
# in the empty tank, clamped at the floor at x = 0.15 m, in equilibrium under
# its own weight; it is released at t = 0 from a static tip deflection of
# 2 mm and decays with 8 % Rayleigh damping (fitted at the prestressed plate's
# first two natural frequencies). The run reports the measured first period
# and damping ratio in /meta (measured_period_solid, measured_damping_ratio_solid).
# Biquadratic 2 x 40 is converged (f1 within 0.05 % of 2 x 80, docs/solid.md);
# expect f1 = 5.16 Hz (T = 0.194 s; damped 0.194/sqrt(1 - 0.08^2)), not the
# paper's 0.114 s (docs/physics.md section 2).
name: dry_vibration
time: {end: 1.5, dt: 2.5e-4}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0, snapshot_interval: 0.01}
solid:
  plane: strain   # the plate spans the tank's width: docs/solid.md, "Plane strain or plane stress"
  material: {model: saint_venant_kirchhoff, youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}
  integrator: {type: wilson_theta, theta: 1.42}
  damping: {ratio: 0.08}
  plates:
    - name: plate
      thickness: 0.003
      height: 0.08
      base_center: [0.15, 0.0]
      elements: [2, 40]
      degree: 2
      clamped: [bottom]
      initial: {static: true, release_tip_deflection: 0.002}
