#!/usr/bin/python3
"""Checks coverage-map on an 8 x 8 grid (step 0.2) over the 2D narrow passage (seed 3.3, Example B):
the targets at the start and the goal are reached from them, a target inside the left ellipse is
infeasible and never reached, the direct connector reaches a target in plain view of the start but not
the goal behind the passage, the potential connector reaches at least what the direct one does from
the start in the lower half, the seed is in the header, the same seed gives the same random map, and a
formation scenario is an error (exit 2)."""
import argparse
import csv
import os
import subprocess
import sys


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args, work, connector, seed=1, extra=()):
    out = os.path.join(work, "%s_%d.csv" % (connector, seed))
    command = [args.app, os.path.join(args.source, "scenarios", "narrow_passage_2d.yaml"), "--connector",
               connector, "--grid", "8", "--seed", str(seed), "--out", out] + list(extra)
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        fail("%s: exit %d\n%s" % (" ".join(command), result.returncode, result.stderr))
    with open(out) as f:
        lines = f.read().splitlines()
    about = dict(l[2:].split(": ", 1) for l in lines if l.startswith("# "))
    cells = list(csv.DictReader(l for l in lines if not l.startswith("#")))
    if len(cells) != 64:
        fail("%s: expected 64 targets, got %d" % (out, len(cells)))
    return about, cells, lines


def at(cells, x, y):
    """The grid target nearest to (x, y)."""
    return min(cells, key=lambda c: (float(c["x"]) - x) ** 2 + (float(c["y"]) - y) ** 2)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--app", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    work = os.path.join(args.work, "coverage_map")
    os.makedirs(work, exist_ok=True)

    about, direct, _ = run(args, work, "direct")
    if about.get("seed") != "1" or about.get("connector") != "direct" or about.get("grid") != "8x8":
        fail("header: %s" % about)
    start, goal = at(direct, 0.0, 0.0), at(direct, 1.0, 1.0)
    if start["start_reached"] != "1" or goal["goal_reached"] != "1":
        fail("the start's and the goal's own targets must be reached from them: %s %s" % (start, goal))
    inside = at(direct, 0.2, 0.4)  # ellipse centre (0.2, 0.44), half axes (0.5, 0.05)
    if inside["valid"] != "0" or inside["start_reached"] != "0" or inside["goal_reached"] != "0":
        fail("a target inside the left ellipse must be infeasible and unreached: %s" % inside)
    if at(direct, 0.2, 0.0)["start_reached"] != "1":
        fail("direct must reach (0.2, 0) in plain view of the start")
    if goal["start_reached"] != "0":
        fail("direct cannot reach the goal from the start in one call (the passage blocks it): %s" % goal)
    stop = (float(goal["start_stop_x"]), float(goal["start_stop_y"]))
    if not (stop[1] < 0.44):
        fail("the direct branch toward the goal must stop below the left ellipse, stopped at %s" % (stop,))

    _, potential, _ = run(args, work, "potential")
    lower = [(d, p) for d, p in zip(direct, potential) if d["valid"] == "1" and float(d["y"]) < 0.3]
    missed = [(p["x"], p["y"]) for d, p in lower if d["start_reached"] == "1" and p["start_reached"] != "1"]
    if missed:
        fail("potential misses lower-half targets that direct reaches from the start: %s" % missed)

    _, _, one = run(args, work, "random", 5, ["--param", "trials=8"])
    _, _, two = run(args, work, "random", 5, ["--param", "trials=8"])
    strip = lambda lines: [l for l in lines if not l.startswith("# seconds") and not l.startswith("# command")]
    if strip(one) != strip(two):
        fail("the same seed gave two different random maps")

    bad = subprocess.run([args.app, os.path.join(args.source, "scenarios", "three_spacecraft.yaml"),
                          "--out", os.path.join(work, "bad.csv")], capture_output=True, text=True)
    if bad.returncode != 2 or "kind" not in bad.stderr:
        fail("a formation scenario: expected exit 2 naming 'kind', got %d\n%s" % (bad.returncode, bad.stderr))
    print("OK: start/goal targets reached, obstacle target infeasible, direct blocked by the passage, "
          "random map reproducible from its seed")


if __name__ == "__main__":
    main()
