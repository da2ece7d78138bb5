# Not in the seed: the star rotation of section 3.4.8 (Table 3.2) with 32 spacecraft, for scaling
# runs.
# Layout (invented; the seed only says 'a spacecraft in the center and the remainder in concentric
# rings'): centre sc1 and rings of 6, 10, 15 members (radii 5 to 15 in steps of 5, every other
# ring turned half a member spacing), all in the X-Y plane.
# Body X of every ring member within 40 deg of the next member counter-clockwise in its ring; body
# Z of every ring member within 40 deg of sc1 ('the choice of which vector depends on the size of
# the formation'); sc1 points body X at sc2.
# The rotation is 90 deg about the formation normal (inertial Z) through sc1; goal positions and
# attitudes are the start ones rotated rigidly. Ring members start with body X and body Z the same
# angle off their two targets. On straight paths the inner ring cuts its 90 deg arcs at 5*cos(45
# deg) = 3.54 < 3.57 from sc1: the direct motion collides.
# Written by scenarios/generate_large.py; edit that script, not this file.
name: star_rotation_32
description: >-
  32 spacecraft in a star-like formation (a centre spacecraft and three concentric rings) rotate
  90 deg about the formation normal while each ring member points body X at the next member
  counter-clockwise and body Z at the centre, both within 40 deg (scaling version of seed
  3.4.8).
