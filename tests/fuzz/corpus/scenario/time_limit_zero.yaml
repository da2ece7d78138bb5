name: fuzz
description: x
seed_reference: x
workspace: {lower: [-20, -20, -20], upper: [20, 20, 20]}
collision_radius: 2
spacecraft:
  - name: sc1
    start: {position: [0, 0, 0]}
    goal: {position: [0, 5, 0], attitude: {axis: [0, 0, 1], angle_deg: 90}}
  - name: sc2
    start: {position: [10, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
    goal: {position: [0, 15, 0]}
planner: {time_limit: 0}
