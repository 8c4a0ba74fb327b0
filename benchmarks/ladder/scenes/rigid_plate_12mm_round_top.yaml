# A diagnostic of rung 3 (docs/validation.md, "A rounded top"), not a
# published case: configs/rigid_plate_oscillating.yaml with the rigid plate
# made 12 mm thick (x = 0.144 to 0.156 m) and its top rounded to a half
# circle of radius 6 mm (24 edges; the top still at 80 mm), driven from rest
# as A (1 - cos 2 pi f t) (phase_deg -90; A = 2 mm, f = 2 Hz). Beside
# rigid_plate_12mm_square_top.yaml (the same plate with square corners) it
# shows how much of the water's loss the sharp corners take.
name: rigid_plate_12mm_round_top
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
      vertices: [[0.144000, 0.000000], [0.156000, 0.000000], [0.156000, 0.074000], [0.155949, 0.074783], [0.155796, 0.075553], [0.155543, 0.076296], [0.155196, 0.077000], [0.154760, 0.077653], [0.154243, 0.078243], [0.153653, 0.078760], [0.153000, 0.079196], [0.152296, 0.079543], [0.151553, 0.079796], [0.150783, 0.079949], [0.150000, 0.080000], [0.149217, 0.079949], [0.148447, 0.079796], [0.147704, 0.079543], [0.147000, 0.079196], [0.146347, 0.078760], [0.145757, 0.078243], [0.145240, 0.077653], [0.144804, 0.077000], [0.144457, 0.076296], [0.144204, 0.075553], [0.144051, 0.074783], [0.144000, 0.074000]]
      motion: {type: sine, amplitude: [0.002, 0.0], frequency: 2.0, phase_deg: -90}
