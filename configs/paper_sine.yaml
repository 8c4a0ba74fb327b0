# The paper's scene (Demir 2020, section 3) under a sine base acceleration:
# a = 1.57 sin(2 pi t / 0.6) m/s^2 for 3 cycles (the amplitude and period of
# the paper's pulses), then free motion. Tank 0.30 x 0.25 m, water 0.10 m,
# the 3 mm x 80 mm rubber plate clamped at x = 0.15 m, all at the paper's
# resolution (plate 4 x 40 quads, dx = 1.5 mm). Tank frame: every body feels
# g - a_table(t) e_x. Output: tip_displacement_x/y, water_level_left/right,
# kinetic energies, the coupler's series (docs/coupler.md).
# Coarser and faster: --set fluid.dx=0.003
name: paper_sine
time: {end: 3.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.0005, snapshot_interval: 0.02}
excitation: {type: sine, amplitude: 1.57, period: 0.6, cycles: 3}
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
  sound_speed: auto
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water: {depth: 0.10}
coupling: {contact_passes: 3, active_set_max_iterations: 20, tunnelling_fraction: 0.25}
