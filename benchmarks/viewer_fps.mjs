// Frames per second of view.html while it plays (issue 17), in Debian's headless chromium on SwiftShader
// (software WebGL: a lower bound for any machine with a GPU). Needs playwright-core from tests/viewer
// (ctest's viewer_npm_ci installs it into build/tests/viewer/node_modules):
//   VIEWER_NODE_MODULES=build/tests/viewer/node_modules node benchmarks/viewer_fps.mjs DIR/view.html [seconds]
// Prints one line per page: frames, seconds, fps, the viewport and the WebGL renderer.
import { launch, openViewer } from '../tests/viewer/browser.mjs';

const [file, seconds = '10'] = process.argv.slice(2);
if (!file) {
  console.error('usage: node benchmarks/viewer_fps.mjs VIEW.html [seconds]');
  process.exit(2);
}
const browser = await launch();
try {
  const viewport = { width: 1280, height: 800 };
  const { page, problems } = await openViewer(browser, file, viewport);
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : 'unknown';
  });
  const counts = await page.evaluate(() => window.viewer.counts());
  const fps = await page.evaluate((ms) => window.viewer.measureFps(ms), 1000 * Number(seconds));
  console.log(`${file}: ${fps.toFixed(1)} fps over ${seconds} s while playing, ${counts.spacecraft} spacecraft, ` +
    `${counts.cones} cones, ${counts.constraints} constraints, viewport ${viewport.width}x${viewport.height}, ${renderer}`);
  if (problems.length) console.log('problems:', problems.join('; '));
} finally {
  await browser.close();
}
