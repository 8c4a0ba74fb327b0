# Rung 2 of the accuracy ladder (docs/validation.md): the paper's plate in the
# paper's tank, straight and at rest at the start, under a small sine table
# acceleration, against linear theory's frequency response (`seiche modes
# --response`, the same scene and the same plate damping). The plate's
# static start is its weight alone; the tip answers at about 1.5 mm at
# 1.6 Hz with this amplitude (linear theory: 0.058 m per m/s^2), small
# against the plate's 80 mm.
#   seiche run configs/wet_forced_response.yaml --set excitation.frequency=F --set excitation.amplitude=A
# Coarser and faster: --set fluid.dx=0.003
name: wet_forced_response
time: {end: 6.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.0005, snapshot_interval: 0.1}
excitation: {type: sine, amplitude: 0.026, frequency: 1.6, initial_state: periodic}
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
      initial: {static: true}
fluid:
  density: 1000
  dx: 0.0015
  smoothing_ratio: 1.33
  sound_speed: auto
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water: {depth: 0.10}
coupling: {contact_passes: 3, active_set_max_iterations: 20, tunnelling_fraction: 0.25}
