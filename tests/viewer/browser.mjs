// Shared by the viewer's browser test and its frame-rate benchmark: Debian's chromium, headless,
// driven by playwright-core (pinned in tests/viewer/package-lock.json, installed by `npm ci` into the
// directory $VIEWER_NODE_MODULES names; never a downloaded browser).
import { createRequire } from 'node:module';
import path from 'node:path';

const modules = process.env.VIEWER_NODE_MODULES;
if (!modules) throw new Error('VIEWER_NODE_MODULES is not set (the node_modules directory of tests/viewer)');
const { chromium } = createRequire(path.resolve(modules, '..', 'package.json'))('playwright-core');

/** Chromium's flags: no network of its own (this machine has none), a fresh profile per launch (playwright). */
const FLAGS = ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--disable-default-apps', '--mute-audio'];

/** Starts the browser at $CHROMIUM (default /usr/bin/chromium); WebGL runs on SwiftShader there. */
export async function launch() {
  return chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args: FLAGS });
}

/** Opens \a file in a new page of \a browser (CSS pixels \a viewport, \a deviceScaleFactor device pixels
    each) and waits for the viewer's first frames. Returns the page and what it wrote to the console:
    messages of type error and uncaught exceptions. */
export async function openViewer(browser, file, viewport = { width: 1280, height: 800 }, deviceScaleFactor = 1) {
  const page = await browser.newPage({ viewport, deviceScaleFactor, acceptDownloads: true });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  // No request may leave the page: everything is inlined.
  await page.route('**/*', (route) => {
    if (route.request().url().startsWith('file:')) return route.continue();
    problems.push(`network request: ${route.request().url()}`);
    return route.abort();
  });
  await page.goto('file://' + path.resolve(file));
  await page.waitForFunction(() => window.viewer && window.viewer.frameCount() >= 1, null, { timeout: 60000 });
  return { page, problems };
}
