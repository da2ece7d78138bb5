name: uav_obstacles_below
description: >-
  Test copy of uav_obstacles_dido.yaml with the guess it had before (below obstacle 2) and a
  two-start multi-start, which finds the cheaper route above both obstacles.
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
    # The homotopy below obstacle 2 the seed file used before (35.396 s); the multi-start leaves it.
    guess: {path: [[0, 0], [12, 2.5], [25, 0.5], [31.7, 6], [31.7, 9], [30, 10]]}
# Default sigmas (3 L, 0.3). Seed 4 is picked to keep the test short: its start 1 already finds the
# other homotopy (with seed 1 it is start 5; seeds 2, 3, 5-7 find none in 3 starts).
solver: {initial_margin: {speed: 0.002}, multi_start: {starts: 2, seed: 4}}
