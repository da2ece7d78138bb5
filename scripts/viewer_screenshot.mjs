// A PNG of view.html at a chosen time, from Debian's headless chromium (the README's figure):
//   VIEWER_NODE_MODULES=build/tests/viewer/node_modules \
//     node scripts/viewer_screenshot.mjs DIR/view.html OUT.png [--time T] [--select spacecraft:I|constraint:I] [--zoom STEPS]
// playwright-core comes from tests/viewer (ctest's viewer_npm_ci installs it into build/tests/viewer).
import { launch, openViewer } from '../tests/viewer/browser.mjs';

const args = process.argv.slice(2);
const option = (name) => {
  const at = args.indexOf(name);
  return at >= 0 ? args.splice(at, 2)[1] : undefined;
};
const time = option('--time'), select = option('--select'), zoom = option('--zoom');
const [file, png] = args;
if (!file || !png) {
  console.error('usage: node scripts/viewer_screenshot.mjs VIEW.html OUT.png [--time T] [--select KIND:INDEX] [--zoom STEPS]');
  process.exit(2);
}
const browser = await launch();
try {
  const { page, problems } = await openViewer(browser, file, { width: 1280, height: 760 });
  if (time !== undefined) await page.evaluate((t) => window.viewer.setTime(t), Number(time));
  if (select) {
    const [kind, index] = select.split(':');
    await page.evaluate(([k, i]) => window.viewer.select(k, i), [kind, Number(index)]);
  }
  if (zoom) {
    // Mouse-wheel steps over the 3D view, as a user would zoom (negative: closer).
    const box = await page.locator('#scene canvas').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    for (let k = 0; k < Math.abs(Number(zoom)); ++k) await page.mouse.wheel(0, Math.sign(Number(zoom)) * 100);
  }
  await page.waitForTimeout(300);
  await page.screenshot({ path: png });
  if (problems.length) {
    console.error(problems.join('\n'));
    process.exitCode = 1;
  }
} finally {
  await browser.close();
}
