kind: plane
name: fuzz
description: x
seed_reference: x
workspace: {lower: [0, 0], upper: [10, 10]}
start: [1, 1]
goal: [9, 9]
ellipses:
  - {center: [5, 5], axes: [1, 2]}
  - {center: [5, 5], axes: [1, 2], center: [1, 1]}
