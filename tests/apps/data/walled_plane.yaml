# Unsolvable on purpose: one flat ellipse spans the whole workspace between start and goal, so every
# planner runs to its time limit (formation-plan's exit code 1 without relying on a planner being slow).
kind: plane
name: walled_plane
description: "A wall across the plane: the goal cannot be reached."
seed_reference: "section 3.3 (Eq. 3.4 ellipses), test only"
workspace: {lower: [-0.2, -0.2], upper: [1.2, 1.2]}
start: [0.0, 0.0]
goal: [1.0, 1.0]
ellipses:
  - {center: [0.5, 0.5], axes: [1.0, 0.05]}
