# The paper's tank and plate at rest (Demir 2020, section 3; docs/physics.md sections 1 and 4).
# 0.30 x 0.25 m tank, water 0.10 m deep, the 3 mm x 80 mm rubber plate clamped
# at the floor at x = 0.15 m, fully submerged. No excitation: the water settles
# around the plate. What to look for (issue 4):
#   |tip_displacement_x| < 0.1 mm after settling (the two sides press equally),
#   contact_force_x near zero, no particle inside the plate (max_residual_overlap ~ 0),
#   the plate's axial compression close to its buoyant weight:
#   (2000 - 1000) kg/m^3 * 9.81 * 0.003 * 0.08 = 2.35 N/m, and the vertical
#   contact force contact_force_y close to the water's pressure on the top edge.
# Coarser and faster: --set fluid.dx=0.003
name: submerged_plate_hydrostatic
time: {end: 1.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.001, snapshot_interval: 0.05}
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
      elements: [4, 40]
      clamped: [bottom]
fluid:
  density: 1000
  dx: 0.0015
  smoothing_ratio: 1.33
  sound_speed: auto          # 10 sqrt(g H) = 9.9 m/s
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water: {depth: 0.10}
  probes:
    - {name: floor_left, at: [0.075, 0.0]}
    - {name: floor_right, at: [0.225, 0.0]}
coupling: {contact_passes: 3, active_set_max_iterations: 20, tunnelling_fraction: 0.25}
