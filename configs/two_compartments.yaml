# A plate taller than the water splits the tank into two compartments with
# levels of 0.10 m (left) and 0.06 m (right) (issue 4, docs/physics.md section 4).
# The plate is 3 mm thick, thinner than the kernel support 2h = 4 mm, so the
# coupler's barriers must stop pressure leaking through it.
# Stiff plate, E = 1 GPa, 120 mm high, clamped at the floor at x = 0.15 m:
#   the levels hold within 1 mm for 1 s and no particle crosses;
#   contact_force_x = rho g (0.10^2 - 0.06^2) / 2 = 31.4 N/m (hydrostatic);
#   static tip deflection under the pressure difference (Euler-Bernoulli,
#   plane strain, q = rho g 0.04 below 0.06 m, rho g (0.10 - y) above):
#   1.42 mm for E = 1 GPa.
# Softer plate, a few millimetres: --set solid.material.youngs_modulus=3.0e8
#   gives 4.74 mm; compare the mean tip_displacement_x over the last half
#   second with that (within 5 %).
# Coarser and faster: --set fluid.dx=0.003
name: two_compartments
time: {end: 1.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.001, snapshot_interval: 0.05}
solid:
  plane: strain   # the plate spans the tank's width: docs/solid.md, "Plane strain or plane stress"
  material: {model: saint_venant_kirchhoff, youngs_modulus: 1.0e9, poisson_ratio: 0.3, density: 2000}
  integrator: {type: wilson_theta, theta: 1.42}
  damping: {ratio: 0.08}
  plates:
    - name: plate
      thickness: 0.003
      height: 0.12
      base_center: [0.15, 0.0]
      elements: [4, 60]
      clamped: [bottom]
fluid:
  density: 1000
  dx: 0.0015
  smoothing_ratio: 1.33
  sound_speed: auto
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water:
    - {lo: [0.0, 0.0], hi: [0.1485, 0.10]}
    - {lo: [0.1515, 0.0], hi: [0.30, 0.06]}
coupling: {contact_passes: 3, active_set_max_iterations: 20, tunnelling_fraction: 0.25}
