#!/usr/bin/python3
"""A rigid wall of the paper plate's bent shape, at rest in the paper's still
water: a diagnostic of the static test (docs/validation.md, "A static
test"), not a published case.

The plate (3 x 80 mm, its base centred at x = 0.15 m on the floor) bent as a
cantilever under a tip load, u(y) = D (3 s^2 - s^3) / 2 with s = y / L: its
faces t/2 either side of the bent centre line, perpendicular to it, and its
top perpendicular to it, as the plate solver's outline is. Every other
setting is configs/rigid_plate_oscillating.yaml's, with the wall fixed.

    /usr/bin/python3 benchmarks/ladder/bent_wall_scene.py D OUT.yaml [--face-segments 80] [--top-segments 8]

D: the tip deflection (m). 80 and 8 segments put the outline's nodes where
the plate's Q2 mesh (4 x 40 elements) has them.
"""
import argparse
import math
import os

L, X_BASE, T = 0.08, 0.15, 0.003  # the paper's plate: height, base centre, thickness (m)
HERE = os.path.dirname(os.path.abspath(__file__))


def outline(d, n_face, n_top):
    """The bent plate's outline, counter-clockwise from the base's right corner."""
    def u(y):
        s = y / L
        return d * (3 * s * s - s ** 3) / 2

    def slope(y):
        s = y / L
        return d * (6 * s - 3 * s * s) / (2 * L)

    def face(y, side):  # side +1: the right face, -1: the left
        th = math.atan(slope(y))
        return (X_BASE + u(y) + side * T / 2 * math.cos(th), y - side * T / 2 * math.sin(th))

    ys = [L * i / n_face for i in range(n_face + 1)]
    right_top, left_top = face(L, +1), face(L, -1)
    top = [(right_top[0] + (left_top[0] - right_top[0]) * k / n_top,
            right_top[1] + (left_top[1] - right_top[1]) * k / n_top) for k in range(1, n_top)]
    return [face(y, +1) for y in ys] + top + [face(y, -1) for y in reversed(ys)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tip", type=float, help="tip deflection D (m)")
    ap.add_argument("out", help="scene file to write")
    ap.add_argument("--face-segments", type=int, default=80)
    ap.add_argument("--top-segments", type=int, default=8)
    a = ap.parse_args()
    base = open(os.path.join(HERE, "..", "..", "configs", "rigid_plate_oscillating.yaml")).read()
    body = base[base.index("name:"):base.index("coupling:")].replace("rigid_plate_oscillating", "rigid_bent_plate_at_rest")
    vertices = ", ".join("[%.8f, %.8f]" % p for p in outline(a.tip, a.face_segments, a.top_segments))
    with open(a.out, "w") as f:
        f.write("# The paper plate's shape bent to a tip deflection of %g m, held at rest\n" % a.tip)
        f.write("# (benchmarks/ladder/bent_wall_scene.py; docs/validation.md, \"A static test\").\n")
        f.write(body)
        f.write("coupling:\n  rigid_walls:\n    - name: plate\n      shape: polygon\n")
        f.write("      vertices: [%s]\n      motion: {type: fixed}\n" % vertices)


if __name__ == "__main__":
    main()
