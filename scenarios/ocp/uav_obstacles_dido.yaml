name: uav_obstacles_dido
description: >-
  Minimum-time 2D UAV (double integrator with a speed band and an input bound) from (0,0) heading +x
  to (30,10) heading -x around DIDO's two circular obstacles; one phase.
seed_reference: "appendix A.1-A.2, Eqs. A.1-A.10, Fig. A.1 (bounds of section 4.6)"
seed_results:
  - {software: DIDO, cost: 35.5, time_s: 28.4, calls: 18440}
vehicle: {speed_min: 0.9, speed_max: 1.1, input_max: 0.5}   # Eqs. A.4-A.5, numbers of section 4.6
start: {position: [0, 0], velocity: [1, 0]}                  # Eqs. A.6, A.8
goal: {position: [30, 10], velocity: [-1, 0]}                # Eqs. A.7, A.9
obstacles:                                                   # Eq. A.10
  - {center: [10, 0], radius: 2}
  - {center: [25, 4], radius: 3}
phases:
  - name: flight
    nodes: 41
    # Above obstacle 1, above obstacle 2, then a left turn onto the goal heading (-x). The guess fixes which
    # side of each obstacle is taken; this homotopy was found by the seeded multi-start
    # (solver.multi_start, 8 starts, seed 1, position_sigma 3) and is cheaper than the one below
    # obstacle 2 this file used before (35.396 s), docs/ocp.md.
    guess: {path: [[0, 0], [12, 3.3], [25, 7.2], [31, 6.6], [31.7, 9], [30, 10]]}
# Between-node safety up front (docs/ocp.md, Results): 2e-3 in ||v||^2 (0.09% of V_max^2) off both speed
# bounds at every point; without it 4-7 refinement rounds were needed.
solver: {initial_margin: {speed: 0.002}}
