// Frames per second of view.html while it plays (issue 17), in Debian's headless chromium on SwiftShader
// (software WebGL: a lower bound for any machine with a GPU). Needs playwright-core from tests/viewer
// (ctest's viewer_npm_ci installs it into build/tests/viewer/node_modules):
//   VIEWER_NODE_MODULES=build/tests/viewer/node_modules node benchmarks/viewer_fps.mjs VIEW.html... [options]
// Options (to find where a frame goes; docs/viewer.md, "Frame rate"):
//   --seconds S        how long each page plays (default 10)
//   --runs N           measure every page N times, alternating between the pages (default 1)
//   --viewport WxH     the browser window, CSS pixels (default 1280x800)
//   --dpr D            devicePixelRatio (default 1)
//   --hide A,B,...     kinds of object to hide (window.viewer.layerNames(): bodies, spheres, pairs, cones,
//                      plan, lines = trails, vectors, workspace box and body axes in one draw call)
//   --no-panel         hides the side panel (summary, margin plot and its time marker)
// Prints one line per measurement: fps, the options, the CPU time per frame of each kind of chromium
// process (the GPU process runs SwiftShader), the counts and the WebGL renderer.
import fs from 'node:fs';
import { launch, openViewer } from '../tests/viewer/browser.mjs';

/** CPU time (ms, user + system) of every process descended from this one, summed by chromium's process
    type (browser, gpu-process, renderer, ...), from /proc (Linux; clock ticks of 10 ms). */
function cpuByType() {
  const parent = new Map(), info = new Map();
  for (const pid of fs.readdirSync('/proc').filter((d) => /^\d+$/.test(d))) {
    try {
      const stat = fs.readFileSync(`/proc/${pid}/stat`, 'utf8');
      const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      parent.set(pid, fields[1]);
      const cmd = fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8');
      const type = /--type=([\w-]+)/.exec(cmd);
      info.set(pid, { type: type ? type[1] : cmd.includes('chrom') ? 'browser' : 'other', ms: 10 * (Number(fields[11]) + Number(fields[12])) });
    } catch { /* the process ended meanwhile */ }
  }
  const mine = (pid) => { for (let p = pid; p && p !== '1' && p !== '0'; p = parent.get(p)) if (p === String(process.pid)) return true; return false; };
  const sum = {};
  for (const [pid, { type, ms }] of info) if (pid !== String(process.pid) && mine(pid)) sum[type] = (sum[type] || 0) + ms;
  return sum;
}

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 ? args.splice(at, 2)[1] : fallback;
};
const flag = (name) => {
  const at = args.indexOf(name);
  if (at >= 0) args.splice(at, 1);
  return at >= 0;
};
const seconds = Number(option('--seconds', '10')), runs = Number(option('--runs', '1'));
const [width, height] = option('--viewport', '1280x800').split('x').map(Number);
const dpr = Number(option('--dpr', '1'));
const hide = option('--hide', '').split(',').filter((x) => x);
const noPanel = flag('--no-panel');
const files = args;
if (!files.length || !(seconds > 0) || !(runs >= 1) || !(width > 0 && height > 0) || !(dpr > 0)) {
  console.error('usage: node benchmarks/viewer_fps.mjs VIEW.html... [--seconds S] [--runs N] [--viewport WxH] [--dpr D] ' +
    '[--hide KIND,...] [--no-panel]');
  process.exit(2);
}

const browser = await launch();
try {
  for (let run = 1; run <= runs; ++run) {
    for (const file of files) {
      const { page: view, problems } = await openViewer(browser, file, { width, height }, dpr);
      const renderer = await view.evaluate(() => {
        const gl = document.createElement('canvas').getContext('webgl');
        const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
        return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : 'unknown';
      });
      await view.evaluate(([kinds, panel]) => {
        for (const k of kinds) window.viewer.setLayer(k, false);
        if (!panel) document.getElementById('side').style.visibility = 'hidden';
      }, [hide, !noPanel]);
      const counts = await view.evaluate(() => window.viewer.counts());
      const cpu0 = cpuByType(), f0 = await view.evaluate(() => window.viewer.frameCount());
      const fps = await view.evaluate((ms) => window.viewer.measureFps(ms), 1000 * seconds);
      const cpu1 = cpuByType(), frames = (await view.evaluate(() => window.viewer.frameCount())) - f0;
      const perFrame = Object.keys(cpu1).filter((k) => cpu1[k] - (cpu0[k] || 0) > 0)
        .map((k) => `${k} ${((cpu1[k] - (cpu0[k] || 0)) / frames).toFixed(1)}`).join(', ');
      console.log(`${file} run ${run}: ${fps.toFixed(1)} fps over ${seconds} s while playing, ` +
        `viewport ${width}x${height} dpr ${dpr}${hide.length ? ', hidden ' + hide.join(',') : ''}${noPanel ? ', no panel' : ''}, ` +
        `CPU ms per frame: ${perFrame}; ${counts.spacecraft} spacecraft, ${counts.cones} cones, ${counts.constraints} constraints` +
        (counts.trailChords !== undefined ? `, ${counts.trailChords} trail and ${counts.planChords} plan segments` : '') + `, ${renderer}`);
      if (problems.length) console.log('problems:', problems.join('; '));
      await view.close();
    }
  }
} finally {
  await browser.close();
}
