# The load alone on a rocking plate (issue 17, rung 3): the rigid plate of
# configs/rigid_plate_oscillating.yaml (3 x 80 mm on the floor at mid length,
# 2 cm of water above it) rocked about the middle of its foot as
# Theta sin(2 pi f t), its top swinging 2 mm along x: a flap hinged on the
# floor, the rigid shape nearest the plate's own first mode. The water's
# moment about the pivot (pressure_moment + contact_moment in /timeseries)
# against linear potential flow: `seiche modes` on this scene prints the
# linear moment, and `--forced T:DT` its history from rest (docs/validation.md,
# rung 3). Change the frequency with
# --set coupling.rigid_walls[0].motion.frequency=F.
name: rigid_plate_rocking
time: {end: 4.0}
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
      shape: rectangle
      corner: [0.1485, 0.0]
      size: [0.003, 0.08]
      motion: {type: sine, rotation_deg: -1.4324, pivot: [0.15, 0.0], frequency: 2.0, phase_deg: 0}
