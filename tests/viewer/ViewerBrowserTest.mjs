// view.html in a real browser (issue 17): formation-plan writes it from real runs (a smoothed 3-spacecraft
// maneuver with absolute and relative cones and collisions, the 2D narrow passage) and formation-view
// from a result stripped of the fields older writers lacked; headless chromium loads each page, waits for
// the first frames, checks that nothing failed or went to the network, compares the drawn spacecraft with
// trajectory.json at a point and between points (the zoh motion r + v t + T t^2 / 2 of Eq. 2.6 with held
// force), clicks, steps, and checks that a screenshot is not blank.
// Run by ctest (tests/viewer/CMakeLists.txt) with FORMATION_PLAN, FORMATION_VIEW, FORMATION_SOURCE_DIR,
// VIEWER_WORK_DIR and VIEWER_NODE_MODULES set.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launch, openViewer } from './browser.mjs';

const env = (name) => {
  if (!process.env[name]) throw new Error(`${name} is not set`);
  return process.env[name];
};
const work = env('VIEWER_WORK_DIR');
const scenarios = path.join(env('FORMATION_SOURCE_DIR'), 'scenarios');
fs.mkdirSync(work, { recursive: true });
const readJson = (file) => JSON.parse(fs.readFileSync(file, 'utf8'));

function plan(name, args = []) {
  const out = path.join(work, name);
  fs.rmSync(out, { recursive: true, force: true });
  execFileSync(env('FORMATION_PLAN'), [path.join(scenarios, `${name}.yaml`), '--out', out, '--quiet', ...args]);
  assert.ok(fs.existsSync(path.join(out, 'view.html')), `formation-plan wrote no ${out}/view.html`);
  return out;
}

let browser;
before(async () => { browser = await launch(); });
after(async () => { if (browser) await browser.close(); });

/** Counts the pixels of a PNG that differ from the background colour, decoded by the browser itself. */
async function litPixels(png, region) {
  const page = await browser.newPage();
  try {
    return await page.evaluate(async ([data, r]) => {
      const image = new Image();
      image.src = 'data:image/png;base64,' + data;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = r.width;
      canvas.height = r.height;
      const ctx = canvas.getContext('2d');
      ctx.drawImage(image, -r.x, -r.y);
      const px = ctx.getImageData(0, 0, r.width, r.height).data;
      let lit = 0;
      const colours = new Set();
      for (let k = 0; k < px.length; k += 4) {
        // The scene's clear colour is #0f1420.
        if (Math.abs(px[k] - 0x0f) + Math.abs(px[k + 1] - 0x14) + Math.abs(px[k + 2] - 0x20) > 40) lit++;
        colours.add((px[k] << 16) | (px[k + 1] << 8) | px[k + 2]);
      }
      return { lit, total: px.length / 4, colours: colours.size };
    }, [png.toString('base64'), region]);
  } finally {
    await page.close();
  }
}

