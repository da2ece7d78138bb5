# Scaling problem for docs/results.md (not in the seed): the crossing of seed section 3.4.7 as an
# antipodal sphere swap.
# 256 spacecraft: 128 directions of the upper half of a Fibonacci sphere and their antipodes, on a
# sphere of radius 3 sqrt(N) = 48; pairs (sc1,sc2), (sc3,sc4), ... swap places, so every
# straight-line path runs through the origin. Body X points at the partner within 40 deg (one
# relative stay-inside cone per spacecraft); the goal attitude is the start one turned 180 deg
# about an axis perpendicular to the pair line.
# Collision radius 2, every pair: N (N - 1) / 2 = 32640 collision constraints.
# Written by scenarios/generate_large.py; edit that script, not this file.
name: swarm_256
description: >-
  Not in the seed: 256 spacecraft on a sphere of radius 48 swap places with their antipodes
  while pointing body X at them within 40 deg; all straight paths meet at the origin (scaling
  family of seed 3.4.7).
seed_reference: "none (scaling extension of section 3.4.7)"
workspace: {lower: [-54, -54, -54], upper: [54, 54, 54]}
collision_radius: 2
safety_margin: 0.02
inertia: [1, 1, 1]
spacecraft:
  - name: sc1
    instruments: {ranging: [1, 0, 0]}
    start: {position: [4.238495458, 0, 47.8125], attitude: {quaternion: [-0.477414393, 0.521608567, 0.521608567, 0.477414393]}}
    goal: {position: [-4.238495458, 0, -47.8125], attitude: {quaternion: [0.521608567, 0.477414393, 0.477414393, -0.521608567]}}
  - name: sc2
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-4.238495458, 0, -47.8125], attitude: {quaternion: [-0.521608567, -0.477414393, -0.477414393, 0.521608567]}}
    goal: {position: [4.238495458, 0, 47.8125], attitude: {quaternion: [-0.477414393, 0.521608567, 0.521608567, 0.477414393]}}
  - name: sc3
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-5.402634581, 4.949255836, 47.4375], attitude: {quaternion: [-0.554076592, 0.494857129, 0.445913645, 0.49927605]}}
    goal: {position: [5.402634581, -4.949255836, -47.4375], attitude: {quaternion: [0.494857129, 0.554076592, 0.49927605, -0.445913645]}}
  - name: sc4
    instruments: {ranging: [1, 0, 0]}
    start: {position: [5.402634581, -4.949255836, -47.4375], attitude: {quaternion: [-0.494857129, -0.554076592, -0.49927605, 0.445913645]}}
    goal: {position: [-5.402634581, 4.949255836, 47.4375], attitude: {quaternion: [-0.554076592, 0.494857129, 0.445913645, 0.49927605]}}
  - name: sc5
    instruments: {ranging: [1, 0, 0]}
    start: {position: [0.825333541, -9.404250012, 47.0625], attitude: {quaternion: [-0.444472714, 0.452182026, 0.551478594, 0.542076362]}}
    goal: {position: [-0.825333541, 9.404250012, -47.0625], attitude: {quaternion: [0.452182026, 0.444472714, 0.542076362, -0.551478594]}}
  - name: sc6
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-0.825333541, 9.404250012, -47.0625], attitude: {quaternion: [-0.452182026, -0.444472714, -0.542076362, 0.551478594]}}
    goal: {position: [0.825333541, -9.404250012, 47.0625], attitude: {quaternion: [-0.444472714, 0.452182026, 0.551478594, 0.542076362]}}
  - name: sc7
    instruments: {ranging: [1, 0, 0]}
    start: {position: [6.782861133, 8.847041234, 46.6875], attitude: {quaternion: [-0.504619349, 0.581764657, 0.481876216, 0.417976685]}}
    goal: {position: [-6.782861133, -8.847041234, -46.6875], attitude: {quaternion: [0.581764657, 0.504619349, 0.417976685, -0.481876216]}}
  - name: sc8
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-6.782861133, -8.847041234, -46.6875], attitude: {quaternion: [-0.581764657, -0.504619349, -0.417976685, 0.481876216]}}
    goal: {position: [6.782861133, 8.847041234, 46.6875], attitude: {quaternion: [-0.504619349, 0.581764657, 0.481876216, 0.417976685]}}
  - name: sc9
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-12.422711652, -2.197402774, 46.3125], attitude: {quaternion: [-0.547527773, 0.420138489, 0.440545575, 0.574122447]}}
    goal: {position: [12.422711652, 2.197402774, -46.3125], attitude: {quaternion: [0.420138489, 0.547527773, 0.574122447, -0.440545575]}}
  - name: sc10
    instruments: {ranging: [1, 0, 0]}
    start: {position: [12.422711652, 2.197402774, -46.3125], attitude: {quaternion: [-0.420138489, -0.547527773, -0.574122447, 0.440545575]}}
    goal: {position: [-12.422711652, -2.197402774, 46.3125], attitude: {quaternion: [-0.547527773, 0.420138489, 0.440545575, 0.574122447]}}
  - name: sc11
    instruments: {ranging: [1, 0, 0]}
    start: {position: [11.74445826, -7.470862998, 45.9375], attitude: {quaternion: [-0.398144963, 0.511096421, 0.600931406, 0.468126566]}}
    goal: {position: [-11.74445826, 7.470862998, -45.9375], attitude: {quaternion: [0.511096421, 0.398144963, 0.468126566, -0.600931406]}}
  - name: sc12
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-11.74445826, 7.470862998, -45.9375], attitude: {quaternion: [-0.511096421, -0.398144963, -0.468126566, 0.600931406]}}
    goal: {position: [11.74445826, -7.470862998, 45.9375], attitude: {quaternion: [-0.398144963, 0.511096421, 0.600931406, 0.468126566]}}
  - name: sc13
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-3.920442702, 14.583851438, 45.5625], attitude: {quaternion: [-0.594016717, 0.547328528, 0.399491598, 0.433569009]}}
    goal: {position: [3.920442702, -14.583851438, -45.5625], attitude: {quaternion: [0.547328528, 0.594016717, 0.433569009, -0.399491598]}}
  - name: sc14
    instruments: {ranging: [1, 0, 0]}
    start: {position: [3.920442702, -14.583851438, -45.5625], attitude: {quaternion: [-0.547328528, -0.594016717, -0.433569009, 0.399491598]}}
    goal: {position: [-3.920442702, 14.583851438, 45.5625], attitude: {quaternion: [-0.594016717, 0.547328528, 0.399491598, 0.433569009]}}
  - name: sc15
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-7.461710981, -14.367070438, 45.1875], attitude: {quaternion: [-0.448707388, 0.383618282, 0.524510112, 0.613504552]}}
    goal: {position: [7.461710981, 14.367070438, -45.1875], attitude: {quaternion: [0.383618282, 0.448707388, 0.613504552, -0.524510112]}}
  - name: sc16
    instruments: {ranging: [1, 0, 0]}
    start: {position: [7.461710981, 14.367070438, -45.1875], attitude: {quaternion: [-0.383618282, -0.448707388, -0.613504552, 0.524510112]}}
    goal: {position: [-7.461710981, -14.367070438, 45.1875], attitude: {quaternion: [-0.448707388, 0.383618282, 0.524510112, 0.613504552]}}
  - name: sc17
    instruments: {ranging: [1, 0, 0]}
    start: {position: [16.15632203, 5.900262893, 44.8125], attitude: {quaternion: [-0.433015813, 0.614627339, 0.53900673, 0.379739759]}}
    goal: {position: [-16.15632203, -5.900262893, -44.8125], attitude: {quaternion: [0.614627339, 0.433015813, 0.379739759, -0.53900673]}}
  - name: sc18
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-16.15632203, -5.900262893, -44.8125], attitude: {quaternion: [-0.614627339, -0.433015813, -0.379739759, 0.53900673]}}
    goal: {position: [16.15632203, 5.900262893, 44.8125], attitude: {quaternion: [-0.433015813, 0.614627339, 0.53900673, 0.379739759]}}
  - name: sc19
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-16.773971077, 6.924051419, 44.4375], attitude: {quaternion: [-0.623942555, 0.433214241, 0.370940098, 0.534251395]}}
    goal: {position: [16.773971077, -6.924051419, -44.4375], attitude: {quaternion: [0.433214241, 0.623942555, 0.534251395, -0.370940098]}}
  - name: sc20
    instruments: {ranging: [1, 0, 0]}
    start: {position: [16.773971077, -6.924051419, -44.4375], attitude: {quaternion: [-0.433214241, -0.623942555, -0.534251395, 0.370940098]}}
    goal: {position: [-16.773971077, 6.924051419, 44.4375], attitude: {quaternion: [-0.623942555, 0.433214241, 0.370940098, 0.534251395]}}
  - name: sc21
    instruments: {ranging: [1, 0, 0]}
    start: {position: [8.069743846, -17.244573872, 44.0625], attitude: {quaternion: [-0.363559528, 0.430812969, 0.631236895, 0.532695633]}}
    goal: {position: [-8.069743846, 17.244573872, -44.0625], attitude: {quaternion: [0.430812969, 0.363559528, 0.532695633, -0.631236895]}}
  - name: sc22
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-8.069743846, 17.244573872, -44.0625], attitude: {quaternion: [-0.430812969, -0.363559528, -0.532695633, 0.631236895]}}
    goal: {position: [8.069743846, -17.244573872, 44.0625], attitude: {quaternion: [-0.363559528, 0.430812969, 0.631236895, 0.532695633]}}
  - name: sc23
    instruments: {ranging: [1, 0, 0]}
    start: {position: [5.951177759, 18.973292467, 43.6875], attitude: {quaternion: [-0.553393836, 0.626841678, 0.411170215, 0.362992874]}}
    goal: {position: [-5.951177759, -18.973292467, -43.6875], attitude: {quaternion: [0.626841678, 0.553393836, 0.362992874, -0.411170215]}}
  - name: sc24
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-5.951177759, -18.973292467, -43.6875], attitude: {quaternion: [-0.626841678, -0.553393836, -0.362992874, 0.411170215]}}
    goal: {position: [5.951177759, 18.973292467, 43.6875], attitude: {quaternion: [-0.553393836, 0.626841678, 0.411170215, 0.362992874]}}
  - name: sc25
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-17.90020046, -10.373532052, 43.3125], attitude: {quaternion: [-0.513114028, 0.346778626, 0.439640948, 0.650518575]}}
    goal: {position: [17.90020046, 10.373532052, -43.3125], attitude: {quaternion: [0.346778626, 0.513114028, 0.650518575, -0.439640948]}}
  - name: sc26
    instruments: {ranging: [1, 0, 0]}
    start: {position: [17.90020046, 10.373532052, -43.3125], attitude: {quaternion: [-0.346778626, -0.513114028, -0.650518575, 0.439640948]}}
    goal: {position: [-17.90020046, -10.373532052, 43.3125], attitude: {quaternion: [-0.513114028, 0.346778626, 0.439640948, 0.650518575]}}
  - name: sc27
    instruments: {ranging: [1, 0, 0]}
    start: {position: [20.955809347, -4.607075899, 42.9375], attitude: {quaternion: [0.434595754, 0.557787173, -0.638093371, 0.304691401]}}
    goal: {position: [-20.955809347, 4.607075899, -42.9375], attitude: {quaternion: [0.557787173, -0.434595754, 0.304691401, 0.638093371]}}
  - name: sc28
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-20.955809347, 4.607075899, -42.9375], attitude: {quaternion: [0.557787173, -0.434595754, 0.304691401, 0.638093371]}}
    goal: {position: [20.955809347, -4.607075899, 42.9375], attitude: {quaternion: [-0.434595754, -0.557787173, 0.638093371, -0.304691401]}}
  - name: sc29
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-12.762607912, 18.153496441, 42.5625], attitude: {quaternion: [-0.367592291, 0.60404959, 0.046693253, 0.70556342]}}
    goal: {position: [12.762607912, -18.153496441, -42.5625], attitude: {quaternion: [0.60404959, 0.367592291, 0.70556342, -0.046693253]}}
  - name: sc30
    instruments: {ranging: [1, 0, 0]}
    start: {position: [12.762607912, -18.153496441, -42.5625], attitude: {quaternion: [-0.60404959, -0.367592291, -0.70556342, 0.046693253]}}
    goal: {position: [-12.762607912, 18.153496441, 42.5625], attitude: {quaternion: [-0.367592291, 0.60404959, 0.046693253, 0.70556342]}}
  - name: sc31
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-2.942347155, -22.705889918, 42.1875], attitude: {quaternion: [-0.695146993, -0.129501576, 0.672740583, 0.217761585]}}
    goal: {position: [2.942347155, 22.705889918, -42.1875], attitude: {quaternion: [-0.129501576, 0.695146993, 0.217761585, -0.672740583]}}
  - name: sc32
    instruments: {ranging: [1, 0, 0]}
    start: {position: [2.942347155, 22.705889918, -42.1875], attitude: {quaternion: [0.129501576, -0.695146993, -0.217761585, 0.672740583]}}
    goal: {position: [-2.942347155, -22.705889918, 42.1875], attitude: {quaternion: [-0.695146993, -0.129501576, 0.672740583, 0.217761585]}}
  - name: sc33
    instruments: {ranging: [1, 0, 0]}
    start: {position: [18.025533237, 15.191938496, 41.8125], attitude: {quaternion: [0.125592912, 0.695863794, -0.451153578, 0.544481817]}}
    goal: {position: [-18.025533237, -15.191938496, -41.8125], attitude: {quaternion: [0.695863794, -0.125592912, 0.544481817, 0.451153578]}}
  - name: sc34
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-18.025533237, -15.191938496, -41.8125], attitude: {quaternion: [0.695863794, -0.125592912, 0.544481817, 0.451153578]}}
    goal: {position: [18.025533237, 15.191938496, 41.8125], attitude: {quaternion: [-0.125592912, -0.695863794, 0.451153578, -0.544481817]}}
  - name: sc35
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-24.206024097, 1.000995092, 41.4375], attitude: {quaternion: [-0.605933838, 0.364477961, 0.339130847, 0.62047584]}}
    goal: {position: [24.206024097, -1.000995092, -41.4375], attitude: {quaternion: [0.364477961, 0.605933838, 0.62047584, -0.339130847]}}
  - name: sc36
    instruments: {ranging: [1, 0, 0]}
    start: {position: [24.206024097, -1.000995092, -41.4375], attitude: {quaternion: [-0.364477961, -0.605933838, -0.62047584, 0.339130847]}}
    goal: {position: [-24.206024097, 1.000995092, 41.4375], attitude: {quaternion: [-0.605933838, 0.364477961, 0.339130847, 0.62047584]}}
  - name: sc37
    instruments: {ranging: [1, 0, 0]}
    start: {position: [17.619381944, -17.533638346, 41.0625], attitude: {quaternion: [0.55595864, 0.436932478, -0.701872665, 0.085876432]}}
    goal: {position: [-17.619381944, 17.533638346, -41.0625], attitude: {quaternion: [0.436932478, -0.55595864, 0.085876432, 0.701872665]}}
  - name: sc38
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-17.619381944, 17.533638346, -41.0625], attitude: {quaternion: [0.436932478, -0.55595864, 0.085876432, 0.701872665]}}
    goal: {position: [17.619381944, -17.533638346, 41.0625], attitude: {quaternion: [-0.55595864, -0.436932478, 0.701872665, -0.085876432]}}
  - name: sc39
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-1.176320602, 25.439017544, 40.6875], attitude: {quaternion: [-0.210805131, 0.674952737, -0.179403076, 0.68396969]}}
    goal: {position: [1.176320602, -25.439017544, -40.6875], attitude: {quaternion: [0.674952737, 0.210805131, 0.68396969, 0.179403076]}}
  - name: sc40
    instruments: {ranging: [1, 0, 0]}
    start: {position: [1.176320602, -25.439017544, -40.6875], attitude: {quaternion: [0.674952737, 0.210805131, 0.68396969, 0.179403076]}}
    goal: {position: [-1.176320602, 25.439017544, 40.6875], attitude: {quaternion: [0.210805131, -0.674952737, 0.179403076, -0.68396969]}}
  - name: sc41
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-16.694160202, -20.005183301, 40.3125], attitude: {quaternion: [-0.705799783, 0.042972852, 0.56943466, 0.419218521]}}
    goal: {position: [16.694160202, 20.005183301, -40.3125], attitude: {quaternion: [0.042972852, 0.705799783, 0.419218521, -0.56943466]}}
  - name: sc42
    instruments: {ranging: [1, 0, 0]}
    start: {position: [16.694160202, 20.005183301, -40.3125], attitude: {quaternion: [-0.042972852, -0.705799783, -0.419218521, 0.56943466]}}
    goal: {position: [-16.694160202, -20.005183301, 40.3125], attitude: {quaternion: [-0.705799783, 0.042972852, 0.56943466, 0.419218521]}}
  - name: sc43
    instruments: {ranging: [1, 0, 0]}
    start: {position: [26.389185987, 3.550627651, 39.9375], attitude: {quaternion: [0.291237202, 0.644345321, -0.599755335, 0.37455779]}}
    goal: {position: [-26.389185987, -3.550627651, -39.9375], attitude: {quaternion: [0.644345321, -0.291237202, 0.37455779, 0.599755335]}}
  - name: sc44
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-26.389185987, -3.550627651, -39.9375], attitude: {quaternion: [0.644345321, -0.291237202, 0.37455779, 0.599755335]}}
    goal: {position: [26.389185987, 3.550627651, 39.9375], attitude: {quaternion: [-0.291237202, -0.644345321, 0.599755335, -0.37455779]}}
  - name: sc45
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-22.311778131, 15.523954083, 39.5625], attitude: {quaternion: [-0.498520594, 0.501475041, 0.126918979, 0.695623154]}}
    goal: {position: [22.311778131, -15.523954083, -39.5625], attitude: {quaternion: [0.501475041, 0.498520594, 0.695623154, -0.126918979]}}
  - name: sc46
    instruments: {ranging: [1, 0, 0]}
    start: {position: [22.311778131, -15.523954083, -39.5625], attitude: {quaternion: [-0.501475041, -0.498520594, -0.695623154, 0.126918979]}}
    goal: {position: [-22.311778131, 15.523954083, 39.5625], attitude: {quaternion: [-0.498520594, 0.501475041, 0.126918979, 0.695623154]}}
  - name: sc47
    instruments: {ranging: [1, 0, 0]}
    start: {position: [6.083791733, -27.043064211, 39.1875], attitude: {quaternion: [-0.646094789, -0.287335212, 0.693405586, 0.13852326]}}
    goal: {position: [-6.083791733, 27.043064211, -39.1875], attitude: {quaternion: [-0.287335212, 0.646094789, 0.13852326, -0.693405586]}}
  - name: sc48
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-6.083791733, 27.043064211, -39.1875], attitude: {quaternion: [0.287335212, -0.646094789, -0.13852326, 0.693405586]}}
    goal: {position: [6.083791733, -27.043064211, 39.1875], attitude: {quaternion: [-0.646094789, -0.287335212, 0.693405586, 0.13852326]}}
  - name: sc49
    instruments: {ranging: [1, 0, 0]}
    start: {position: [14.041199887, 24.503766027, 38.8125], attitude: {quaternion: [-0.038409393, 0.706062829, -0.384366726, 0.593516823]}}
    goal: {position: [-14.041199887, -24.503766027, -38.8125], attitude: {quaternion: [0.706062829, 0.038409393, 0.593516823, 0.384366726]}}
  - name: sc50
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-14.041199887, -24.503766027, -38.8125], attitude: {quaternion: [0.706062829, 0.038409393, 0.593516823, 0.384366726]}}
    goal: {position: [14.041199887, 24.503766027, 38.8125], attitude: {quaternion: [0.038409393, -0.706062829, 0.384366726, -0.593516823]}}
  - name: sc51
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-27.389852623, -8.738110037, 38.4375], attitude: {quaternion: [-0.673425453, 0.215634318, 0.410110809, 0.576028753]}}
    goal: {position: [27.389852623, 8.738110037, -38.4375], attitude: {quaternion: [0.215634318, 0.673425453, 0.576028753, -0.410110809]}}
  - name: sc52
    instruments: {ranging: [1, 0, 0]}
    start: {position: [27.389852623, 8.738110037, -38.4375], attitude: {quaternion: [-0.215634318, -0.673425453, -0.576028753, 0.410110809]}}
    goal: {position: [-27.389852623, -8.738110037, 38.4375], attitude: {quaternion: [-0.673425453, 0.215634318, 0.410110809, 0.576028753]}}
  - name: sc53
    instruments: {ranging: [1, 0, 0]}
    start: {position: [26.547980275, -12.265840251, 38.0625], attitude: {quaternion: [0.441448195, 0.552379843, -0.686598842, 0.169062207]}}
    goal: {position: [-26.547980275, 12.265840251, -38.0625], attitude: {quaternion: [0.552379843, -0.441448195, 0.169062207, 0.686598842]}}
  - name: sc54
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-26.547980275, 12.265840251, -38.0625], attitude: {quaternion: [0.552379843, -0.441448195, 0.169062207, 0.686598842]}}
    goal: {position: [26.547980275, -12.265840251, 38.0625], attitude: {quaternion: [-0.441448195, -0.552379843, 0.686598842, -0.169062207]}}
  - name: sc55
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-11.47616386, 27.421706854, 37.6875], attitude: {quaternion: [-0.358748217, 0.609343677, -0.095691744, 0.700601948]}}
    goal: {position: [11.47616386, -27.421706854, -37.6875], attitude: {quaternion: [0.609343677, 0.358748217, 0.700601948, 0.095691744]}}
  - name: sc56
    instruments: {ranging: [1, 0, 0]}
    start: {position: [11.47616386, -27.421706854, -37.6875], attitude: {quaternion: [0.609343677, 0.358748217, 0.700601948, 0.095691744]}}
    goal: {position: [-11.47616386, 27.421706854, 37.6875], attitude: {quaternion: [0.358748217, -0.609343677, 0.095691744, -0.700601948]}}
  - name: sc57
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-10.219786936, -28.413611153, 37.3125], attitude: {quaternion: [-0.69720512, -0.117919554, 0.616148411, 0.346931024]}}
    goal: {position: [10.219786936, 28.413611153, -37.3125], attitude: {quaternion: [-0.117919554, 0.69720512, 0.346931024, -0.616148411]}}
  - name: sc58
    instruments: {ranging: [1, 0, 0]}
    start: {position: [10.219786936, 28.413611153, -37.3125], attitude: {quaternion: [0.117919554, -0.69720512, -0.346931024, 0.616148411]}}
    goal: {position: [-10.219786936, -28.413611153, 37.3125], attitude: {quaternion: [-0.69720512, -0.117919554, 0.616148411, 0.346931024]}}
  - name: sc59
    instruments: {ranging: [1, 0, 0]}
    start: {position: [27.133923855, 14.260829919, 36.9375], attitude: {quaternion: [0.138474105, 0.693415404, -0.549381578, 0.445173991]}}
    goal: {position: [-27.133923855, -14.260829919, -36.9375], attitude: {quaternion: [0.693415404, -0.138474105, 0.445173991, 0.549381578]}}
  - name: sc60
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-27.133923855, -14.260829919, -36.9375], attitude: {quaternion: [0.693415404, -0.138474105, 0.445173991, 0.549381578]}}
    goal: {position: [27.133923855, 14.260829919, 36.9375], attitude: {quaternion: [-0.138474105, -0.693415404, 0.549381578, -0.445173991]}}
  - name: sc61
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-30.072356644, 7.926976701, 36.5625], attitude: {quaternion: [-0.598404711, 0.376711828, 0.211741548, 0.674659556]}}
    goal: {position: [30.072356644, -7.926976701, -36.5625], attitude: {quaternion: [0.376711828, 0.598404711, 0.674659556, -0.211741548]}}
  - name: sc62
    instruments: {ranging: [1, 0, 0]}
    start: {position: [30.072356644, -7.926976701, -36.5625], attitude: {quaternion: [-0.376711828, -0.598404711, -0.674659556, 0.211741548]}}
    goal: {position: [-30.072356644, 7.926976701, 36.5625], attitude: {quaternion: [-0.598404711, 0.376711828, 0.211741548, 0.674659556]}}
  - name: sc63
    instruments: {ranging: [1, 0, 0]}
    start: {position: [17.055391986, -26.525053213, 36.1875], attitude: {quaternion: [-0.565422452, -0.424614473, 0.705239592, 0.051352876]}}
    goal: {position: [-17.055391986, 26.525053213, -36.1875], attitude: {quaternion: [-0.424614473, 0.565422452, 0.051352876, -0.705239592]}}
  - name: sc64
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-17.055391986, 26.525053213, -36.1875], attitude: {quaternion: [0.424614473, -0.565422452, -0.051352876, 0.705239592]}}
    goal: {position: [17.055391986, -26.525053213, 36.1875], attitude: {quaternion: [-0.565422452, -0.424614473, 0.705239592, 0.051352876]}}
  - name: sc65
    instruments: {ranging: [1, 0, 0]}
    start: {position: [5.413324065, 31.498583561, 35.8125], attitude: {quaternion: [-0.194877281, 0.679722624, -0.307190408, 0.636894067]}}
    goal: {position: [-5.413324065, -31.498583561, -35.8125], attitude: {quaternion: [0.679722624, 0.194877281, 0.636894067, 0.307190408]}}
  - name: sc66
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-5.413324065, -31.498583561, -35.8125], attitude: {quaternion: [0.679722624, 0.194877281, 0.636894067, 0.307190408]}}
    goal: {position: [5.413324065, 31.498583561, 35.8125], attitude: {quaternion: [0.194877281, -0.679722624, 0.307190408, -0.636894067]}}
  - name: sc67
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-25.596949949, -19.823716782, 35.4375], attitude: {quaternion: [-0.70450721, 0.060577154, 0.479265598, 0.519908152]}}
    goal: {position: [25.596949949, 19.823716782, -35.4375], attitude: {quaternion: [0.060577154, 0.70450721, 0.519908152, -0.479265598]}}
  - name: sc68
    instruments: {ranging: [1, 0, 0]}
    start: {position: [25.596949949, 19.823716782, -35.4375], attitude: {quaternion: [-0.060577154, -0.70450721, -0.519908152, 0.479265598]}}
    goal: {position: [-25.596949949, -19.823716782, 35.4375], attitude: {quaternion: [-0.70450721, 0.060577154, 0.479265598, 0.519908152]}}
  - name: sc69
    instruments: {ranging: [1, 0, 0]}
    start: {position: [32.669487428, -2.706600254, 35.0625], attitude: {quaternion: [0.30809775, 0.636455636, -0.659720686, 0.254496789]}}
    goal: {position: [-32.669487428, 2.706600254, -35.0625], attitude: {quaternion: [0.636455636, -0.30809775, 0.254496789, 0.659720686]}}
  - name: sc70
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-32.669487428, 2.706600254, -35.0625], attitude: {quaternion: [0.636455636, -0.30809775, 0.254496789, 0.659720686]}}
    goal: {position: [32.669487428, -2.706600254, 35.0625], attitude: {quaternion: [-0.30809775, -0.636455636, 0.659720686, -0.254496789]}}
  - name: sc71
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-22.530470607, 24.354778545, 34.6875], attitude: {quaternion: [-0.484486386, 0.515046543, -0.005886969, 0.707082275]}}
    goal: {position: [22.530470607, -24.354778545, -34.6875], attitude: {quaternion: [0.515046543, 0.484486386, 0.707082275, 0.005886969]}}
  - name: sc72
    instruments: {ranging: [1, 0, 0]}
    start: {position: [22.530470607, -24.354778545, -34.6875], attitude: {quaternion: [0.515046543, 0.484486386, 0.707082275, 0.005886969]}}
    goal: {position: [-22.530470607, 24.354778545, 34.6875], attitude: {quaternion: [0.484486386, -0.515046543, 0.005886969, -0.707082275]}}
  - name: sc73
    instruments: {ranging: [1, 0, 0]}
    start: {position: [0.163742506, -33.565242918, 34.3125], attitude: {quaternion: [-0.654107014, -0.268596378, 0.655409518, 0.265402267]}}
    goal: {position: [-0.163742506, 33.565242918, -34.3125], attitude: {quaternion: [-0.268596378, 0.654107014, 0.265402267, -0.655409518]}}
  - name: sc74
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-0.163742506, 33.565242918, -34.3125], attitude: {quaternion: [0.268596378, -0.654107014, -0.265402267, 0.655409518]}}
    goal: {position: [0.163742506, -33.565242918, 34.3125], attitude: {quaternion: [-0.654107014, -0.268596378, 0.655409518, 0.265402267]}}
  - name: sc75
    instruments: {ranging: [1, 0, 0]}
    start: {position: [22.806974428, 25.141360568, 33.9375], attitude: {quaternion: [-0.017235381, 0.706896698, -0.487718883, 0.511986612]}}
    goal: {position: [-22.806974428, -25.141360568, -33.9375], attitude: {quaternion: [0.706896698, 0.017235381, 0.511986612, 0.487718883]}}
  - name: sc76
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-22.806974428, -25.141360568, -33.9375], attitude: {quaternion: [0.706896698, 0.017235381, 0.511986612, 0.487718883]}}
    goal: {position: [22.806974428, 25.141360568, 33.9375], attitude: {quaternion: [0.017235381, -0.706896698, 0.487718883, -0.511986612]}}
  - name: sc77
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-34.169138808, -3.166788105, 33.5625], attitude: {quaternion: [-0.666405274, 0.236440289, 0.29693006, 0.641741801]}}
    goal: {position: [34.169138808, 3.166788105, -33.5625], attitude: {quaternion: [0.236440289, 0.666405274, 0.641741801, -0.29693006]}}
  - name: sc78
    instruments: {ranging: [1, 0, 0]}
    start: {position: [34.169138808, 3.166788105, -33.5625], attitude: {quaternion: [-0.236440289, -0.666405274, -0.641741801, 0.29693006]}}
    goal: {position: [-34.169138808, -3.166788105, 33.5625], attitude: {quaternion: [-0.666405274, 0.236440289, 0.29693006, 0.641741801]}}
  - name: sc79
    instruments: {ranging: [1, 0, 0]}
    start: {position: [27.623388766, -20.965167226, 33.1875], attitude: {quaternion: [0.458941567, 0.537933675, -0.705953961, 0.040360939]}}
    goal: {position: [-27.623388766, 20.965167226, -33.1875], attitude: {quaternion: [0.537933675, -0.458941567, 0.040360939, 0.705953961]}}
  - name: sc80
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-27.623388766, 20.965167226, -33.1875], attitude: {quaternion: [0.537933675, -0.458941567, 0.040360939, 0.705953961]}}
    goal: {position: [27.623388766, -20.965167226, 33.1875], attitude: {quaternion: [-0.458941567, -0.537933675, 0.705953961, -0.040360939]}}
  - name: sc81
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-6.270405321, 34.467693002, 32.8125], attitude: {quaternion: [-0.338407419, 0.620870694, -0.221817175, 0.671414284]}}
    goal: {position: [6.270405321, -34.467693002, -32.8125], attitude: {quaternion: [0.620870694, 0.338407419, 0.671414284, 0.221817175]}}
  - name: sc82
    instruments: {ranging: [1, 0, 0]}
    start: {position: [6.270405321, -34.467693002, -32.8125], attitude: {quaternion: [0.620870694, 0.338407419, 0.671414284, 0.221817175]}}
    goal: {position: [-6.270405321, 34.467693002, 32.8125], attitude: {quaternion: [0.338407419, -0.620870694, 0.221817175, -0.671414284]}}
  - name: sc83
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-18.844069091, -29.945110684, 32.4375], attitude: {quaternion: [-0.700810495, -0.094152271, 0.542994442, 0.452942642]}}
    goal: {position: [18.844069091, 29.945110684, -32.4375], attitude: {quaternion: [-0.094152271, 0.700810495, 0.452942642, -0.542994442]}}
  - name: sc84
    instruments: {ranging: [1, 0, 0]}
    start: {position: [18.844069091, 29.945110684, -32.4375], attitude: {quaternion: [0.094152271, -0.700810495, -0.452942642, 0.542994442]}}
    goal: {position: [-18.844069091, -29.945110684, 32.4375], attitude: {quaternion: [-0.700810495, -0.094152271, 0.542994442, 0.452942642]}}
  - name: sc85
    instruments: {ranging: [1, 0, 0]}
    start: {position: [34.450744263, 9.441520719, 32.0625], attitude: {quaternion: [0.162576016, 0.688163526, -0.620719647, 0.338684395]}}
    goal: {position: [-34.450744263, -9.441520719, -32.0625], attitude: {quaternion: [0.688163526, -0.162576016, 0.338684395, 0.620719647]}}
  - name: sc86
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-34.450744263, -9.441520719, -32.0625], attitude: {quaternion: [0.688163526, -0.162576016, 0.338684395, 0.620719647]}}
    goal: {position: [34.450744263, 9.441520719, 32.0625], attitude: {quaternion: [-0.162576016, -0.688163526, 0.620719647, -0.338684395]}}
  - name: sc87
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-32.076890924, 16.461330821, 31.6875], attitude: {quaternion: [-0.584563831, 0.397850635, 0.087066595, 0.701726021]}}
    goal: {position: [32.076890924, -16.461330821, -31.6875], attitude: {quaternion: [0.397850635, 0.584563831, 0.701726021, -0.087066595]}}
  - name: sc88
    instruments: {ranging: [1, 0, 0]}
    start: {position: [32.076890924, -16.461330821, -31.6875], attitude: {quaternion: [-0.397850635, -0.584563831, -0.701726021, 0.087066595]}}
    goal: {position: [-32.076890924, 16.461330821, 31.6875], attitude: {quaternion: [-0.584563831, 0.397850635, 0.087066595, 0.701726021]}}
  - name: sc89
    instruments: {ranging: [1, 0, 0]}
    start: {position: [12.646409481, -34.111518157, 31.3125], attitude: {quaternion: [-0.580558904, -0.403672341, 0.68467662, 0.176685955]}}
    goal: {position: [-12.646409481, 34.111518157, -31.3125], attitude: {quaternion: [-0.403672341, 0.580558904, 0.176685955, -0.68467662]}}
  - name: sc90
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-12.646409481, 34.111518157, -31.3125], attitude: {quaternion: [0.403672341, -0.580558904, -0.176685955, 0.68467662]}}
    goal: {position: [12.646409481, -34.111518157, 31.3125], attitude: {quaternion: [-0.580558904, -0.403672341, 0.68467662, 0.176685955]}}
  - name: sc91
    instruments: {ranging: [1, 0, 0]}
    start: {position: [13.837368304, 33.991150792, 30.9375], attitude: {quaternion: [-0.169380707, 0.686520339, -0.415727167, 0.571988569]}}
    goal: {position: [-13.837368304, -33.991150792, -30.9375], attitude: {quaternion: [0.686520339, 0.169380707, 0.571988569, 0.415727167]}}
  - name: sc92
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-13.837368304, -33.991150792, -30.9375], attitude: {quaternion: [0.686520339, 0.169380707, 0.571988569, 0.415727167]}}
    goal: {position: [13.837368304, 33.991150792, 30.9375], attitude: {quaternion: [0.169380707, -0.686520339, 0.415727167, -0.571988569]}}
  - name: sc93
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-33.446665411, -15.850998915, 30.5625], attitude: {quaternion: [-0.701691938, 0.087340851, 0.379432222, 0.596683491]}}
    goal: {position: [33.446665411, 15.850998915, -30.5625], attitude: {quaternion: [0.087340851, 0.701691938, 0.596683491, -0.379432222]}}
  - name: sc94
    instruments: {ranging: [1, 0, 0]}
    start: {position: [33.446665411, 15.850998915, -30.5625], attitude: {quaternion: [-0.087340851, -0.701691938, -0.596683491, 0.379432222]}}
    goal: {position: [-33.446665411, -15.850998915, 30.5625], attitude: {quaternion: [-0.701691938, 0.087340851, 0.379432222, 0.596683491]}}
  - name: sc95
    instruments: {ranging: [1, 0, 0]}
    start: {position: [35.662603142, -10.995161705, 30.1875], attitude: {quaternion: [0.332536088, 0.624035055, -0.694309512, 0.133919009]}}
    goal: {position: [-35.662603142, 10.995161705, -30.1875], attitude: {quaternion: [0.624035055, -0.332536088, 0.133919009, 0.694309512]}}
  - name: sc96
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-35.662603142, 10.995161705, -30.1875], attitude: {quaternion: [0.624035055, -0.332536088, 0.133919009, 0.694309512]}}
    goal: {position: [35.662603142, -10.995161705, 30.1875], attitude: {quaternion: [-0.332536088, -0.624035055, 0.694309512, -0.133919009]}}
  - name: sc97
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-19.021179973, 32.456271446, 29.8125], attitude: {quaternion: [-0.463794917, 0.533754883, -0.130262941, 0.695004724]}}
    goal: {position: [19.021179973, -32.456271446, -29.8125], attitude: {quaternion: [0.533754883, 0.463794917, 0.695004724, 0.130262941]}}
  - name: sc98
    instruments: {ranging: [1, 0, 0]}
    start: {position: [19.021179973, -32.456271446, -29.8125], attitude: {quaternion: [0.533754883, 0.463794917, 0.695004724, 0.130262941]}}
    goal: {position: [-19.021179973, 32.456271446, 29.8125], attitude: {quaternion: [0.463794917, -0.533754883, 0.130262941, -0.695004724]}}
  - name: sc99
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-7.96002983, -37.068470684, 29.4375], attitude: {quaternion: [-0.664350464, -0.242153797, 0.598702398, 0.37623854]}}
    goal: {position: [7.96002983, 37.068470684, -29.4375], attitude: {quaternion: [-0.242153797, 0.664350464, 0.37623854, -0.598702398]}}
  - name: sc100
    instruments: {ranging: [1, 0, 0]}
    start: {position: [7.96002983, 37.068470684, -29.4375], attitude: {quaternion: [0.242153797, -0.664350464, -0.37623854, 0.598702398]}}
    goal: {position: [-7.96002983, -37.068470684, 29.4375], attitude: {quaternion: [-0.664350464, -0.242153797, 0.598702398, 0.37623854]}}
  - name: sc101
    instruments: {ranging: [1, 0, 0]}
    start: {position: [31.143836358, 22.123122534, 29.0625], attitude: {quaternion: [0.011565653, 0.707012189, -0.569691782, 0.418869041]}}
    goal: {position: [-31.143836358, -22.123122534, -29.0625], attitude: {quaternion: [0.707012189, -0.011565653, 0.418869041, 0.569691782]}}
  - name: sc102
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-31.143836358, -22.123122534, -29.0625], attitude: {quaternion: [0.707012189, -0.011565653, 0.418869041, 0.569691782]}}
    goal: {position: [31.143836358, 22.123122534, 29.0625], attitude: {quaternion: [-0.011565653, -0.707012189, 0.569691782, -0.418869041]}}
  - name: sc103
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-38.188684512, 4.759382203, 28.6875], attitude: {quaternion: [-0.656064907, 0.263778009, 0.180616625, 0.683650228]}}
    goal: {position: [38.188684512, -4.759382203, -28.6875], attitude: {quaternion: [0.263778009, 0.656064907, 0.683650228, -0.180616625]}}
  - name: sc104
    instruments: {ranging: [1, 0, 0]}
    start: {position: [38.188684512, -4.759382203, -28.6875], attitude: {quaternion: [-0.263778009, -0.656064907, -0.683650228, 0.180616625]}}
    goal: {position: [-38.188684512, 4.759382203, 28.6875], attitude: {quaternion: [-0.656064907, 0.263778009, 0.180616625, 0.683650228]}}
  - name: sc105
    instruments: {ranging: [1, 0, 0]}
    start: {position: [25.123590554, -29.516225054, 28.3125], attitude: {quaternion: [-0.481080966, -0.518228815, 0.702241386, 0.082807223]}}
    goal: {position: [-25.123590554, 29.516225054, -28.3125], attitude: {quaternion: [-0.518228815, 0.481080966, 0.082807223, -0.702241386]}}
  - name: sc106
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-25.123590554, 29.516225054, -28.3125], attitude: {quaternion: [0.518228815, -0.481080966, -0.082807223, 0.702241386]}}
    goal: {position: [25.123590554, -29.516225054, 28.3125], attitude: {quaternion: [-0.481080966, -0.518228815, 0.702241386, 0.082807223]}}
  - name: sc107
    instruments: {ranging: [1, 0, 0]}
    start: {position: [1.422451453, 39.006060114, 27.9375], attitude: {quaternion: [-0.311737459, 0.634680831, -0.334660195, 0.62289851]}}
    goal: {position: [-1.422451453, -39.006060114, -27.9375], attitude: {quaternion: [0.634680831, 0.311737459, 0.62289851, 0.334660195]}}
  - name: sc108
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-1.422451453, -39.006060114, -27.9375], attitude: {quaternion: [0.634680831, 0.311737459, 0.62289851, 0.334660195]}}
    goal: {position: [1.422451453, 39.006060114, 27.9375], attitude: {quaternion: [0.311737459, -0.634680831, 0.334660195, -0.62289851]}}
  - name: sc109
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-27.583587646, -27.990253417, 27.5625], attitude: {quaternion: [-0.704210956, -0.063929097, 0.456710009, 0.539829573]}}
    goal: {position: [27.583587646, 27.990253417, -27.5625], attitude: {quaternion: [-0.063929097, 0.704210956, 0.539829573, -0.456710009]}}
  - name: sc110
    instruments: {ranging: [1, 0, 0]}
    start: {position: [27.583587646, 27.990253417, -27.5625], attitude: {quaternion: [0.063929097, -0.704210956, -0.539829573, 0.456710009]}}
    goal: {position: [-27.583587646, -27.990253417, 27.5625], attitude: {quaternion: [-0.704210956, -0.063929097, 0.456710009, 0.539829573]}}
  - name: sc111
    instruments: {ranging: [1, 0, 0]}
    start: {position: [39.506448575, 2.019991275, 27.1875], attitude: {quaternion: [0.192370761, 0.68043625, -0.669725328, 0.226865565]}}
    goal: {position: [-39.506448575, -2.019991275, -27.1875], attitude: {quaternion: [0.68043625, -0.192370761, 0.226865565, 0.669725328]}}
  - name: sc112
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-39.506448575, -2.019991275, -27.1875], attitude: {quaternion: [0.68043625, -0.192370761, 0.226865565, 0.669725328]}}
    goal: {position: [39.506448575, 2.019991275, 27.1875], attitude: {quaternion: [-0.192370761, -0.68043625, 0.669725328, -0.226865565]}}
  - name: sc113
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-30.691990051, 25.35925059, 26.8125], attitude: {quaternion: [-0.566484065, 0.423197121, -0.034582751, 0.706260599]}}
    goal: {position: [30.691990051, -25.35925059, -26.8125], attitude: {quaternion: [0.423197121, 0.566484065, 0.706260599, 0.034582751]}}
  - name: sc114
    instruments: {ranging: [1, 0, 0]}
    start: {position: [30.691990051, -25.35925059, -26.8125], attitude: {quaternion: [0.423197121, 0.566484065, 0.706260599, 0.034582751]}}
    goal: {position: [-30.691990051, 25.35925059, 26.8125], attitude: {quaternion: [0.566484065, -0.423197121, 0.034582751, -0.706260599]}}
  - name: sc115
    instruments: {ranging: [1, 0, 0]}
    start: {position: [5.535935063, -39.678861082, 26.4375], attitude: {quaternion: [-0.597947675, -0.377436853, 0.6443659, 0.291191668]}}
    goal: {position: [-5.535935063, 39.678861082, -26.4375], attitude: {quaternion: [-0.377436853, 0.597947675, 0.291191668, -0.6443659]}}
  - name: sc116
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-5.535935063, 39.678861082, -26.4375], attitude: {quaternion: [0.377436853, -0.597947675, -0.291191668, 0.6443659]}}
    goal: {position: [5.535935063, -39.678861082, 26.4375], attitude: {quaternion: [-0.597947675, -0.377436853, 0.6443659, 0.291191668]}}
  - name: sc117
    instruments: {ranging: [1, 0, 0]}
    start: {position: [22.859579376, 33.199182588, 26.0625], attitude: {quaternion: [-0.138339125, 0.693442345, -0.5072064, 0.492688206]}}
    goal: {position: [-22.859579376, -33.199182588, -26.0625], attitude: {quaternion: [0.693442345, 0.138339125, 0.492688206, 0.5072064]}}
  - name: sc118
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-22.859579376, -33.199182588, -26.0625], attitude: {quaternion: [0.693442345, 0.138339125, 0.492688206, 0.5072064]}}
    goal: {position: [22.859579376, 33.199182588, 26.0625], attitude: {quaternion: [0.138339125, -0.693442345, 0.5072064, -0.492688206]}}
  - name: sc119
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-39.515565198, -9.092439214, 25.6875], attitude: {quaternion: [-0.697001319, 0.119118266, 0.272379089, 0.652540905]}}
    goal: {position: [39.515565198, 9.092439214, -25.6875], attitude: {quaternion: [0.119118266, 0.697001319, 0.652540905, -0.272379089]}}
  - name: sc120
    instruments: {ranging: [1, 0, 0]}
    start: {position: [39.515565198, 9.092439214, -25.6875], attitude: {quaternion: [-0.119118266, -0.697001319, -0.652540905, 0.272379089]}}
    goal: {position: [-39.515565198, -9.092439214, 25.6875], attitude: {quaternion: [-0.697001319, 0.119118266, 0.272379089, 0.652540905]}}
  - name: sc121
    instruments: {ranging: [1, 0, 0]}
    start: {position: [35.483996534, -20.103813909, 25.3125], attitude: {quaternion: [0.360797773, 0.60813236, -0.706965344, 0.014142239]}}
    goal: {position: [-35.483996534, 20.103813909, -25.3125], attitude: {quaternion: [0.60813236, -0.360797773, 0.014142239, 0.706965344]}}
  - name: sc122
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-35.483996534, 20.103813909, -25.3125], attitude: {quaternion: [0.60813236, -0.360797773, 0.014142239, 0.706965344]}}
    goal: {position: [35.483996534, -20.103813909, 25.3125], attitude: {quaternion: [-0.360797773, -0.60813236, 0.706965344, -0.014142239]}}
  - name: sc123
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-12.655951543, 39.012151752, 24.9375], attitude: {quaternion: [-0.438602376, 0.554642188, -0.246047181, 0.662918385]}}
    goal: {position: [12.655951543, -39.012151752, -24.9375], attitude: {quaternion: [0.554642188, 0.438602376, 0.662918385, 0.246047181]}}
  - name: sc124
    instruments: {ranging: [1, 0, 0]}
    start: {position: [12.655951543, -39.012151752, -24.9375], attitude: {quaternion: [0.554642188, 0.438602376, 0.662918385, 0.246047181]}}
    goal: {position: [-12.655951543, 39.012151752, 24.9375], attitude: {quaternion: [0.438602376, -0.554642188, 0.246047181, -0.662918385]}}
  - name: sc125
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-17.113877994, -37.520644634, 24.5625], attitude: {quaternion: [-0.674928579, -0.210882462, 0.526553914, 0.471954421]}}
    goal: {position: [17.113877994, 37.520644634, -24.5625], attitude: {quaternion: [-0.210882462, 0.674928579, 0.471954421, -0.526553914]}}
  - name: sc126
    instruments: {ranging: [1, 0, 0]}
    start: {position: [17.113877994, 37.520644634, -24.5625], attitude: {quaternion: [0.210882462, -0.674928579, -0.471954421, 0.526553914]}}
    goal: {position: [-17.113877994, -37.520644634, 24.5625], attitude: {quaternion: [-0.674928579, -0.210882462, 0.526553914, 0.471954421]}}
  - name: sc127
    instruments: {ranging: [1, 0, 0]}
    start: {position: [38.167571518, 16.192631911, 24.1875], attitude: {quaternion: [0.044828462, 0.705684355, -0.632130098, 0.316877798]}}
    goal: {position: [-38.167571518, -16.192631911, -24.1875], attitude: {quaternion: [0.705684355, -0.044828462, 0.316877798, 0.632130098]}}
  - name: sc128
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-38.167571518, -16.192631911, -24.1875], attitude: {quaternion: [0.705684355, -0.044828462, 0.316877798, 0.632130098]}}
    goal: {position: [38.167571518, 16.192631911, 24.1875], attitude: {quaternion: [-0.044828462, -0.705684355, 0.632130098, -0.316877798]}}
  - name: sc129
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-39.285631809, 13.914164621, 23.8125], attitude: {quaternion: [-0.642811376, 0.294607426, 0.063096222, 0.704286069]}}
    goal: {position: [39.285631809, -13.914164621, -23.8125], attitude: {quaternion: [0.294607426, 0.642811376, 0.704286069, -0.063096222]}}
  - name: sc130
    instruments: {ranging: [1, 0, 0]}
    start: {position: [39.285631809, -13.914164621, -23.8125], attitude: {quaternion: [-0.294607426, -0.642811376, -0.704286069, 0.063096222]}}
    goal: {position: [-39.285631809, 13.914164621, 23.8125], attitude: {quaternion: [-0.642811376, 0.294607426, 0.063096222, 0.704286069]}}
  - name: sc131
    instruments: {ranging: [1, 0, 0]}
    start: {position: [19.668677975, -36.984141202, 23.4375], attitude: {quaternion: [-0.50530782, -0.494635226, 0.678393732, 0.199454117]}}
    goal: {position: [-19.668677975, 36.984141202, -23.4375], attitude: {quaternion: [-0.494635226, 0.50530782, 0.199454117, -0.678393732]}}
  - name: sc132
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-19.668677975, 36.984141202, -23.4375], attitude: {quaternion: [0.494635226, -0.50530782, -0.199454117, 0.678393732]}}
    goal: {position: [19.668677975, -36.984141202, 23.4375], attitude: {quaternion: [-0.50530782, -0.494635226, 0.678393732, 0.199454117]}}
  - name: sc133
    instruments: {ranging: [1, 0, 0]}
    start: {position: [10.531298985, 40.757978795, 23.0625], attitude: {quaternion: [-0.280805613, 0.648959327, -0.434226696, 0.558074526]}}
    goal: {position: [-10.531298985, -40.757978795, -23.0625], attitude: {quaternion: [0.648959327, 0.280805613, 0.558074526, 0.434226696]}}
  - name: sc134
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-10.531298985, -40.757978795, -23.0625], attitude: {quaternion: [0.648959327, 0.280805613, 0.558074526, 0.434226696]}}
    goal: {position: [10.531298985, 40.757978795, 23.0625], attitude: {quaternion: [0.280805613, -0.648959327, 0.434226696, -0.558074526]}}
  - name: sc135
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-35.467518583, -23.050650085, 22.6875], attitude: {quaternion: [-0.706483078, -0.029692762, 0.360090296, 0.608551541]}}
    goal: {position: [35.467518583, 23.050650085, -22.6875], attitude: {quaternion: [-0.029692762, 0.706483078, 0.608551541, -0.360090296]}}
  - name: sc136
    instruments: {ranging: [1, 0, 0]}
    start: {position: [35.467518583, 23.050650085, -22.6875], attitude: {quaternion: [0.029692762, -0.706483078, -0.608551541, 0.360090296]}}
    goal: {position: [-35.467518583, -23.050650085, 22.6875], attitude: {quaternion: [-0.706483078, -0.029692762, 0.360090296, 0.608551541]}}
  - name: sc137
    instruments: {ranging: [1, 0, 0]}
    start: {position: [41.91942231, -6.993881392, 22.3125], attitude: {quaternion: [0.225375435, 0.670228254, -0.698179587, 0.112005643]}}
    goal: {position: [-41.91942231, 6.993881392, -22.3125], attitude: {quaternion: [0.670228254, -0.225375435, 0.112005643, 0.698179587]}}
  - name: sc138
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-41.91942231, 6.993881392, -22.3125], attitude: {quaternion: [0.670228254, -0.225375435, 0.112005643, 0.698179587]}}
    goal: {position: [41.91942231, -6.993881392, 22.3125], attitude: {quaternion: [-0.225375435, -0.670228254, 0.698179587, -0.112005643]}}
  - name: sc139
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-26.305792306, 33.626646947, 21.9375], attitude: {quaternion: [-0.544992497, 0.450536545, -0.151651415, 0.690653204]}}
    goal: {position: [26.305792306, -33.626646947, -21.9375], attitude: {quaternion: [0.450536545, 0.544992497, 0.690653204, 0.151651415]}}
  - name: sc140
    instruments: {ranging: [1, 0, 0]}
    start: {position: [26.305792306, -33.626646947, -21.9375], attitude: {quaternion: [0.450536545, 0.544992497, 0.690653204, 0.151651415]}}
    goal: {position: [-26.305792306, 33.626646947, 21.9375], attitude: {quaternion: [0.544992497, -0.450536545, 0.151651415, -0.690653204]}}
  - name: sc141
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-3.332212407, -42.754589861, 21.5625], attitude: {quaternion: [-0.615889939, -0.34738967, 0.587034813, 0.394195546]}}
    goal: {position: [3.332212407, 42.754589861, -21.5625], attitude: {quaternion: [-0.34738967, 0.615889939, 0.394195546, -0.587034813]}}
  - name: sc142
    instruments: {ranging: [1, 0, 0]}
    start: {position: [3.332212407, 42.754589861, -21.5625], attitude: {quaternion: [0.34738967, -0.615889939, -0.394195546, 0.587034813]}}
    goal: {position: [-3.332212407, -42.754589861, 21.5625], attitude: {quaternion: [-0.615889939, -0.34738967, 0.587034813, 0.394195546]}}
  - name: sc143
    instruments: {ranging: [1, 0, 0]}
    start: {position: [31.473669317, 29.402346564, 21.1875], attitude: {quaternion: [-0.103647952, 0.699469157, -0.581887979, 0.401754129]}}
    goal: {position: [-31.473669317, -29.402346564, -21.1875], attitude: {quaternion: [0.699469157, 0.103647952, 0.401754129, 0.581887979]}}
  - name: sc144
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-31.473669317, -29.402346564, -21.1875], attitude: {quaternion: [0.699469157, 0.103647952, 0.401754129, 0.581887979]}}
    goal: {position: [31.473669317, 29.402346564, 21.1875], attitude: {quaternion: [0.103647952, -0.699469157, 0.581887979, -0.401754129]}}
  - name: sc145
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-43.251147523, -0.421997234, 20.8125], attitude: {quaternion: [-0.690162282, 0.153870153, 0.160596355, 0.688628209]}}
    goal: {position: [43.251147523, 0.421997234, -20.8125], attitude: {quaternion: [0.153870153, 0.690162282, 0.688628209, -0.160596355]}}
  - name: sc146
    instruments: {ranging: [1, 0, 0]}
    start: {position: [43.251147523, 0.421997234, -20.8125], attitude: {quaternion: [-0.153870153, -0.690162282, -0.688628209, 0.160596355]}}
    goal: {position: [-43.251147523, -0.421997234, 20.8125], attitude: {quaternion: [-0.690162282, 0.153870153, 0.160596355, 0.688628209]}}
  - name: sc147
    instruments: {ranging: [1, 0, 0]}
    start: {position: [32.309857026, -29.023813201, 20.4375], attitude: {quaternion: [-0.390964283, -0.58919176, 0.699581361, 0.102887895]}}
    goal: {position: [-32.309857026, 29.023813201, -20.4375], attitude: {quaternion: [-0.58919176, 0.390964283, 0.102887895, -0.699581361]}}
  - name: sc148
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-32.309857026, 29.023813201, -20.4375], attitude: {quaternion: [0.58919176, -0.390964283, -0.102887895, 0.699581361]}}
    goal: {position: [32.309857026, -29.023813201, 20.4375], attitude: {quaternion: [-0.390964283, -0.58919176, 0.699581361, 0.102887895]}}
  - name: sc149
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-4.235929283, 43.399919319, 20.0625], attitude: {quaternion: [-0.409956245, 0.576138766, -0.352050933, 0.613237426]}}
    goal: {position: [4.235929283, -43.399919319, -20.0625], attitude: {quaternion: [0.576138766, 0.409956245, 0.613237426, 0.352050933]}}
  - name: sc150
    instruments: {ranging: [1, 0, 0]}
    start: {position: [4.235929283, -43.399919319, -20.0625], attitude: {quaternion: [0.576138766, 0.409956245, 0.613237426, 0.352050933]}}
    goal: {position: [-4.235929283, 43.399919319, 20.0625], attitude: {quaternion: [0.409956245, -0.576138766, 0.352050933, -0.613237426]}}
  - name: sc151
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-26.295246944, -34.99946188, 19.6875], attitude: {quaternion: [-0.684787783, -0.176254625, 0.441616898, 0.552244978]}}
    goal: {position: [26.295246944, 34.99946188, -19.6875], attitude: {quaternion: [-0.176254625, 0.684787783, 0.552244978, -0.441616898]}}
  - name: sc152
    instruments: {ranging: [1, 0, 0]}
    start: {position: [26.295246944, 34.99946188, -19.6875], attitude: {quaternion: [0.176254625, -0.684787783, -0.552244978, 0.441616898]}}
    goal: {position: [-26.295246944, -34.99946188, 19.6875], attitude: {quaternion: [-0.684787783, -0.176254625, 0.441616898, 0.552244978]}}
  - name: sc153
    instruments: {ranging: [1, 0, 0]}
    start: {position: [43.194977088, 8.075970412, 19.3125], attitude: {quaternion: [0.080872623, 0.70246681, -0.675639001, 0.20859516]}}
    goal: {position: [-43.194977088, -8.075970412, -19.3125], attitude: {quaternion: [0.70246681, -0.080872623, 0.20859516, 0.675639001]}}
  - name: sc154
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-43.194977088, -8.075970412, -19.3125], attitude: {quaternion: [0.70246681, -0.080872623, 0.20859516, 0.675639001]}}
    goal: {position: [43.194977088, 8.075970412, 19.3125], attitude: {quaternion: [-0.080872623, -0.70246681, 0.675639001, -0.20859516]}}
  - name: sc155
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-37.444169847, 23.308908989, 18.9375], attitude: {quaternion: [-0.626815116, 0.327265656, -0.053420541, 0.705085985]}}
    goal: {position: [37.444169847, -23.308908989, -18.9375], attitude: {quaternion: [0.327265656, 0.626815116, 0.705085985, 0.053420541]}}
  - name: sc156
    instruments: {ranging: [1, 0, 0]}
    start: {position: [37.444169847, -23.308908989, -18.9375], attitude: {quaternion: [0.327265656, 0.626815116, 0.705085985, 0.053420541]}}
    goal: {position: [-37.444169847, 23.308908989, 18.9375], attitude: {quaternion: [0.626815116, -0.327265656, 0.053420541, -0.705085985]}}
  - name: sc157
    instruments: {ranging: [1, 0, 0]}
    start: {position: [11.908031556, -42.63370003, 18.5625], attitude: {quaternion: [-0.530183665, -0.467873147, 0.636503507, 0.307998841]}}
    goal: {position: [-11.908031556, 42.63370003, -18.5625], attitude: {quaternion: [-0.467873147, 0.530183665, 0.307998841, -0.636503507]}}
  - name: sc158
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-11.908031556, 42.63370003, -18.5625], attitude: {quaternion: [0.467873147, -0.530183665, -0.307998841, 0.636503507]}}
    goal: {position: [11.908031556, -42.63370003, 18.5625], attitude: {quaternion: [-0.530183665, -0.467873147, 0.636503507, 0.307998841]}}
  - name: sc159
    instruments: {ranging: [1, 0, 0]}
    start: {position: [20.088311625, 39.619118867, 18.1875], attitude: {quaternion: [-0.246751842, 0.662656418, -0.519749668, 0.479437465]}}
    goal: {position: [-20.088311625, -39.619118867, -18.1875], attitude: {quaternion: [0.662656418, 0.246751842, 0.479437465, 0.519749668]}}
  - name: sc160
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-20.088311625, -39.619118867, -18.1875], attitude: {quaternion: [0.662656418, 0.246751842, 0.479437465, 0.519749668]}}
    goal: {position: [20.088311625, 39.619118867, 18.1875], attitude: {quaternion: [0.246751842, -0.662656418, 0.519749668, -0.479437465]}}
  - name: sc161
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-41.716803369, -15.697871206, 17.8125], attitude: {quaternion: [-0.707070429, 0.007169971, 0.255731415, 0.659243084]}}
    goal: {position: [41.716803369, 15.697871206, -17.8125], attitude: {quaternion: [0.007169971, 0.707070429, 0.659243084, -0.255731415]}}
  - name: sc162
    instruments: {ranging: [1, 0, 0]}
    start: {position: [41.716803369, 15.697871206, -17.8125], attitude: {quaternion: [-0.007169971, -0.707070429, -0.659243084, 0.255731415]}}
    goal: {position: [-41.716803369, -15.697871206, 17.8125], attitude: {quaternion: [-0.707070429, 0.007169971, 0.255731415, 0.659243084]}}
  - name: sc163
    instruments: {ranging: [1, 0, 0]}
    start: {position: [41.501814607, -16.659321058, 17.4375], attitude: {quaternion: [-0.260148211, -0.657512668, 0.707098056, 0.003512738]}}
    goal: {position: [-41.501814607, 16.659321058, -17.4375], attitude: {quaternion: [-0.657512668, 0.260148211, 0.003512738, -0.707098056]}}
  - name: sc164
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-41.501814607, 16.659321058, -17.4375], attitude: {quaternion: [0.657512668, -0.260148211, -0.003512738, 0.707098056]}}
    goal: {position: [41.501814607, -16.659321058, 17.4375], attitude: {quaternion: [-0.260148211, -0.657512668, 0.707098056, 0.003512738]}}
  - name: sc165
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-19.4114197, 40.448335924, 17.0625], attitude: {quaternion: [-0.520559702, 0.47855783, -0.262259633, 0.656673347]}}
    goal: {position: [19.4114197, -40.448335924, -17.0625], attitude: {quaternion: [0.47855783, 0.520559702, 0.656673347, 0.262259633]}}
  - name: sc166
    instruments: {ranging: [1, 0, 0]}
    start: {position: [19.4114197, -40.448335924, -17.0625], attitude: {quaternion: [0.47855783, 0.520559702, 0.656673347, 0.262259633]}}
    goal: {position: [-19.4114197, 40.448335924, 17.0625], attitude: {quaternion: [0.520559702, -0.47855783, 0.262259633, -0.656673347]}}
  - name: sc167
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-13.049915826, -43.072346589, 16.6875], attitude: {quaternion: [-0.633362794, -0.314406697, 0.51498719, 0.484549476]}}
    goal: {position: [13.049915826, 43.072346589, -16.6875], attitude: {quaternion: [-0.314406697, 0.633362794, 0.484549476, -0.51498719]}}
  - name: sc168
    instruments: {ranging: [1, 0, 0]}
    start: {position: [13.049915826, 43.072346589, -16.6875], attitude: {quaternion: [0.314406697, -0.633362794, -0.484549476, 0.51498719]}}
    goal: {position: [-13.049915826, -43.072346589, 16.6875], attitude: {quaternion: [-0.633362794, -0.314406697, 0.51498719, 0.484549476]}}
  - name: sc169
    instruments: {ranging: [1, 0, 0]}
    start: {position: [38.835646602, 23.015101493, 16.3125], attitude: {quaternion: [-0.066451404, 0.703977422, -0.639494937, 0.301738671]}}
    goal: {position: [-38.835646602, -23.015101493, -16.3125], attitude: {quaternion: [0.703977422, 0.066451404, 0.301738671, 0.639494937]}}
  - name: sc170
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-38.835646602, -23.015101493, -16.3125], attitude: {quaternion: [0.703977422, 0.066451404, 0.301738671, 0.639494937]}}
    goal: {position: [38.835646602, 23.015101493, 16.3125], attitude: {quaternion: [0.066451404, -0.703977422, 0.639494937, -0.301738671]}}
  - name: sc171
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-44.313579995, 9.28992582, 15.9375], attitude: {quaternion: [-0.681005378, 0.190346197, 0.046567517, 0.70557173]}}
    goal: {position: [44.313579995, -9.28992582, -15.9375], attitude: {quaternion: [0.190346197, 0.681005378, 0.70557173, -0.046567517]}}
  - name: sc172
    instruments: {ranging: [1, 0, 0]}
    start: {position: [44.313579995, -9.28992582, -15.9375], attitude: {quaternion: [-0.190346197, -0.681005378, -0.70557173, 0.046567517]}}
    goal: {position: [-44.313579995, 9.28992582, 15.9375], attitude: {quaternion: [-0.681005378, 0.190346197, 0.046567517, 0.70557173]}}
  - name: sc173
    instruments: {ranging: [1, 0, 0]}
    start: {position: [26.47615248, -36.889320184, 15.5625], attitude: {quaternion: [-0.42184499, -0.567491678, 0.673607045, 0.215066383]}}
    goal: {position: [-26.47615248, 36.889320184, -15.5625], attitude: {quaternion: [-0.567491678, 0.42184499, 0.215066383, -0.673607045]}}
  - name: sc174
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-26.47615248, 36.889320184, -15.5625], attitude: {quaternion: [0.567491678, -0.42184499, -0.215066383, 0.673607045]}}
    goal: {position: [26.47615248, -36.889320184, 15.5625], attitude: {quaternion: [-0.42184499, -0.567491678, 0.673607045, 0.215066383]}}
  - name: sc175
    instruments: {ranging: [1, 0, 0]}
    start: {position: [5.410754314, 45.211321386, 15.1875], attitude: {quaternion: [-0.378520649, 0.597262186, -0.446810816, 0.548051179]}}
    goal: {position: [-5.410754314, -45.211321386, -15.1875], attitude: {quaternion: [0.597262186, 0.378520649, 0.548051179, 0.446810816]}}
  - name: sc176
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-5.410754314, -45.211321386, -15.1875], attitude: {quaternion: [0.597262186, 0.378520649, 0.548051179, 0.446810816]}}
    goal: {position: [5.410754314, 45.211321386, 15.1875], attitude: {quaternion: [0.378520649, -0.597262186, 0.446810816, -0.548051179]}}
  - name: sc177
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-34.623082992, -29.762929423, 14.8125], attitude: {quaternion: [-0.693267492, -0.139212732, 0.346356321, 0.616471653]}}
    goal: {position: [34.623082992, 29.762929423, -14.8125], attitude: {quaternion: [-0.139212732, 0.693267492, 0.616471653, -0.346356321]}}
  - name: sc178
    instruments: {ranging: [1, 0, 0]}
    start: {position: [34.623082992, 29.762929423, -14.8125], attitude: {quaternion: [0.139212732, -0.693267492, -0.616471653, 0.346356321]}}
    goal: {position: [-34.623082992, -29.762929423, 14.8125], attitude: {quaternion: [-0.693267492, -0.139212732, 0.346356321, 0.616471653]}}
  - name: sc179
    instruments: {ranging: [1, 0, 0]}
    start: {position: [45.754456847, -1.445085598, 14.4375], attitude: {quaternion: [0.118614014, 0.697087309, -0.700484268, 0.096549418]}}
    goal: {position: [-45.754456847, 1.445085598, -14.4375], attitude: {quaternion: [0.697087309, -0.118614014, 0.096549418, 0.700484268]}}
  - name: sc180
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-45.754456847, 1.445085598, -14.4375], attitude: {quaternion: [0.697087309, -0.118614014, 0.096549418, 0.700484268]}}
    goal: {position: [45.754456847, -1.445085598, 14.4375], attitude: {quaternion: [-0.118614014, -0.697087309, 0.700484268, -0.096549418]}}
  - name: sc181
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-32.845208666, 32.053679375, 14.0625], attitude: {quaternion: [-0.608205723, 0.360674089, -0.166663167, 0.68718512]}}
    goal: {position: [32.845208666, -32.053679375, -14.0625], attitude: {quaternion: [0.360674089, 0.608205723, 0.68718512, 0.166663167]}}
  - name: sc182
    instruments: {ranging: [1, 0, 0]}
    start: {position: [32.845208666, -32.053679375, -14.0625], attitude: {quaternion: [0.360674089, 0.608205723, 0.68718512, 0.166663167]}}
    goal: {position: [-32.845208666, 32.053679375, 14.0625], attitude: {quaternion: [0.608205723, -0.360674089, 0.166663167, -0.68718512]}}
  - name: sc183
    instruments: {ranging: [1, 0, 0]}
    start: {position: [2.573419088, -45.935061314, 13.6875], attitude: {quaternion: [-0.554774033, -0.438435597, 0.578429491, 0.406717744]}}
    goal: {position: [-2.573419088, 45.935061314, -13.6875], attitude: {quaternion: [-0.438435597, 0.554774033, 0.406717744, -0.578429491]}}
  - name: sc184
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-2.573419088, 45.935061314, -13.6875], attitude: {quaternion: [0.438435597, -0.554774033, -0.406717744, 0.578429491]}}
    goal: {position: [2.573419088, -45.935061314, 13.6875], attitude: {quaternion: [-0.554774033, -0.438435597, 0.578429491, 0.406717744]}}
  - name: sc185
    instruments: {ranging: [1, 0, 0]}
    start: {position: [29.200720148, 35.694471373, 13.3125], attitude: {quaternion: [-0.210349771, 0.675094789, -0.590272136, 0.389331229]}}
    goal: {position: [-29.200720148, -35.694471373, -13.3125], attitude: {quaternion: [0.675094789, 0.210349771, 0.389331229, 0.590272136]}}
  - name: sc186
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-29.200720148, -35.694471373, -13.3125], attitude: {quaternion: [0.675094789, 0.210349771, 0.389331229, 0.590272136]}}
    goal: {position: [29.200720148, 35.694471373, 13.3125], attitude: {quaternion: [0.210349771, -0.675094789, 0.590272136, -0.389331229]}}
  - name: sc187
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-45.748478111, -6.6104345, 12.9375], attitude: {quaternion: [-0.705627193, 0.045719405, 0.146161175, 0.691835899]}}
    goal: {position: [45.748478111, 6.6104345, -12.9375], attitude: {quaternion: [0.045719405, 0.705627193, 0.691835899, -0.146161175]}}
  - name: sc188
    instruments: {ranging: [1, 0, 0]}
    start: {position: [45.748478111, 6.6104345, -12.9375], attitude: {quaternion: [-0.045719405, -0.705627193, -0.691835899, 0.146161175]}}
    goal: {position: [-45.748478111, -6.6104345, 12.9375], attitude: {quaternion: [-0.705627193, 0.045719405, 0.146161175, 0.691835899]}}
  - name: sc189
    instruments: {ranging: [1, 0, 0]}
    start: {position: [38.284172702, -26.086504447, 12.5625], attitude: {quaternion: [-0.295713482, -0.642303306, 0.697309063, 0.117303329]}}
    goal: {position: [-38.284172702, 26.086504447, -12.5625], attitude: {quaternion: [-0.642303306, 0.295713482, 0.117303329, -0.697309063]}}
  - name: sc190
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-38.284172702, 26.086504447, -12.5625], attitude: {quaternion: [0.642303306, -0.295713482, -0.117303329, 0.697309063]}}
    goal: {position: [38.284172702, -26.086504447, 12.5625], attitude: {quaternion: [-0.295713482, -0.642303306, 0.697309063, 0.117303329]}}
  - name: sc191
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-10.631290321, 45.193367985, 12.1875], attitude: {quaternion: [-0.493539647, 0.506377939, -0.364470542, 0.605938301]}}
    goal: {position: [10.631290321, -45.193367985, -12.1875], attitude: {quaternion: [0.506377939, 0.493539647, 0.605938301, 0.364470542]}}
  - name: sc192
    instruments: {ranging: [1, 0, 0]}
    start: {position: [10.631290321, -45.193367985, -12.1875], attitude: {quaternion: [0.506377939, 0.493539647, 0.605938301, 0.364470542]}}
    goal: {position: [-10.631290321, 45.193367985, 12.1875], attitude: {quaternion: [0.493539647, -0.506377939, 0.364470542, -0.605938301]}}
  - name: sc193
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-22.73581664, -40.58999243, 11.8125], attitude: {quaternion: [-0.649686251, -0.279119643, 0.430419332, 0.56101622]}}
    goal: {position: [22.73581664, 40.58999243, -11.8125], attitude: {quaternion: [-0.279119643, 0.649686251, 0.56101622, -0.430419332]}}
  - name: sc194
    instruments: {ranging: [1, 0, 0]}
    start: {position: [22.73581664, 40.58999243, -11.8125], attitude: {quaternion: [0.279119643, -0.649686251, -0.56101622, 0.430419332]}}
    goal: {position: [-22.73581664, -40.58999243, 11.8125], attitude: {quaternion: [-0.649686251, -0.279119643, 0.430419332, 0.56101622]}}
  - name: sc195
    instruments: {ranging: [1, 0, 0]}
    start: {position: [44.271727239, 14.601293128, 11.4375], attitude: {quaternion: [-0.027563524, 0.706569354, -0.679649596, 0.195131819]}}
    goal: {position: [-44.271727239, -14.601293128, -11.4375], attitude: {quaternion: [0.706569354, 0.027563524, 0.195131819, 0.679649596]}}
  - name: sc196
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-44.271727239, -14.601293128, -11.4375], attitude: {quaternion: [0.706569354, 0.027563524, 0.195131819, 0.679649596]}}
    goal: {position: [44.271727239, 14.601293128, 11.4375], attitude: {quaternion: [0.027563524, -0.706569354, 0.679649596, -0.195131819]}}
  - name: sc197
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-42.590064745, 19.175700215, 11.0625], attitude: {quaternion: [-0.669454078, 0.227664749, -0.067247708, 0.703901801]}}
    goal: {position: [42.590064745, -19.175700215, -11.0625], attitude: {quaternion: [0.227664749, 0.669454078, 0.703901801, 0.067247708]}}
  - name: sc198
    instruments: {ranging: [1, 0, 0]}
    start: {position: [42.590064745, -19.175700215, -11.0625], attitude: {quaternion: [0.227664749, 0.669454078, 0.703901801, 0.067247708]}}
    goal: {position: [-42.590064745, 19.175700215, 11.0625], attitude: {quaternion: [0.669454078, -0.227664749, 0.067247708, -0.703901801]}}
  - name: sc199
    instruments: {ranging: [1, 0, 0]}
    start: {position: [18.48604843, -42.988874807, 10.6875], attitude: {quaternion: [-0.4526091, -0.543272494, 0.630410979, 0.320284246]}}
    goal: {position: [-18.48604843, 42.988874807, -10.6875], attitude: {quaternion: [-0.543272494, 0.4526091, 0.320284246, -0.630410979]}}
  - name: sc200
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-18.48604843, 42.988874807, -10.6875], attitude: {quaternion: [0.543272494, -0.4526091, -0.320284246, 0.630410979]}}
    goal: {position: [18.48604843, -42.988874807, 10.6875], attitude: {quaternion: [-0.4526091, -0.543272494, 0.630410979, 0.320284246]}}
  - name: sc201
    instruments: {ranging: [1, 0, 0]}
    start: {position: [15.435210752, 44.26518511, 10.3125], attitude: {quaternion: [-0.344807505, 0.617339278, -0.528843702, 0.469387195]}}
    goal: {position: [-15.435210752, -44.26518511, -10.3125], attitude: {quaternion: [0.617339278, 0.344807505, 0.469387195, 0.528843702]}}
  - name: sc202
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-15.435210752, -44.26518511, -10.3125], attitude: {quaternion: [0.617339278, 0.344807505, 0.469387195, 0.528843702]}}
    goal: {position: [15.435210752, 44.26518511, 10.3125], attitude: {quaternion: [0.344807505, -0.617339278, 0.528843702, -0.469387195]}}
  - name: sc203
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-41.353408441, -22.251779795, 9.9375], attitude: {quaternion: [-0.699933934, -0.100461377, 0.243193011, 0.663970752]}}
    goal: {position: [41.353408441, 22.251779795, -9.9375], attitude: {quaternion: [-0.100461377, 0.699933934, 0.663970752, -0.243193011]}}
  - name: sc204
    instruments: {ranging: [1, 0, 0]}
    start: {position: [41.353408441, 22.251779795, -9.9375], attitude: {quaternion: [0.100461377, -0.699933934, -0.663970752, 0.243193011]}}
    goal: {position: [-41.353408441, -22.251779795, 9.9375], attitude: {quaternion: [-0.699933934, -0.100461377, 0.243193011, 0.663970752]}}
  - name: sc205
    instruments: {ranging: [1, 0, 0]}
    start: {position: [45.598992303, -11.545150268, 9.5625], attitude: {quaternion: [-0.157256173, -0.689398648, 0.706908061, 0.016762843]}}
    goal: {position: [-45.598992303, 11.545150268, -9.5625], attitude: {quaternion: [-0.689398648, 0.157256173, 0.016762843, -0.706908061]}}
  - name: sc206
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-45.598992303, 11.545150268, -9.5625], attitude: {quaternion: [0.689398648, -0.157256173, -0.016762843, 0.706908061]}}
    goal: {position: [45.598992303, -11.545150268, 9.5625], attitude: {quaternion: [-0.157256173, -0.689398648, 0.706908061, 0.016762843]}}
  - name: sc207
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-25.865642125, 39.377130434, 9.1875], attitude: {quaternion: [-0.587130359, 0.394053221, -0.274387111, 0.651699097]}}
    goal: {position: [25.865642125, -39.377130434, -9.1875], attitude: {quaternion: [0.394053221, 0.587130359, 0.651699097, 0.274387111]}}
  - name: sc208
    instruments: {ranging: [1, 0, 0]}
    start: {position: [25.865642125, -39.377130434, -9.1875], attitude: {quaternion: [0.394053221, 0.587130359, 0.651699097, 0.274387111]}}
    goal: {position: [-25.865642125, 39.377130434, 9.1875], attitude: {quaternion: [0.587130359, -0.394053221, 0.274387111, -0.651699097]}}
  - name: sc209
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-7.537785422, -46.578123993, 8.8125], attitude: {quaternion: [-0.578418764, -0.406733, 0.506013506, 0.493913284]}}
    goal: {position: [7.537785422, 46.578123993, -8.8125], attitude: {quaternion: [-0.406733, 0.578418764, 0.493913284, -0.506013506]}}
  - name: sc210
    instruments: {ranging: [1, 0, 0]}
    start: {position: [7.537785422, 46.578123993, -8.8125], attitude: {quaternion: [0.406733, -0.578418764, -0.493913284, 0.506013506]}}
    goal: {position: [-7.537785422, -46.578123993, 8.8125], attitude: {quaternion: [-0.578418764, -0.406733, 0.506013506, 0.493913284]}}
  - name: sc211
    instruments: {ranging: [1, 0, 0]}
    start: {position: [37.074943592, 29.296026205, 8.4375], attitude: {quaternion: [-0.172208562, 0.685816456, -0.644866744, 0.29008082]}}
    goal: {position: [-37.074943592, -29.296026205, -8.4375], attitude: {quaternion: [0.685816456, 0.172208562, 0.29008082, 0.644866744]}}
  - name: sc212
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-37.074943592, -29.296026205, -8.4375], attitude: {quaternion: [0.685816456, 0.172208562, 0.29008082, 0.644866744]}}
    goal: {position: [37.074943592, 29.296026205, 8.4375], attitude: {quaternion: [0.172208562, -0.685816456, 0.644866744, -0.29008082]}}
  - name: sc213
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-47.19234442, 3.446552177, 8.0625], attitude: {quaternion: [-0.701950734, 0.085235953, 0.033880839, 0.706294619]}}
    goal: {position: [47.19234442, -3.446552177, -8.0625], attitude: {quaternion: [0.085235953, 0.701950734, 0.706294619, -0.033880839]}}
  - name: sc214
    instruments: {ranging: [1, 0, 0]}
    start: {position: [47.19234442, -3.446552177, -8.0625], attitude: {quaternion: [-0.085235953, -0.701950734, -0.706294619, 0.033880839]}}
    goal: {position: [-47.19234442, 3.446552177, 8.0625], attitude: {quaternion: [-0.701950734, 0.085235953, 0.033880839, 0.706294619]}}
  - name: sc215
    instruments: {ranging: [1, 0, 0]}
    start: {position: [32.512851702, -34.464718452, 7.6875], attitude: {quaternion: [-0.331340952, -0.624670452, 0.669673327, 0.227019019]}}
    goal: {position: [-32.512851702, 34.464718452, -7.6875], attitude: {quaternion: [-0.624670452, 0.331340952, 0.227019019, -0.669673327]}}
  - name: sc216
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-32.512851702, 34.464718452, -7.6875], attitude: {quaternion: [0.624670452, -0.331340952, -0.227019019, 0.669673327]}}
    goal: {position: [32.512851702, -34.464718452, 7.6875], attitude: {quaternion: [-0.331340952, -0.624670452, 0.669673327, 0.227019019]}}
  - name: sc217
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-0.694250327, 47.434643039, 7.3125], attitude: {quaternion: [-0.464256425, 0.533353515, -0.456401418, 0.540090498]}}
    goal: {position: [0.694250327, -47.434643039, -7.3125], attitude: {quaternion: [0.533353515, 0.464256425, 0.540090498, 0.456401418]}}
  - name: sc218
    instruments: {ranging: [1, 0, 0]}
    start: {position: [0.694250327, -47.434643039, -7.3125], attitude: {quaternion: [0.533353515, 0.464256425, 0.540090498, 0.456401418]}}
    goal: {position: [-0.694250327, 47.434643039, 7.3125], attitude: {quaternion: [0.464256425, -0.533353515, 0.456401418, -0.540090498]}}
  - name: sc219
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-31.567132978, -35.487845938, 6.9375], attitude: {quaternion: [-0.664386706, -0.242054342, 0.33553747, 0.622426386]}}
    goal: {position: [31.567132978, 35.487845938, -6.9375], attitude: {quaternion: [-0.242054342, 0.664386706, 0.622426386, -0.33553747]}}
  - name: sc220
    instruments: {ranging: [1, 0, 0]}
    start: {position: [31.567132978, 35.487845938, -6.9375], attitude: {quaternion: [0.242054342, -0.664386706, -0.622426386, 0.33553747]}}
    goal: {position: [-31.567132978, -35.487845938, 6.9375], attitude: {quaternion: [-0.664386706, -0.242054342, 0.33553747, 0.622426386]}}
  - name: sc221
    instruments: {ranging: [1, 0, 0]}
    start: {position: [47.301303231, 4.849773854, 6.5625], attitude: {quaternion: [0.012365228, 0.706998657, -0.702050431, 0.084410855]}}
    goal: {position: [-47.301303231, -4.849773854, -6.5625], attitude: {quaternion: [0.706998657, -0.012365228, 0.084410855, 0.702050431]}}
  - name: sc222
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-47.301303231, -4.849773854, -6.5625], attitude: {quaternion: [0.706998657, -0.012365228, 0.084410855, 0.702050431]}}
    goal: {position: [47.301303231, 4.849773854, 6.5625], attitude: {quaternion: [-0.012365228, -0.706998657, 0.702050431, -0.084410855]}}
  - name: sc223
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-38.194805854, 28.405486258, 6.1875], attitude: {quaternion: [-0.655514883, 0.265141921, -0.17842982, 0.684224232]}}
    goal: {position: [38.194805854, -28.405486258, -6.1875], attitude: {quaternion: [0.265141921, 0.655514883, 0.684224232, 0.17842982]}}
  - name: sc224
    instruments: {ranging: [1, 0, 0]}
    start: {position: [38.194805854, -28.405486258, -6.1875], attitude: {quaternion: [0.265141921, 0.655514883, 0.684224232, 0.17842982]}}
    goal: {position: [-38.194805854, 28.405486258, 6.1875], attitude: {quaternion: [0.655514883, -0.265141921, 0.17842982, -0.684224232]}}
  - name: sc225
    instruments: {ranging: [1, 0, 0]}
    start: {position: [8.984940222, -46.79194047, 5.8125], attitude: {quaternion: [-0.482632094, -0.516784541, 0.571425293, 0.416501062]}}
    goal: {position: [-8.984940222, 46.79194047, -5.8125], attitude: {quaternion: [-0.516784541, 0.482632094, 0.416501062, -0.571425293]}}
  - name: sc226
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-8.984940222, 46.79194047, -5.8125], attitude: {quaternion: [0.516784541, -0.482632094, -0.416501062, 0.571425293]}}
    goal: {position: [8.984940222, -46.79194047, 5.8125], attitude: {quaternion: [-0.482632094, -0.516784541, 0.571425293, 0.416501062]}}
  - name: sc227
    instruments: {ranging: [1, 0, 0]}
    start: {position: [25.005487918, 40.609840775, 5.4375], attitude: {quaternion: [-0.309269756, 0.635886954, -0.59675926, 0.379313044]}}
    goal: {position: [-25.005487918, -40.609840775, -5.4375], attitude: {quaternion: [0.635886954, 0.309269756, 0.379313044, 0.59675926]}}
  - name: sc228
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-25.005487918, -40.609840775, -5.4375], attitude: {quaternion: [0.635886954, 0.309269756, 0.379313044, 0.59675926]}}
    goal: {position: [25.005487918, 40.609840775, 5.4375], attitude: {quaternion: [0.309269756, -0.635886954, 0.59675926, -0.379313044]}}
  - name: sc229
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-45.90950962, -13.064762537, 5.0625], attitude: {quaternion: [-0.704506188, -0.060589031, 0.13455449, 0.694186639]}}
    goal: {position: [45.90950962, 13.064762537, -5.0625], attitude: {quaternion: [-0.060589031, 0.704506188, 0.694186639, -0.13455449]}}
  - name: sc230
    instruments: {ranging: [1, 0, 0]}
    start: {position: [45.90950962, 13.064762537, -5.0625], attitude: {quaternion: [0.060589031, -0.704506188, -0.694186639, 0.13455449]}}
    goal: {position: [-45.90950962, -13.064762537, 5.0625], attitude: {quaternion: [-0.704506188, -0.060589031, 0.13455449, 0.694186639]}}
  - name: sc231
    instruments: {ranging: [1, 0, 0]}
    start: {position: [42.711593734, -21.395025227, 4.6875], attitude: {quaternion: [-0.196158403, -0.679354017, 0.695262939, 0.12887764]}}
    goal: {position: [-42.711593734, 21.395025227, -4.6875], attitude: {quaternion: [-0.679354017, 0.196158403, 0.12887764, -0.695262939]}}
  - name: sc232
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-42.711593734, 21.395025227, -4.6875], attitude: {quaternion: [0.679354017, -0.196158403, -0.12887764, 0.695262939]}}
    goal: {position: [42.711593734, -21.395025227, 4.6875], attitude: {quaternion: [-0.196158403, -0.679354017, 0.695262939, 0.12887764]}}
  - name: sc233
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-17.054665577, 44.6602813, 4.3125], attitude: {quaternion: [-0.563775987, 0.426798122, -0.374420347, 0.599841149]}}
    goal: {position: [17.054665577, -44.6602813, -4.3125], attitude: {quaternion: [0.426798122, 0.563775987, 0.599841149, 0.374420347]}}
  - name: sc234
    instruments: {ranging: [1, 0, 0]}
    start: {position: [17.054665577, -44.6602813, -4.3125], attitude: {quaternion: [0.426798122, 0.563775987, 0.599841149, 0.374420347]}}
    goal: {position: [-17.054665577, 44.6602813, 4.3125], attitude: {quaternion: [0.563775987, -0.426798122, 0.374420347, -0.599841149]}}
  - name: sc235
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-17.603910061, -44.481439324, 3.9375], attitude: {quaternion: [-0.600629519, -0.373154366, 0.421167136, 0.567994933]}}
    goal: {position: [17.603910061, 44.481439324, -3.9375], attitude: {quaternion: [-0.373154366, 0.600629519, 0.567994933, -0.421167136]}}
  - name: sc236
    instruments: {ranging: [1, 0, 0]}
    start: {position: [17.603910061, 44.481439324, -3.9375], attitude: {quaternion: [0.373154366, -0.600629519, -0.567994933, 0.421167136]}}
    goal: {position: [-17.603910061, -44.481439324, 3.9375], attitude: {quaternion: [-0.600629519, -0.373154366, 0.421167136, 0.567994933]}}
  - name: sc237
    instruments: {ranging: [1, 0, 0]}
    start: {position: [43.053787561, 20.920802336, 3.5625], attitude: {quaternion: [-0.13286119, 0.69451271, -0.682736442, 0.184040622]}}
    goal: {position: [-43.053787561, -20.920802336, -3.5625], attitude: {quaternion: [0.69451271, 0.13286119, 0.184040622, 0.682736442]}}
  - name: sc238
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-43.053787561, -20.920802336, -3.5625], attitude: {quaternion: [0.69451271, 0.13286119, 0.184040622, 0.682736442]}}
    goal: {position: [43.053787561, 20.920802336, 3.5625], attitude: {quaternion: [0.13286119, -0.69451271, 0.682736442, -0.184040622]}}
  - name: sc239
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-45.903656268, 13.663608052, 3.1875], attitude: {quaternion: [-0.695949217, 0.125118693, -0.078627137, 0.70272169]}}
    goal: {position: [45.903656268, -13.663608052, -3.1875], attitude: {quaternion: [0.125118693, 0.695949217, 0.70272169, 0.078627137]}}
  - name: sc240
    instruments: {ranging: [1, 0, 0]}
    start: {position: [45.903656268, -13.663608052, -3.1875], attitude: {quaternion: [0.125118693, 0.695949217, 0.70272169, 0.078627137]}}
    goal: {position: [-45.903656268, 13.663608052, 3.1875], attitude: {quaternion: [0.695949217, -0.125118693, 0.078627137, -0.70272169]}}
  - name: sc241
    instruments: {ranging: [1, 0, 0]}
    start: {position: [24.630363833, -41.102737393, 2.8125], attitude: {quaternion: [-0.366445089, -0.604746225, 0.625178609, 0.330381154]}}
    goal: {position: [-24.630363833, 41.102737393, -2.8125], attitude: {quaternion: [-0.604746225, 0.366445089, 0.330381154, -0.625178609]}}
  - name: sc242
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-24.630363833, 41.102737393, -2.8125], attitude: {quaternion: [0.604746225, -0.366445089, -0.330381154, 0.625178609]}}
    goal: {position: [24.630363833, -41.102737393, 2.8125], attitude: {quaternion: [-0.366445089, -0.604746225, 0.625178609, 0.330381154]}}
  - name: sc243
    instruments: {ranging: [1, 0, 0]}
    start: {position: [9.606952457, 46.965573117, 2.4375], attitude: {quaternion: [-0.433042747, 0.55899372, -0.536282055, 0.460870435]}}
    goal: {position: [-9.606952457, -46.965573117, -2.4375], attitude: {quaternion: [0.55899372, 0.433042747, 0.460870435, 0.536282055]}}
  - name: sc244
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-9.606952457, -46.965573117, -2.4375], attitude: {quaternion: [0.55899372, 0.433042747, 0.460870435, 0.536282055]}}
    goal: {position: [9.606952457, 46.965573117, 2.4375], attitude: {quaternion: [0.433042747, -0.55899372, 0.536282055, -0.460870435]}}
  - name: sc245
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-38.822902844, -28.151879307, 2.0625], attitude: {quaternion: [-0.677132712, -0.203694111, 0.232601529, 0.667754842]}}
    goal: {position: [38.822902844, 28.151879307, -2.0625], attitude: {quaternion: [-0.203694111, 0.677132712, 0.667754842, -0.232601529]}}
  - name: sc246
    instruments: {ranging: [1, 0, 0]}
    start: {position: [38.822902844, 28.151879307, -2.0625], attitude: {quaternion: [0.203694111, -0.677132712, -0.667754842, 0.232601529]}}
    goal: {position: [-38.822902844, -28.151879307, 2.0625], attitude: {quaternion: [-0.677132712, -0.203694111, 0.232601529, 0.667754842]}}
  - name: sc247
    instruments: {ranging: [1, 0, 0]}
    start: {position: [47.657685746, -5.46784538, 1.6875], attitude: {quaternion: [-0.052770242, -0.705134953, 0.706554262, 0.02794772]}}
    goal: {position: [-47.657685746, 5.46784538, -1.6875], attitude: {quaternion: [-0.705134953, 0.052770242, 0.02794772, -0.706554262]}}
  - name: sc248
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-47.657685746, 5.46784538, -1.6875], attitude: {quaternion: [0.705134953, -0.052770242, -0.02794772, 0.706554262]}}
    goal: {position: [47.657685746, -5.46784538, 1.6875], attitude: {quaternion: [-0.052770242, -0.705134953, 0.706554262, 0.02794772]}}
  - name: sc249
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-31.455504037, 36.232976824, 1.3125], attitude: {quaternion: [-0.639271998, 0.302210709, -0.284617615, 0.647296542]}}
    goal: {position: [31.455504037, -36.232976824, -1.3125], attitude: {quaternion: [0.302210709, 0.639271998, 0.647296542, 0.284617615]}}
  - name: sc250
    instruments: {ranging: [1, 0, 0]}
    start: {position: [31.455504037, -36.232976824, -1.3125], attitude: {quaternion: [0.302210709, 0.639271998, 0.647296542, 0.284617615]}}
    goal: {position: [-31.455504037, 36.232976824, 1.3125], attitude: {quaternion: [0.639271998, -0.302210709, 0.284617615, -0.647296542]}}
  - name: sc251
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-1.280949115, -47.973745561, 0.9375], attitude: {quaternion: [-0.511422216, -0.488310677, 0.498206245, 0.501787343]}}
    goal: {position: [1.280949115, 47.973745561, -0.9375], attitude: {quaternion: [-0.488310677, 0.511422216, 0.501787343, -0.498206245]}}
  - name: sc252
    instruments: {ranging: [1, 0, 0]}
    start: {position: [1.280949115, 47.973745561, -0.9375], attitude: {quaternion: [0.488310677, -0.511422216, -0.501787343, 0.498206245]}}
    goal: {position: [-1.280949115, -47.973745561, 0.9375], attitude: {quaternion: [-0.511422216, -0.488310677, 0.498206245, 0.501787343]}}
  - name: sc253
    instruments: {ranging: [1, 0, 0]}
    start: {position: [33.354403908, 34.513292131, 0.5625], attitude: {quaternion: [-0.272346246, 0.652554613, -0.649318246, 0.279974669]}}
    goal: {position: [-33.354403908, -34.513292131, -0.5625], attitude: {quaternion: [0.652554613, 0.272346246, 0.279974669, 0.649318246]}}
  - name: sc254
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-33.354403908, -34.513292131, -0.5625], attitude: {quaternion: [0.652554613, 0.272346246, 0.279974669, 0.649318246]}}
    goal: {position: [33.354403908, 34.513292131, 0.5625], attitude: {quaternion: [0.272346246, -0.652554613, 0.649318246, -0.279974669]}}
  - name: sc255
    instruments: {ranging: [1, 0, 0]}
    start: {position: [-47.910817624, -2.918629534, 0.1875], attitude: {quaternion: [-0.706820266, -0.02012738, 0.022888243, 0.706736251]}}
    goal: {position: [47.910817624, 2.918629534, -0.1875], attitude: {quaternion: [-0.02012738, 0.706820266, 0.706736251, -0.022888243]}}
  - name: sc256
    instruments: {ranging: [1, 0, 0]}
    start: {position: [47.910817624, 2.918629534, -0.1875], attitude: {quaternion: [0.02012738, -0.706820266, -0.706736251, 0.022888243]}}
    goal: {position: [-47.910817624, -2.918629534, 0.1875], attitude: {quaternion: [-0.706820266, -0.02012738, 0.022888243, 0.706736251]}}
