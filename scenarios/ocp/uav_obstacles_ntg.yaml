name: uav_obstacles_ntg
description: >-
  Minimum-time 2D UAV from (0,0) heading +x to (30,10) heading -x around NTG's two circular
  obstacles; one phase.
seed_reference: "appendix A.1, A.3, Eqs. A.1-A.10, Fig. A.2 (bounds of section 4.6)"
seed_results:
  - {software: NTG, cost: 36.45, time_s: 1.0, calls: 1080}
vehicle: {speed_min: 0.9, speed_max: 1.1, input_max: 0.5}
start: {position: [0, 0], velocity: [1, 0]}
goal: {position: [30, 10], velocity: [-1, 0]}
obstacles:
  - {center: [15, 7], radius: 5}
  - {center: [25, 4], radius: 3}
phases:
  - name: flight
    nodes: 41
    # Below obstacle 1, above obstacle 2, then a left turn onto the goal heading (-x). The guess fixes which
    # side of each obstacle is taken; this homotopy was found by the seeded multi-start
    # (solver.multi_start, 8 starts, seed 1, position_sigma 3) and is cheaper than the one below
    # obstacle 2 this file used before (35.192 s), docs/ocp.md.
    guess: {path: [[0, 0], [15, 1.6], [21, 5], [25, 7.2], [31, 6.6], [31.7, 9], [30, 10]]}
# Between-node safety up front (docs/ocp.md, Results): 2e-3 in ||v||^2 (0.09% of V_max^2) off both speed
# bounds at every point; without it 4-7 refinement rounds were needed.
solver: {initial_margin: {speed: 0.002}}
