name: fuzz
description: x
seed_reference: x
vehicle: {speed_max: 1}
start: {position: [0, 0]}
goal: {position: [10, 0]}
phases:
  - nodes: 100000000
    guess: {path: [[0, 0], [10, 0]]}
