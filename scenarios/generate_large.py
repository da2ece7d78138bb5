#!/usr/bin/env python3
"""Write the chapter-3 formation scenarios whose numbers follow from geometry.

Seed (Garcia 2005 thesis) sections 3.4.7-3.4.9 describe these problems in words only; this script
computes positions and attitudes so that start and goal satisfy every constraint with the safety
margin, and writes plain YAML in the schema of docs/scenarios.md:

  crossing_8, crossing_16           section 3.4.7, Figs. 3.14-3.15 (cube corners swap through the centre)
  crossing_32, crossing_64          not in the seed: antipodal swaps on a sphere, for scaling runs
  star_rotation_8, star_rotation_16 section 3.4.8 (90 deg rotation of a star-like formation)
  star_rotation_32, _64             not in the seed: the same rotation with more rings, for scaling runs
  diagonal_to_star_8, _16           section 3.4.9 (randomly perturbed diagonal -> star), RANDOM_SEED
  swarm_N (N even, 4..1000)         not in the seed: antipodal sphere swaps for the scaling runs of
                                    docs/results.md (N/2 Fibonacci directions, radius 3 sqrt(N), R 2)

Python 3 standard library only; the output is deterministic (random.Random(RANDOM_SEED), which uses
only random.random()). Usage: python3 scenarios/generate_large.py [output_dir]  (default: the
directory of this script) writes the files above, and swarm_128 and swarm_256 into its swarm/
subfolder (kept out of the test suites, which plan every file of scenarios/);
python3 scenarios/generate_large.py --swarm N [output_dir] writes swarm_N alone into output_dir
(default: the swarm/ subfolder), as benchmarks/run_scaling.py does for the other sizes. The geometry choices are listed in docs/scenarios.md.
"""
import math
import os
import random
import sys

RANDOM_SEED = 20050520          # for the perturbations of section 3.4.9
MARGIN = 0.02                   # safety_margin written to every file (seed 2.2.2)
COLLISION_RADIUS = 3.5          # the radius of seed 2.3.2; not given in chapter 3
CONE_DEG = 40.0                 # "within a 40 deg angle" (3.4.7, 3.4.8)
SUN_CONE_DEG = 40.0             # crossing_32/64 only: the 40 deg sun cone of seed 2.3.1
SUN = (1.0, 0.4, 0.25)          # crossing_32/64 only (not in the seed); normalised below


