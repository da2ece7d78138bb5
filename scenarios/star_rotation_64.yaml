# Not in the seed: the star rotation of section 3.4.8 (Table 3.2) with 64 spacecraft, for scaling
# runs.
# Layout (invented; the seed only says 'a spacecraft in the center and the remainder in concentric
# rings'): centre sc1 and rings of 7, 14, 21, 21 members (radii 5 to 20 in steps of 5, every other
# ring turned half a member spacing), all in the X-Y plane.
# Body X of every ring member within 40 deg of the next member counter-clockwise in its ring; body
# Z of every ring member within 40 deg of sc1 ('the choice of which vector depends on the size of
# the formation'); sc1 points body X at sc2.
# The rotation is 90 deg about the formation normal (inertial Z) through sc1; goal positions and
# attitudes are the start ones rotated rigidly. Ring members start with body X and body Z the same
# angle off their two targets. On straight paths the inner ring cuts its 90 deg arcs at 5*cos(45
# deg) = 3.54 < 3.57 from sc1: the direct motion collides.
# Written by scenarios/generate_large.py; edit that script, not this file.
name: star_rotation_64
description: >-
  64 spacecraft in a star-like formation (a centre spacecraft and four concentric rings) rotate
  90 deg about the formation normal while each ring member points body X at the next member
  counter-clockwise and body Z at the centre, both within 40 deg (scaling version of seed
  3.4.8).
