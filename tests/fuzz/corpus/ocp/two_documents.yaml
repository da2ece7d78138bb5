name: fuzz
description: x
seed_reference: x
vehicle: {speed_min: 0.9, speed_max: 1.1, input_max: 0.5}
start: {position: [0, 0], velocity: [1, 0]}
goal: {position: [10, 0], velocity: [1, 0]}
obstacles:
  - {center: [5, 3], radius: 1}
phases:
  - name: only
    nodes: 5
    inside_circle: {center: [5, 0], radius: 20}
    guess: {path: [[0, 0], [10, 0]]}
---
