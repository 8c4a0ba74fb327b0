# Base-excited dry plate: the paper's plate (converged biquadratic 2 x 40 mesh)
# standing in the empty tank under a sine table acceleration
# a = 1.57 sin(2 pi t / 0.6) m/s^2 for 3 cycles, then free motion. Solved in
# the tank frame (body force g - a_table e_x); the tip displacement is
# relative to the tank. 8 % Rayleigh damping at the first two frequencies.
name: dry_sine
time: {end: 3.0, dt: 5.0e-4}
tank: {length: 0.30, height: 0.25}
gravity: [0, -9.81]
output: {timeseries_interval: 0, snapshot_interval: 0.02}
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
      elements: [2, 40]
      degree: 2
      clamped: [bottom]
