# Wet free vibration (issue 4): the paper's plate, submerged in 0.10 m of still
# water, released from rest with a 5 mm tip deflection (static start under a
# tip load that gives it). The added mass of the water lengthens the period:
# compare measured_period_solid in /meta with the dry plate's (`seiche check`
# prints 5.66 Hz, 0.177 s, for this mesh; docs/physics.md section 6 lists 5.16 Hz
# under self-weight in air and 5.39 Hz with the buoyant weight, both without
# added mass). Density ratio plate/water = 2.
# With no viscosity and no damping (--set solid.damping.ratio=0
# --set fluid.viscosity.alpha=0 --set fluid.viscosity.beta=0 --set fluid.xsph=0
# --set fluid.density_diffusion.delta=0.1) the coupled free oscillation must not
# gain energy over 2 s: add --set coupling.load_iterations=1 (docs/coupler.md,
# "Energy of the undamped plate-water oscillation").
# Coarser and faster: --set fluid.dx=0.003
name: wet_free_vibration
time: {end: 2.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.0005, snapshot_interval: 0.02}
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
      initial: {static: true, release_tip_deflection: 0.005}
fluid:
  density: 1000
  dx: 0.0015
  smoothing_ratio: 1.33
  sound_speed: auto
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water: {depth: 0.10}
coupling: {contact_passes: 3, active_set_max_iterations: 20, tunnelling_fraction: 0.25}
