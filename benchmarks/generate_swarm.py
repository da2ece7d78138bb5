#!/usr/bin/env python3
"""Write a formation scenario of N spacecraft for the size measurements (docs/results.md, "Size").

The spacecraft sit on a cubic grid of spacing 1.8 with collision radius 1 (so each grid neighbour
pair is within 2R and its margins go into trajectory.json), every one translating by [2, 1, 0.5]
and turning 30 deg about its body Z: the direct motion keeps every distance and so is valid, and
the planner's first connection solves it. Python 3 standard library only, deterministic.

Usage: python3 benchmarks/generate_swarm.py N OUTPUT.yaml   (the scenario's name is OUTPUT's stem)
"""
import math
import os
import sys

SPACING = 1.8
RADIUS = 1.0
SHIFT = (2.0, 1.0, 0.5)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    n, path = int(sys.argv[1]), sys.argv[2]
    side = max(1, math.ceil(round(n ** (1.0 / 3.0), 9)))
    extent = side * SPACING
    half = math.sin(math.radians(15.0))
    lines = [
        "name: %s" % os.path.splitext(os.path.basename(path))[0],
        "description: %d spacecraft on a grid, translating together (benchmarks/generate_swarm.py)" % n,
        "seed_reference: none (size measurement)",
        "workspace: {lower: [-2, -2, -2], upper: [%g, %g, %g]}" % ((extent + 3,) * 3),
        "collision_radius: %g" % RADIUS,
        "safety_margin: 0.02",
        "spacecraft:",
    ]
    for i in range(n):
        x, y, z = (i % side) * SPACING, (i // side % side) * SPACING, (i // side // side) * SPACING
        lines += [
            "  - name: sc%d" % (i + 1),
            "    start: {position: [%g, %g, %g]}" % (x, y, z),
            "    goal: {position: [%g, %g, %g], attitude: {quaternion: [0, 0, %.12g, %.12g]}}"
            % (x + SHIFT[0], y + SHIFT[1], z + SHIFT[2], half, math.cos(math.radians(15.0))),
        ]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
