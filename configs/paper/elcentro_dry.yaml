# El Centro 1940 NS (PEER AT2, 0.02 s, whole 31.2 s record), scaled to PGA 1.57 m/s^2 as in the paper, cubic baseline (ends at rest); run for the first 10 s (the paper's dry peak is at 2.75 s)
# The paper's plate alone in the empty tank (Demir 2020, section 3.1, Fig. 9 / 3.2, Fig. 14):
# 3 mm x 80 mm rubber, 4 x 40 bilinear quads, E = 10 MPa, nu = 0.3, rho = 2000 kg/m^3,
# 8 % damping in the plate's first mode, mass-proportional (the paper's Eq. 3,
# C = int mu N^T N dV; docs/reproduction.md section 4.5), clamped at the floor at x = 0.15 m, in a 0.30 x 0.25 m tank.
# Tank frame: the plate feels g - a_table(t) e_x; the tip displacement is relative to the tank.
name: elcentro_dry
time: {end: 10.0, dt: 5.0e-4}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0, snapshot_interval: 0.1}
excitation:
  type: record
  file: ../../data/ground_motions/elcentro_1940_ns_peknold.at2
  scale_to_pga: 1.57
  baseline: polynomial
  baseline_order: 3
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
