# Free sloshing in the paper's tank: first mode, surface eta = A cos(pi x / L)
# with A = 3 mm, released from rest. Linear theory: f1 = 1.425 Hz (T 0.702 s).
# /meta/measured_sloshing_frequency is measured from water_level_left.
name: sloshing_free
time: {end: 4.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.0025, snapshot_interval: 0.05}
fluid:
  dx: 0.0015
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2}   # the paper; try alpha: 0.02 for low dissipation
  water: {depth: 0.10}
  perturbation: {mode: 1, amplitude: 0.003}
  gauges:
    - {name: mid, x: 0.15}
  probes:
    - {name: floor_left, at: [0.0, 0.0]}