seed_reference: "none (scaling version of 3.4.8)"
workspace: {lower: [-20, -20, -10], upper: [20, 20, 10]}
collision_radius: 3.5
safety_margin: 0.02
inertia: [1, 1, 1]
spacecraft:
  - name: sc1
    instruments: {ranging: [1, 0, 0]}
    start: {position: [0, 0, 0], attitude: {quaternion: [0, 0, 0.707106781, 0.707106781]}}
    goal: {position: [0, 0, 0], attitude: {quaternion: [0, 0, 1, 0]}}
  - name: sc2
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [0, 5, 0], attitude: {quaternion: [-0.092295956, 0.701057385, -0.701057385, 0.092295956]}}
    goal: {position: [-5, 0, 0], attitude: {quaternion: [-0.560985527, 0.430459335, -0.430459335, 0.560985527]}}
  - name: sc3
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-4.330127019, 2.5, 0], attitude: {quaternion: [-0.430459335, 0.560985527, -0.560985527, 0.430459335]}}
    goal: {position: [-2.5, -4.330127019, 0], attitude: {quaternion: [-0.701057385, 0.092295956, -0.092295956, 0.701057385]}}
  - name: sc4
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-4.330127019, -2.5, 0], attitude: {quaternion: [-0.653281482, 0.27059805, -0.27059805, 0.653281482]}}
    goal: {position: [2.5, -4.330127019, 0], attitude: {quaternion: [-0.653281482, -0.27059805, 0.27059805, 0.653281482]}}
  - name: sc5
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [0, -5, 0], attitude: {quaternion: [-0.701057385, -0.092295956, 0.092295956, 0.701057385]}}
    goal: {position: [5, 0, 0], attitude: {quaternion: [-0.430459335, -0.560985527, 0.560985527, 0.430459335]}}
  - name: sc6
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [4.330127019, -2.5, 0], attitude: {quaternion: [-0.560985527, -0.430459335, 0.430459335, 0.560985527]}}
    goal: {position: [2.5, 4.330127019, 0], attitude: {quaternion: [-0.092295956, -0.701057385, 0.701057385, 0.092295956]}}
  - name: sc7
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [4.330127019, 2.5, 0], attitude: {quaternion: [-0.27059805, -0.653281482, 0.653281482, 0.27059805]}}
    goal: {position: [-2.5, 4.330127019, 0], attitude: {quaternion: [0.27059805, -0.653281482, 0.653281482, -0.27059805]}}
  - name: sc8
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-3.090169944, 9.510565163, 0], attitude: {quaternion: [-0.1650708, 0.687569365, -0.687569365, 0.1650708]}}
    goal: {position: [-9.510565163, -3.090169944, 0], attitude: {quaternion: [-0.602907642, 0.369462278, -0.369462278, 0.602907642]}}
  - name: sc9
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-8.090169944, 5.877852523, 0], attitude: {quaternion: [-0.369462278, 0.602907642, -0.602907642, 0.369462278]}}
    goal: {position: [-5.877852523, -8.090169944, 0], attitude: {quaternion: [-0.687569365, 0.1650708, -0.1650708, 0.687569365]}}
  - name: sc10
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-10, 0, 0], attitude: {quaternion: [-0.537688215, 0.459229119, -0.459229119, 0.537688215]}}
    goal: {position: [0, -10, 0], attitude: {quaternion: [-0.704927007, -0.055478959, 0.055478959, 0.704927007]}}
  - name: sc11
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-8.090169944, -5.877852523, 0], attitude: {quaternion: [-0.653281482, 0.27059805, -0.27059805, 0.653281482]}}
    goal: {position: [5.877852523, -8.090169944, 0], attitude: {quaternion: [-0.653281482, -0.27059805, 0.27059805, 0.653281482]}}
  - name: sc12
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-3.090169944, -9.510565163, 0], attitude: {quaternion: [-0.704927007, 0.055478959, -0.055478959, 0.704927007]}}
    goal: {position: [9.510565163, -3.090169944, 0], attitude: {quaternion: [-0.537688215, -0.459229119, 0.459229119, 0.537688215]}}
  - name: sc13
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [3.090169944, -9.510565163, 0], attitude: {quaternion: [-0.687569365, -0.1650708, 0.1650708, 0.687569365]}}
    goal: {position: [9.510565163, 3.090169944, 0], attitude: {quaternion: [-0.369462278, -0.602907642, 0.602907642, 0.369462278]}}
  - name: sc14
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [8.090169944, -5.877852523, 0], attitude: {quaternion: [-0.602907642, -0.369462278, 0.369462278, 0.602907642]}}
    goal: {position: [5.877852523, 8.090169944, 0], attitude: {quaternion: [-0.1650708, -0.687569365, 0.687569365, 0.1650708]}}
  - name: sc15
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [10, 0, 0], attitude: {quaternion: [-0.459229119, -0.537688215, 0.537688215, 0.459229119]}}
    goal: {position: [0, 10, 0], attitude: {quaternion: [0.055478959, -0.704927007, 0.704927007, -0.055478959]}}
  - name: sc16
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [8.090169944, 5.877852523, 0], attitude: {quaternion: [-0.27059805, -0.653281482, 0.653281482, 0.27059805]}}
    goal: {position: [-5.877852523, 8.090169944, 0], attitude: {quaternion: [0.27059805, -0.653281482, 0.653281482, -0.27059805]}}
  - name: sc17
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [3.090169944, 9.510565163, 0], attitude: {quaternion: [-0.055478959, -0.704927007, 0.704927007, 0.055478959]}}
    goal: {position: [-9.510565163, 3.090169944, 0], attitude: {quaternion: [0.459229119, -0.537688215, 0.537688215, -0.459229119]}}
  - name: sc18
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [0, 15, 0], attitude: {quaternion: [-0.03700711, 0.706137716, -0.706137716, 0.03700711]}}
    goal: {position: [-15, 0, 0], attitude: {quaternion: [-0.525482745, 0.473146789, -0.473146789, 0.525482745]}}
  - name: sc19
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-6.101049646, 13.703181865, 0], attitude: {quaternion: [-0.183012702, 0.683012702, -0.683012702, 0.183012702]}}
    goal: {position: [-13.703181865, -6.101049646, 0], attitude: {quaternion: [-0.612372436, 0.353553391, -0.353553391, 0.612372436]}}
  - name: sc20
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-11.147172382, 10.036959095, 0], attitude: {quaternion: [-0.321019761, 0.630036755, -0.630036755, 0.321019761]}}
    goal: {position: [-10.036959095, -11.147172382, 0], attitude: {quaternion: [-0.672498512, 0.218508012, -0.218508012, 0.672498512]}}
  - name: sc21
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-14.265847744, 4.635254916, 0], attitude: {quaternion: [-0.444996716, 0.549525179, -0.549525179, 0.444996716]}}
    goal: {position: [-4.635254916, -14.265847744, 0], attitude: {quaternion: [-0.703233176, 0.073912785, -0.073912785, 0.703233176]}}
  - name: sc22
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-14.917828431, -1.567926949, 0], attitude: {quaternion: [-0.549525179, 0.444996716, -0.444996716, 0.549525179]}}
    goal: {position: [1.567926949, -14.917828431, 0], attitude: {quaternion: [-0.703233176, -0.073912785, 0.073912785, 0.703233176]}}
  - name: sc23
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-12.990381057, -7.5, 0], attitude: {quaternion: [-0.630036755, 0.321019761, -0.321019761, 0.630036755]}}
    goal: {position: [7.5, -12.990381057, 0], attitude: {quaternion: [-0.672498512, -0.218508012, 0.218508012, 0.672498512]}}
  - name: sc24
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-8.816778784, -12.135254916, 0], attitude: {quaternion: [-0.683012702, 0.183012702, -0.183012702, 0.683012702]}}
    goal: {position: [12.135254916, -8.816778784, 0], attitude: {quaternion: [-0.612372436, -0.353553391, 0.353553391, 0.612372436]}}
  - name: sc25
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-3.118675362, -14.672214011, 0], attitude: {quaternion: [-0.706137716, 0.03700711, -0.03700711, 0.706137716]}}
    goal: {position: [14.672214011, -3.118675362, 0], attitude: {quaternion: [-0.525482745, -0.473146789, 0.473146789, 0.525482745]}}
  - name: sc26
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [3.118675362, -14.672214011, 0], attitude: {quaternion: [-0.698401123, -0.110615871, 0.110615871, 0.698401123]}}
    goal: {position: [14.672214011, 3.118675362, 0], attitude: {quaternion: [-0.415626938, -0.572061403, 0.572061403, 0.415626938]}}
  - name: sc27
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [8.816778784, -12.135254916, 0], attitude: {quaternion: [-0.66014105, -0.253404407, 0.253404407, 0.66014105]}}
    goal: {position: [12.135254916, 8.816778784, 0], attitude: {quaternion: [-0.287606238, -0.645974188, 0.645974188, 0.287606238]}}
  - name: sc28
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [12.990381057, -7.5, 0], attitude: {quaternion: [-0.593029646, -0.385117955, 0.385117955, 0.593029646]}}
    goal: {position: [7.5, 12.990381057, 0], attitude: {quaternion: [-0.147015766, -0.691654801, 0.691654801, 0.147015766]}}
  - name: sc29
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [14.917828431, -1.567926949, 0], attitude: {quaternion: [-0.5, -0.5, 0.5, 0.5]}}
    goal: {position: [1.567926949, 14.917828431, 0], attitude: {quaternion: [0, -0.707106781, 0.707106781, 0]}}
  - name: sc30
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [14.265847744, 4.635254916, 0], attitude: {quaternion: [-0.385117955, -0.593029646, 0.593029646, 0.385117955]}}
    goal: {position: [-4.635254916, 14.265847744, 0], attitude: {quaternion: [0.147015766, -0.691654801, 0.691654801, -0.147015766]}}
  - name: sc31
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [11.147172382, 10.036959095, 0], attitude: {quaternion: [-0.253404407, -0.66014105, 0.66014105, 0.253404407]}}
    goal: {position: [-10.036959095, 11.147172382, 0], attitude: {quaternion: [0.287606238, -0.645974188, 0.645974188, -0.287606238]}}
  - name: sc32
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [6.101049646, 13.703181865, 0], attitude: {quaternion: [-0.110615871, -0.698401123, 0.698401123, 0.110615871]}}
    goal: {position: [-13.703181865, 6.101049646, 0], attitude: {quaternion: [0.415626938, -0.572061403, 0.572061403, -0.415626938]}}
