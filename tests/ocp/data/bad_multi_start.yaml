name: bad_multi_start
description: a misspelt multi-start key on line 13
seed_reference: "test"
vehicle: {speed_min: 0.9, speed_max: 1.1, input_max: 0.5}
start: {position: [0, 0], velocity: [1, 0]}
goal: {position: [3, 0], velocity: [1, 0]}
phases:
  - name: only
    guess: {path: [[0, 0], [3, 0]]}
solver:
  multi_start:
    starts: 2
    sed: 4
