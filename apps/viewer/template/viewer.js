// ompl_formation's result viewer (docs/viewer.md): draws the result files inlined in view.html
// (summary.json, trajectory.json, path.json; the scenario's geometry for results that lack it) with
// three.js. window.viewer is a small API for tests and scripts (setTime, drawn positions, frame count,
// errors, fps).
(function () {
  'use strict';

  const errors = [];
  window.addEventListener('error', (e) => errors.push(String(e.message || e)));

  const BACKGROUND = 0x0f1420;
  const COLORS = { safe: 0x2e9d4a, amber: 0xe0a000, violated: 0xd62828, none: 0x8a93a6 };
  const CSS = (hex) => '#' + hex.toString(16).padStart(6, '0');
  const $ = (id) => document.getElementById(id);

  // ---------------------------------------------------------------- the motion, from the result files

  /** Margin state of a true and a safe margin: violated below the true limit, amber within the safety
      margin, safe otherwise (docs/constraints.md: margins are positive where a constraint holds). */
  function marginState(real, safe) {
    if (!(Number.isFinite(real) && Number.isFinite(safe))) return 'none';
    return real < 0 ? 'violated' : safe < 0 ? 'amber' : 'safe';
  }

  /** The first of the given values that is neither undefined nor null. */
  function first(...values) {
    for (const v of values) if (v !== undefined && v !== null) return v;
    return null;
  }

  function flatten(rows, width) {
    const out = new Float64Array(rows.length * width);
    rows.forEach((r, k) => {
      for (let c = 0; c < width; ++c) out[k * width + c] = r[c] === null ? NaN : r[c];
    });
    return out;
  }

  /** One common description of what to draw, whatever files the result has:
      kind ('formation' | 'plane'), names, times, per spacecraft positions (3 per point), velocities or
      null, attitudes (x, y, z, w per point), plan (waypoint positions per spacecraft), workspace,
      collision radius, safety fraction, pointing definitions, constraints with their margin series. */
  function buildMotion(data) {
    const summary = data.summary || {};
    const traj = data.trajectory;
    const path = data.path;
    const scene = data.scene || {};
    const notes = (data.notes || []).slice();
    const m = {
      summary, notes, scenario: first(summary.scenario, traj && traj.scenario, path && path.scenario, 'result'),
      kind: summary.kind === 'plane' || (path && !traj && path.waypoints.length && path.waypoints[0].length === 2 &&
        typeof path.waypoints[0][0] === 'number') ? 'plane' : 'formation',
      pointing: [], constraints: [], ellipses: [], timeLabel: 't', timeUnit: 's',
    };
    const src = traj || path || {};
    m.workspace = first(src.workspace, path && path.workspace, scene.workspace);
    m.radius = first(src.collision_radius, path && path.collision_radius, scene.collision_radius);
    m.safety = first(src.safety_margin, path && path.safety_margin, scene.safety_margin, 0);
    m.ellipses = first(path && path.ellipses, scene.ellipses, []);

    if (m.kind === 'plane') {
      // A point in the plane along its path, timed by arc length.
      const w = path.waypoints;
      m.names = ['point'];
      m.times = new Float64Array(w.length);
      for (let k = 1; k < w.length; ++k)
        m.times[k] = m.times[k - 1] + Math.hypot(w[k][0] - w[k - 1][0], w[k][1] - w[k - 1][1]);
      m.positions = [flatten(w.map((p) => [p[0], p[1], 0]), 3)];
      m.attitudes = [flatten(w.map(() => [0, 0, 0, 1]), 4)];
      m.velocities = null;
      m.plan = [w.map((p) => [p[0], p[1], 0])];
      m.timeLabel = 's';
      m.timeUnit = '(path length)';
      (path.constraints || []).forEach((c, k) => m.constraints.push({
        name: c.name, kind: 'ellipse', spacecraft: [0], ellipse: k,
        real: Float64Array.from(c.true_margin, (v) => first(v, NaN)),
        safe: Float64Array.from(c.safe_margin, (v) => first(v, NaN)),
      }));
    } else if (traj) {
      m.names = traj.spacecraft.map((s) => s.name);
      m.times = Float64Array.from(traj.time);
      m.positions = traj.spacecraft.map((s) => flatten(s.position, 3));
      m.attitudes = traj.spacecraft.map((s) => flatten(s.attitude, 4));
      // Under zoh the translation between points is r + v t + T t^2 / 2 (inputs held over the step), which
      // the cubic Hermite curve through the points and velocities reproduces exactly; under Euler the
      // verified motion between points is linear (docs/smoothing.md).
      m.velocities = summary.dynamics === 'zoh' ? traj.spacecraft.map((s) => flatten(s.velocity, 3)) : null;
      m.pointing = traj.pointing || [];
      const index = new Map(m.names.map((n, i) => [n, i]));
      let p = 0;
      (traj.constraints || []).forEach((c) => {
        const entry = { name: c.name, kind: c.kind, spacecraft: c.spacecraft.map((n) => index.get(n)) };
        if (c.true_margin) {
          entry.real = Float64Array.from(c.true_margin, (v) => first(v, NaN));
          entry.safe = Float64Array.from(c.safe_margin, (v) => first(v, NaN));
        } else {
          // Collision margins left out of view.html (docs/viewer.md): ||r_i - r_j|| - R and - R (1 + s).
          const [a, b] = entry.spacecraft.map((i) => m.positions[i]);
          entry.real = new Float64Array(m.times.length);
          entry.safe = new Float64Array(m.times.length);
          for (let k = 0; k < m.times.length; ++k) {
            const d = Math.hypot(a[3 * k] - b[3 * k], a[3 * k + 1] - b[3 * k + 1], a[3 * k + 2] - b[3 * k + 2]);
            entry.real[k] = d - m.radius;
            entry.safe[k] = d - m.radius * (1 + m.safety);
          }
        }
        // Pointing constraints come in the order of the scenario's definitions (FormationConstraintModel).
        if (c.kind === 'pointing') entry.pointing = p++;
        m.constraints.push(entry);
      });
      if (p !== m.pointing.length) {
        notes.push('pointing constraints and definitions differ in number: cones not drawn');
        m.pointing = [];
        m.constraints.forEach((c) => delete c.pointing);
      }
      if (!summary.dynamics) notes.push('dynamics model not recorded: drawn linear between the points');
    } else {
      // Only the plan (no trajectory passed its check): the waypoints, one per time unit.
      m.names = path.spacecraft;
      m.times = Float64Array.from(path.waypoints, (_, k) => k);
      m.positions = m.names.map((_, i) => flatten(path.waypoints.map((w) => w[i].position), 3));
      m.attitudes = m.names.map((_, i) => flatten(path.waypoints.map((w) => w[i].attitude), 4));
      m.velocities = null;
      m.timeLabel = 'waypoint';
      m.timeUnit = '';
      notes.push('no trajectory.json: the planned waypoints, without margins or cones');
    }
    if (path && m.kind === 'formation')
      m.plan = m.names.map((_, i) => path.waypoints.map((w) => w[i].position));
    else if (!m.plan) m.plan = null;
    if (!m.workspace) {
      notes.push('workspace box not recorded: drawn around the motion');
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      m.positions.forEach((p) => {
        for (let k = 0; k < p.length; ++k) {
          lo[k % 3] = Math.min(lo[k % 3], p[k]);
          hi[k % 3] = Math.max(hi[k % 3], p[k]);
        }
      });
      m.workspace = { lower: lo.map((v) => v - 1), upper: hi.map((v) => v + 1) };
    }
    if (m.workspace.lower.length === 2) {
      m.workspace = { lower: [...m.workspace.lower, 0], upper: [...m.workspace.upper, 0] };
    }
    if (m.radius === null && m.kind === 'formation') notes.push('collision radius not recorded: no spheres');
    m.constraints.forEach((c) => {
      let k = 0;
      for (let j = 1; j < c.real.length; ++j) if (c.real[j] < c.real[k]) k = j;
      c.minMargin = c.real[k];
      c.minTime = m.times[k];
    });
    return m;
  }

  /** The interval index k and fraction s of time t in the sorted times (t clamped to their range). */
  function locate(times, t) {
    const last = times.length - 1;
    if (last <= 0 || t <= times[0]) return [0, 0];
    if (t >= times[last]) return [last - 1, 1];
    let lo = 0, hi = last;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return [lo, (t - times[lo]) / (times[lo + 1] - times[lo])];
  }

  /** Position of spacecraft i at interval k, fraction s, into out (3 numbers). */
  function positionAt(m, i, k, s, out) {
    const p = m.positions[i];
    const a = 3 * k, b = a + 3;
    if (b >= p.length) { out[0] = p[a]; out[1] = p[a + 1]; out[2] = p[a + 2]; return out; }
    if (m.velocities) {
      const v = m.velocities[i], h = m.times[k + 1] - m.times[k];
      const s2 = s * s, s3 = s2 * s;
      const h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      for (let c = 0; c < 3; ++c)
        out[c] = h00 * p[a + c] + h10 * h * v[a + c] + h01 * p[b + c] + h11 * h * v[b + c];
    } else {
      for (let c = 0; c < 3; ++c) out[c] = p[a + c] + s * (p[b + c] - p[a + c]);
    }
    return out;
  }

  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  /** Attitude of spacecraft i at interval k, fraction s (slerp), into the THREE.Quaternion out. */
  function attitudeAt(m, i, k, s, out) {
    const q = m.attitudes[i];
    const a = 4 * k;
    out.set(q[a], q[a + 1], q[a + 2], q[a + 3]);
    if (4 * (k + 1) < q.length && s > 0) {
      qa.copy(out);
      qb.set(q[a + 4], q[a + 5], q[a + 6], q[a + 7]);
      THREE.Quaternion.slerp(qa, qb, out, s);
    }
    return out.normalize();
  }

  function seriesAt(series, k, s) {
    return k + 1 < series.length ? series[k] + s * (series[k + 1] - series[k]) : series[k];
  }

  // ---------------------------------------------------------------- the 3D scene

  function spacecraftColor(i, n) {
    return new THREE.Color().setHSL((i / Math.max(n, 1)) * 0.85, 0.7, 0.6);
  }

  function lineSegments(count, material) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(count * 6), 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(count * 6), 3));
    return new THREE.LineSegments(g, material);
  }

  /** Segments of a cone's rim: SwiftShader's cost of the 128 cones of 64 spacecraft is per triangle
      (docs/viewer.md, "Frame rate"), and 16 still read as a cone. */
  const CONE_SEGMENTS = 16;

  /** An open cone of half-angle theta (rad, <= pi/2) and slant length len, apex at the origin, opening
      along +Y: one triangle per rim segment (no normals: the cones are not lit). */
  function coneGeometry(theta, len) {
    const h = Math.max(len * Math.cos(theta), 1e-3 * len), r = len * Math.sin(theta);
    const v = new Float32Array(9 * CONE_SEGMENTS);
    for (let j = 0; j < CONE_SEGMENTS; ++j) {
      const a = (2 * Math.PI * j) / CONE_SEGMENTS, b = (2 * Math.PI * (j + 1)) / CONE_SEGMENTS;
      v.set([0, 0, 0, r * Math.cos(a), h, r * Math.sin(a), r * Math.cos(b), h, r * Math.sin(b)], 9 * j);
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(v, 3));
    return g;
  }

  function boxEdges(lo, hi) {
    const c = [];
    for (let a = 0; a < 3; ++a) {
      const b = (a + 1) % 3, d = (a + 2) % 3;
      for (const u of [lo[b], hi[b]]) for (const v of [lo[d], hi[d]]) {
        const p = [0, 0, 0], q = [0, 0, 0];
        p[a] = lo[a]; q[a] = hi[a]; p[b] = q[b] = u; p[d] = q[d] = v;
        c.push(...p, ...q);
      }
    }
    return c;
  }

  function ellipsePoints(e, scale, n) {
    const pts = [];
    for (let j = 0; j <= n; ++j) {
      const a = (2 * Math.PI * j) / n;
      pts.push(new THREE.Vector3(e.center[0] + scale * e.axes[0] * Math.cos(a), e.center[1] + scale * e.axes[1] * Math.sin(a), 0));
    }
    return pts;
  }

  /** Many small meshes drawn as one (SwiftShader's cost is per draw call, and 64 spacecraft with their
      cones would be hundreds of calls): every instance has its own template (any BufferGeometry), pose,
      scale and colour, transformed here on the CPU. Normals only for a lit \a material (\a normals). */
  class Batch {
    constructor(templates, material, normals = true) {
      const flat = new Map();
      this.normals = normals;
      this.templates = templates.map((g) => {
        if (!flat.has(g)) {
          const f = g.index ? g.toNonIndexed() : g;
          flat.set(g, { position: f.attributes.position.array, normal: normals ? f.attributes.normal.array : null });
        }
        return flat.get(g);
      });
      this.offsets = [0];
      this.templates.forEach((t) => this.offsets.push(this.offsets[this.offsets.length - 1] + t.position.length / 3));
      const count = this.offsets[this.offsets.length - 1];
      this.geometry = new THREE.BufferGeometry();
      for (const name of normals ? ['position', 'normal', 'color'] : ['position', 'color'])
        this.geometry.setAttribute(name, new THREE.BufferAttribute(new Float32Array(3 * count), 3));
      this.mesh = new THREE.Mesh(this.geometry, material);
      this.mesh.frustumCulled = false;
      this.colors = new Array(templates.length).fill(-1);
      this.matrix = new THREE.Matrix4();
      this.scale = new THREE.Vector3();
    }

    get count() { return this.templates.length; }

    /** Puts instance i at position p (array), attitude q (THREE.Quaternion), uniform scale. */
    place(i, p, q, scale) {
      const e = this.matrix.makeRotationFromQuaternion(q).elements, t = this.templates[i];
      const pos = this.geometry.attributes.position.array, nor = this.normals ? this.geometry.attributes.normal.array : null;
      for (let v = 0, o = 3 * this.offsets[i]; v < t.position.length; v += 3, o += 3) {
        const x = t.position[v], y = t.position[v + 1], z = t.position[v + 2];
        pos[o] = p[0] + scale * (e[0] * x + e[4] * y + e[8] * z);
        pos[o + 1] = p[1] + scale * (e[1] * x + e[5] * y + e[9] * z);
        pos[o + 2] = p[2] + scale * (e[2] * x + e[6] * y + e[10] * z);
        if (!nor) continue;
        const a = t.normal[v], b = t.normal[v + 1], c = t.normal[v + 2];
        nor[o] = e[0] * a + e[4] * b + e[8] * c;
        nor[o + 1] = e[1] * a + e[5] * b + e[9] * c;
        nor[o + 2] = e[2] * a + e[6] * b + e[10] * c;
      }
    }

    /** Colours instance i (a hex number). */
    color(i, hex) {
      if (this.colors[i] === hex) return;
      this.colors[i] = hex;
      const c = new THREE.Color(hex), col = this.geometry.attributes.color.array;
      for (let o = 3 * this.offsets[i]; o < 3 * this.offsets[i + 1]; o += 3) {
        col[o] = c.r; col[o + 1] = c.g; col[o + 2] = c.b;
      }
      this.geometry.attributes.color.needsUpdate = true;
    }

    commit() {
      this.geometry.attributes.position.needsUpdate = true;
      if (this.normals) this.geometry.attributes.normal.needsUpdate = true;
    }

    /** The instance a raycast face belongs to. */
    instanceOf(faceIndex) {
      const v = 3 * faceIndex;
      let lo = 0, hi = this.count - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (this.offsets[mid] <= v) lo = mid; else hi = mid - 1;
      }
      return lo;
    }
  }

  /** The collision spheres of radius r about the spacecraft, drawn as what a sphere looks like from any
      side: a faint disc with a brighter rim, facing the camera (one point sprite each, sized in the
      vertex shader to the sphere's projected radius). 64 spheres of a hundred triangles each cost
      SwiftShader a fifth of the frame; 64 points cost it about as much as one empty draw call (docs/viewer.md, "Frame rate"). */
  class Spheres {
    constructor(count, radius, color) {
      this.count = count;
      this.geometry = new THREE.BufferGeometry();
      this.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * count), 3));
      this.material = new THREE.ShaderMaterial({
        uniforms: { radius: { value: radius }, height: { value: 1 }, maxSize: { value: 1 }, color: { value: new THREE.Color(color) } },
        // Projected radius in pixels: r P11 (H / 2) / depth (P11 = 1 / tan(fov / 2)); 2 pixels more for the rim.
        vertexShader: `uniform float radius; uniform float height; varying float size;
          void main() {
            vec4 mv = modelViewMatrix * vec4(position, 1.0);
            gl_Position = projectionMatrix * mv;
            size = radius * projectionMatrix[1][1] * height / max(-mv.z, 1e-6) + 2.0;
            gl_PointSize = size;
          }`,
        // A sprite larger than the renderer's points can be is not drawn (its rim would be cut off).
        fragmentShader: `uniform vec3 color; uniform float maxSize; varying float size;
          void main() {
            float d = length(gl_PointCoord - 0.5) * size, r = 0.5 * size - 1.0;
            if (d > r + 1.0 || size > maxSize) discard;
            gl_FragColor = vec4(color, d > r - 1.5 ? 0.45 : 0.08);
          }`,
        transparent: true, depthWrite: false,
      });
      this.mesh = new THREE.Points(this.geometry, this.material);
      this.mesh.frustumCulled = false;
    }

    /** Sizes the sprites for a drawing buffer \a height pixels high whose points are at most \a maxSize. */
    setViewport(height, maxSize) {
      this.material.uniforms.height.value = height;
      this.material.uniforms.maxSize.value = maxSize;
    }

    /** Centres sphere i at p (array). */
    place(i, p) {
      this.geometry.attributes.position.array.set(p, 3 * i);
    }

    commit() {
      this.geometry.attributes.position.needsUpdate = true;
    }
  }

  /** The number of entries of the sorted array a that are <= x. */
  function upperBound(a, x) {
    let lo = 0, hi = a.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= x) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  /** Indices of the points (3 numbers each in pts) of the polyline that, joined, stay within tol of
      every point left out (Douglas-Peucker): the first, the last, and recursively the farthest from the
      chord while it is farther than tol. */
  function simplify(pts, tol) {
    const count = pts.length / 3, keep = new Uint8Array(count);
    if (count === 0) return [];
    keep[0] = keep[count - 1] = 1;
    const stack = count > 2 ? [[0, count - 1]] : [];
    while (stack.length) {
      const [a, b] = stack.pop();
      const ax = pts[3 * a], ay = pts[3 * a + 1], az = pts[3 * a + 2];
      const dx = pts[3 * b] - ax, dy = pts[3 * b + 1] - ay, dz = pts[3 * b + 2] - az, dd = dx * dx + dy * dy + dz * dz;
      let far = -1, farD = tol * tol;
      for (let j = a + 1; j < b; ++j) {
        const px = pts[3 * j] - ax, py = pts[3 * j + 1] - ay, pz = pts[3 * j + 2] - az;
        const f = dd > 0 ? Math.min(Math.max((px * dx + py * dy + pz * dz) / dd, 0), 1) : 0;
        const ex = px - f * dx, ey = py - f * dy, ez = pz - f * dz, d = ex * ex + ey * ey + ez * ez;
        if (d > farD) { farD = d; far = j; }
      }
      if (far >= 0) {
        keep[far] = 1;
        stack.push([a, far], [far, b]);
      }
    }
    const kept = [];
    keep.forEach((k, j) => { if (k) kept.push(j); });
    return kept;
  }

  /** A colour \a amount of the way to white. */
  function lighter(hex, amount) {
    return new THREE.Color(hex).lerp(new THREE.Color(0xffffff), amount).getHex();
  }

  /** The WebGL renderer's name (e.g. "ANGLE (..., SwiftShader driver)"), or "" if the browser hides it. */
  function rendererName() {
    const gl = document.createElement('canvas').getContext('webgl');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
    const lose = gl && gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return name;
  }

  class Viewer {
    constructor(m) {
      this.m = m;
      this.top = m.kind === 'plane';
      this.t = m.times[0];
      this.playing = false;
      this.speed = 1;
      this.frames = 0;
      this.selected = null;
      this.lastTick = null;
      const lo = m.workspace.lower, hi = m.workspace.upper;
      this.center = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
      this.extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-6);
      // One length for the drawn details: the collision radius where there is one.
      this.unit = m.radius > 0 ? Math.min(m.radius, 0.15 * this.extent) : 0.06 * this.extent;
      this.initRenderer();
      this.initScene();
      this.initPanel();
      this.initControls();
      this.setTime(this.t);
      // Frames are drawn while playing and after any change (time, selection, camera, size), not when idle.
      this.dirty = true;
      this.controls.addEventListener('change', () => { this.dirty = true; });
      const tick = (now) => {
        this.advance(now);
        if (this.dirty || this.playing) {
          this.renderer.render(this.scene, this.camera);
          this.frames++;
          this.dirty = false;
        }
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    }

    initRenderer() {
      const box = $('scene');
      // Multisampling costs a software renderer (SwiftShader, e.g. a headless browser) about half its frame
      // rate; on a GPU it is free.
      this.software = /swiftshader|llvmpipe|software/i.test(rendererName());
      this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, preserveDrawingBuffer: false });
      // A software renderer draws every device pixel on the CPU: at devicePixelRatio 2 four times as many.
      this.renderer.setPixelRatio(this.software ? 1 : window.devicePixelRatio || 1);
      const gl = this.renderer.getContext();
      this.maxPointSize = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE)[1];
      this.renderer.setClearColor(BACKGROUND);
      box.appendChild(this.renderer.domElement);
      const aspect = () => box.clientWidth / Math.max(box.clientHeight, 1);
      if (this.top) {
        this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -10 * this.extent, 10 * this.extent);
      } else {
        this.camera = new THREE.PerspectiveCamera(40, aspect(), this.extent * 1e-3, this.extent * 50);
        this.camera.up.set(0, 0, 1);
      }
      this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
      this.controls.enableRotate = !this.top;
      this.controls.screenSpacePanning = true;
      this.resize = () => {
        this.dirty = true;
        this.renderer.setSize(box.clientWidth, box.clientHeight);
        if (this.spheres) this.spheres.setViewport(this.renderer.getDrawingBufferSize(new THREE.Vector2()).y, this.maxPointSize);
        if (this.top) this.fitTop();
        else {
          this.camera.aspect = aspect();
          this.camera.updateProjectionMatrix();
        }
      };
      window.addEventListener('resize', this.resize);
      this.resize();
      this.resetView();
    }

    fitTop() {
      const box = $('scene'), a = box.clientWidth / Math.max(box.clientHeight, 1);
      const lo = this.m.workspace.lower, hi = this.m.workspace.upper;
      const half = 0.55 * Math.max(hi[0] - lo[0], (hi[1] - lo[1]) * a);
      this.camera.left = -half; this.camera.right = half;
      this.camera.top = half / a; this.camera.bottom = -half / a;
      this.camera.updateProjectionMatrix();
    }

    resetView() {
      const c = this.center;
      if (this.top) {
        this.camera.position.set(c.x, c.y, c.z + this.extent);
        this.camera.zoom = 1;
        this.fitTop();
        this.controls.target.copy(c);
      } else {
        // Frame the motion (not the whole workspace): its bounding sphere, seen from the front-right.
        const sphere = this.motionSphere();
        const r = Math.max(sphere.radius + 0.8 * this.unit, 0.05 * this.extent);
        const d = (0.95 * r) / Math.sin((this.camera.fov * Math.PI) / 360);
        const dir = new THREE.Vector3(0.55, -0.75, 0.37).normalize();
        this.camera.position.copy(sphere.center).addScaledVector(dir, d);
        this.controls.target.copy(sphere.center);
      }
      this.controls.update();
    }

    /** The bounding sphere of every spacecraft's positions at the time points. */
    motionSphere() {
      const box = new THREE.Box3(), v = new THREE.Vector3();
      this.m.positions.forEach((p) => { for (let k = 0; k < p.length; k += 3) box.expandByPoint(v.fromArray(p, k)); });
      return box.getBoundingSphere(new THREE.Sphere());
    }

    initScene() {
      const m = this.m, n = m.names.length, u = this.unit;
      this.scene = new THREE.Scene();
      this.scene.add(new THREE.AmbientLight(0xffffff, 0.55));
      const sun = new THREE.DirectionalLight(0xffffff, 0.7);
      sun.position.set(1, -2, 3);
      this.scene.add(sun);
      this.colors = m.names.map((_, i) => spacecraftColor(i, n));

      // Bodies (a box longer along body X), collision spheres of radius R/2 (two touch at the collision
      // distance R), each kind one draw call; invisible pick spheres hold every spacecraft's drawn pose.
      this.anchors = [];
      const bodyGeometry = this.top ? new THREE.CircleBufferGeometry(0.012 * this.extent, 24)
        : new THREE.BoxBufferGeometry(0.5 * u, 0.3 * u, 0.3 * u);
      this.bodies = new Batch(m.names.map(() => bodyGeometry), this.top
        ? new THREE.MeshBasicMaterial({ vertexColors: THREE.VertexColors })
        : new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors }));
      this.scene.add(this.bodies.mesh);
      this.spheres = new Spheres(m.radius > 0 && !this.top ? n : 0, m.radius / 2, 0x9fb4d8);
      this.spheres.setViewport(this.renderer.getDrawingBufferSize(new THREE.Vector2()).y, this.maxPointSize);
      this.scene.add(this.spheres.mesh);
      const pickGeometry = new THREE.SphereBufferGeometry(this.top ? 0.03 * this.extent : 0.45 * u, 8, 6);
      for (let i = 0; i < n; ++i) {
        const anchor = new THREE.Mesh(pickGeometry, new THREE.MeshBasicMaterial({ visible: false }));
        anchor.userData = { pick: { type: 'spacecraft', index: i } };
        this.scene.add(anchor);
        this.anchors.push(anchor);
      }
      // Trails: the motion ahead faint, the part flown bright. Lines cost SwiftShader per segment, so the
      // curve, sampled four times a step under zoh (at most 2000 samples a spacecraft), is drawn as the
      // chords that stay within `tolerance` of it (a fraction of a pixel in the reset view). The chords of
      // all spacecraft are ordered by the sample they end at, so that those passed are the first ones
      // (recoloured bright as they are passed); one head chord per spacecraft, drawn after them, runs
      // from its last point passed to where it is now.
      const steps = m.times.length - 1;
      const samples = Math.max(2, Math.min((m.velocities ? 4 : 1) * steps + 1, 2001));
      const tolerance = (this.trailTolerance = 1e-3 * this.motionSphere().radius);
      this.trailSamplesPerStep = (samples - 1) / Math.max(steps, 1);
      const chords = [];
      this.trailPoints = m.names.map((_, i) => {
        const pts = new Float64Array(3 * samples), tmp = [0, 0, 0];
        for (let j = 0; j < samples; ++j) {
          const u = (j * steps) / (samples - 1), k = Math.min(Math.floor(u), Math.max(steps - 1, 0));
          pts.set(positionAt(m, i, k, steps > 0 ? u - k : 0, tmp), 3 * j);
        }
        const kept = simplify(pts, tolerance);
        for (let a = 0; a + 1 < kept.length; ++a) chords.push([kept[a + 1], i, a]);
        return { samples: kept, positions: Float64Array.from(kept.flatMap((j) => [pts[3 * j], pts[3 * j + 1], pts[3 * j + 2]])) };
      });
      chords.sort((x, y) => x[0] - y[0] || x[1] - y[1]);
      this.trailEnds = Float64Array.from(chords, (c) => c[0]);
      // Chord [end sample, spacecraft, index of its first point among the spacecraft's kept points].
      const chordPositions = new Float32Array(6 * chords.length);
      this.chordColors = new Float32Array(chordPositions.length);
      chords.forEach(([, i, a], j) => {
        const c = this.colors[i];
        chordPositions.set(this.trailPoints[i].positions.subarray(3 * a, 3 * a + 6), 6 * j);
        this.chordColors.set([c.r, c.g, c.b, c.r, c.g, c.b], 6 * j);
      });
      // The faint part is opaque, its colours mixed with the background: blending costs a software renderer.
      const background = new THREE.Color(BACKGROUND).toArray();
      this.faintChordColors = this.chordColors.map((v, k) => 0.3 * v + 0.7 * background[k % 3]);

      // The planned path, dashed, all spacecraft in one draw call (its collinear waypoints merged). A
      // spacecraft whose plan is its trajectory (every result written with --smoother none: the timed
      // plan) has its plan drawn once, as the trail: the copy under it would cost a software renderer a
      // fifth of the frame of 64 spacecraft.
      this.planIsTrail = 0;
      if (m.plan) {
        const pos = [], col = [];
        m.plan.forEach((wps, i) => {
          const flat = Float64Array.from(wps.flatMap((w) => [w[0], w[1], this.top ? 0 : w[2]]));
          const kept = simplify(flat, tolerance), c = this.colors[i], trail = this.trailPoints[i].positions;
          const same = 3 * kept.length === trail.length && kept.every((j, a) =>
            Math.hypot(flat[3 * j] - trail[3 * a], flat[3 * j + 1] - trail[3 * a + 1], flat[3 * j + 2] - trail[3 * a + 2]) <= tolerance);
          if (same) {
            ++this.planIsTrail;
            return;
          }
          for (let a = 0; a + 1 < kept.length; ++a) {
            pos.push(...flat.subarray(3 * kept[a], 3 * kept[a] + 3), ...flat.subarray(3 * kept[a + 1], 3 * kept[a + 1] + 3));
            col.push(c.r, c.g, c.b, c.r, c.g, c.b);
          }
        });
        const g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(pos), 3));
        g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(col), 3));
        this.plan = new THREE.LineSegments(g, new THREE.LineDashedMaterial({
          vertexColors: THREE.VertexColors, dashSize: 0.012 * this.extent, gapSize: 0.008 * this.extent,
        }));
        this.plan.computeLineDistances();
        this.scene.add(this.plan);
      }

      // Pointing constraints: a cone about the sun (absolute) or the line of sight to the partner
      // (relative) on the owner, and the instrument's body vector, coloured by the margin.
      const pointingConstraints = m.constraints.filter((c) => c.pointing !== undefined);
      this.coneInfo = pointingConstraints.map((c) => {
        const def = m.pointing[c.pointing];
        const theta = (def.angle_deg * Math.PI) / 180;
        // A cone wider than a hemisphere is the narrower one about the opposite axis.
        const flip = theta > Math.PI / 2;
        return { constraint: m.constraints.indexOf(c), def, flip, theta: Math.max(flip ? Math.PI - theta : theta, 0.01) };
      });
      this.cones = new Batch(this.coneInfo.map((c) => coneGeometry(c.theta, 0.9 * u)),
        new THREE.MeshBasicMaterial({ vertexColors: THREE.VertexColors, transparent: true, opacity: 0.32, side: THREE.DoubleSide, depthWrite: false }), false);
      this.cones.mesh.userData = { batch: 'cones' };
      this.scene.add(this.cones.mesh);
      this.initLines(chordPositions, pointingConstraints.length);

      // Lines between pairs closer than 1.5 R.
      this.pairs = lineSegments((n * (n - 1)) / 2, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
      this.pairs.geometry.setDrawRange(0, 0);
      this.scene.add(this.pairs);

      // The plane's ellipses (filled, coloured by margin) and their safety-scaled outlines (dashed).
      this.ellipses = m.ellipses.map((e, k) => {
        const shape = new THREE.Shape(ellipsePoints(e, 1, 64).map((p) => new THREE.Vector2(p.x, p.y)));
        const fill = new THREE.Mesh(new THREE.ShapeGeometry(shape), new THREE.MeshBasicMaterial({ color: COLORS.safe, transparent: true, opacity: 0.55 }));
        fill.position.z = -0.01;
        fill.userData = { pick: { type: 'constraint', index: m.constraints.findIndex((c) => c.ellipse === k) } };
        this.scene.add(fill);
        const outline = new THREE.Line(new THREE.BufferGeometry().setFromPoints(ellipsePoints(e, 1 + m.safety, 96)),
          new THREE.LineDashedMaterial({ color: 0xc8cfdc, dashSize: 0.01 * this.extent, gapSize: 0.006 * this.extent }));
        outline.computeLineDistances();
        this.scene.add(outline);
        return fill;
      });
      this.raycaster = new THREE.Raycaster();
    }

    /** The plain lines in one draw call (SwiftShader spends about a millisecond on any draw call,
        docs/viewer.md "Frame rate"): the trail chords, the trail heads, the workspace box, the body axes
        (X red, Y green, Z blue; none in the top view) and the instrument vectors, in this order, so that
        hiding the trails or the vectors (with the cones) shortens the draw range. */
    initLines(chordPositions, vectors) {
      const n = this.m.names.length, at = {};
      let count = 0;
      for (const [part, size] of [['chords', chordPositions.length / 6], ['heads', n], ['box', 12], ['axes', this.top ? 0 : 3 * n], ['vectors', vectors]]) {
        at[part] = count;
        count += size;
      }
      at.end = count;
      this.lineAt = at;
      this.lineParts = { trails: true, vectors: true };
      this.lines = lineSegments(count, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
      this.lines.frustumCulled = false;
      const pos = this.lines.geometry.attributes.position, col = this.lines.geometry.attributes.color;
      pos.setUsage(THREE.DynamicDrawUsage);
      col.setUsage(THREE.DynamicDrawUsage);
      pos.array.set(chordPositions, 0);
      col.array.set(this.faintChordColors, 0);
      this.passed = 0;
      this.colors.forEach((c, i) => col.array.set([c.r, c.g, c.b, c.r, c.g, c.b], 6 * (at.heads + i)));
      pos.array.set(boxEdges(this.m.workspace.lower, this.m.workspace.upper), 6 * at.box);
      const edge = new THREE.Color(0x4d5a75);
      for (let e = 0; e < 24; ++e) col.array.set([edge.r, edge.g, edge.b], 6 * at.box + 3 * e);
      for (let i = 0; i < (this.top ? 0 : n); ++i)
        [[1, 0.25, 0.25], [0.3, 0.9, 0.3], [0.35, 0.55, 1]].forEach((c, a) => {
          col.array.set(c, 6 * (at.axes + 3 * i + a));
          col.array.set(c, 6 * (at.axes + 3 * i + a) + 3);
        });
      this.scene.add(this.lines);
      this.updateLineRange();
    }

    /** The draw range of the lines: without the trails (chords and heads) or the vectors if hidden. */
    updateLineRange() {
      const at = this.lineAt, first = this.lineParts.trails ? 0 : at.box, last = this.lineParts.vectors ? at.end : at.vectors;
      this.lines.geometry.setDrawRange(2 * first, 2 * (last - first));
    }

    /** Places everything at time t. */
    setTime(t) {
      const m = this.m, n = m.names.length, u = this.unit;
      const t0 = m.times[0], t1 = m.times[m.times.length - 1];
      this.t = Math.min(Math.max(Number(t), t0), t1);
      const [k, s] = locate(m.times, this.t);
      this.k = k;
      this.s = s;
      const p = [0, 0, 0], q = new THREE.Quaternion(), v = new THREE.Vector3();
      const axes = this.lines.geometry.attributes.position.array, axesAt = 6 * this.lineAt.axes;
      this.positions = [];
      this.quaternions = [];
      const lit = new Set(this.selectedSpacecraft());
      for (let i = 0; i < n; ++i) {
        positionAt(m, i, k, s, p);
        attitudeAt(m, i, k, s, q);
        this.positions.push(p.slice());
        this.quaternions.push(q.clone());
        const anchor = this.anchors[i];
        anchor.position.set(p[0], p[1], p[2]);
        anchor.quaternion.copy(q);
        this.bodies.place(i, p, q, lit.has(i) ? 1.3 : 1);
        if (i < this.spheres.count) this.spheres.place(i, p);
        for (let a = 0; a < 3 && !this.top; ++a) {
          v.set(a === 0 ? 1 : 0, a === 1 ? 1 : 0, a === 2 ? 1 : 0).applyQuaternion(q).multiplyScalar(0.8 * u);
          axes.set([p[0], p[1], p[2], p[0] + v.x, p[1] + v.y, p[2] + v.z], axesAt + 18 * i + 6 * a);
        }
      }
      this.lines.geometry.attributes.position.needsUpdate = true;
      this.bodies.commit();
      this.spheres.commit();
      this.updateTrails(k, s);

      this.margins = m.constraints.map((c) => [seriesAt(c.real, k, s), seriesAt(c.safe, k, s)]);
      this.updateCones();
      this.updatePairs();
      this.ellipses.forEach((fill, e) => {
        const c = m.constraints.findIndex((x) => x.ellipse === e);
        const state = c >= 0 ? marginState(...this.margins[c]) : 'none';
        fill.material.color.setHex(this.isSelected('constraint', c) ? 0xffffff : COLORS[state]);
      });
      this.updateHighlight();
      // While playing, the panel follows at 10 Hz: a software compositor repaints every changed element.
      if (!this.playing || !(performance.now() - this.panelAt < 100)) this.updatePanel();
      this.dirty = true;
    }

    /** The trails at interval k, fraction s: the chords passed bright, the rest faint, and the heads. */
    updateTrails(k, s) {
      const u = (k + s) * this.trailSamplesPerStep + 1e-9, at = this.lineAt;
      const pos = this.lines.geometry.attributes.position.array, col = this.lines.geometry.attributes.color;
      const passed = upperBound(this.trailEnds, u);
      if (passed !== this.passed) {
        const lo = Math.min(passed, this.passed), hi = Math.max(passed, this.passed);
        col.array.set((passed > this.passed ? this.chordColors : this.faintChordColors).subarray(6 * lo, 6 * hi), 6 * (at.chords + lo));
        col.needsUpdate = true;
        this.passed = passed;
      }
      this.trailPoints.forEach((t, i) => {
        const j = Math.max(upperBound(t.samples, u) - 1, 0);
        pos.set(t.positions.subarray(3 * j, 3 * j + 3), 6 * (at.heads + i));
        pos.set(this.positions[i], 6 * (at.heads + i) + 3);
      });
    }

    /** The slider, clock, selection text and time marker, at the current time. */
    updatePanel() {
      const m = this.m, t1 = m.times[m.times.length - 1];
      this.panelAt = performance.now();
      $('slider').value = String(this.t);
      const label = m.timeLabel === 't' ? `t = ${this.t.toFixed(2)} s of ${t1.toFixed(2)} s`
        : `${m.timeLabel} ${this.t.toFixed(m.timeLabel === 'waypoint' ? 2 : 3)} of ${t1.toFixed(3)} ${m.timeUnit}`;
      $('clock').textContent = label + ` (step ${this.k + Math.round(this.s)})`;
      this.describeSelection();
      this.drawMarker();
    }

    updateCones() {
      const m = this.m, u = this.unit;
      const vec = this.lines.geometry.attributes.position.array, col = this.lines.geometry.attributes.color.array, at = 6 * this.lineAt.vectors;
      const axis = new THREE.Vector3(), y = new THREE.Vector3(), yUp = new THREE.Vector3(0, 1, 0), turn = new THREE.Quaternion();
      this.coneInfo.forEach(({ constraint, def, flip }, j) => {
        const i = def.spacecraft, p = this.positions[i];
        if (def.inertial_vector) axis.fromArray(def.inertial_vector);
        else axis.fromArray(this.positions[def.target]).sub(new THREE.Vector3().fromArray(p));
        axis.normalize();
        if (flip) axis.negate();
        const state = marginState(...this.margins[constraint]);
        const selected = this.isSelected('constraint', constraint);
        this.cones.place(j, p, turn.setFromUnitVectors(yUp, axis), 1);
        this.cones.color(j, selected ? lighter(COLORS[state], 0.55) : COLORS[state]);
        y.fromArray(def.body_vector).applyQuaternion(this.quaternions[i]).multiplyScalar(1.25 * u);
        vec.set([p[0], p[1], p[2], p[0] + y.x, p[1] + y.y, p[2] + y.z], at + 6 * j);
        const color = new THREE.Color(selected ? 0xffffff : COLORS[state]);
        col.set([color.r, color.g, color.b, color.r, color.g, color.b], at + 6 * j);
      });
      this.lines.geometry.attributes.position.needsUpdate = true;
      this.lines.geometry.attributes.color.needsUpdate = true;
      this.cones.commit();
    }

    updatePairs() {
      const m = this.m, R = m.radius;
      if (!(R > 0)) return;
      const pos = this.pairs.geometry.attributes.position.array, col = this.pairs.geometry.attributes.color.array;
      let j = 0;
      for (let a = 0; a < this.positions.length; ++a)
        for (let b = a + 1; b < this.positions.length; ++b) {
          const p = this.positions[a], q = this.positions[b];
          const d = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
          if (d >= 1.5 * R) continue;
          pos.set([...p, ...q], 6 * j);
          const c = new THREE.Color(d < R ? COLORS.violated : d < R * (1 + m.safety) ? COLORS.amber : 0xd9d27a);
          col.set([c.r, c.g, c.b, c.r, c.g, c.b], 6 * j);
          ++j;
        }
      this.closePairs = j;
      this.pairs.geometry.setDrawRange(0, 2 * j);
      this.pairs.geometry.attributes.position.needsUpdate = true;
      this.pairs.geometry.attributes.color.needsUpdate = true;
    }

    isSelected(type, index) {
      return this.selected !== null && this.selected.type === type && this.selected.index === index;
    }

    /** Spacecraft the selection involves: the one selected, or the constraint's. */
    selectedSpacecraft() {
      if (!this.selected) return [];
      if (this.selected.type === 'spacecraft') return [this.selected.index];
      const c = this.m.constraints[this.selected.index];
      if (!c) return [];
      if (c.pointing !== undefined) {
        const def = this.m.pointing[c.pointing];
        return def.target !== undefined ? [def.spacecraft, def.target] : [def.spacecraft];
      }
      return c.spacecraft;
    }

    updateHighlight() {
      const lit = new Set(this.selectedSpacecraft());
      for (let i = 0; i < this.bodies.count; ++i) this.bodies.color(i, lit.has(i) ? lighter(this.colors[i].getHex(), 0.45) : this.colors[i].getHex());
    }

    describeSelection() {
      const box = $('selection');
      const s = this.selected;
      if (!s) {
        box.textContent = 'Click a spacecraft, a cone or a curve to highlight it.';
        return;
      }
      if (s.type === 'spacecraft') {
        const own = this.m.constraints.filter((c) => c.spacecraft.includes(s.index));
        const worst = own.reduce((w, c) => (w === null || c.minMargin < w.minMargin ? c : w), null);
        box.textContent = `${this.m.names[s.index]}: ${own.length} constraints` +
          (worst ? `; its worst, ${worst.name}, ${worst.minMargin.toPrecision(3)} at ${this.m.timeLabel} ${worst.minTime.toFixed(2)}` : '');
      } else {
        const c = this.m.constraints[s.index], [real, safe] = this.margins[s.index];
        box.textContent = `${c.name} (${c.kind}): margin now ${real.toPrecision(3)} (safe ${safe.toPrecision(3)}), ` +
          `${marginState(real, safe)}; lowest ${c.minMargin.toPrecision(3)} at ${this.m.timeLabel} ${c.minTime.toFixed(2)}`;
      }
      Array.from($('worst').children).forEach((li) => li.classList.toggle('selected', this.isSelected('constraint', Number(li.dataset.index))));
    }

    select(type, index) {
      this.selected = type === null || index < 0 ? null : { type, index };
      this.drawPlot();
      this.setTime(this.t);
    }

    // ---------------------------------------------------------------- the panel

    initPanel() {
      const m = this.m, s = m.summary;
      document.title = `${m.scenario}: ompl_formation viewer`;
      $('title').textContent = m.scenario;
      $('view-title').textContent = this.top ? 'top view (x right, y up)' : '3D view: drag to orbit, wheel to zoom, right-drag to pan';
      const fmt = (v) => (v === undefined || v === null ? '\u2014' : typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toPrecision(6)) : String(v));
      const rows = [
        ['kind', s.kind || m.kind], ['spacecraft', m.kind === 'plane' ? '\u2014' : m.names.length],
        ['constraints', first(s.num_constraints, m.constraints.length)], ['planner', s.planner],
        ['status', s.status], ['solved', s.solved], ['planning time, s', s.planning_time_s],
        ['path length', s.path_length], ['path min margin', s.min_margin], ['smoother', s.smoother],
        ['dynamics', s.dynamics], ['cost', s.cost], ['cost before', s.cost_before], ['cost after', s.cost_after],
        ['cost lower bound', s.cost_lower_bound], ['certified margin', s.min_margin_certified],
        ['smoother status', s.smoother_status], ['steps \u00d7 dt', s.num_steps !== undefined ? `${s.num_steps} \u00d7 ${fmt(s.time_step_s)} s` : null],
      ];
      const table = $('summary');
      rows.forEach(([k, v]) => {
        const tr = table.insertRow();
        tr.insertCell().textContent = k;
        tr.insertCell().textContent = fmt(v);
      });
      m.notes.forEach((n) => {
        const li = document.createElement('li');
        li.textContent = n;
        $('notes').appendChild(li);
      });
      const worst = m.constraints.map((c, k) => k).sort((a, b) => m.constraints[a].minMargin - m.constraints[b].minMargin).slice(0, 8);
      worst.forEach((k) => {
        const c = m.constraints[k], li = document.createElement('li');
        li.dataset.index = String(k);
        li.textContent = `${c.name}: ${c.minMargin.toPrecision(3)} at ${m.timeLabel} ${c.minTime.toFixed(2)}`;
        li.addEventListener('click', () => this.select('constraint', this.isSelected('constraint', k) ? -1 : k));
        $('worst').appendChild(li);
      });
      const sw = (c) => `<span class="swatch" style="background:${CSS(c)}"></span>`;
      $('legend').innerHTML = [
        `${sw(COLORS.safe)}margin safe ${sw(COLORS.amber)}within the safety margin ${sw(COLORS.violated)}violated`,
        this.top ? 'ellipses filled by their margin; dashed: scaled by 1 + s (safety margin)'
          : 'cone: where an instrument must (stay inside) or must not (stay outside) point, about the sun or the line of sight to the partner; the line from the spacecraft is the instrument',
        this.top ? '' : 'body axes: X red, Y green, Z blue; faint discs: the spheres of radius R/2 (two touch at the collision distance R); yellow line: a pair closer than 1.5 R',
        'solid line: the trajectory (bright where flown); dashed: the planned path' +
          (!this.planIsTrail ? '' : this.planIsTrail === m.names.length ? ' (here the plan is the trajectory: drawn once, solid)'
            : ` (the plan of ${this.planIsTrail} spacecraft is their trajectory: drawn once, solid)`),
        this.m.constraints.some((c) => c.kind === 'collision') ? 'margins: pointing in cosine units, collision in length units (plotted to 2 R)' : '',
      ].filter((x) => x).map((x) => `<div>${x}</div>`).join('');
      this.groups = [];
      const kinds = [['pointing', 'pointing (cos)'], ['ellipse', 'ellipses'], ['collision', 'collision (length)']];
      for (const [kind, title] of kinds) {
        const list = m.constraints.map((c, k) => k).filter((k) => m.constraints[k].kind === kind);
        if (list.length) this.groups.push({ kind, title, list });
      }
      const plot = $('plot-marker');
      plot.addEventListener('click', (e) => this.pickCurve(e));
      new ResizeObserver(() => { this.drawPlot(); this.drawMarker(); }).observe($('plot-box'));
      this.drawPlot();
    }

    /** Plot rectangles of the groups, in CSS pixels, with their margin ranges (cached until a resize). */
    layout() {
      const box = $('plot-box');
      const key = `${box.clientWidth}x${box.clientHeight}`;
      if (this.layoutKey !== key) {
        this.layoutKey = key;
        this.rects = this.computeLayout();
      }
      return this.rects;
    }

    computeLayout() {
      const box = $('plot-box'), w = box.clientWidth, h = box.clientHeight;
      const g = Math.max(this.groups.length, 1), gap = 20, left = 46, right = 8, top = 14;
      const each = (h - top - 18 - gap * (g - 1)) / g;
      return this.groups.map((grp, j) => {
        const m = this.m, list = grp.list;
        let lo = 0, hi = -Infinity;
        for (const k of list) for (const v of m.constraints[k].real) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
        if (grp.kind === 'collision' && m.radius > 0) hi = Math.min(hi, 2 * m.radius);
        if (!(hi > lo)) hi = lo + 1;
        const pad = 0.05 * (hi - lo), t0 = m.times[0], t1 = m.times[m.times.length - 1];
        const r = { grp, x: left, y: top + j * (each + gap), w: w - left - right, h: each, lo: lo - pad, hi: hi + pad };
        // Page pixels of a time and of a margin (clamped to the plot).
        r.X = (t) => r.x + ((t - t0) / Math.max(t1 - t0, 1e-12)) * r.w;
        r.Y = (v) => r.y + r.h - ((Math.min(Math.max(v, r.lo), r.hi) - r.lo) / (r.hi - r.lo)) * r.h;
        return r;
      });
    }

    /** The cleared 2D context of one of the panel's stacked canvases, sized to the plot box. */
    canvas(id) {
      const canvas = $(id), box = $('plot-box'), dpr = window.devicePixelRatio || 1;
      if (canvas.width !== Math.round(box.clientWidth * dpr) || canvas.height !== Math.round(box.clientHeight * dpr)) {
        canvas.width = Math.round(box.clientWidth * dpr);
        canvas.height = Math.round(box.clientHeight * dpr);
      }
      const ctx = canvas.getContext('2d');
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.clearRect(0, 0, box.clientWidth, box.clientHeight);
      return ctx;
    }

    drawPlot() {
      const ctx = this.canvas('plot'), box = $('plot-box'), m = this.m;
      if (!this.groups.length) {
        ctx.fillStyle = '#6b7385';
        ctx.fillText('no constraint margins in these result files', 10, 20);
        return;
      }
      const lit = new Set(this.selectedSpacecraft());
      for (const r of this.layout()) {
        const { X, Y } = r;
        ctx.strokeStyle = '#c9ced8';
        ctx.strokeRect(r.x, r.y, r.w, r.h);
        ctx.fillStyle = '#1d2330';
        ctx.font = '11px system-ui, sans-serif';
        ctx.fillText(r.grp.title, r.x + 4, r.y - 3);
        ctx.fillStyle = '#5b6474';
        ctx.textAlign = 'right';
        ctx.fillText(r.hi.toPrecision(2), r.x - 3, r.y + 9);
        ctx.fillText(r.lo.toPrecision(2), r.x - 3, r.y + r.h);
        if (Math.abs(Y(0) - r.y) > 18 && Math.abs(Y(0) - r.y - r.h) > 14) ctx.fillText('0', r.x - 3, Y(0) + 4);
        ctx.textAlign = 'left';
        ctx.strokeStyle = CSS(COLORS.violated);
        ctx.setLineDash([4, 3]);
        ctx.beginPath(); ctx.moveTo(r.x, Y(0)); ctx.lineTo(r.x + r.w, Y(0)); ctx.stroke();
        ctx.setLineDash([]);
        const worst = r.grp.list.reduce((w, k) => (w < 0 || m.constraints[k].minMargin < m.constraints[w].minMargin ? k : w), -1);
        const curve = (k) => {
          const c = m.constraints[k];
          ctx.beginPath();
          for (let j = 0; j < c.real.length; ++j) (j ? ctx.lineTo : ctx.moveTo).call(ctx, X(m.times[j]), Y(c.real[j]));
          ctx.stroke();
        };
        ctx.lineWidth = 1;
        ctx.strokeStyle = 'rgba(90, 110, 150, 0.35)';
        const emphasised = [];
        for (const k of r.grp.list) {
          const c = m.constraints[k];
          const mine = this.isSelected('constraint', k) || (this.selected && this.selected.type === 'spacecraft' && c.spacecraft.some((i) => lit.has(i)));
          if (mine || k === worst) emphasised.push(k); else curve(k);
        }
        for (const k of emphasised) {
          const selected = this.isSelected('constraint', k) || (this.selected && this.selected.type === 'spacecraft');
          ctx.lineWidth = selected ? 2.5 : 2;
          ctx.strokeStyle = selected ? '#1f5fd6' : CSS(COLORS.violated);
          curve(k);
        }
        if (worst >= 0) {
          ctx.fillStyle = CSS(COLORS.violated);
          ctx.fillText(`worst: ${m.constraints[worst].name}`, r.x + r.w - ctx.measureText(`worst: ${m.constraints[worst].name}`).width - 4, r.y - 3);
        }
        ctx.lineWidth = 1;
      }
      ctx.fillStyle = '#5b6474';
      ctx.fillText(m.timeLabel === 't' ? 'time, s' : m.timeLabel === 's' ? 'path length' : 'waypoint', 46, box.clientHeight - 3);
    }

    drawMarker() {
      const ctx = this.canvas('plot-marker');
      ctx.strokeStyle = '#111';
      for (const r of this.layout()) {
        const x = r.X(this.t);
        ctx.beginPath(); ctx.moveTo(x, r.y); ctx.lineTo(x, r.y + r.h); ctx.stroke();
      }
    }

    /** Selects the curve nearest to a click on the plot, at the clicked time. */
    pickCurve(e) {
      const box = $('plot-box').getBoundingClientRect(), px = e.clientX - box.left, py = e.clientY - box.top;
      const m = this.m, t0 = m.times[0], t1 = m.times[m.times.length - 1];
      for (const r of this.layout()) {
        if (px < r.x || px > r.x + r.w || py < r.y - 4 || py > r.y + r.h + 4) continue;
        const [k, s] = locate(m.times, t0 + ((px - r.x) / r.w) * (t1 - t0));
        let best = -1, bestD = 8;
        for (const c of r.grp.list) {
          const y = r.Y(seriesAt(m.constraints[c].real, k, s));
          if (Math.abs(y - py) < bestD) { bestD = Math.abs(y - py); best = c; }
        }
        this.select(best >= 0 ? 'constraint' : null, best);
        return;
      }
    }

    // ---------------------------------------------------------------- controls

    initControls() {
      const m = this.m, t0 = m.times[0], t1 = m.times[m.times.length - 1];
      const slider = $('slider');
      slider.min = String(t0);
      slider.max = String(t1);
      slider.addEventListener('input', () => this.setTime(Number(slider.value)));
      $('play').addEventListener('click', () => (this.playing ? this.pause() : this.play()));
      $('step-forward').addEventListener('click', () => this.step(1));
      $('step-back').addEventListener('click', () => this.step(-1));
      $('reset-view').addEventListener('click', () => this.resetView());
      $('save-png').addEventListener('click', () => this.savePng());
      // Speeds in units of the time axis per second; the default plays the whole motion in about 20 s.
      const speeds = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500];
      const wanted = (t1 - t0) / 20;
      this.speed = speeds.reduce((a, b) => (Math.abs(Math.log(b / wanted)) < Math.abs(Math.log(a / wanted)) ? b : a));
      const select = $('speed');
      speeds.forEach((v) => select.add(new Option(`\u00d7${v}`, String(v), false, v === this.speed)));
      select.addEventListener('change', () => { this.speed = Number(select.value); });
      const show = (id, layers) => $(id).addEventListener('change', (e) => layers.forEach((l) => this.setLayer(l, e.target.checked)));
      show('show-cones', ['cones', 'vectors']);
      show('show-spheres', ['spheres', 'pairs']);
      show('show-trails', ['trails']);
      show('show-plan', ['plan']);
      window.addEventListener('keydown', (e) => {
        if (e.target.tagName === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
        if (e.key === ' ') { e.preventDefault(); this.playing ? this.pause() : this.play(); }
        if (e.key === 'ArrowRight') this.step(1);
        if (e.key === 'ArrowLeft') this.step(-1);
      });
      const canvas = this.renderer.domElement;
      let down = null;
      canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
      canvas.addEventListener('pointerup', (e) => {
        if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) this.pick(e);
        down = null;
      });
    }

    pick(e) {
      const r = this.renderer.domElement.getBoundingClientRect();
      const ndc = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
      this.raycaster.setFromCamera(ndc, this.camera);
      this.cones.geometry.computeBoundingSphere();
      const targets = [...this.anchors, ...(this.cones.mesh.visible ? [this.cones.mesh] : []), ...this.ellipses];
      const what = (h) => (h.object === this.cones.mesh ? { type: 'constraint', index: this.coneInfo[this.cones.instanceOf(h.faceIndex)].constraint } : h.object.userData.pick);
      // A spacecraft wins over a cone in front of it: the cones sit on the spacecraft.
      const hit = this.raycaster.intersectObjects(targets, false)
        .sort((a, b) => (what(a).type === 'spacecraft' ? 0 : 1) - (what(b).type === 'spacecraft' ? 0 : 1) || a.distance - b.distance)[0];
      if (!hit) { this.select(null, -1); return; }
      const p = what(hit);
      this.select(this.isSelected(p.type, p.index) ? null : p.type, p.index);
    }

    play() {
      if (this.t >= this.m.times[this.m.times.length - 1]) this.setTime(this.m.times[0]);
      this.playing = true;
      this.lastTick = null;
      $('play').textContent = 'Pause';
    }

    pause() {
      this.playing = false;
      $('play').textContent = 'Play';
      this.updatePanel();
    }

    /** Moves to the next (+1) or previous (-1) time point. */
    step(direction) {
      this.pause();
      const times = this.m.times, eps = 1e-9 * Math.max(1, Math.abs(times[times.length - 1]));
      let k = direction > 0 ? times.findIndex((x) => x > this.t + eps) : -1;
      if (direction < 0) for (let j = times.length - 1; j >= 0; --j) if (times[j] < this.t - eps) { k = j; break; }
      if (k >= 0) this.setTime(times[k]);
    }

    advance(now) {
      if (!this.playing) return;
      if (this.lastTick !== null) {
        const t1 = this.m.times[this.m.times.length - 1];
        const t = this.t + ((now - this.lastTick) / 1000) * this.speed;
        this.setTime(t >= t1 ? this.m.times[0] + ((t - this.m.times[0]) % Math.max(t1 - this.m.times[0], 1e-12)) : t);
      }
      this.lastTick = now;
    }

    /** The scene's objects by kind (what setLayer toggles): an object, null (none in this result) or
        the name of a part of the lines (trails, vectors), which are drawn in one call with the box and
        the axes ('lines'). */
    layers() {
      return { bodies: this.bodies.mesh, spheres: this.spheres.mesh, pairs: this.pairs, cones: this.cones.mesh,
        plan: this.plan || null, lines: this.lines, trails: 'trails', vectors: 'vectors' };
    }

    setLayer(name, visible) {
      const o = this.layers()[name];
      if (o === undefined) throw new Error(`setLayer: expected one of ${Object.keys(this.layers()).join(', ')}, got ${name}`);
      if (typeof o === 'string') {
        this.lineParts[o] = Boolean(visible);
        this.updateLineRange();
      } else if (o) o.visible = Boolean(visible);
      this.dirty = true;
    }

    savePng() {
      this.renderer.render(this.scene, this.camera);
      const a = document.createElement('a');
      a.href = this.renderer.domElement.toDataURL('image/png');
      a.download = `${this.m.scenario}_t${this.t.toFixed(2)}.png`;
      document.body.appendChild(a);
      a.click();
      a.remove();
    }
  }

  // ---------------------------------------------------------------- start, and the test API

  function showError(message) {
    errors.push(message);
    console.error(message);
    const box = document.createElement('div');
    box.id = 'error';
    box.textContent = 'The viewer could not start: ' + message;
    document.body.appendChild(box);
  }

  let viewer = null;
  try {
    viewer = new Viewer(buildMotion(JSON.parse($('view-data').textContent)));
  } catch (e) {
    showError(String(e && e.stack ? e.stack : e));
  }

  /** The test and scripting API (docs/viewer.md). */
  window.viewer = {
    /** Errors seen so far (uncaught exceptions, a failed start). */
    errors: () => errors.slice(),
    /** Frames rendered since the start. */
    frameCount: () => (viewer ? viewer.frames : 0),
    /** 'top' (the plane) or '3d'. */
    view: () => (viewer && viewer.top ? 'top' : '3d'),
    /** The time points of the result. */
    times: () => (viewer ? Array.from(viewer.m.times) : []),
    getTime: () => (viewer ? viewer.t : NaN),
    /** Places everything at time t (clamped to the motion) at once. */
    setTime: (t) => viewer.setTime(t),
    /** The drawn spacecraft centres [[x, y, z], ...] and attitudes [[x, y, z, w], ...]. */
    spacecraftPositions: () => viewer.anchors.map((b) => [b.position.x, b.position.y, b.position.z]),
    spacecraftAttitudes: () => viewer.anchors.map((b) => [b.quaternion.x, b.quaternion.y, b.quaternion.z, b.quaternion.w]),
    names: () => viewer.m.names.slice(),
    /** Where spacecraft i is drawn on the page, [x, y] in CSS pixels (for clicks). */
    screenPosition: (i) => {
      const v = viewer.anchors[i].position.clone().project(viewer.camera), r = viewer.renderer.domElement.getBoundingClientRect();
      return [r.left + ((v.x + 1) / 2) * r.width, r.top + ((1 - v.y) / 2) * r.height];
    },
    /** The drawn trail of spacecraft i: its points [[x, y, z], ...] (the chords between them stay within
        tolerance of the motion). */
    trail: (i) => ({ points: Array.from({ length: viewer.trailPoints[i].positions.length / 3 },
      (_, j) => Array.from(viewer.trailPoints[i].positions.subarray(3 * j, 3 * j + 3))), tolerance: viewer.trailTolerance }),
    /** What the result files lacked (also listed in the page). */
    notes: () => viewer.m.notes.slice(),
    /** The drawn workspace box, collision radius and safety fraction. */
    geometry: () => ({ workspace: viewer.m.workspace, collisionRadius: viewer.m.radius, safetyMargin: viewer.m.safety }),
    /** Counts of what is drawn: cones, constraints, close pairs, ellipses, spheres, the line segments of
        the trails (without the heads) and of the plan, and the spacecraft whose plan is their trajectory
        (drawn once, as the trail). */
    counts: () => ({ spacecraft: viewer.anchors.length, cones: viewer.cones.count, constraints: viewer.m.constraints.length,
      closePairs: viewer.closePairs || 0, ellipses: viewer.ellipses.length, spheres: viewer.spheres.count,
      trailChords: viewer.trailEnds.length, planChords: viewer.plan ? viewer.plan.geometry.attributes.position.count / 2 : 0,
      planIsTrail: viewer.planIsTrail }),
    /** Margin states of the constraints at the current time ('safe' | 'amber' | 'violated'). */
    marginStates: () => viewer.margins.map((x) => marginState(...x)),
    select: (type, index) => viewer.select(type, index),
    selection: () => (viewer.selected ? { ...viewer.selected, spacecraft: viewer.selectedSpacecraft() } : null),
    play: () => viewer.play(),
    pause: () => viewer.pause(),
    setSpeed: (v) => { viewer.speed = v; },
    /** Shows or hides one kind of object (for benchmarks/viewer_fps.mjs): one of layerNames(). */
    setLayer: (name, visible) => viewer.setLayer(name, visible),
    layerNames: () => Object.keys(viewer.layers()),
    /** Plays for ms milliseconds and resolves to the frames per second rendered meanwhile. */
    measureFps: (ms) => new Promise((resolve) => {
      viewer.play();
      const start = performance.now(), f0 = viewer.frames;
      setTimeout(() => resolve((1000 * (viewer.frames - f0)) / (performance.now() - start)), ms);
    }),
  };
})();