# ----------------------------------------------------------------------------- vector / quaternion
def norm(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def scale(a, s):
    return [x * s for x in a]


def angle_deg(a, b):
    return math.degrees(math.acos(max(-1.0, min(1.0, dot(norm(a), norm(b))))))


def qmul(p, q):
    """Hamilton product, quaternions stored [x, y, z, w] (scalar last, as the seed's q)."""
    px, py, pz, pw = p
    qx, qy, qz, qw = q
    return [pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
            pw * qw - px * qx - py * qy - pz * qz]


def qaxis(axis, deg):
    a = norm(axis)
    h = math.radians(deg) / 2
    return [a[0] * math.sin(h), a[1] * math.sin(h), a[2] * math.sin(h), math.cos(h)]


def qrot(q, v):
    """Body vector v to inertial, seed Eq. 2.12 (= Eigen Quaterniond(w,x,y,z) * v)."""
    q0, q4 = q[:3], q[3]
    out = scale(v, 1 - 2 * dot(q0, q0))
    out = add(out, scale(q0, 2 * dot(q0, v)))
    return sub(out, scale(cross(v, q0), 2 * q4))


def mat2q(r):
    """Rotation matrix (columns = body axes in inertial coordinates) to [x, y, z, w], w >= 0."""
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1) * 2
        q = [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, s / 4]
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = math.sqrt(1 + r[0][0] - r[1][1] - r[2][2]) * 2
        q = [s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s, (r[2][1] - r[1][2]) / s]
    elif r[1][1] > r[2][2]:
        s = math.sqrt(1 + r[1][1] - r[0][0] - r[2][2]) * 2
        q = [(r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s, (r[0][2] - r[2][0]) / s]
    else:
        s = math.sqrt(1 + r[2][2] - r[0][0] - r[1][1]) * 2
        q = [(r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4, (r[1][0] - r[0][1]) / s]
    return q if q[3] >= 0 else [-c for c in q]


def frames_to_q(body, inertial):
    """Rotation taking the orthonormal body triad onto the inertial triad: R = I * B^T."""
    r = [[sum(inertial[k][i] * body[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mat2q(r)


def triad(a, b):
    u = norm(add(norm(a), norm(b)))
    w = norm(cross(a, b))
    return [u, cross(w, u), w]


def attitude_balanced(b1, b2, t1, t2):
    """Body b1 toward t1 and body b2 toward t2 with equal angular errors (bisectors aligned)."""
    return frames_to_q(triad(b1, b2), triad(t1, t2))


def attitude_pointing(b, t, bref, tref):
    """Body b exactly along t; body bref as close as possible to inertial tref."""
    bu, tu = norm(b), norm(t)
    bw, tw = norm(cross(b, bref)), norm(cross(t, tref))
    return frames_to_q([bu, cross(bw, bu), bw], [tu, cross(tw, tu), tw])


X_AXIS, Y_AXIS, Z_AXIS = [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]


# ----------------------------------------------------------------------------- YAML output
def num(x):
    if abs(x) < 5e-10:
        return "0"
    s = ("%.9f" % x).rstrip("0").rstrip(".")
    return s if s not in ("-0", "") else "0"


def vec(v):
    return "[" + ", ".join(num(c) for c in v) + "]"


def wrap(text, width=94, indent="  "):
    words, lines, cur = text.split(), [], ""
    for w in words:
        if cur and len(cur) + 1 + len(w) > width:
            lines.append(cur)
            cur = w
        else:
            cur = w if not cur else cur + " " + w
    lines.append(cur)
    return "\n".join(indent + line for line in lines)


def write_scenario(outdir, sc):
    """sc: dict with name, comment, description, seed_reference, workspace, vehicles, constraints."""
    out = []
    for para in sc["comment"].strip("\n").split("\n"):   # one paragraph per line, wrapped here
        out.append(wrap(para, 96, "# ") if para else "#")
    out.append("# Written by scenarios/generate_large.py; edit that script, not this file.")
    out.append("name: " + sc["name"])
    out.append("description: >-")
    out.append(wrap(sc["description"]))
    out.append('seed_reference: "%s"' % sc["seed_reference"])
    lo, hi = sc["workspace"]
    out.append("workspace: {lower: %s, upper: %s}" % (vec(lo), vec(hi)))
    out.append("collision_radius: %s" % num(sc.get("collision_radius", COLLISION_RADIUS)))
    out.append("safety_margin: %s" % num(MARGIN))
    out.append("inertia: [1, 1, 1]")
    if sc.get("inertial_vectors"):
        out.append("inertial_vectors:")
        for k, v in sc["inertial_vectors"].items():
            out.append("  %s: %s" % (k, vec(v)))
    out.append("spacecraft:")
    for v in sc["vehicles"]:
        out.append("  - name: " + v["name"])
        out.append("    instruments: {%s}" % ", ".join(
            "%s: %s" % (k, vec(b)) for k, b in v["instruments"].items()))
        for which in ("start", "goal"):
            p, q = v[which]
            out.append("    %s: {position: %s, attitude: {quaternion: %s}}" % (which, vec(p), vec(q)))
    out.append("constraints:")
    for c in sc["constraints"]:
        if c["type"].startswith("relative"):
            out.append("  - {name: %s, type: %s, spacecraft: %s, instrument: %s, target_spacecraft: %s, "
                       "angle_deg: %s}" % (c["name"], c["type"], c["spacecraft"], c["instrument"],
                                           c["target_spacecraft"], num(c["angle_deg"])))
        else:
            out.append("  - {name: %s, type: %s, spacecraft: %s, instrument: %s, target: %s, "
                       "angle_deg: %s}" % (c["name"], c["type"], c["spacecraft"], c["instrument"],
                                           c["target"], num(c["angle_deg"])))
    out.append("planner: {time_limit: %s, ka: 6, seed: 1}" % num(sc.get("time_limit", 30)))
    path = os.path.join(outdir, sc["name"] + ".yaml")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    return path


# ----------------------------------------------------------------------------- checks
def check_configuration(vehicles, constraints, which, workspace, sun=None, radius=COLLISION_RADIUS):
    """Every constraint of the file, with the margin, at 'start' or 'goal'. Raises on failure."""
    pos = {v["name"]: v[which][0] for v in vehicles}
    att = {v["name"]: v[which][1] for v in vehicles}
    ins = {v["name"]: v["instruments"] for v in vehicles}
    lo, hi = workspace
    for n, p in pos.items():
        if any(p[k] < lo[k] or p[k] > hi[k] for k in range(3)):
            raise ValueError("%s %s outside workspace" % (n, which))
    names = list(pos)
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            d = math.dist(pos[names[i]], pos[names[j]])
            if d < radius * (1 + MARGIN):
                raise ValueError("%s: %s-%s only %.3f apart" % (which, names[i], names[j], d))
    for c in constraints:
        i = c["spacecraft"]
        y = qrot(att[i], ins[i][c["instrument"]])
        if c["type"].startswith("relative"):
            z = sub(pos[c["target_spacecraft"]], pos[i])
        else:
            z = sun
        a = angle_deg(y, z)
        ok = a <= c["angle_deg"] * (1 - MARGIN) if c["type"].endswith("inside") \
            else a >= c["angle_deg"] * (1 + MARGIN)
        if not ok:
            raise ValueError("%s: %s violated (%.3f deg)" % (which, c["name"], a))


def rel_inside(i, instrument, j, name):
    return {"name": name, "type": "relative_stay_inside", "spacecraft": i, "instrument": instrument,
            "target_spacecraft": j, "angle_deg": CONE_DEG}


# ----------------------------------------------------------------------------- 3.4.7 crossing
def cube_corners(half, rot_z_deg=0.0):
    """The 8 corners of a cube centred at the origin, listed as 4 antipodal pairs (p, -p)."""
    q = qaxis(Z_AXIS, rot_z_deg)
    reps = [[1, 1, 1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]]
    return [qrot(q, scale(r, half)) for r in reps]


def fibonacci_half(n_pairs):
    """The upper half of a Fibonacci sphere of 2 * n_pairs points (unit vectors, deterministic)."""
    n = 2 * n_pairs
    ga = math.pi * (3 - math.sqrt(5))
    pts = []
    for k in range(n_pairs):
        z = 1 - (2 * k + 1) / n
        r = math.sqrt(1 - z * z)
        pts.append([r * math.cos(k * ga), r * math.sin(k * ga), z])
    return pts


def antipodal_sphere(n_pairs, radius, iterations=400):
    """n_pairs points p_k whose set {p_k, -p_k} is spread evenly over a sphere (deterministic).

    Start: the upper half of a Fibonacci sphere of 2*n_pairs points; then repulsion steps acting on
    all 2*n_pairs points with the antipodal symmetry kept exactly."""
    pts = fibonacci_half(n_pairs)
    step = 0.02
    for _ in range(iterations):
        allp = pts + [scale(p, -1) for p in pts]
        new = []
        for i, p in enumerate(pts):
            f = [0.0, 0.0, 0.0]
            for j, o in enumerate(allp):
                if j == i:
                    continue
                d = sub(p, o)
                dd = math.sqrt(dot(d, d))
                if dd > 1e-12:
                    f = add(f, scale(d, 1.0 / dd ** 3))
            f = sub(f, scale(p, dot(f, p)))        # tangential part
            fn = math.sqrt(dot(f, f))
            new.append(norm(add(p, scale(f, step / max(fn, 1e-12) * min(1.0, fn)))))
        pts = new
    return [scale(p, radius) for p in pts]


def crossing(n, outdir):
    with_sun = n > 16
    sun = norm(SUN)
    if n == 8:
        reps = cube_corners(5.0)
        ws = ([-15.0] * 3, [15.0] * 3)
        geom = "Geometry: cube of side 10 centred at the origin (Fig. 3.14 axes span +-10)."
    elif n == 16:
        reps = cube_corners(5.0) + cube_corners(10.0, 45.0)
        ws = ([-20.0] * 3, [20.0] * 3)
        geom = ("Geometry: two concentric cubes: side 10 (as crossing_8) and side 20 turned 45 deg about "
                "inertial Z, so that no two pair lines coincide (Fig. 3.15 axes span +-15).")
    else:
        radius = {32: 14.0, 64: 20.0}[n]
        reps = antipodal_sphere(n // 2, radius)
        ws = ([-(radius + 6.0)] * 3, [radius + 6.0] * 3)
        geom = ("Geometry: %d points spread over a sphere of radius %s in antipodal pairs (half a Fibonacci "
                "sphere, then repulsion steps with the symmetry kept); a sun stay-outside on body Z is "
                "added to every spacecraft." % (n, num(radius)))
    vehicles, constraints = [], []
    for k, p in enumerate(reps):
        ph = norm(p)
        # Revolve axis of the pair: perpendicular to the pair line. Body Z is kept along it, and the
        # goal attitude is the start attitude turned 180 deg about it (the pair turns rigidly).
        n_axis = norm(cross(ph, sun)) if with_sun else norm(cross(ph, Z_AXIS))
        flip = qaxis(n_axis, 180.0)
        a, b = "sc%d" % (2 * k + 1), "sc%d" % (2 * k + 2)
        for name, pos, to_partner in ((a, p, scale(ph, -1)), (b, scale(p, -1), ph)):
            # body X exactly on the partner, body Z on the revolve axis
            q0 = frames_to_q([X_AXIS, Y_AXIS, Z_AXIS],
                             [to_partner, cross(n_axis, to_partner), n_axis])
            ins = {"ranging": X_AXIS}
            if with_sun:
                ins["telescope"] = Z_AXIS
            vehicles.append({"name": name, "instruments": ins,
                             "start": (pos, q0), "goal": (scale(pos, -1), qmul(flip, q0))})
        constraints.append(rel_inside(a, "ranging", b, "%s_at_%s" % (a, b)))
        constraints.append(rel_inside(b, "ranging", a, "%s_at_%s" % (b, a)))
    if with_sun:
        for v in vehicles:
            constraints.append({"name": v["name"] + "_sun", "type": "absolute_stay_outside",
                                "spacecraft": v["name"], "instrument": "telescope", "target": "sun",
                                "angle_deg": SUN_CONE_DEG})
    for which in ("start", "goal"):
        check_configuration(vehicles, constraints, which, ws, sun)
    seed_part = n <= 16
    comment = ("%s\n"
               "%d spacecraft in antipodal pairs (sc1,sc2), (sc3,sc4), ...; each points body X at its "
               "partner within 40 deg and swaps places with it, so every straight-line path runs "
               "through the origin. %s\n"
               "Attitudes: body X exactly on the partner, body Z on an axis perpendicular to the pair "
               "line%s; the goal attitude is the start one turned 180 deg about that axis. Along the "
               "straight paths the pair line does not turn until the pair meets, so the direct motion "
               "fails on pointing as well as on collisions.\n"
               "Collision radius 3.5 (seed 2.3.2; not given in chapter 3)."
               % ("Seed section 3.4.7, Fig. %s: crossing at the centre." % ("3.14" if n == 8 else "3.15")
                  if seed_part else "Scaling problem in the style of seed section 3.4.7 (not in the seed).",
                  n, geom, " and as far as possible from the sun (90 deg off it)" if with_sun else ""))
    if seed_part:
        desc = ("%d spacecraft at the corners of %s, facing each other in antipodal pairs, switch "
                "places with their partners while pointing body X at them within 40 deg; all straight "
                "paths meet at the origin (seed 3.4.7, Fig. %s, Table 3.2)."
                % (n, "a cube" if n == 8 else "two concentric cubes", "3.14" if n == 8 else "3.15"))
        ref = "section 3.4.7, Fig. %s, Table 3.2" % ("3.14" if n == 8 else "3.15")
    else:
        desc = ("Not in the seed: %d spacecraft spread over a sphere swap places with their antipodes "
                "while pointing body X at them within 40 deg and keeping body Z 40 deg off the sun; all "
                "straight paths meet at the origin (scaling version of seed 3.4.7)." % n)
        ref = "none (scaling extension of section 3.4.7)"
    sc = {"name": "crossing_%d" % n, "comment": comment, "description": desc, "seed_reference": ref,
          "workspace": ws, "vehicles": vehicles, "constraints": constraints,
          "inertial_vectors": {"sun": sun} if with_sun else None,
          "time_limit": {8: 30, 16: 60, 32: 120, 64: 300}[n]}
    return write_scenario(outdir, sc)


# ----------------------------------------------------------------------------- 3.4.8 star
def star_layout(n):
    """Centre sc1 plus concentric rings in the X-Y plane, members counter-clockwise.

    8:  rings of 3 (radius 5) and 4 (radius 10, turned 45 deg)
    16: three rings of 5 (radii 5, 10, 15; the middle one turned 36 deg), i.e. a five-pointed star
    32, 64 (not in the seed, for scaling runs): rings of 6, 10, 15 (radii 5, 10, 15) and of 7, 14,
        21, 21 (radii 5, 10, 15, 20); every other ring turned half a member spacing
    Returns (positions, rings) with rings = lists of spacecraft indices (0-based)."""
    if n == 8:
        spec = [(3, 5.0, 90.0), (4, 10.0, 45.0)]
    elif n == 16:
        spec = [(5, 5.0, 90.0), (5, 10.0, 126.0), (5, 15.0, 90.0)]
    else:
        counts = {32: (6, 10, 15), 64: (7, 14, 21, 21)}[n]
        spec = [(m, 5.0 * (r + 1), 90.0 + (180.0 / m if r % 2 else 0.0)) for r, m in enumerate(counts)]
    pos, rings = [[0.0, 0.0, 0.0]], []
    for count, radius, first_deg in spec:
        ring = []
        for m in range(count):
            t = math.radians(first_deg + 360.0 * m / count)
            ring.append(len(pos))
            pos.append([radius * math.cos(t), radius * math.sin(t), 0.0])
        rings.append(ring)
    return pos, rings


def star_next(rings):
    """Spacecraft index -> index of the next one counter-clockwise in its ring; centre -> sc2."""
    nxt = {0: rings[0][0]}
    for ring in rings:
        for m, i in enumerate(ring):
            nxt[i] = ring[(m + 1) % len(ring)]
    return nxt


def star_attitudes(pos, rings, centre_vec):
    nxt = star_next(rings)
    att = [attitude_pointing(X_AXIS, sub(pos[nxt[0]], pos[0]), Z_AXIS, Z_AXIS)]
    for i in range(1, len(pos)):
        att.append(attitude_balanced(X_AXIS, centre_vec, sub(pos[nxt[i]], pos[i]), sub(pos[0], pos[i])))
    return att


def star_constraints(n, rings, centre_instrument):
    nxt = star_next(rings)
    cons = []
    for i in range(n):
        a, b = "sc%d" % (i + 1), "sc%d" % (nxt[i] + 1)
        cons.append(rel_inside(a, "ranging", b, "%s_x_at_%s" % (a, b)))
    if centre_instrument:
        for i in range(1, n):
            a = "sc%d" % (i + 1)
            cons.append(rel_inside(a, centre_instrument, "sc1", "%s_at_centre" % a))
    return cons


def star_rotation(n, outdir):
    pos, rings = star_layout(n)
    centre_vec = Y_AXIS if n == 8 else Z_AXIS
    centre_name = "y_axis" if n == 8 else "z_axis"
    att = star_attitudes(pos, rings, centre_vec)
    outer = 5.0 * len(rings)
    rot = qaxis(Z_AXIS, 90.0)
    vehicles = []
    for i in range(n):
        ins = {"ranging": X_AXIS}
        if i > 0:
            ins[centre_name] = centre_vec
        vehicles.append({"name": "sc%d" % (i + 1), "instruments": ins, "start": (pos[i], att[i]),
                         "goal": (qrot(rot, pos[i]), qmul(rot, att[i]))})
    cons = star_constraints(n, rings, centre_name)
    ws = ([-(outer + 5.0), -(outer + 5.0), -10.0], [outer + 5.0, outer + 5.0, 10.0])
    for which in ("start", "goal"):
        check_configuration(vehicles, cons, which, ws)
    if n == 8:
        layout = "centre sc1, ring sc2-sc4 (radius 5) and ring sc5-sc8 (radius 10, turned 45 deg)"
    elif n == 16:
        layout = ("centre sc1 and rings sc2-sc6, sc7-sc11, sc12-sc16 of five (radii 5, 10, 15, the middle "
                  "one turned 36 deg: a five-pointed star)")
    else:
        layout = ("centre sc1 and rings of %s members (radii 5 to %s in steps of 5, every other ring "
                  "turned half a member spacing)" % (", ".join(str(len(r)) for r in rings), num(outer)))
    in_seed = n <= 16
    origin = ("Seed section 3.4.8 (Table 3.2): rotation of a star configuration by 90 deg." if in_seed else
              "Not in the seed: the star rotation of section 3.4.8 (Table 3.2) with %d spacecraft, for "
              "scaling runs." % n)
    comment = (origin + "\n"
               "Layout (invented; the seed only says 'a spacecraft in the center and the remainder in "
               "concentric rings'): %s, all in the X-Y plane.\n"
               "Body X of every ring member within 40 deg of the next member counter-clockwise in its "
               "ring; body %s of every ring member within 40 deg of sc1 ('the choice of which vector "
               "depends on the size of the formation'); sc1 points body X at sc2.\n"
               "The rotation is 90 deg about the formation normal (inertial Z) through sc1; goal "
               "positions and attitudes are the start ones rotated rigidly. Ring members start with "
               "body X and body %s the same angle off their two targets. On straight paths the inner "
               "ring cuts its 90 deg arcs at 5*cos(45 deg) = 3.54 < 3.57 from sc1: the direct motion "
               "collides." % (layout, centre_name[0].upper(), centre_name[0].upper()))
    desc = ("%d spacecraft in a star-like formation (a centre spacecraft and %s concentric rings) rotate "
            "90 deg about the formation normal while each ring member points body X at the next member "
            "counter-clockwise and body %s at the centre, both within 40 deg (%s)."
            % (n, {2: "two", 3: "three", 4: "four"}[len(rings)], centre_name[0].upper(),
               "seed 3.4.8, Table 3.2" if in_seed else "scaling version of seed 3.4.8"))
    sc = {"name": "star_rotation_%d" % n, "comment": comment, "description": desc,
          "seed_reference": "section 3.4.8, Table 3.2" if in_seed else "none (scaling version of 3.4.8)",
          "workspace": ws, "vehicles": vehicles, "constraints": cons, "time_limit": 30 if n == 8 else 60}
    return write_scenario(outdir, sc)


# ----------------------------------------------------------------------------- 3.4.9 diagonal
def diagonal_to_star(n, outdir, rnd):
    pos_star, rings = star_layout(n)
    centre_vec = Y_AXIS if n == 8 else Z_AXIS
    att_star = star_attitudes(pos_star, rings, centre_vec)
    nxt = star_next(rings)
    d = norm([1.0, 1.0, 1.0])
    spacing = 5.0
    base_pos = [scale(d, (k - (n - 1) / 2.0) * spacing) for k in range(n)]
    base_att = [attitude_pointing(X_AXIS, sub(base_pos[nxt[i]], base_pos[i]), Z_AXIS, Z_AXIS)
                for i in range(n)]
    cons = star_constraints(n, rings, None)
    half = 15.0 if n == 8 else 25.0
    ws = ([-half] * 3, [half] * 3)
    attempts = 0
    while True:
        attempts += 1
        vehicles = []
        for i in range(n):
            dp = [rnd.uniform(-0.5, 0.5) for _ in range(3)]
            z = rnd.uniform(-1.0, 1.0)
            phi = rnd.uniform(0.0, 2 * math.pi)
            s = math.sqrt(1 - z * z)
            axis = [s * math.cos(phi), s * math.sin(phi), z]
            ang = rnd.uniform(0.0, 10.0)
            vehicles.append({"name": "sc%d" % (i + 1), "instruments": {"ranging": X_AXIS},
                             "start": (add(base_pos[i], dp), qmul(qaxis(axis, ang), base_att[i])),
                             "goal": (pos_star[i], att_star[i])})
        try:
            check_configuration(vehicles, cons, "start", ws)
            break
        except ValueError:
            continue
    check_configuration(vehicles, cons, "goal", ws)
    comment = ("Seed section 3.4.9 (Table 3.2): random diagonal configuration to star configuration.\n"
               "Start: sc1..sc%d %s apart along the diagonal [1,1,1]/sqrt(3) through the origin, body X "
               "exactly on the spacecraft that follows in the star of star_rotation_%d, then perturbed as "
               "the seed says: positions by uniform offsets in [-0.5,0.5]^3, attitudes by a rotation of "
               "uniform angle in [0,10] deg about a uniformly random axis; the whole configuration is "
               "redrawn until it satisfies every constraint (random.Random(%d), shared by both "
               "files in the order 8 then 16; %d draw(s) here).\n"
               "Goal: the start configuration of star_rotation_%d (positions and attitudes).\n"
               "Constraints: only the body-X ones. The centre-pointing cones of 3.4.8 cannot hold near a "
               "line (both targets lie along the line, and body X and the second vector are 90 deg apart)."
               % (n, num(spacing), n, RANDOM_SEED, attempts, n))
    desc = ("%d spacecraft start close to a diagonal line (randomly perturbed positions and attitudes, "
            "random.Random(%d)) pointing body X within 40 deg at the spacecraft that follows in the star, "
            "and move to the star configuration of star_rotation_%d (seed 3.4.9, Table 3.2)."
            % (n, RANDOM_SEED, n))
    sc = {"name": "diagonal_to_star_%d" % n, "comment": comment, "description": desc,
          "seed_reference": "section 3.4.9, Table 3.2", "workspace": ws, "vehicles": vehicles,
          "constraints": cons, "time_limit": 30 if n == 8 else 60}
    return write_scenario(outdir, sc)


# ----------------------------------------------------------------------------- swarm scaling family
SWARM_RADIUS = 2.0              # collision radius of the swarm_N files (issue 19's measurements)


def swarm(n, outdir):
    """swarm_N: N/2 Fibonacci directions and their antipodes on a sphere of radius 3 sqrt(N); each
    spacecraft swaps with its antipode and points body X at it within 40 deg (one relative cone each)."""
    if n < 4 or n % 2:
        raise ValueError("swarm_N needs an even N >= 4, not %d" % n)
    radius = 3.0 * math.sqrt(n)
    ws = ([-(radius + 6.0)] * 3, [radius + 6.0] * 3)
    vehicles, constraints = [], []
    for k, d in enumerate(fibonacci_half(n // 2)):
        p = scale(d, radius)
        n_axis = norm(cross(d, Z_AXIS if abs(d[2]) < 0.9 else X_AXIS))
        flip = qaxis(n_axis, 180.0)
        a, b = "sc%d" % (2 * k + 1), "sc%d" % (2 * k + 2)
        for name, pos, to_partner in ((a, p, scale(d, -1)), (b, scale(p, -1), d)):
            q0 = frames_to_q([X_AXIS, Y_AXIS, Z_AXIS], [to_partner, cross(n_axis, to_partner), n_axis])
            vehicles.append({"name": name, "instruments": {"ranging": X_AXIS},
                             "start": (pos, q0), "goal": (scale(pos, -1), qmul(flip, q0))})
        constraints.append(rel_inside(a, "ranging", b, "%s_at_%s" % (a, b)))
        constraints.append(rel_inside(b, "ranging", a, "%s_at_%s" % (b, a)))
    for which in ("start", "goal"):
        check_configuration(vehicles, constraints, which, ws, radius=SWARM_RADIUS)
    comment = ("Scaling problem for docs/results.md (not in the seed): the crossing of seed section 3.4.7 "
               "as an antipodal sphere swap.\n"
               "%d spacecraft: %d directions of the upper half of a Fibonacci sphere and their antipodes, on "
               "a sphere of radius 3 sqrt(N) = %s; pairs (sc1,sc2), (sc3,sc4), ... swap places, so every "
               "straight-line path runs through the origin. Body X points at the partner within 40 deg "
               "(one relative stay-inside cone per spacecraft); the goal attitude is the start one turned "
               "180 deg about an axis perpendicular to the pair line.\n"
               "Collision radius %s, every pair: N (N - 1) / 2 = %d collision constraints."
               % (n, n // 2, num(radius), num(SWARM_RADIUS), n * (n - 1) // 2))
    desc = ("Not in the seed: %d spacecraft on a sphere of radius %s swap places with their antipodes "
            "while pointing body X at them within 40 deg; all straight paths meet at the origin "
            "(scaling family of seed 3.4.7)." % (n, num(radius)))
    sc = {"name": "swarm_%d" % n, "comment": comment, "description": desc,
          "seed_reference": "none (scaling extension of section 3.4.7)", "workspace": ws,
          "vehicles": vehicles, "constraints": constraints, "collision_radius": SWARM_RADIUS,
          "time_limit": 60}
    return write_scenario(outdir, sc)


def main():
    swarm_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "swarm")
    if len(sys.argv) > 1 and sys.argv[1] == "--swarm":
        if len(sys.argv) < 3:
            sys.exit("usage: generate_large.py --swarm N [output_dir]")
        outdir = sys.argv[3] if len(sys.argv) > 3 else swarm_dir
        os.makedirs(outdir, exist_ok=True)
        print("wrote", swarm(int(sys.argv[2]), outdir))
        return
    outdir = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    rnd = random.Random(RANDOM_SEED)
    written = [crossing(n, outdir) for n in (8, 16, 32, 64)]
    written += [star_rotation(n, outdir) for n in (8, 16, 32, 64)]
    written += [diagonal_to_star(n, outdir, rnd) for n in (8, 16)]
    swarm_out = os.path.join(outdir, "swarm")
    os.makedirs(swarm_out, exist_ok=True)
    written += [swarm(n, swarm_out) for n in (128, 256)]
    for p in written:
        print("wrote", p)


if __name__ == "__main__":
    main()
