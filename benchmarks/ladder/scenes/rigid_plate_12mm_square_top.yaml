# A diagnostic of rung 3 (docs/validation.md, "A rounded top"), not a
# published case: configs/rigid_plate_oscillating.yaml with the rigid plate
# made 12 mm thick (x = 0.144 to 0.156 m, square corners, as a polygon),
# driven from rest as A (1 - cos 2 pi f t) (phase_deg -90; A = 2 mm,
# f = 2 Hz). Its linear theory: `seiche modes` on
# configs/rigid_plate_oscillating.yaml with the same wall as a rectangle.
name: rigid_plate_12mm_square_top
time: {end: 3.0}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0.001, snapshot_interval: 0}
fluid:
  density: 1000
  dx: 0.0015
  smoothing_ratio: 1.33
  sound_speed: auto
  viscosity: {model: artificial, alpha: 1.0, beta: 0.2, eta2: 0.001}
  xsph: 0.005
  water: {depth: 0.10}
coupling:
  rigid_walls:
    - name: plate
      shape: polygon
      vertices: [[0.144000, 0.000000], [0.156000, 0.000000], [0.156000, 0.080000], [0.144000, 0.080000]]
      motion: {type: sine, amplitude: [0.002, 0.0], frequency: 2.0, phase_deg: -90}
