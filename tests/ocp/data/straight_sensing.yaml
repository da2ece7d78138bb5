name: straight_sensing
description: >-
  A case whose optimum is known: (0,0) to (40,0), both heading +x at speed 1, through a sensing disc
  on the line; the straight full-speed flight is optimal and meets the 9 s in the disc.
seed_reference: "test: MinimumTimeBound against an analytic optimum (sections 4.5-4.6 bounds)"
vehicle: {speed_min: 0.9, speed_max: 1.1, input_max: 0.5}
start: {position: [0, 0], velocity: [1, 0]}
goal: {position: [40, 0], velocity: [1, 0]}
phases:
  - name: to sensing area
    nodes: 31
    guess: {path: [[0, 0], [15, 0]]}
  - name: sensing
    nodes: 11
    duration: {min: 9}
    inside_circle: {center: [20, 0], radius: 5}
    guess: {path: [[15, 0], [25, 0]], duration: 9}
  - name: to goal
    nodes: 31
    guess: {path: [[25, 0], [40, 0]]}