constraints:
  - {name: sc1_at_sc2, type: relative_stay_inside, spacecraft: sc1, instrument: ranging, target_spacecraft: sc2, angle_deg: 40}
  - {name: sc2_at_sc1, type: relative_stay_inside, spacecraft: sc2, instrument: ranging, target_spacecraft: sc1, angle_deg: 40}
  - {name: sc3_at_sc4, type: relative_stay_inside, spacecraft: sc3, instrument: ranging, target_spacecraft: sc4, angle_deg: 40}
  - {name: sc4_at_sc3, type: relative_stay_inside, spacecraft: sc4, instrument: ranging, target_spacecraft: sc3, angle_deg: 40}
  - {name: sc5_at_sc6, type: relative_stay_inside, spacecraft: sc5, instrument: ranging, target_spacecraft: sc6, angle_deg: 40}
  - {name: sc6_at_sc5, type: relative_stay_inside, spacecraft: sc6, instrument: ranging, target_spacecraft: sc5, angle_deg: 40}
  - {name: sc7_at_sc8, type: relative_stay_inside, spacecraft: sc7, instrument: ranging, target_spacecraft: sc8, angle_deg: 40}
  - {name: sc8_at_sc7, type: relative_stay_inside, spacecraft: sc8, instrument: ranging, target_spacecraft: sc7, angle_deg: 40}
  - {name: sc9_at_sc10, type: relative_stay_inside, spacecraft: sc9, instrument: ranging, target_spacecraft: sc10, angle_deg: 40}
  - {name: sc10_at_sc9, type: relative_stay_inside, spacecraft: sc10, instrument: ranging, target_spacecraft: sc9, angle_deg: 40}
  - {name: sc11_at_sc12, type: relative_stay_inside, spacecraft: sc11, instrument: ranging, target_spacecraft: sc12, angle_deg: 40}
  - {name: sc12_at_sc11, type: relative_stay_inside, spacecraft: sc12, instrument: ranging, target_spacecraft: sc11, angle_deg: 40}
  - {name: sc13_at_sc14, type: relative_stay_inside, spacecraft: sc13, instrument: ranging, target_spacecraft: sc14, angle_deg: 40}
  - {name: sc14_at_sc13, type: relative_stay_inside, spacecraft: sc14, instrument: ranging, target_spacecraft: sc13, angle_deg: 40}
  - {name: sc15_at_sc16, type: relative_stay_inside, spacecraft: sc15, instrument: ranging, target_spacecraft: sc16, angle_deg: 40}
  - {name: sc16_at_sc15, type: relative_stay_inside, spacecraft: sc16, instrument: ranging, target_spacecraft: sc15, angle_deg: 40}
  - {name: sc17_at_sc18, type: relative_stay_inside, spacecraft: sc17, instrument: ranging, target_spacecraft: sc18, angle_deg: 40}
  - {name: sc18_at_sc17, type: relative_stay_inside, spacecraft: sc18, instrument: ranging, target_spacecraft: sc17, angle_deg: 40}
  - {name: sc19_at_sc20, type: relative_stay_inside, spacecraft: sc19, instrument: ranging, target_spacecraft: sc20, angle_deg: 40}
  - {name: sc20_at_sc19, type: relative_stay_inside, spacecraft: sc20, instrument: ranging, target_spacecraft: sc19, angle_deg: 40}
  - {name: sc21_at_sc22, type: relative_stay_inside, spacecraft: sc21, instrument: ranging, target_spacecraft: sc22, angle_deg: 40}
  - {name: sc22_at_sc21, type: relative_stay_inside, spacecraft: sc22, instrument: ranging, target_spacecraft: sc21, angle_deg: 40}
  - {name: sc23_at_sc24, type: relative_stay_inside, spacecraft: sc23, instrument: ranging, target_spacecraft: sc24, angle_deg: 40}
  - {name: sc24_at_sc23, type: relative_stay_inside, spacecraft: sc24, instrument: ranging, target_spacecraft: sc23, angle_deg: 40}
  - {name: sc25_at_sc26, type: relative_stay_inside, spacecraft: sc25, instrument: ranging, target_spacecraft: sc26, angle_deg: 40}
  - {name: sc26_at_sc25, type: relative_stay_inside, spacecraft: sc26, instrument: ranging, target_spacecraft: sc25, angle_deg: 40}
  - {name: sc27_at_sc28, type: relative_stay_inside, spacecraft: sc27, instrument: ranging, target_spacecraft: sc28, angle_deg: 40}
  - {name: sc28_at_sc27, type: relative_stay_inside, spacecraft: sc28, instrument: ranging, target_spacecraft: sc27, angle_deg: 40}
  - {name: sc29_at_sc30, type: relative_stay_inside, spacecraft: sc29, instrument: ranging, target_spacecraft: sc30, angle_deg: 40}
  - {name: sc30_at_sc29, type: relative_stay_inside, spacecraft: sc30, instrument: ranging, target_spacecraft: sc29, angle_deg: 40}
  - {name: sc31_at_sc32, type: relative_stay_inside, spacecraft: sc31, instrument: ranging, target_spacecraft: sc32, angle_deg: 40}
  - {name: sc32_at_sc31, type: relative_stay_inside, spacecraft: sc32, instrument: ranging, target_spacecraft: sc31, angle_deg: 40}
  - {name: sc33_at_sc34, type: relative_stay_inside, spacecraft: sc33, instrument: ranging, target_spacecraft: sc34, angle_deg: 40}
  - {name: sc34_at_sc33, type: relative_stay_inside, spacecraft: sc34, instrument: ranging, target_spacecraft: sc33, angle_deg: 40}
  - {name: sc35_at_sc36, type: relative_stay_inside, spacecraft: sc35, instrument: ranging, target_spacecraft: sc36, angle_deg: 40}
  - {name: sc36_at_sc35, type: relative_stay_inside, spacecraft: sc36, instrument: ranging, target_spacecraft: sc35, angle_deg: 40}
  - {name: sc37_at_sc38, type: relative_stay_inside, spacecraft: sc37, instrument: ranging, target_spacecraft: sc38, angle_deg: 40}
  - {name: sc38_at_sc37, type: relative_stay_inside, spacecraft: sc38, instrument: ranging, target_spacecraft: sc37, angle_deg: 40}
  - {name: sc39_at_sc40, type: relative_stay_inside, spacecraft: sc39, instrument: ranging, target_spacecraft: sc40, angle_deg: 40}
  - {name: sc40_at_sc39, type: relative_stay_inside, spacecraft: sc40, instrument: ranging, target_spacecraft: sc39, angle_deg: 40}
  - {name: sc41_at_sc42, type: relative_stay_inside, spacecraft: sc41, instrument: ranging, target_spacecraft: sc42, angle_deg: 40}
  - {name: sc42_at_sc41, type: relative_stay_inside, spacecraft: sc42, instrument: ranging, target_spacecraft: sc41, angle_deg: 40}
  - {name: sc43_at_sc44, type: relative_stay_inside, spacecraft: sc43, instrument: ranging, target_spacecraft: sc44, angle_deg: 40}
  - {name: sc44_at_sc43, type: relative_stay_inside, spacecraft: sc44, instrument: ranging, target_spacecraft: sc43, angle_deg: 40}
  - {name: sc45_at_sc46, type: relative_stay_inside, spacecraft: sc45, instrument: ranging, target_spacecraft: sc46, angle_deg: 40}
  - {name: sc46_at_sc45, type: relative_stay_inside, spacecraft: sc46, instrument: ranging, target_spacecraft: sc45, angle_deg: 40}
  - {name: sc47_at_sc48, type: relative_stay_inside, spacecraft: sc47, instrument: ranging, target_spacecraft: sc48, angle_deg: 40}
  - {name: sc48_at_sc47, type: relative_stay_inside, spacecraft: sc48, instrument: ranging, target_spacecraft: sc47, angle_deg: 40}
  - {name: sc49_at_sc50, type: relative_stay_inside, spacecraft: sc49, instrument: ranging, target_spacecraft: sc50, angle_deg: 40}
  - {name: sc50_at_sc49, type: relative_stay_inside, spacecraft: sc50, instrument: ranging, target_spacecraft: sc49, angle_deg: 40}
  - {name: sc51_at_sc52, type: relative_stay_inside, spacecraft: sc51, instrument: ranging, target_spacecraft: sc52, angle_deg: 40}
  - {name: sc52_at_sc51, type: relative_stay_inside, spacecraft: sc52, instrument: ranging, target_spacecraft: sc51, angle_deg: 40}
  - {name: sc53_at_sc54, type: relative_stay_inside, spacecraft: sc53, instrument: ranging, target_spacecraft: sc54, angle_deg: 40}
  - {name: sc54_at_sc53, type: relative_stay_inside, spacecraft: sc54, instrument: ranging, target_spacecraft: sc53, angle_deg: 40}
  - {name: sc55_at_sc56, type: relative_stay_inside, spacecraft: sc55, instrument: ranging, target_spacecraft: sc56, angle_deg: 40}
  - {name: sc56_at_sc55, type: relative_stay_inside, spacecraft: sc56, instrument: ranging, target_spacecraft: sc55, angle_deg: 40}
  - {name: sc57_at_sc58, type: relative_stay_inside, spacecraft: sc57, instrument: ranging, target_spacecraft: sc58, angle_deg: 40}
  - {name: sc58_at_sc57, type: relative_stay_inside, spacecraft: sc58, instrument: ranging, target_spacecraft: sc57, angle_deg: 40}
  - {name: sc59_at_sc60, type: relative_stay_inside, spacecraft: sc59, instrument: ranging, target_spacecraft: sc60, angle_deg: 40}
  - {name: sc60_at_sc59, type: relative_stay_inside, spacecraft: sc60, instrument: ranging, target_spacecraft: sc59, angle_deg: 40}
  - {name: sc61_at_sc62, type: relative_stay_inside, spacecraft: sc61, instrument: ranging, target_spacecraft: sc62, angle_deg: 40}
  - {name: sc62_at_sc61, type: relative_stay_inside, spacecraft: sc62, instrument: ranging, target_spacecraft: sc61, angle_deg: 40}
  - {name: sc63_at_sc64, type: relative_stay_inside, spacecraft: sc63, instrument: ranging, target_spacecraft: sc64, angle_deg: 40}
  - {name: sc64_at_sc63, type: relative_stay_inside, spacecraft: sc64, instrument: ranging, target_spacecraft: sc63, angle_deg: 40}
  - {name: sc65_at_sc66, type: relative_stay_inside, spacecraft: sc65, instrument: ranging, target_spacecraft: sc66, angle_deg: 40}
  - {name: sc66_at_sc65, type: relative_stay_inside, spacecraft: sc66, instrument: ranging, target_spacecraft: sc65, angle_deg: 40}
  - {name: sc67_at_sc68, type: relative_stay_inside, spacecraft: sc67, instrument: ranging, target_spacecraft: sc68, angle_deg: 40}
  - {name: sc68_at_sc67, type: relative_stay_inside, spacecraft: sc68, instrument: ranging, target_spacecraft: sc67, angle_deg: 40}
  - {name: sc69_at_sc70, type: relative_stay_inside, spacecraft: sc69, instrument: ranging, target_spacecraft: sc70, angle_deg: 40}
  - {name: sc70_at_sc69, type: relative_stay_inside, spacecraft: sc70, instrument: ranging, target_spacecraft: sc69, angle_deg: 40}
  - {name: sc71_at_sc72, type: relative_stay_inside, spacecraft: sc71, instrument: ranging, target_spacecraft: sc72, angle_deg: 40}
  - {name: sc72_at_sc71, type: relative_stay_inside, spacecraft: sc72, instrument: ranging, target_spacecraft: sc71, angle_deg: 40}
  - {name: sc73_at_sc74, type: relative_stay_inside, spacecraft: sc73, instrument: ranging, target_spacecraft: sc74, angle_deg: 40}
  - {name: sc74_at_sc73, type: relative_stay_inside, spacecraft: sc74, instrument: ranging, target_spacecraft: sc73, angle_deg: 40}
  - {name: sc75_at_sc76, type: relative_stay_inside, spacecraft: sc75, instrument: ranging, target_spacecraft: sc76, angle_deg: 40}
  - {name: sc76_at_sc75, type: relative_stay_inside, spacecraft: sc76, instrument: ranging, target_spacecraft: sc75, angle_deg: 40}
  - {name: sc77_at_sc78, type: relative_stay_inside, spacecraft: sc77, instrument: ranging, target_spacecraft: sc78, angle_deg: 40}
  - {name: sc78_at_sc77, type: relative_stay_inside, spacecraft: sc78, instrument: ranging, target_spacecraft: sc77, angle_deg: 40}
  - {name: sc79_at_sc80, type: relative_stay_inside, spacecraft: sc79, instrument: ranging, target_spacecraft: sc80, angle_deg: 40}
  - {name: sc80_at_sc79, type: relative_stay_inside, spacecraft: sc80, instrument: ranging, target_spacecraft: sc79, angle_deg: 40}
  - {name: sc81_at_sc82, type: relative_stay_inside, spacecraft: sc81, instrument: ranging, target_spacecraft: sc82, angle_deg: 40}
  - {name: sc82_at_sc81, type: relative_stay_inside, spacecraft: sc82, instrument: ranging, target_spacecraft: sc81, angle_deg: 40}
  - {name: sc83_at_sc84, type: relative_stay_inside, spacecraft: sc83, instrument: ranging, target_spacecraft: sc84, angle_deg: 40}
  - {name: sc84_at_sc83, type: relative_stay_inside, spacecraft: sc84, instrument: ranging, target_spacecraft: sc83, angle_deg: 40}
  - {name: sc85_at_sc86, type: relative_stay_inside, spacecraft: sc85, instrument: ranging, target_spacecraft: sc86, angle_deg: 40}
  - {name: sc86_at_sc85, type: relative_stay_inside, spacecraft: sc86, instrument: ranging, target_spacecraft: sc85, angle_deg: 40}
  - {name: sc87_at_sc88, type: relative_stay_inside, spacecraft: sc87, instrument: ranging, target_spacecraft: sc88, angle_deg: 40}
  - {name: sc88_at_sc87, type: relative_stay_inside, spacecraft: sc88, instrument: ranging, target_spacecraft: sc87, angle_deg: 40}
  - {name: sc89_at_sc90, type: relative_stay_inside, spacecraft: sc89, instrument: ranging, target_spacecraft: sc90, angle_deg: 40}
  - {name: sc90_at_sc89, type: relative_stay_inside, spacecraft: sc90, instrument: ranging, target_spacecraft: sc89, angle_deg: 40}
  - {name: sc91_at_sc92, type: relative_stay_inside, spacecraft: sc91, instrument: ranging, target_spacecraft: sc92, angle_deg: 40}
  - {name: sc92_at_sc91, type: relative_stay_inside, spacecraft: sc92, instrument: ranging, target_spacecraft: sc91, angle_deg: 40}
  - {name: sc93_at_sc94, type: relative_stay_inside, spacecraft: sc93, instrument: ranging, target_spacecraft: sc94, angle_deg: 40}
  - {name: sc94_at_sc93, type: relative_stay_inside, spacecraft: sc94, instrument: ranging, target_spacecraft: sc93, angle_deg: 40}
  - {name: sc95_at_sc96, type: relative_stay_inside, spacecraft: sc95, instrument: ranging, target_spacecraft: sc96, angle_deg: 40}
  - {name: sc96_at_sc95, type: relative_stay_inside, spacecraft: sc96, instrument: ranging, target_spacecraft: sc95, angle_deg: 40}
  - {name: sc97_at_sc98, type: relative_stay_inside, spacecraft: sc97, instrument: ranging, target_spacecraft: sc98, angle_deg: 40}
  - {name: sc98_at_sc97, type: relative_stay_inside, spacecraft: sc98, instrument: ranging, target_spacecraft: sc97, angle_deg: 40}
  - {name: sc99_at_sc100, type: relative_stay_inside, spacecraft: sc99, instrument: ranging, target_spacecraft: sc100, angle_deg: 40}
  - {name: sc100_at_sc99, type: relative_stay_inside, spacecraft: sc100, instrument: ranging, target_spacecraft: sc99, angle_deg: 40}
  - {name: sc101_at_sc102, type: relative_stay_inside, spacecraft: sc101, instrument: ranging, target_spacecraft: sc102, angle_deg: 40}
  - {name: sc102_at_sc101, type: relative_stay_inside, spacecraft: sc102, instrument: ranging, target_spacecraft: sc101, angle_deg: 40}
  - {name: sc103_at_sc104, type: relative_stay_inside, spacecraft: sc103, instrument: ranging, target_spacecraft: sc104, angle_deg: 40}
  - {name: sc104_at_sc103, type: relative_stay_inside, spacecraft: sc104, instrument: ranging, target_spacecraft: sc103, angle_deg: 40}
  - {name: sc105_at_sc106, type: relative_stay_inside, spacecraft: sc105, instrument: ranging, target_spacecraft: sc106, angle_deg: 40}
  - {name: sc106_at_sc105, type: relative_stay_inside, spacecraft: sc106, instrument: ranging, target_spacecraft: sc105, angle_deg: 40}
  - {name: sc107_at_sc108, type: relative_stay_inside, spacecraft: sc107, instrument: ranging, target_spacecraft: sc108, angle_deg: 40}
  - {name: sc108_at_sc107, type: relative_stay_inside, spacecraft: sc108, instrument: ranging, target_spacecraft: sc107, angle_deg: 40}
  - {name: sc109_at_sc110, type: relative_stay_inside, spacecraft: sc109, instrument: ranging, target_spacecraft: sc110, angle_deg: 40}
  - {name: sc110_at_sc109, type: relative_stay_inside, spacecraft: sc110, instrument: ranging, target_spacecraft: sc109, angle_deg: 40}
  - {name: sc111_at_sc112, type: relative_stay_inside, spacecraft: sc111, instrument: ranging, target_spacecraft: sc112, angle_deg: 40}
  - {name: sc112_at_sc111, type: relative_stay_inside, spacecraft: sc112, instrument: ranging, target_spacecraft: sc111, angle_deg: 40}
  - {name: sc113_at_sc114, type: relative_stay_inside, spacecraft: sc113, instrument: ranging, target_spacecraft: sc114, angle_deg: 40}
  - {name: sc114_at_sc113, type: relative_stay_inside, spacecraft: sc114, instrument: ranging, target_spacecraft: sc113, angle_deg: 40}
  - {name: sc115_at_sc116, type: relative_stay_inside, spacecraft: sc115, instrument: ranging, target_spacecraft: sc116, angle_deg: 40}
  - {name: sc116_at_sc115, type: relative_stay_inside, spacecraft: sc116, instrument: ranging, target_spacecraft: sc115, angle_deg: 40}
  - {name: sc117_at_sc118, type: relative_stay_inside, spacecraft: sc117, instrument: ranging, target_spacecraft: sc118, angle_deg: 40}
  - {name: sc118_at_sc117, type: relative_stay_inside, spacecraft: sc118, instrument: ranging, target_spacecraft: sc117, angle_deg: 40}
  - {name: sc119_at_sc120, type: relative_stay_inside, spacecraft: sc119, instrument: ranging, target_spacecraft: sc120, angle_deg: 40}
  - {name: sc120_at_sc119, type: relative_stay_inside, spacecraft: sc120, instrument: ranging, target_spacecraft: sc119, angle_deg: 40}
  - {name: sc121_at_sc122, type: relative_stay_inside, spacecraft: sc121, instrument: ranging, target_spacecraft: sc122, angle_deg: 40}
  - {name: sc122_at_sc121, type: relative_stay_inside, spacecraft: sc122, instrument: ranging, target_spacecraft: sc121, angle_deg: 40}
  - {name: sc123_at_sc124, type: relative_stay_inside, spacecraft: sc123, instrument: ranging, target_spacecraft: sc124, angle_deg: 40}
  - {name: sc124_at_sc123, type: relative_stay_inside, spacecraft: sc124, instrument: ranging, target_spacecraft: sc123, angle_deg: 40}
  - {name: sc125_at_sc126, type: relative_stay_inside, spacecraft: sc125, instrument: ranging, target_spacecraft: sc126, angle_deg: 40}
  - {name: sc126_at_sc125, type: relative_stay_inside, spacecraft: sc126, instrument: ranging, target_spacecraft: sc125, angle_deg: 40}
  - {name: sc127_at_sc128, type: relative_stay_inside, spacecraft: sc127, instrument: ranging, target_spacecraft: sc128, angle_deg: 40}
  - {name: sc128_at_sc127, type: relative_stay_inside, spacecraft: sc128, instrument: ranging, target_spacecraft: sc127, angle_deg: 40}
  - {name: sc129_at_sc130, type: relative_stay_inside, spacecraft: sc129, instrument: ranging, target_spacecraft: sc130, angle_deg: 40}
  - {name: sc130_at_sc129, type: relative_stay_inside, spacecraft: sc130, instrument: ranging, target_spacecraft: sc129, angle_deg: 40}
  - {name: sc131_at_sc132, type: relative_stay_inside, spacecraft: sc131, instrument: ranging, target_spacecraft: sc132, angle_deg: 40}
  - {name: sc132_at_sc131, type: relative_stay_inside, spacecraft: sc132, instrument: ranging, target_spacecraft: sc131, angle_deg: 40}
  - {name: sc133_at_sc134, type: relative_stay_inside, spacecraft: sc133, instrument: ranging, target_spacecraft: sc134, angle_deg: 40}
  - {name: sc134_at_sc133, type: relative_stay_inside, spacecraft: sc134, instrument: ranging, target_spacecraft: sc133, angle_deg: 40}
  - {name: sc135_at_sc136, type: relative_stay_inside, spacecraft: sc135, instrument: ranging, target_spacecraft: sc136, angle_deg: 40}
  - {name: sc136_at_sc135, type: relative_stay_inside, spacecraft: sc136, instrument: ranging, target_spacecraft: sc135, angle_deg: 40}
  - {name: sc137_at_sc138, type: relative_stay_inside, spacecraft: sc137, instrument: ranging, target_spacecraft: sc138, angle_deg: 40}
  - {name: sc138_at_sc137, type: relative_stay_inside, spacecraft: sc138, instrument: ranging, target_spacecraft: sc137, angle_deg: 40}
  - {name: sc139_at_sc140, type: relative_stay_inside, spacecraft: sc139, instrument: ranging, target_spacecraft: sc140, angle_deg: 40}
  - {name: sc140_at_sc139, type: relative_stay_inside, spacecraft: sc140, instrument: ranging, target_spacecraft: sc139, angle_deg: 40}
  - {name: sc141_at_sc142, type: relative_stay_inside, spacecraft: sc141, instrument: ranging, target_spacecraft: sc142, angle_deg: 40}
  - {name: sc142_at_sc141, type: relative_stay_inside, spacecraft: sc142, instrument: ranging, target_spacecraft: sc141, angle_deg: 40}
  - {name: sc143_at_sc144, type: relative_stay_inside, spacecraft: sc143, instrument: ranging, target_spacecraft: sc144, angle_deg: 40}
  - {name: sc144_at_sc143, type: relative_stay_inside, spacecraft: sc144, instrument: ranging, target_spacecraft: sc143, angle_deg: 40}
  - {name: sc145_at_sc146, type: relative_stay_inside, spacecraft: sc145, instrument: ranging, target_spacecraft: sc146, angle_deg: 40}
  - {name: sc146_at_sc145, type: relative_stay_inside, spacecraft: sc146, instrument: ranging, target_spacecraft: sc145, angle_deg: 40}
  - {name: sc147_at_sc148, type: relative_stay_inside, spacecraft: sc147, instrument: ranging, target_spacecraft: sc148, angle_deg: 40}
  - {name: sc148_at_sc147, type: relative_stay_inside, spacecraft: sc148, instrument: ranging, target_spacecraft: sc147, angle_deg: 40}
  - {name: sc149_at_sc150, type: relative_stay_inside, spacecraft: sc149, instrument: ranging, target_spacecraft: sc150, angle_deg: 40}
  - {name: sc150_at_sc149, type: relative_stay_inside, spacecraft: sc150, instrument: ranging, target_spacecraft: sc149, angle_deg: 40}
  - {name: sc151_at_sc152, type: relative_stay_inside, spacecraft: sc151, instrument: ranging, target_spacecraft: sc152, angle_deg: 40}
  - {name: sc152_at_sc151, type: relative_stay_inside, spacecraft: sc152, instrument: ranging, target_spacecraft: sc151, angle_deg: 40}
  - {name: sc153_at_sc154, type: relative_stay_inside, spacecraft: sc153, instrument: ranging, target_spacecraft: sc154, angle_deg: 40}
  - {name: sc154_at_sc153, type: relative_stay_inside, spacecraft: sc154, instrument: ranging, target_spacecraft: sc153, angle_deg: 40}
  - {name: sc155_at_sc156, type: relative_stay_inside, spacecraft: sc155, instrument: ranging, target_spacecraft: sc156, angle_deg: 40}
  - {name: sc156_at_sc155, type: relative_stay_inside, spacecraft: sc156, instrument: ranging, target_spacecraft: sc155, angle_deg: 40}
  - {name: sc157_at_sc158, type: relative_stay_inside, spacecraft: sc157, instrument: ranging, target_spacecraft: sc158, angle_deg: 40}
  - {name: sc158_at_sc157, type: relative_stay_inside, spacecraft: sc158, instrument: ranging, target_spacecraft: sc157, angle_deg: 40}
  - {name: sc159_at_sc160, type: relative_stay_inside, spacecraft: sc159, instrument: ranging, target_spacecraft: sc160, angle_deg: 40}
  - {name: sc160_at_sc159, type: relative_stay_inside, spacecraft: sc160, instrument: ranging, target_spacecraft: sc159, angle_deg: 40}
  - {name: sc161_at_sc162, type: relative_stay_inside, spacecraft: sc161, instrument: ranging, target_spacecraft: sc162, angle_deg: 40}
  - {name: sc162_at_sc161, type: relative_stay_inside, spacecraft: sc162, instrument: ranging, target_spacecraft: sc161, angle_deg: 40}
  - {name: sc163_at_sc164, type: relative_stay_inside, spacecraft: sc163, instrument: ranging, target_spacecraft: sc164, angle_deg: 40}
  - {name: sc164_at_sc163, type: relative_stay_inside, spacecraft: sc164, instrument: ranging, target_spacecraft: sc163, angle_deg: 40}
  - {name: sc165_at_sc166, type: relative_stay_inside, spacecraft: sc165, instrument: ranging, target_spacecraft: sc166, angle_deg: 40}
  - {name: sc166_at_sc165, type: relative_stay_inside, spacecraft: sc166, instrument: ranging, target_spacecraft: sc165, angle_deg: 40}
  - {name: sc167_at_sc168, type: relative_stay_inside, spacecraft: sc167, instrument: ranging, target_spacecraft: sc168, angle_deg: 40}
  - {name: sc168_at_sc167, type: relative_stay_inside, spacecraft: sc168, instrument: ranging, target_spacecraft: sc167, angle_deg: 40}
  - {name: sc169_at_sc170, type: relative_stay_inside, spacecraft: sc169, instrument: ranging, target_spacecraft: sc170, angle_deg: 40}
  - {name: sc170_at_sc169, type: relative_stay_inside, spacecraft: sc170, instrument: ranging, target_spacecraft: sc169, angle_deg: 40}
  - {name: sc171_at_sc172, type: relative_stay_inside, spacecraft: sc171, instrument: ranging, target_spacecraft: sc172, angle_deg: 40}
  - {name: sc172_at_sc171, type: relative_stay_inside, spacecraft: sc172, instrument: ranging, target_spacecraft: sc171, angle_deg: 40}
  - {name: sc173_at_sc174, type: relative_stay_inside, spacecraft: sc173, instrument: ranging, target_spacecraft: sc174, angle_deg: 40}
  - {name: sc174_at_sc173, type: relative_stay_inside, spacecraft: sc174, instrument: ranging, target_spacecraft: sc173, angle_deg: 40}
  - {name: sc175_at_sc176, type: relative_stay_inside, spacecraft: sc175, instrument: ranging, target_spacecraft: sc176, angle_deg: 40}
  - {name: sc176_at_sc175, type: relative_stay_inside, spacecraft: sc176, instrument: ranging, target_spacecraft: sc175, angle_deg: 40}
  - {name: sc177_at_sc178, type: relative_stay_inside, spacecraft: sc177, instrument: ranging, target_spacecraft: sc178, angle_deg: 40}
  - {name: sc178_at_sc177, type: relative_stay_inside, spacecraft: sc178, instrument: ranging, target_spacecraft: sc177, angle_deg: 40}
  - {name: sc179_at_sc180, type: relative_stay_inside, spacecraft: sc179, instrument: ranging, target_spacecraft: sc180, angle_deg: 40}
  - {name: sc180_at_sc179, type: relative_stay_inside, spacecraft: sc180, instrument: ranging, target_spacecraft: sc179, angle_deg: 40}
  - {name: sc181_at_sc182, type: relative_stay_inside, spacecraft: sc181, instrument: ranging, target_spacecraft: sc182, angle_deg: 40}
  - {name: sc182_at_sc181, type: relative_stay_inside, spacecraft: sc182, instrument: ranging, target_spacecraft: sc181, angle_deg: 40}
  - {name: sc183_at_sc184, type: relative_stay_inside, spacecraft: sc183, instrument: ranging, target_spacecraft: sc184, angle_deg: 40}
  - {name: sc184_at_sc183, type: relative_stay_inside, spacecraft: sc184, instrument: ranging, target_spacecraft: sc183, angle_deg: 40}
  - {name: sc185_at_sc186, type: relative_stay_inside, spacecraft: sc185, instrument: ranging, target_spacecraft: sc186, angle_deg: 40}
  - {name: sc186_at_sc185, type: relative_stay_inside, spacecraft: sc186, instrument: ranging, target_spacecraft: sc185, angle_deg: 40}
  - {name: sc187_at_sc188, type: relative_stay_inside, spacecraft: sc187, instrument: ranging, target_spacecraft: sc188, angle_deg: 40}
  - {name: sc188_at_sc187, type: relative_stay_inside, spacecraft: sc188, instrument: ranging, target_spacecraft: sc187, angle_deg: 40}
  - {name: sc189_at_sc190, type: relative_stay_inside, spacecraft: sc189, instrument: ranging, target_spacecraft: sc190, angle_deg: 40}
  - {name: sc190_at_sc189, type: relative_stay_inside, spacecraft: sc190, instrument: ranging, target_spacecraft: sc189, angle_deg: 40}
  - {name: sc191_at_sc192, type: relative_stay_inside, spacecraft: sc191, instrument: ranging, target_spacecraft: sc192, angle_deg: 40}
  - {name: sc192_at_sc191, type: relative_stay_inside, spacecraft: sc192, instrument: ranging, target_spacecraft: sc191, angle_deg: 40}
  - {name: sc193_at_sc194, type: relative_stay_inside, spacecraft: sc193, instrument: ranging, target_spacecraft: sc194, angle_deg: 40}
  - {name: sc194_at_sc193, type: relative_stay_inside, spacecraft: sc194, instrument: ranging, target_spacecraft: sc193, angle_deg: 40}
  - {name: sc195_at_sc196, type: relative_stay_inside, spacecraft: sc195, instrument: ranging, target_spacecraft: sc196, angle_deg: 40}
  - {name: sc196_at_sc195, type: relative_stay_inside, spacecraft: sc196, instrument: ranging, target_spacecraft: sc195, angle_deg: 40}
  - {name: sc197_at_sc198, type: relative_stay_inside, spacecraft: sc197, instrument: ranging, target_spacecraft: sc198, angle_deg: 40}
  - {name: sc198_at_sc197, type: relative_stay_inside, spacecraft: sc198, instrument: ranging, target_spacecraft: sc197, angle_deg: 40}
  - {name: sc199_at_sc200, type: relative_stay_inside, spacecraft: sc199, instrument: ranging, target_spacecraft: sc200, angle_deg: 40}
  - {name: sc200_at_sc199, type: relative_stay_inside, spacecraft: sc200, instrument: ranging, target_spacecraft: sc199, angle_deg: 40}
  - {name: sc201_at_sc202, type: relative_stay_inside, spacecraft: sc201, instrument: ranging, target_spacecraft: sc202, angle_deg: 40}
  - {name: sc202_at_sc201, type: relative_stay_inside, spacecraft: sc202, instrument: ranging, target_spacecraft: sc201, angle_deg: 40}
  - {name: sc203_at_sc204, type: relative_stay_inside, spacecraft: sc203, instrument: ranging, target_spacecraft: sc204, angle_deg: 40}
  - {name: sc204_at_sc203, type: relative_stay_inside, spacecraft: sc204, instrument: ranging, target_spacecraft: sc203, angle_deg: 40}
  - {name: sc205_at_sc206, type: relative_stay_inside, spacecraft: sc205, instrument: ranging, target_spacecraft: sc206, angle_deg: 40}
  - {name: sc206_at_sc205, type: relative_stay_inside, spacecraft: sc206, instrument: ranging, target_spacecraft: sc205, angle_deg: 40}
  - {name: sc207_at_sc208, type: relative_stay_inside, spacecraft: sc207, instrument: ranging, target_spacecraft: sc208, angle_deg: 40}
  - {name: sc208_at_sc207, type: relative_stay_inside, spacecraft: sc208, instrument: ranging, target_spacecraft: sc207, angle_deg: 40}
  - {name: sc209_at_sc210, type: relative_stay_inside, spacecraft: sc209, instrument: ranging, target_spacecraft: sc210, angle_deg: 40}
  - {name: sc210_at_sc209, type: relative_stay_inside, spacecraft: sc210, instrument: ranging, target_spacecraft: sc209, angle_deg: 40}
  - {name: sc211_at_sc212, type: relative_stay_inside, spacecraft: sc211, instrument: ranging, target_spacecraft: sc212, angle_deg: 40}
  - {name: sc212_at_sc211, type: relative_stay_inside, spacecraft: sc212, instrument: ranging, target_spacecraft: sc211, angle_deg: 40}
  - {name: sc213_at_sc214, type: relative_stay_inside, spacecraft: sc213, instrument: ranging, target_spacecraft: sc214, angle_deg: 40}
  - {name: sc214_at_sc213, type: relative_stay_inside, spacecraft: sc214, instrument: ranging, target_spacecraft: sc213, angle_deg: 40}
  - {name: sc215_at_sc216, type: relative_stay_inside, spacecraft: sc215, instrument: ranging, target_spacecraft: sc216, angle_deg: 40}
  - {name: sc216_at_sc215, type: relative_stay_inside, spacecraft: sc216, instrument: ranging, target_spacecraft: sc215, angle_deg: 40}
  - {name: sc217_at_sc218, type: relative_stay_inside, spacecraft: sc217, instrument: ranging, target_spacecraft: sc218, angle_deg: 40}
  - {name: sc218_at_sc217, type: relative_stay_inside, spacecraft: sc218, instrument: ranging, target_spacecraft: sc217, angle_deg: 40}
  - {name: sc219_at_sc220, type: relative_stay_inside, spacecraft: sc219, instrument: ranging, target_spacecraft: sc220, angle_deg: 40}
  - {name: sc220_at_sc219, type: relative_stay_inside, spacecraft: sc220, instrument: ranging, target_spacecraft: sc219, angle_deg: 40}
  - {name: sc221_at_sc222, type: relative_stay_inside, spacecraft: sc221, instrument: ranging, target_spacecraft: sc222, angle_deg: 40}
  - {name: sc222_at_sc221, type: relative_stay_inside, spacecraft: sc222, instrument: ranging, target_spacecraft: sc221, angle_deg: 40}
  - {name: sc223_at_sc224, type: relative_stay_inside, spacecraft: sc223, instrument: ranging, target_spacecraft: sc224, angle_deg: 40}
  - {name: sc224_at_sc223, type: relative_stay_inside, spacecraft: sc224, instrument: ranging, target_spacecraft: sc223, angle_deg: 40}
  - {name: sc225_at_sc226, type: relative_stay_inside, spacecraft: sc225, instrument: ranging, target_spacecraft: sc226, angle_deg: 40}
  - {name: sc226_at_sc225, type: relative_stay_inside, spacecraft: sc226, instrument: ranging, target_spacecraft: sc225, angle_deg: 40}
  - {name: sc227_at_sc228, type: relative_stay_inside, spacecraft: sc227, instrument: ranging, target_spacecraft: sc228, angle_deg: 40}
  - {name: sc228_at_sc227, type: relative_stay_inside, spacecraft: sc228, instrument: ranging, target_spacecraft: sc227, angle_deg: 40}
  - {name: sc229_at_sc230, type: relative_stay_inside, spacecraft: sc229, instrument: ranging, target_spacecraft: sc230, angle_deg: 40}
  - {name: sc230_at_sc229, type: relative_stay_inside, spacecraft: sc230, instrument: ranging, target_spacecraft: sc229, angle_deg: 40}
  - {name: sc231_at_sc232, type: relative_stay_inside, spacecraft: sc231, instrument: ranging, target_spacecraft: sc232, angle_deg: 40}
  - {name: sc232_at_sc231, type: relative_stay_inside, spacecraft: sc232, instrument: ranging, target_spacecraft: sc231, angle_deg: 40}
  - {name: sc233_at_sc234, type: relative_stay_inside, spacecraft: sc233, instrument: ranging, target_spacecraft: sc234, angle_deg: 40}
  - {name: sc234_at_sc233, type: relative_stay_inside, spacecraft: sc234, instrument: ranging, target_spacecraft: sc233, angle_deg: 40}
  - {name: sc235_at_sc236, type: relative_stay_inside, spacecraft: sc235, instrument: ranging, target_spacecraft: sc236, angle_deg: 40}
  - {name: sc236_at_sc235, type: relative_stay_inside, spacecraft: sc236, instrument: ranging, target_spacecraft: sc235, angle_deg: 40}
  - {name: sc237_at_sc238, type: relative_stay_inside, spacecraft: sc237, instrument: ranging, target_spacecraft: sc238, angle_deg: 40}
  - {name: sc238_at_sc237, type: relative_stay_inside, spacecraft: sc238, instrument: ranging, target_spacecraft: sc237, angle_deg: 40}
  - {name: sc239_at_sc240, type: relative_stay_inside, spacecraft: sc239, instrument: ranging, target_spacecraft: sc240, angle_deg: 40}
  - {name: sc240_at_sc239, type: relative_stay_inside, spacecraft: sc240, instrument: ranging, target_spacecraft: sc239, angle_deg: 40}
  - {name: sc241_at_sc242, type: relative_stay_inside, spacecraft: sc241, instrument: ranging, target_spacecraft: sc242, angle_deg: 40}
  - {name: sc242_at_sc241, type: relative_stay_inside, spacecraft: sc242, instrument: ranging, target_spacecraft: sc241, angle_deg: 40}
  - {name: sc243_at_sc244, type: relative_stay_inside, spacecraft: sc243, instrument: ranging, target_spacecraft: sc244, angle_deg: 40}
  - {name: sc244_at_sc243, type: relative_stay_inside, spacecraft: sc244, instrument: ranging, target_spacecraft: sc243, angle_deg: 40}
  - {name: sc245_at_sc246, type: relative_stay_inside, spacecraft: sc245, instrument: ranging, target_spacecraft: sc246, angle_deg: 40}
  - {name: sc246_at_sc245, type: relative_stay_inside, spacecraft: sc246, instrument: ranging, target_spacecraft: sc245, angle_deg: 40}
  - {name: sc247_at_sc248, type: relative_stay_inside, spacecraft: sc247, instrument: ranging, target_spacecraft: sc248, angle_deg: 40}
  - {name: sc248_at_sc247, type: relative_stay_inside, spacecraft: sc248, instrument: ranging, target_spacecraft: sc247, angle_deg: 40}
  - {name: sc249_at_sc250, type: relative_stay_inside, spacecraft: sc249, instrument: ranging, target_spacecraft: sc250, angle_deg: 40}
  - {name: sc250_at_sc249, type: relative_stay_inside, spacecraft: sc250, instrument: ranging, target_spacecraft: sc249, angle_deg: 40}
  - {name: sc251_at_sc252, type: relative_stay_inside, spacecraft: sc251, instrument: ranging, target_spacecraft: sc252, angle_deg: 40}
  - {name: sc252_at_sc251, type: relative_stay_inside, spacecraft: sc252, instrument: ranging, target_spacecraft: sc251, angle_deg: 40}
  - {name: sc253_at_sc254, type: relative_stay_inside, spacecraft: sc253, instrument: ranging, target_spacecraft: sc254, angle_deg: 40}
  - {name: sc254_at_sc253, type: relative_stay_inside, spacecraft: sc254, instrument: ranging, target_spacecraft: sc253, angle_deg: 40}
  - {name: sc255_at_sc256, type: relative_stay_inside, spacecraft: sc255, instrument: ranging, target_spacecraft: sc256, angle_deg: 40}
  - {name: sc256_at_sc255, type: relative_stay_inside, spacecraft: sc256, instrument: ranging, target_spacecraft: sc255, angle_deg: 40}
planner: {time_limit: 60, ka: 6, seed: 1}
