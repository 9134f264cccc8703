// Times a report page in headless Chromium: navigation to window.__hamiltonReady (the page
// interactive: data decoded, 3D scene and charts drawn), then the time of one scrub (setFrame and
// render). Usage: node report_page_bench.mjs NODE_MODULES_DIR PAGE.html
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import { join, resolve } from 'node:path';

const [nodeModules, page] = process.argv.slice(2);
if (!existsSync('/usr/bin/chromium')) {
  console.log('page         skipped: no /usr/bin/chromium');
  process.exit(0);
}
const puppeteer = createRequire(join(resolve(nodeModules), 'noop.js'))('puppeteer-core');
const browser = await puppeteer.launch({
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const tab = await browser.newPage();
await tab.setViewport({ width: 1280, height: 900 });
const errors = [];
tab.on('pageerror', (e) => errors.push(e.message));
const start = Date.now();
await tab.goto(`file://${resolve(page)}`, { waitUntil: 'load', timeout: 120000 });
await tab.waitForFunction(() => window.__hamiltonReady || (window.__hamiltonErrors || []).length, { timeout: 120000, polling: 20 });
const ready = (Date.now() - start) / 1000;
const scrub = await tab.evaluate(() => {
  const v = window.__hamiltonViewer;
  const t0 = performance.now();
  for (let i = 0; i < 100; ++i) { v.setFrame((i * 1427) % v.frames); v.renderer.render(v.world, v.camera); }
  return (performance.now() - t0) / 100;
});
const pageErrors = errors.concat(await tab.evaluate(() => window.__hamiltonErrors));
const timings = await tab.evaluate(() => window.__hamiltonTimings);
console.log(`page         interactive after ${ready.toFixed(2)} s (bar: < 5 s); one scrub (frame + render) ${scrub.toFixed(1)} ms; errors: ${pageErrors.length ? pageErrors.join('; ') : 'none'}`);
console.log(`             steps (ms since navigation): ${JSON.stringify(timings)}`);
await browser.close();
process.exit(pageErrors.length ? 1 : 0);