constraints:
  - {name: sc1_x_at_sc2, type: relative_stay_inside, spacecraft: sc1, instrument: ranging, target_spacecraft: sc2, angle_deg: 40}
  - {name: sc2_x_at_sc3, type: relative_stay_inside, spacecraft: sc2, instrument: ranging, target_spacecraft: sc3, angle_deg: 40}
  - {name: sc3_x_at_sc4, type: relative_stay_inside, spacecraft: sc3, instrument: ranging, target_spacecraft: sc4, angle_deg: 40}
  - {name: sc4_x_at_sc5, type: relative_stay_inside, spacecraft: sc4, instrument: ranging, target_spacecraft: sc5, angle_deg: 40}
  - {name: sc5_x_at_sc6, type: relative_stay_inside, spacecraft: sc5, instrument: ranging, target_spacecraft: sc6, angle_deg: 40}
  - {name: sc6_x_at_sc7, type: relative_stay_inside, spacecraft: sc6, instrument: ranging, target_spacecraft: sc7, angle_deg: 40}
  - {name: sc7_x_at_sc2, type: relative_stay_inside, spacecraft: sc7, instrument: ranging, target_spacecraft: sc2, angle_deg: 40}
  - {name: sc8_x_at_sc9, type: relative_stay_inside, spacecraft: sc8, instrument: ranging, target_spacecraft: sc9, angle_deg: 40}
  - {name: sc9_x_at_sc10, type: relative_stay_inside, spacecraft: sc9, instrument: ranging, target_spacecraft: sc10, angle_deg: 40}
  - {name: sc10_x_at_sc11, type: relative_stay_inside, spacecraft: sc10, instrument: ranging, target_spacecraft: sc11, angle_deg: 40}
  - {name: sc11_x_at_sc12, type: relative_stay_inside, spacecraft: sc11, instrument: ranging, target_spacecraft: sc12, angle_deg: 40}
  - {name: sc12_x_at_sc13, type: relative_stay_inside, spacecraft: sc12, instrument: ranging, target_spacecraft: sc13, angle_deg: 40}
  - {name: sc13_x_at_sc14, type: relative_stay_inside, spacecraft: sc13, instrument: ranging, target_spacecraft: sc14, angle_deg: 40}
  - {name: sc14_x_at_sc15, type: relative_stay_inside, spacecraft: sc14, instrument: ranging, target_spacecraft: sc15, angle_deg: 40}
  - {name: sc15_x_at_sc16, type: relative_stay_inside, spacecraft: sc15, instrument: ranging, target_spacecraft: sc16, angle_deg: 40}
  - {name: sc16_x_at_sc17, type: relative_stay_inside, spacecraft: sc16, instrument: ranging, target_spacecraft: sc17, angle_deg: 40}
  - {name: sc17_x_at_sc8, type: relative_stay_inside, spacecraft: sc17, instrument: ranging, target_spacecraft: sc8, angle_deg: 40}
  - {name: sc18_x_at_sc19, type: relative_stay_inside, spacecraft: sc18, instrument: ranging, target_spacecraft: sc19, angle_deg: 40}
  - {name: sc19_x_at_sc20, type: relative_stay_inside, spacecraft: sc19, instrument: ranging, target_spacecraft: sc20, angle_deg: 40}
  - {name: sc20_x_at_sc21, type: relative_stay_inside, spacecraft: sc20, instrument: ranging, target_spacecraft: sc21, angle_deg: 40}
  - {name: sc21_x_at_sc22, type: relative_stay_inside, spacecraft: sc21, instrument: ranging, target_spacecraft: sc22, angle_deg: 40}
  - {name: sc22_x_at_sc23, type: relative_stay_inside, spacecraft: sc22, instrument: ranging, target_spacecraft: sc23, angle_deg: 40}
  - {name: sc23_x_at_sc24, type: relative_stay_inside, spacecraft: sc23, instrument: ranging, target_spacecraft: sc24, angle_deg: 40}
  - {name: sc24_x_at_sc25, type: relative_stay_inside, spacecraft: sc24, instrument: ranging, target_spacecraft: sc25, angle_deg: 40}
  - {name: sc25_x_at_sc26, type: relative_stay_inside, spacecraft: sc25, instrument: ranging, target_spacecraft: sc26, angle_deg: 40}
  - {name: sc26_x_at_sc27, type: relative_stay_inside, spacecraft: sc26, instrument: ranging, target_spacecraft: sc27, angle_deg: 40}
  - {name: sc27_x_at_sc28, type: relative_stay_inside, spacecraft: sc27, instrument: ranging, target_spacecraft: sc28, angle_deg: 40}
  - {name: sc28_x_at_sc29, type: relative_stay_inside, spacecraft: sc28, instrument: ranging, target_spacecraft: sc29, angle_deg: 40}
  - {name: sc29_x_at_sc30, type: relative_stay_inside, spacecraft: sc29, instrument: ranging, target_spacecraft: sc30, angle_deg: 40}
  - {name: sc30_x_at_sc31, type: relative_stay_inside, spacecraft: sc30, instrument: ranging, target_spacecraft: sc31, angle_deg: 40}
  - {name: sc31_x_at_sc32, type: relative_stay_inside, spacecraft: sc31, instrument: ranging, target_spacecraft: sc32, angle_deg: 40}
  - {name: sc32_x_at_sc18, type: relative_stay_inside, spacecraft: sc32, instrument: ranging, target_spacecraft: sc18, angle_deg: 40}
  - {name: sc2_at_centre, type: relative_stay_inside, spacecraft: sc2, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc3_at_centre, type: relative_stay_inside, spacecraft: sc3, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc4_at_centre, type: relative_stay_inside, spacecraft: sc4, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc5_at_centre, type: relative_stay_inside, spacecraft: sc5, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc6_at_centre, type: relative_stay_inside, spacecraft: sc6, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc7_at_centre, type: relative_stay_inside, spacecraft: sc7, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc8_at_centre, type: relative_stay_inside, spacecraft: sc8, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc9_at_centre, type: relative_stay_inside, spacecraft: sc9, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc10_at_centre, type: relative_stay_inside, spacecraft: sc10, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc11_at_centre, type: relative_stay_inside, spacecraft: sc11, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc12_at_centre, type: relative_stay_inside, spacecraft: sc12, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc13_at_centre, type: relative_stay_inside, spacecraft: sc13, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc14_at_centre, type: relative_stay_inside, spacecraft: sc14, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc15_at_centre, type: relative_stay_inside, spacecraft: sc15, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc16_at_centre, type: relative_stay_inside, spacecraft: sc16, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc17_at_centre, type: relative_stay_inside, spacecraft: sc17, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc18_at_centre, type: relative_stay_inside, spacecraft: sc18, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc19_at_centre, type: relative_stay_inside, spacecraft: sc19, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc20_at_centre, type: relative_stay_inside, spacecraft: sc20, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc21_at_centre, type: relative_stay_inside, spacecraft: sc21, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc22_at_centre, type: relative_stay_inside, spacecraft: sc22, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc23_at_centre, type: relative_stay_inside, spacecraft: sc23, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc24_at_centre, type: relative_stay_inside, spacecraft: sc24, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc25_at_centre, type: relative_stay_inside, spacecraft: sc25, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc26_at_centre, type: relative_stay_inside, spacecraft: sc26, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc27_at_centre, type: relative_stay_inside, spacecraft: sc27, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc28_at_centre, type: relative_stay_inside, spacecraft: sc28, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc29_at_centre, type: relative_stay_inside, spacecraft: sc29, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc30_at_centre, type: relative_stay_inside, spacecraft: sc30, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc31_at_centre, type: relative_stay_inside, spacecraft: sc31, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc32_at_centre, type: relative_stay_inside, spacecraft: sc32, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
planner: {time_limit: 60, ka: 6, seed: 1}
