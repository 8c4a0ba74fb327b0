# Resonant sine forcing of the paper's tank at its first sloshing frequency
# (1.425 Hz), 1.5 m/s^2 table acceleration, 10 s: large, breaking waves that
# run up the walls. Delta-SPH density diffusion keeps the pressure field clean.
name: sloshing_sine
time: {end: 10.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.005, snapshot_interval: 0.05}
excitation: {type: sine, amplitude: 1.5, frequency: 1.425, duration: 10}
fluid:
  dx: 0.0015
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2}
  density_diffusion: {delta: 0.1}
  water: {depth: 0.10}
  gauges:
    - {name: mid, x: 0.15}
  probes:
    - {name: floor_left, at: [0.0, 0.0]}
    - {name: wall_left, at: [0.0, 0.05]}