seed_reference: "none (scaling version of 3.4.8)"
workspace: {lower: [-25, -25, -10], upper: [25, 25, 10]}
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
    start: {position: [0, 5, 0], attitude: {quaternion: [-0.07917084, 0.702660642, -0.702660642, 0.07917084]}}
    goal: {position: [-5, 0, 0], attitude: {quaternion: [-0.552838343, 0.440873867, -0.440873867, 0.552838343]}}
  - name: sc3
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-3.909157412, 3.117449009, 0], attitude: {quaternion: [-0.376203489, 0.598724423, -0.598724423, 0.376203489]}}
    goal: {position: [-3.117449009, -3.909157412, 0], attitude: {quaternion: [-0.689378138, 0.157346061, -0.157346061, 0.689378138]}}
  - name: sc4
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-4.874639561, -1.11260467, 0], attitude: {quaternion: [-0.598724423, 0.376203489, -0.376203489, 0.598724423]}}
    goal: {position: [1.11260467, -4.874639561, 0], attitude: {quaternion: [-0.689378138, -0.157346061, 0.157346061, 0.689378138]}}
  - name: sc5
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-2.169418696, -4.50484434, 0], attitude: {quaternion: [-0.702660642, 0.07917084, -0.07917084, 0.702660642]}}
    goal: {position: [4.50484434, -2.169418696, 0], attitude: {quaternion: [-0.552838343, -0.440873867, 0.440873867, 0.552838343]}}
  - name: sc6
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [2.169418696, -4.50484434, 0], attitude: {quaternion: [-0.667426304, -0.233542564, 0.233542564, 0.667426304]}}
    goal: {position: [4.50484434, 2.169418696, 0], attitude: {quaternion: [-0.306802134, -0.637081196, 0.637081196, 0.306802134]}}
  - name: sc7
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [4.874639561, -1.11260467, 0], attitude: {quaternion: [-0.5, -0.5, 0.5, 0.5]}}
    goal: {position: [1.11260467, 4.874639561, 0], attitude: {quaternion: [0, -0.707106781, 0.707106781, 0]}}
  - name: sc8
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [3.909157412, 3.117449009, 0], attitude: {quaternion: [-0.233542564, -0.667426304, 0.667426304, 0.233542564]}}
    goal: {position: [-3.117449009, 3.909157412, 0], attitude: {quaternion: [0.306802134, -0.637081196, 0.637081196, -0.306802134]}}
  - name: sc9
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-2.22520934, 9.749279122, 0], attitude: {quaternion: [-0.118444786, 0.697116083, -0.697116083, 0.118444786]}}
    goal: {position: [-9.749279122, -2.22520934, 0], attitude: {quaternion: [-0.576688621, 0.409182398, -0.409182398, 0.576688621]}}
  - name: sc10
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-6.234898019, 7.818314825, 0], attitude: {quaternion: [-0.27059805, 0.653281482, -0.653281482, 0.27059805]}}
    goal: {position: [-7.818314825, -6.234898019, 0], attitude: {quaternion: [-0.653281482, 0.27059805, -0.27059805, 0.653281482]}}
  - name: sc11
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-9.009688679, 4.338837391, 0], attitude: {quaternion: [-0.409182398, 0.576688621, -0.576688621, 0.409182398]}}
    goal: {position: [-4.338837391, -9.009688679, 0], attitude: {quaternion: [-0.697116083, 0.118444786, -0.118444786, 0.697116083]}}
  - name: sc12
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-10, 0, 0], attitude: {quaternion: [-0.527248631, 0.471178184, -0.471178184, 0.527248631]}}
    goal: {position: [0, -10, 0], attitude: {quaternion: [-0.705994371, -0.039647793, 0.039647793, 0.705994371]}}
  - name: sc13
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-9.009688679, -4.338837391, 0], attitude: {quaternion: [-0.618876417, 0.342040905, -0.342040905, 0.618876417]}}
    goal: {position: [4.338837391, -9.009688679, 0], attitude: {quaternion: [-0.679471155, -0.195752267, 0.195752267, 0.679471155]}}
  - name: sc14
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-6.234898019, -7.818314825, 0], attitude: {quaternion: [-0.679471155, 0.195752267, -0.195752267, 0.679471155]}}
    goal: {position: [7.818314825, -6.234898019, 0], attitude: {quaternion: [-0.618876417, -0.342040905, 0.342040905, 0.618876417]}}
  - name: sc15
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-2.22520934, -9.749279122, 0], attitude: {quaternion: [-0.705994371, 0.039647793, -0.039647793, 0.705994371]}}
    goal: {position: [9.749279122, -2.22520934, 0], attitude: {quaternion: [-0.527248631, -0.471178184, 0.471178184, 0.527248631]}}
  - name: sc16
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [2.22520934, -9.749279122, 0], attitude: {quaternion: [-0.697116083, -0.118444786, 0.118444786, 0.697116083]}}
    goal: {position: [9.749279122, 2.22520934, 0], attitude: {quaternion: [-0.409182398, -0.576688621, 0.576688621, 0.409182398]}}
  - name: sc17
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [6.234898019, -7.818314825, 0], attitude: {quaternion: [-0.653281482, -0.27059805, 0.27059805, 0.653281482]}}
    goal: {position: [7.818314825, 6.234898019, 0], attitude: {quaternion: [-0.27059805, -0.653281482, 0.653281482, 0.27059805]}}
  - name: sc18
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [9.009688679, -4.338837391, 0], attitude: {quaternion: [-0.576688621, -0.409182398, 0.409182398, 0.576688621]}}
    goal: {position: [4.338837391, 9.009688679, 0], attitude: {quaternion: [-0.118444786, -0.697116083, 0.697116083, 0.118444786]}}
  - name: sc19
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [10, 0, 0], attitude: {quaternion: [-0.471178184, -0.527248631, 0.527248631, 0.471178184]}}
    goal: {position: [0, 10, 0], attitude: {quaternion: [0.039647793, -0.705994371, 0.705994371, -0.039647793]}}
  - name: sc20
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [9.009688679, 4.338837391, 0], attitude: {quaternion: [-0.342040905, -0.618876417, 0.618876417, 0.342040905]}}
    goal: {position: [-4.338837391, 9.009688679, 0], attitude: {quaternion: [0.195752267, -0.679471155, 0.679471155, -0.195752267]}}
  - name: sc21
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [6.234898019, 7.818314825, 0], attitude: {quaternion: [-0.195752267, -0.679471155, 0.679471155, 0.195752267]}}
    goal: {position: [-7.818314825, 6.234898019, 0], attitude: {quaternion: [0.342040905, -0.618876417, 0.618876417, -0.342040905]}}
  - name: sc22
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [2.22520934, 9.749279122, 0], attitude: {quaternion: [-0.039647793, -0.705994371, 0.705994371, 0.039647793]}}
    goal: {position: [-9.749279122, 2.22520934, 0], attitude: {quaternion: [0.471178184, -0.527248631, 0.527248631, -0.471178184]}}
  - name: sc23
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [0, 15, 0], attitude: {quaternion: [-0.026439567, 0.706612305, -0.706612305, 0.026439567]}}
    goal: {position: [-15, 0, 0], attitude: {quaternion: [-0.51834595, 0.480954755, -0.480954755, 0.51834595]}}
  - name: sc24
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-4.421327616, 14.333592087, 0], attitude: {quaternion: [-0.131459358, 0.694779416, -0.694779416, 0.131459358]}}
    goal: {position: [-14.333592087, -4.421327616, 0], attitude: {quaternion: [-0.58423904, 0.398327433, -0.398327433, 0.58423904]}}
  - name: sc25
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-8.449800871, 12.393581615, 0], attitude: {quaternion: [-0.233542564, 0.667426304, -0.667426304, 0.233542564]}}
    goal: {position: [-12.393581615, -8.449800871, 0], attitude: {quaternion: [-0.637081196, 0.306802134, -0.306802134, 0.637081196]}}
  - name: sc26
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-11.727472237, 9.352347028, 0], attitude: {quaternion: [-0.330408816, 0.62516399, -0.62516399, 0.330408816]}}
    goal: {position: [-9.352347028, -11.727472237, 0], attitude: {quaternion: [-0.675692011, 0.208423383, -0.208423383, 0.675692011]}}
  - name: sc27
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-13.96310623, 5.480115365, 0], attitude: {quaternion: [-0.41989428, 0.568936546, -0.568936546, 0.41989428]}}
    goal: {position: [-5.480115365, -13.96310623, 0], attitude: {quaternion: [-0.699208983, 0.105388797, -0.105388797, 0.699208983]}}
  - name: sc28
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-14.958056958, 1.120951404, 0], attitude: {quaternion: [-0.5, 0.5, -0.5, 0.5]}}
    goal: {position: [-1.120951404, -14.958056958, 0], attitude: {quaternion: [-0.707106781, 0, 0, 0.707106781]}}
  - name: sc29
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-14.623918683, -3.337814009, 0], attitude: {quaternion: [-0.568936546, 0.41989428, -0.41989428, 0.568936546]}}
    goal: {position: [3.337814009, -14.623918683, 0], attitude: {quaternion: [-0.699208983, -0.105388797, 0.105388797, 0.699208983]}}
  - name: sc30
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-12.990381057, -7.5, 0], attitude: {quaternion: [-0.62516399, 0.330408816, -0.330408816, 0.62516399]}}
    goal: {position: [7.5, -12.990381057, 0], attitude: {quaternion: [-0.675692011, -0.208423383, 0.208423383, 0.675692011]}}
  - name: sc31
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-10.202591067, -10.995778077, 0], attitude: {quaternion: [-0.667426304, 0.233542564, -0.233542564, 0.667426304]}}
    goal: {position: [10.995778077, -10.202591067, 0], attitude: {quaternion: [-0.637081196, -0.306802134, 0.306802134, 0.637081196]}}
  - name: sc32
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-6.508256087, -13.514533019, 0], attitude: {quaternion: [-0.694779416, 0.131459358, -0.131459358, 0.694779416]}}
    goal: {position: [13.514533019, -6.508256087, 0], attitude: {quaternion: [-0.58423904, -0.398327433, 0.398327433, 0.58423904]}}
  - name: sc33
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-2.235633993, -14.832462393, 0], attitude: {quaternion: [-0.706612305, 0.026439567, -0.026439567, 0.706612305]}}
    goal: {position: [14.832462393, -2.235633993, 0], attitude: {quaternion: [-0.51834595, -0.480954755, 0.480954755, 0.51834595]}}
  - name: sc34
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [2.235633993, -14.832462393, 0], attitude: {quaternion: [-0.702660642, -0.07917084, 0.07917084, 0.702660642]}}
    goal: {position: [14.832462393, 2.235633993, 0], attitude: {quaternion: [-0.440873867, -0.552838343, 0.552838343, 0.440873867]}}
  - name: sc35
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [6.508256087, -13.514533019, 0], attitude: {quaternion: [-0.683012702, -0.183012702, 0.183012702, 0.683012702]}}
    goal: {position: [13.514533019, 6.508256087, 0], attitude: {quaternion: [-0.353553391, -0.612372436, 0.612372436, 0.353553391]}}
  - name: sc36
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [10.202591067, -10.995778077, 0], attitude: {quaternion: [-0.648107387, -0.282766362, 0.282766362, 0.648107387]}}
    goal: {position: [10.995778077, 10.202591067, 0], attitude: {quaternion: [-0.258335116, -0.65822714, 0.65822714, 0.258335116]}}
  - name: sc37
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [12.990381057, -7.5, 0], attitude: {quaternion: [-0.598724423, -0.376203489, 0.376203489, 0.598724423]}}
    goal: {position: [7.5, 12.990381057, 0], attitude: {quaternion: [-0.157346061, -0.689378138, 0.689378138, 0.157346061]}}
  - name: sc38
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [14.623918683, -3.337814009, 0], attitude: {quaternion: [-0.535966945, -0.461236852, 0.461236852, 0.535966945]}}
    goal: {position: [3.337814009, 14.623918683, 0], attitude: {quaternion: [-0.052842156, -0.705129567, 0.705129567, 0.052842156]}}
  - name: sc39
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [14.958056958, 1.120951404, 0], attitude: {quaternion: [-0.461236852, -0.535966945, 0.535966945, 0.461236852]}}
    goal: {position: [-1.120951404, 14.958056958, 0], attitude: {quaternion: [0.052842156, -0.705129567, 0.705129567, -0.052842156]}}
  - name: sc40
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [13.96310623, 5.480115365, 0], attitude: {quaternion: [-0.376203489, -0.598724423, 0.598724423, 0.376203489]}}
    goal: {position: [-5.480115365, 13.96310623, 0], attitude: {quaternion: [0.157346061, -0.689378138, 0.689378138, -0.157346061]}}
  - name: sc41
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [11.727472237, 9.352347028, 0], attitude: {quaternion: [-0.282766362, -0.648107387, 0.648107387, 0.282766362]}}
    goal: {position: [-9.352347028, 11.727472237, 0], attitude: {quaternion: [0.258335116, -0.65822714, 0.65822714, -0.258335116]}}
  - name: sc42
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [8.449800871, 12.393581615, 0], attitude: {quaternion: [-0.183012702, -0.683012702, 0.683012702, 0.183012702]}}
    goal: {position: [-12.393581615, 8.449800871, 0], attitude: {quaternion: [0.353553391, -0.612372436, 0.612372436, -0.353553391]}}
  - name: sc43
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [4.421327616, 14.333592087, 0], attitude: {quaternion: [-0.07917084, -0.702660642, 0.702660642, 0.07917084]}}
    goal: {position: [-14.333592087, 4.421327616, 0], attitude: {quaternion: [0.440873867, -0.552838343, 0.552838343, -0.440873867]}}
  - name: sc44
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-2.980845324, 19.776616525, 0], attitude: {quaternion: [-0.07917084, 0.702660642, -0.702660642, 0.07917084]}}
    goal: {position: [-19.776616525, -2.980845324, 0], attitude: {quaternion: [-0.552838343, 0.440873867, -0.440873867, 0.552838343]}}
  - name: sc45
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-8.677674782, 18.019377358, 0], attitude: {quaternion: [-0.183012702, 0.683012702, -0.683012702, 0.183012702]}}
    goal: {position: [-18.019377358, -8.677674782, 0], attitude: {quaternion: [-0.612372436, 0.353553391, -0.353553391, 0.612372436]}}
  - name: sc46
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-13.603454755, 14.661037437, 0], attitude: {quaternion: [-0.282766362, 0.648107387, -0.648107387, 0.282766362]}}
    goal: {position: [-14.661037437, -13.603454755, 0], attitude: {quaternion: [-0.65822714, 0.258335116, -0.258335116, 0.65822714]}}
  - name: sc47
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-17.320508076, 10, 0], attitude: {quaternion: [-0.376203489, 0.598724423, -0.598724423, 0.376203489]}}
    goal: {position: [-10, -17.320508076, 0], attitude: {quaternion: [-0.689378138, 0.157346061, -0.157346061, 0.689378138]}}
  - name: sc48
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-19.498558244, 4.450418679, 0], attitude: {quaternion: [-0.461236852, 0.535966945, -0.535966945, 0.461236852]}}
    goal: {position: [-4.450418679, -19.498558244, 0], attitude: {quaternion: [-0.705129567, 0.052842156, -0.052842156, 0.705129567]}}
  - name: sc49
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-19.944075944, -1.494601872, 0], attitude: {quaternion: [-0.535966945, 0.461236852, -0.461236852, 0.535966945]}}
    goal: {position: [1.494601872, -19.944075944, 0], attitude: {quaternion: [-0.705129567, -0.052842156, 0.052842156, 0.705129567]}}
  - name: sc50
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-18.617474973, -7.306820487, 0], attitude: {quaternion: [-0.598724423, 0.376203489, -0.376203489, 0.598724423]}}
    goal: {position: [7.306820487, -18.617474973, 0], attitude: {quaternion: [-0.689378138, -0.157346061, 0.157346061, 0.689378138]}}
  - name: sc51
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-15.636629649, -12.469796037, 0], attitude: {quaternion: [-0.648107387, 0.282766362, -0.282766362, 0.648107387]}}
    goal: {position: [12.469796037, -15.636629649, 0], attitude: {quaternion: [-0.65822714, -0.258335116, 0.258335116, 0.65822714]}}
  - name: sc52
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-11.266401161, -16.524775486, 0], attitude: {quaternion: [-0.683012702, 0.183012702, -0.183012702, 0.683012702]}}
    goal: {position: [16.524775486, -11.266401161, 0], attitude: {quaternion: [-0.612372436, -0.353553391, 0.353553391, 0.612372436]}}
  - name: sc53
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [-5.895103488, -19.111456116, 0], attitude: {quaternion: [-0.702660642, 0.07917084, -0.07917084, 0.702660642]}}
    goal: {position: [19.111456116, -5.895103488, 0], attitude: {quaternion: [-0.552838343, -0.440873867, 0.440873867, 0.552838343]}}
  - name: sc54
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [0, -20, 0], attitude: {quaternion: [-0.706612305, -0.026439567, 0.026439567, 0.706612305]}}
    goal: {position: [20, 0, 0], attitude: {quaternion: [-0.480954755, -0.51834595, 0.51834595, 0.480954755]}}
  - name: sc55
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [5.895103488, -19.111456116, 0], attitude: {quaternion: [-0.694779416, -0.131459358, 0.131459358, 0.694779416]}}
    goal: {position: [19.111456116, 5.895103488, 0], attitude: {quaternion: [-0.398327433, -0.58423904, 0.58423904, 0.398327433]}}
  - name: sc56
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [11.266401161, -16.524775486, 0], attitude: {quaternion: [-0.667426304, -0.233542564, 0.233542564, 0.667426304]}}
    goal: {position: [16.524775486, 11.266401161, 0], attitude: {quaternion: [-0.306802134, -0.637081196, 0.637081196, 0.306802134]}}
  - name: sc57
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [15.636629649, -12.469796037, 0], attitude: {quaternion: [-0.62516399, -0.330408816, 0.330408816, 0.62516399]}}
    goal: {position: [12.469796037, 15.636629649, 0], attitude: {quaternion: [-0.208423383, -0.675692011, 0.675692011, 0.208423383]}}
  - name: sc58
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [18.617474973, -7.306820487, 0], attitude: {quaternion: [-0.568936546, -0.41989428, 0.41989428, 0.568936546]}}
    goal: {position: [7.306820487, 18.617474973, 0], attitude: {quaternion: [-0.105388797, -0.699208983, 0.699208983, 0.105388797]}}
  - name: sc59
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [19.944075944, -1.494601872, 0], attitude: {quaternion: [-0.5, -0.5, 0.5, 0.5]}}
    goal: {position: [1.494601872, 19.944075944, 0], attitude: {quaternion: [0, -0.707106781, 0.707106781, 0]}}
  - name: sc60
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [19.498558244, 4.450418679, 0], attitude: {quaternion: [-0.41989428, -0.568936546, 0.568936546, 0.41989428]}}
    goal: {position: [-4.450418679, 19.498558244, 0], attitude: {quaternion: [0.105388797, -0.699208983, 0.699208983, -0.105388797]}}
  - name: sc61
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [17.320508076, 10, 0], attitude: {quaternion: [-0.330408816, -0.62516399, 0.62516399, 0.330408816]}}
    goal: {position: [-10, 17.320508076, 0], attitude: {quaternion: [0.208423383, -0.675692011, 0.675692011, -0.208423383]}}
  - name: sc62
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [13.603454755, 14.661037437, 0], attitude: {quaternion: [-0.233542564, -0.667426304, 0.667426304, 0.233542564]}}
    goal: {position: [-14.661037437, 13.603454755, 0], attitude: {quaternion: [0.306802134, -0.637081196, 0.637081196, -0.306802134]}}
  - name: sc63
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [8.677674782, 18.019377358, 0], attitude: {quaternion: [-0.131459358, -0.694779416, 0.694779416, 0.131459358]}}
    goal: {position: [-18.019377358, 8.677674782, 0], attitude: {quaternion: [0.398327433, -0.58423904, 0.58423904, -0.398327433]}}
  - name: sc64
    instruments: {ranging: [1, 0, 0], z_axis: [0, 0, 1]}
    start: {position: [2.980845324, 19.776616525, 0], attitude: {quaternion: [-0.026439567, -0.706612305, 0.706612305, 0.026439567]}}
    goal: {position: [-19.776616525, 2.980845324, 0], attitude: {quaternion: [0.480954755, -0.51834595, 0.51834595, -0.480954755]}}