/** Distance of point p from the segment a b (3-vectors). */
function distanceToSegment(p, a, b) {
  const d = [0, 1, 2].map((c) => b[c] - a[c]), e = [0, 1, 2].map((c) => p[c] - a[c]);
  const dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const f = dd > 0 ? Math.min(Math.max((e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / dd, 0), 1) : 0;
  return Math.hypot(e[0] - f * d[0], e[1] - f * d[1], e[2] - f * d[2]);
}

/** Screenshot of the 3D view: not blank (a few percent of its pixels drawn, many colours). */
async function assertDrawn(page, file) {
  const box = await page.locator('#scene canvas').boundingBox();
  const region = { x: Math.round(box.x), y: Math.round(box.y), width: Math.round(box.width), height: Math.round(box.height) };
  const png = await page.screenshot({ path: file });
  const { lit, total, colours } = await litPixels(png, region);
  assert.ok(lit > 0.01 * total, `only ${lit} of ${total} pixels of the 3D view are drawn (${file})`);
  assert.ok(colours > 50, `only ${colours} colours in the 3D view (${file})`);
}

test('a smoothed formation result: positions at and between points, cones, clicks, steps', async () => {
  const dir = plan('coupled_maneuver');
  const traj = readJson(path.join(dir, 'trajectory.json'));
  assert.equal(readJson(path.join(dir, 'summary.json')).dynamics, 'zoh');
  const { page, problems } = await openViewer(browser, path.join(dir, 'view.html'));
  assert.deepEqual(await page.evaluate(() => window.viewer.errors()), []);
  assert.equal(await page.evaluate(() => window.viewer.view()), '3d');
  assert.deepEqual(await page.evaluate(() => window.viewer.names()), traj.spacecraft.map((s) => s.name));
  assert.deepEqual(await page.evaluate(() => window.viewer.times()), traj.time);
  // coupled_maneuver: 7 pointing constraints (cones) and 3 collision pairs.
  const counts = await page.evaluate(() => window.viewer.counts());
  assert.equal(counts.cones, traj.pointing.length);
  assert.equal(counts.cones, 7);
  assert.equal(counts.constraints, traj.constraints.length);
  assert.equal(counts.spheres, 3);
  // Smoothed, the plans differ from the trajectories (but for a spacecraft whose plan and trajectory are
  // the same straight line): both drawn.
  assert.ok(counts.planIsTrail < traj.spacecraft.length);
  assert.ok(counts.planChords > 0);
  assert.deepEqual(await page.evaluate(() => window.viewer.notes()), []);

  // The drawn trails (chords of the curved zoh motion, simplified) pass within their tolerance of every
  // point of the file, and the tolerance is a small fraction of the motion.
  for (let i = 0; i < traj.spacecraft.length; ++i) {
    const { points, tolerance } = await page.evaluate((j) => window.viewer.trail(j), i);
    assert.ok(tolerance > 0 && tolerance < 1e-2 * Math.max(...traj.spacecraft.flatMap((s) => s.position.flat().map(Math.abs))));
    for (const r of traj.spacecraft[i].position) {
      const d = Math.min(...points.slice(1).map((b, j) => distanceToSegment(r, points[j], b)));
      assert.ok(d <= tolerance * (1 + 1e-9), `${traj.spacecraft[i].name} at ${r}: ${d} from its trail (tolerance ${tolerance})`);
    }
  }

  // At a time point the drawn centres and attitudes are the file's.
  const k = Math.floor(traj.num_steps / 3);
  await page.evaluate((t) => window.viewer.setTime(t), traj.time[k]);
  const at = await page.evaluate(() => [window.viewer.spacecraftPositions(), window.viewer.spacecraftAttitudes()]);
  traj.spacecraft.forEach((s, i) => {
    for (let c = 0; c < 3; ++c) assert.ok(Math.abs(at[0][i][c] - s.position[k][c]) < 1e-9, `${s.name} position at step ${k}`);
    const dot = at[1][i].reduce((sum, v, c) => sum + v * s.attitude[k][c], 0);
    assert.ok(Math.abs(Math.abs(dot) - 1) < 1e-9, `${s.name} attitude at step ${k}`);
  });
  // Between two points, the motion of the held force: r + v tau + T tau^2 / 2 (unit mass, Eq. 2.6).
  // The step with the largest force, where the motion is farthest from a straight line.
  const thrust = (n) => Math.max(...traj.spacecraft.map((s) => Math.hypot(...s.force[n])));
  let j = 0;
  for (let n = 1; n < traj.num_steps; ++n) if (thrust(n) > thrust(j)) j = n;
  const tau = 0.37 * traj.time_step;
  // The drawn point must not be the chord's: tau (dt - tau) |T| / 2 away from it.
  assert.ok((0.5 * tau * (traj.time_step - tau) * thrust(j)) > 1e-4, 'no step with a force to check the curve on');
  await page.evaluate((t) => window.viewer.setTime(t), traj.time[j] + tau);
  const between = await page.evaluate(() => window.viewer.spacecraftPositions());
  traj.spacecraft.forEach((s, i) => {
    for (let c = 0; c < 3; ++c) {
      const expected = s.position[j][c] + s.velocity[j][c] * tau + 0.5 * s.force[j][c] * tau * tau;
      assert.ok(Math.abs(between[i][c] - expected) < 1e-7, `${s.name} between steps ${j} and ${j + 1}: ${between[i][c]} vs ${expected}`);
    }
  });

  // The margin colours at a point follow the file's margins.
  await page.evaluate((t) => window.viewer.setTime(t), traj.time[k]);
  const states = await page.evaluate(() => window.viewer.marginStates());
  traj.constraints.forEach((c, n) => {
    const expected = c.true_margin[k] < 0 ? 'violated' : c.safe_margin[k] < 0 ? 'amber' : 'safe';
    assert.equal(states[n], expected, `${c.name} at step ${k}`);
  });

  // Clicking a spacecraft selects it; clicking it again clears the selection (at the time point k,
  // where the spacecraft are apart on screen).
  await page.evaluate((t) => window.viewer.setTime(t), traj.time[k]);
  const [x, y] = await page.evaluate(() => window.viewer.screenPosition(1));
  await page.mouse.click(x, y);
  const selected = await page.evaluate(() => window.viewer.selection());
  assert.equal(selected && selected.type, 'spacecraft');
  assert.equal(selected.index, 1);
  // Selecting a constraint highlights its spacecraft too (the cone's owner and partner).
  const relative = traj.pointing.findIndex((p) => p.target !== undefined);
  const constraint = traj.constraints.findIndex((c) => c.name === traj.pointing[relative].name);
  await page.evaluate((n) => window.viewer.select('constraint', n), constraint);
  assert.deepEqual((await page.evaluate(() => window.viewer.selection())).spacecraft,
    [traj.pointing[relative].spacecraft, traj.pointing[relative].target]);

  // The first row of the worst list is the constraint with the lowest margin of the file; clicking it
  // selects that constraint (from no selection: a click on the selected row clears it).
  await page.evaluate(() => window.viewer.select(null, -1));
  const lowest = traj.constraints.map((c) => Math.min(...c.true_margin));
  const worst = lowest.indexOf(Math.min(...lowest));
  await page.click('#worst li:first-child');
  assert.deepEqual(await page.evaluate(() => { const s = window.viewer.selection(); return [s.type, s.index]; }),
    ['constraint', worst]);

  // One step forward from a time point lands on the next one; play moves time on.
  await page.evaluate((t) => window.viewer.setTime(t), traj.time[k]);
  await page.click('#step-forward');
  assert.equal(await page.evaluate(() => window.viewer.getTime()), traj.time[k + 1]);
  await page.click('#step-back');
  await page.click('#step-back');
  assert.equal(await page.evaluate(() => window.viewer.getTime()), traj.time[k - 1]);
  await page.click('#play');
  const frames = await page.evaluate(() => window.viewer.frameCount());
  await page.waitForFunction((f) => window.viewer.frameCount() > f + 5, frames);
  assert.ok((await page.evaluate(() => window.viewer.getTime())) !== traj.time[k - 1], 'play did not move time');
  await page.click('#play');

  await assertDrawn(page, path.join(dir, 'screenshot.png'));
  // Save PNG downloads the 3D view at the current time, drawn.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-png')]);
  const t = await page.evaluate(() => window.viewer.getTime());
  assert.equal(download.suggestedFilename(), `coupled_maneuver_t${t.toFixed(2)}.png`);
  const saved = fs.readFileSync(await download.path());
  assert.equal(saved.subarray(1, 4).toString(), 'PNG');
  const box = await page.locator('#scene canvas').boundingBox();
  const { lit, total } = await litPixels(saved, { x: 0, y: 0, width: Math.round(box.width), height: Math.round(box.height) });
  assert.ok(lit > 0.01 * total, `the saved PNG has ${lit} of ${total} pixels drawn`);
  assert.deepEqual(problems, []);
  assert.deepEqual(await page.evaluate(() => window.viewer.errors()), []);
  await page.close();
});

test('a 2D plane result draws in a top view along its path', async () => {
  const dir = plan('narrow_passage_2d');
  const pathJson = readJson(path.join(dir, 'path.json'));
  const { page, problems } = await openViewer(browser, path.join(dir, 'view.html'));
  assert.equal(await page.evaluate(() => window.viewer.view()), 'top');
  assert.equal((await page.evaluate(() => window.viewer.counts())).ellipses, 2);
  // The plane's time axis is the length along the path: its end is the goal, its second point the waypoint.
  const times = await page.evaluate(() => window.viewer.times());
  const w = pathJson.waypoints;
  assert.ok(Math.abs(times[1] - Math.hypot(w[1][0] - w[0][0], w[1][1] - w[0][1])) < 1e-12);
  for (const n of [1, w.length - 1]) {
    await page.evaluate((t) => window.viewer.setTime(t), times[n]);
    const [p] = await page.evaluate(() => window.viewer.spacecraftPositions());
    assert.ok(Math.abs(p[0] - w[n][0]) < 1e-12 && Math.abs(p[1] - w[n][1]) < 1e-12, `waypoint ${n}`);
  }
  await assertDrawn(page, path.join(dir, 'screenshot.png'));
  assert.deepEqual(problems, []);
  assert.deepEqual(await page.evaluate(() => window.viewer.errors()), []);
  await page.close();
});

test('formation-view regenerates the page of a result written before the files carried their geometry', async () => {
  const dir = plan('crossing_8', ['--smoother', 'none']);
  // What the writers wrote before issue 17: no workspace, collision radius or safety fraction.
  for (const name of ['trajectory.json', 'path.json']) {
    const json = readJson(path.join(dir, name));
    delete json.workspace;
    delete json.collision_radius;
    delete json.safety_margin;
    fs.writeFileSync(path.join(dir, name), JSON.stringify(json));
  }
  fs.rmSync(path.join(dir, 'view.html'));
  execFileSync(env('FORMATION_VIEW'), [dir], { stdio: 'pipe' });
  const { page, problems } = await openViewer(browser, path.join(dir, 'view.html'));
  // The geometry came from the scenario file summary.json names.
  assert.deepEqual(await page.evaluate(() => window.viewer.geometry()),
    { workspace: { lower: [-15, -15, -15], upper: [15, 15, 15] }, collisionRadius: 3.5, safetyMargin: 0.02 });
  const counts = await page.evaluate(() => window.viewer.counts());
  assert.equal(counts.spheres, 8);
  // A plan-only result: every plan is its trajectory, drawn once (as the trail).
  assert.equal(counts.planIsTrail, 8);
  assert.equal(counts.planChords, 0);
  assert.deepEqual(await page.evaluate(() => window.viewer.notes()), []);
  await assertDrawn(page, path.join(dir, 'screenshot.png'));
  assert.deepEqual(problems, []);
  await page.close();

  // Without the scenario file the page still opens, says what it lacks and draws around the motion.
  const moved = path.join(work, 'crossing_8_moved');
  fs.rmSync(moved, { recursive: true, force: true });
  fs.cpSync(dir, moved, { recursive: true });
  const summary = readJson(path.join(moved, 'summary.json'));
  summary.scenario_file = path.join(work, 'no_such_scenario.yaml');
  fs.writeFileSync(path.join(moved, 'summary.json'), JSON.stringify(summary));
  execFileSync(env('FORMATION_VIEW'), [moved], { stdio: 'pipe' });
  const second = await openViewer(browser, path.join(moved, 'view.html'));
  const notes = await second.page.evaluate(() => window.viewer.notes());
  assert.ok(notes.some((n) => n.includes('no_such_scenario.yaml not found')), notes.join('; '));
  assert.ok(notes.some((n) => n.includes('workspace box not recorded')), notes.join('; '));
  assert.deepEqual(second.problems, []);
  await second.page.close();
});