constraints:
  - {name: sc1_x_at_sc2, type: relative_stay_inside, spacecraft: sc1, instrument: ranging, target_spacecraft: sc2, angle_deg: 40}
  - {name: sc2_x_at_sc3, type: relative_stay_inside, spacecraft: sc2, instrument: ranging, target_spacecraft: sc3, angle_deg: 40}
  - {name: sc3_x_at_sc4, type: relative_stay_inside, spacecraft: sc3, instrument: ranging, target_spacecraft: sc4, angle_deg: 40}
  - {name: sc4_x_at_sc5, type: relative_stay_inside, spacecraft: sc4, instrument: ranging, target_spacecraft: sc5, angle_deg: 40}
  - {name: sc5_x_at_sc6, type: relative_stay_inside, spacecraft: sc5, instrument: ranging, target_spacecraft: sc6, angle_deg: 40}
  - {name: sc6_x_at_sc7, type: relative_stay_inside, spacecraft: sc6, instrument: ranging, target_spacecraft: sc7, angle_deg: 40}
  - {name: sc7_x_at_sc8, type: relative_stay_inside, spacecraft: sc7, instrument: ranging, target_spacecraft: sc8, angle_deg: 40}
  - {name: sc8_x_at_sc2, type: relative_stay_inside, spacecraft: sc8, instrument: ranging, target_spacecraft: sc2, angle_deg: 40}
  - {name: sc9_x_at_sc10, type: relative_stay_inside, spacecraft: sc9, instrument: ranging, target_spacecraft: sc10, angle_deg: 40}
  - {name: sc10_x_at_sc11, type: relative_stay_inside, spacecraft: sc10, instrument: ranging, target_spacecraft: sc11, angle_deg: 40}
  - {name: sc11_x_at_sc12, type: relative_stay_inside, spacecraft: sc11, instrument: ranging, target_spacecraft: sc12, angle_deg: 40}
  - {name: sc12_x_at_sc13, type: relative_stay_inside, spacecraft: sc12, instrument: ranging, target_spacecraft: sc13, angle_deg: 40}
  - {name: sc13_x_at_sc14, type: relative_stay_inside, spacecraft: sc13, instrument: ranging, target_spacecraft: sc14, angle_deg: 40}
  - {name: sc14_x_at_sc15, type: relative_stay_inside, spacecraft: sc14, instrument: ranging, target_spacecraft: sc15, angle_deg: 40}
  - {name: sc15_x_at_sc16, type: relative_stay_inside, spacecraft: sc15, instrument: ranging, target_spacecraft: sc16, angle_deg: 40}
  - {name: sc16_x_at_sc17, type: relative_stay_inside, spacecraft: sc16, instrument: ranging, target_spacecraft: sc17, angle_deg: 40}
  - {name: sc17_x_at_sc18, type: relative_stay_inside, spacecraft: sc17, instrument: ranging, target_spacecraft: sc18, angle_deg: 40}
  - {name: sc18_x_at_sc19, type: relative_stay_inside, spacecraft: sc18, instrument: ranging, target_spacecraft: sc19, angle_deg: 40}
  - {name: sc19_x_at_sc20, type: relative_stay_inside, spacecraft: sc19, instrument: ranging, target_spacecraft: sc20, angle_deg: 40}
  - {name: sc20_x_at_sc21, type: relative_stay_inside, spacecraft: sc20, instrument: ranging, target_spacecraft: sc21, angle_deg: 40}
  - {name: sc21_x_at_sc22, type: relative_stay_inside, spacecraft: sc21, instrument: ranging, target_spacecraft: sc22, angle_deg: 40}
  - {name: sc22_x_at_sc9, type: relative_stay_inside, spacecraft: sc22, instrument: ranging, target_spacecraft: sc9, angle_deg: 40}
  - {name: sc23_x_at_sc24, type: relative_stay_inside, spacecraft: sc23, instrument: ranging, target_spacecraft: sc24, angle_deg: 40}
  - {name: sc24_x_at_sc25, type: relative_stay_inside, spacecraft: sc24, instrument: ranging, target_spacecraft: sc25, angle_deg: 40}
  - {name: sc25_x_at_sc26, type: relative_stay_inside, spacecraft: sc25, instrument: ranging, target_spacecraft: sc26, angle_deg: 40}
  - {name: sc26_x_at_sc27, type: relative_stay_inside, spacecraft: sc26, instrument: ranging, target_spacecraft: sc27, angle_deg: 40}
  - {name: sc27_x_at_sc28, type: relative_stay_inside, spacecraft: sc27, instrument: ranging, target_spacecraft: sc28, angle_deg: 40}
  - {name: sc28_x_at_sc29, type: relative_stay_inside, spacecraft: sc28, instrument: ranging, target_spacecraft: sc29, angle_deg: 40}
  - {name: sc29_x_at_sc30, type: relative_stay_inside, spacecraft: sc29, instrument: ranging, target_spacecraft: sc30, angle_deg: 40}
  - {name: sc30_x_at_sc31, type: relative_stay_inside, spacecraft: sc30, instrument: ranging, target_spacecraft: sc31, angle_deg: 40}
  - {name: sc31_x_at_sc32, type: relative_stay_inside, spacecraft: sc31, instrument: ranging, target_spacecraft: sc32, angle_deg: 40}
  - {name: sc32_x_at_sc33, type: relative_stay_inside, spacecraft: sc32, instrument: ranging, target_spacecraft: sc33, angle_deg: 40}
  - {name: sc33_x_at_sc34, type: relative_stay_inside, spacecraft: sc33, instrument: ranging, target_spacecraft: sc34, angle_deg: 40}
  - {name: sc34_x_at_sc35, type: relative_stay_inside, spacecraft: sc34, instrument: ranging, target_spacecraft: sc35, angle_deg: 40}
  - {name: sc35_x_at_sc36, type: relative_stay_inside, spacecraft: sc35, instrument: ranging, target_spacecraft: sc36, angle_deg: 40}
  - {name: sc36_x_at_sc37, type: relative_stay_inside, spacecraft: sc36, instrument: ranging, target_spacecraft: sc37, angle_deg: 40}
  - {name: sc37_x_at_sc38, type: relative_stay_inside, spacecraft: sc37, instrument: ranging, target_spacecraft: sc38, angle_deg: 40}
  - {name: sc38_x_at_sc39, type: relative_stay_inside, spacecraft: sc38, instrument: ranging, target_spacecraft: sc39, angle_deg: 40}
  - {name: sc39_x_at_sc40, type: relative_stay_inside, spacecraft: sc39, instrument: ranging, target_spacecraft: sc40, angle_deg: 40}
  - {name: sc40_x_at_sc41, type: relative_stay_inside, spacecraft: sc40, instrument: ranging, target_spacecraft: sc41, angle_deg: 40}
  - {name: sc41_x_at_sc42, type: relative_stay_inside, spacecraft: sc41, instrument: ranging, target_spacecraft: sc42, angle_deg: 40}
  - {name: sc42_x_at_sc43, type: relative_stay_inside, spacecraft: sc42, instrument: ranging, target_spacecraft: sc43, angle_deg: 40}
  - {name: sc43_x_at_sc23, type: relative_stay_inside, spacecraft: sc43, instrument: ranging, target_spacecraft: sc23, angle_deg: 40}
  - {name: sc44_x_at_sc45, type: relative_stay_inside, spacecraft: sc44, instrument: ranging, target_spacecraft: sc45, angle_deg: 40}
  - {name: sc45_x_at_sc46, type: relative_stay_inside, spacecraft: sc45, instrument: ranging, target_spacecraft: sc46, angle_deg: 40}
  - {name: sc46_x_at_sc47, type: relative_stay_inside, spacecraft: sc46, instrument: ranging, target_spacecraft: sc47, angle_deg: 40}
  - {name: sc47_x_at_sc48, type: relative_stay_inside, spacecraft: sc47, instrument: ranging, target_spacecraft: sc48, angle_deg: 40}
  - {name: sc48_x_at_sc49, type: relative_stay_inside, spacecraft: sc48, instrument: ranging, target_spacecraft: sc49, angle_deg: 40}
  - {name: sc49_x_at_sc50, type: relative_stay_inside, spacecraft: sc49, instrument: ranging, target_spacecraft: sc50, angle_deg: 40}
  - {name: sc50_x_at_sc51, type: relative_stay_inside, spacecraft: sc50, instrument: ranging, target_spacecraft: sc51, angle_deg: 40}
  - {name: sc51_x_at_sc52, type: relative_stay_inside, spacecraft: sc51, instrument: ranging, target_spacecraft: sc52, angle_deg: 40}
  - {name: sc52_x_at_sc53, type: relative_stay_inside, spacecraft: sc52, instrument: ranging, target_spacecraft: sc53, angle_deg: 40}
  - {name: sc53_x_at_sc54, type: relative_stay_inside, spacecraft: sc53, instrument: ranging, target_spacecraft: sc54, angle_deg: 40}
  - {name: sc54_x_at_sc55, type: relative_stay_inside, spacecraft: sc54, instrument: ranging, target_spacecraft: sc55, angle_deg: 40}
  - {name: sc55_x_at_sc56, type: relative_stay_inside, spacecraft: sc55, instrument: ranging, target_spacecraft: sc56, angle_deg: 40}
  - {name: sc56_x_at_sc57, type: relative_stay_inside, spacecraft: sc56, instrument: ranging, target_spacecraft: sc57, angle_deg: 40}
  - {name: sc57_x_at_sc58, type: relative_stay_inside, spacecraft: sc57, instrument: ranging, target_spacecraft: sc58, angle_deg: 40}
  - {name: sc58_x_at_sc59, type: relative_stay_inside, spacecraft: sc58, instrument: ranging, target_spacecraft: sc59, angle_deg: 40}
  - {name: sc59_x_at_sc60, type: relative_stay_inside, spacecraft: sc59, instrument: ranging, target_spacecraft: sc60, angle_deg: 40}
  - {name: sc60_x_at_sc61, type: relative_stay_inside, spacecraft: sc60, instrument: ranging, target_spacecraft: sc61, angle_deg: 40}
  - {name: sc61_x_at_sc62, type: relative_stay_inside, spacecraft: sc61, instrument: ranging, target_spacecraft: sc62, angle_deg: 40}
  - {name: sc62_x_at_sc63, type: relative_stay_inside, spacecraft: sc62, instrument: ranging, target_spacecraft: sc63, angle_deg: 40}
  - {name: sc63_x_at_sc64, type: relative_stay_inside, spacecraft: sc63, instrument: ranging, target_spacecraft: sc64, angle_deg: 40}
  - {name: sc64_x_at_sc44, type: relative_stay_inside, spacecraft: sc64, instrument: ranging, target_spacecraft: sc44, angle_deg: 40}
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
  - {name: sc33_at_centre, type: relative_stay_inside, spacecraft: sc33, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc34_at_centre, type: relative_stay_inside, spacecraft: sc34, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc35_at_centre, type: relative_stay_inside, spacecraft: sc35, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc36_at_centre, type: relative_stay_inside, spacecraft: sc36, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc37_at_centre, type: relative_stay_inside, spacecraft: sc37, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc38_at_centre, type: relative_stay_inside, spacecraft: sc38, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc39_at_centre, type: relative_stay_inside, spacecraft: sc39, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc40_at_centre, type: relative_stay_inside, spacecraft: sc40, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc41_at_centre, type: relative_stay_inside, spacecraft: sc41, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc42_at_centre, type: relative_stay_inside, spacecraft: sc42, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc43_at_centre, type: relative_stay_inside, spacecraft: sc43, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc44_at_centre, type: relative_stay_inside, spacecraft: sc44, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc45_at_centre, type: relative_stay_inside, spacecraft: sc45, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc46_at_centre, type: relative_stay_inside, spacecraft: sc46, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc47_at_centre, type: relative_stay_inside, spacecraft: sc47, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc48_at_centre, type: relative_stay_inside, spacecraft: sc48, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc49_at_centre, type: relative_stay_inside, spacecraft: sc49, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc50_at_centre, type: relative_stay_inside, spacecraft: sc50, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc51_at_centre, type: relative_stay_inside, spacecraft: sc51, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc52_at_centre, type: relative_stay_inside, spacecraft: sc52, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc53_at_centre, type: relative_stay_inside, spacecraft: sc53, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc54_at_centre, type: relative_stay_inside, spacecraft: sc54, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc55_at_centre, type: relative_stay_inside, spacecraft: sc55, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc56_at_centre, type: relative_stay_inside, spacecraft: sc56, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc57_at_centre, type: relative_stay_inside, spacecraft: sc57, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc58_at_centre, type: relative_stay_inside, spacecraft: sc58, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc59_at_centre, type: relative_stay_inside, spacecraft: sc59, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc60_at_centre, type: relative_stay_inside, spacecraft: sc60, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc61_at_centre, type: relative_stay_inside, spacecraft: sc61, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc62_at_centre, type: relative_stay_inside, spacecraft: sc62, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc63_at_centre, type: relative_stay_inside, spacecraft: sc63, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc64_at_centre, type: relative_stay_inside, spacecraft: sc64, instrument: z_axis, target_spacecraft: sc1, angle_deg: 40}
planner: {time_limit: 60, ka: 6, seed: 1}
