// Opens Hamilton's HTML pages in headless Chromium (Debian's /usr/bin/chromium, driven by
// puppeteer-core from report/web's node_modules) as a person would: the report of a `tiny`
// synthetic session and `hamilton view` of a real C3D. Fails on any JavaScript error, console
// error or failed request; checks that the 3D canvas draws, that the markers are drawn where the
// projection puts them, that every chart has its series; saves screenshots.
// Exit 0 passed, 1 failed, 77 skipped (no Chromium).
// Usage: node browser_test.mjs --hamilton BIN --node-modules DIR --out DIR [--c3d FILE]
import { createRequire } from 'node:module';
import { cpSync, existsSync, mkdirSync, readFileSync, renameSync, rmSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { join, resolve } from 'node:path';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const chromium = [process.env.HAMILTON_CHROMIUM, '/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => p && existsSync(p));
if (!chromium) {
  console.log('SKIP: no Chromium (/usr/bin/chromium); scripts/install-deps.sh installs Debian\'s chromium');
  process.exit(77);
}
const puppeteer = createRequire(join(resolve(args['node-modules']), 'noop.js'))('puppeteer-core');
const out = resolve(args.out);
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });

let failed = 0;
let passed = 0;
function check(ok, what) {
  if (ok) ++passed;
  else ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

function hamilton(...argv) {
  const run = spawnSync(args.hamilton, argv, { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`hamilton ${argv.join(' ')} exited ${run.status}:\n${run.stdout}${run.stderr}`);
  return run.stdout;
}

// `offline`: a folder; every request of the page must be a file inside it, anything else (the
// network, or a file left behind where the page was made) is refused and reported.
async function openPage(browser, file, name, { offline = null } = {}) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  const problems = [];
  if (offline) {
    await page.setRequestInterception(true);
    page.on('request', (r) => {
      if (r.url().startsWith(`file://${offline}/`) || r.url().startsWith('data:') || r.url().startsWith('blob:')) {
        r.continue();
      } else {
        problems.push(`request outside the copied folder: ${r.url().slice(0, 120)}`);
        r.abort();
      }
    });
  }
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(0, 120)}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url().slice(0, 120)}`); });
  const start = Date.now();
  await page.goto(`file://${file}`, { waitUntil: 'load', timeout: 120000 });
  await page.waitForFunction(() => window.__hamiltonReady || (window.__hamiltonErrors || []).length > 0, { timeout: 120000 });
  console.log(`     ${name}: interactive after ${((Date.now() - start) / 1000).toFixed(2)} s`);
  const errors = await page.evaluate(() => window.__hamiltonErrors);
  check(problems.length === 0 && errors.length === 0, `${name}: no JavaScript error nor failed resource ${JSON.stringify(problems.concat(errors))}`);
  return page;
}

async function checkViewer(page, name, { markers }) {
  const pixels = await page.evaluate(() => window.__hamiltonViewer.drawnPixels());
  check(pixels.drawn > 0.01 * pixels.total, `${name}: the 3D canvas draws (${pixels.drawn} of ${pixels.total} pixels not background)`);
  if (!markers) return;
  for (const where of ['first', 'middle']) {
    const probe = await page.evaluate((w) => {
      const v = window.__hamiltonViewer;
      v.setFrame(w === 'first' ? 0 : Math.floor(v.frames / 2));
      return v.probeMarkers();
    }, where);
    check(probe.visible > 0 && probe.hits >= 0.8 * probe.visible,
      `${name}: markers drawn where the projection puts them, ${where} frame (${probe.hits} of ${probe.visible})`);
  }
}

async function checkCharts(page, name, { minimum }) {
  const charts = await page.evaluate(() => ({
    registered: window.__hamiltonCharts,
    inPage: document.querySelectorAll('.chart .uplot').length,
  }));
  const uplots = charts.registered.filter((c) => c.kind === 'chart' || c.kind === 'histogram');
  check(uplots.length >= minimum && uplots.length === charts.inPage, `${name}: ${uplots.length} charts in the page (at least ${minimum})`);
  const empty = charts.registered.filter((c) => c.kind !== 'image' && (c.series < 1 || c.points < 2)).map((c) => c.title);
  check(empty.length === 0, `${name}: every chart has its series ${empty.length ? JSON.stringify(empty) : ''}`);
}

// The charts and pictures a section must have: each title prefix in `charts` a chart with points,
// `images` coverage pictures decoded (natural size > 0), `fillMethods` drawn in the marker x time
// picture's legend.
async function checkSection(page, name, { charts = [], images = 0, histogram = false, fillMethods = [] }) {
  await page.waitForFunction((n) => window.__hamiltonCharts.filter((c) => c.kind === 'image' && c.loaded).length >= n,
    { timeout: 10000 }, images).catch(() => {});
  const registered = await page.evaluate(() => window.__hamiltonCharts);
  for (const title of charts) {
    const chart = registered.find((c) => c.kind === 'chart' && c.title.startsWith(title));
    check(chart && chart.points >= 2, `${name}: chart "${title}" has its series (${chart ? chart.points : 0} points)`);
  }
  const decoded = registered.filter((c) => c.kind === 'image' && c.loaded && c.width > 0 && c.height > 0);
  if (images) check(decoded.length >= images, `${name}: ${decoded.length} coverage pictures decoded (at least ${images}; ${decoded.map((c) => `${c.width}x${c.height}`).join(', ')})`);
  if (histogram) {
    const bars = registered.find((c) => c.kind === 'histogram');
    check(bars && bars.points >= 2, `${name}: the wand-length histogram has its bins (${bars ? bars.points : 0})`);
  }
  if (fillMethods.length) {
    const grid = registered.find((c) => c.kind === 'grid');
    const drawn = grid ? grid.fill_methods_drawn : [];
    check(fillMethods.every((m) => drawn.includes(m) && grid.legend.includes(`filled: ${m}`)),
      `${name}: filled samples drawn by method ${JSON.stringify(drawn)} (expected ${JSON.stringify(fillMethods)})`);
  }
}

// One coverage picture per [[camera]] of the session's results/calibration.toml.
function calibratedCameras(session) {
  return readFileSync(join(session, 'results', 'calibration.toml'), 'utf8').split('[[camera]]').length - 1;
}

// A screenshot of one section, without the sticky navigation bar drawn over its top.
async function sectionShot(page, id, path) {
  await page.evaluate(() => { document.querySelector('nav').style.position = 'static'; });
  await (await page.$(`#${id}`)).screenshot({ path });
  await page.evaluate(() => { document.querySelector('nav').style.position = ''; });
}

async function checkSelection(page, name) {
  const before = await page.evaluate(() => document.querySelectorAll('.chart .uplot').length);
  const info = await page.evaluate(() => { window.__hamiltonViewer.select(0); return document.querySelector('.marker-info').textContent; });
  const after = await page.evaluate(() => document.querySelectorAll('.chart .uplot').length);
  check(after === before + 1 && info.length > 0, `${name}: selecting a marker shows its label and residual ("${info.slice(0, 60)}")`);
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--allow-file-access-from-files'],
});
try {
  const session = join(out, 'tiny');
  hamilton('synth', '--preset', 'tiny', '--seed', '1', '--out', session);
  hamilton('run', session);
  const report = join(session, 'results', 'report', 'index.html');
  check(existsSync(report), 'hamilton run wrote results/report/index.html');
  const page = await openPage(browser, report, 'report');
  await checkViewer(page, 'report', { markers: true });
  await checkCharts(page, 'report', { minimum: 3 });
  await checkSection(page, 'report', {
    images: calibratedCameras(session),
    charts: ['Marker error against truth/', 'Joint-angle error against truth/'],
  });
  await checkSelection(page, 'report');
  await page.evaluate(() => { window.__hamiltonViewer.setFrame(0); window.__hamiltonViewer.select(-1); });
  await page.screenshot({ path: join(out, 'report.png') });
  await page.screenshot({ path: join(out, 'report-full.png'), fullPage: true });
  for (const id of ['calibration', 'reconstruction', 'solve', 'truth']) await sectionShot(page, id, join(out, `report-${id}.png`));
  await page.close();

  // The session folder copied elsewhere and the original moved away, opened with no network.
  const moved = join(out, 'tiny-copied');
  rmSync(moved, { recursive: true, force: true });
  cpSync(session, moved, { recursive: true });
  rmSync(`${session}-away`, { recursive: true, force: true });
  renameSync(session, `${session}-away`);
  try {
    const copied = await openPage(browser, join(moved, 'results', 'report', 'index.html'), 'copied report', { offline: moved });
    await checkViewer(copied, 'copied report', { markers: true });
    await checkCharts(copied, 'copied report', { minimum: 3 });
    await copied.close();
  } finally {
    renameSync(`${session}-away`, session);
  }

  // A take longer than the 3D view's budget and the charts' points (tiny's 120 frames against
  // 50 and 40): the view shows one frame in 3 and says so, the charts are min/max envelopes.
  hamilton('report', session, '--scene-frames', '50', '--chart-points', '40');
  const decimated = await openPage(browser, report, 'decimated report');
  await checkViewer(decimated, 'decimated report', { markers: true });
  await checkCharts(decimated, 'decimated report', { minimum: 3 });
  const shown = await decimated.evaluate(() => {
    const v = window.__hamiltonViewer;
    v.setFrame(v.frames - 1);
    const note = document.getElementById('viewer-rate');
    return { frames: v.frames, step: v.step, readout: v.readout.textContent, note: note ? note.textContent : '' };
  });
  check(shown.frames === 40 && shown.step === 3 && shown.readout.startsWith('frame 117 / 117') && /one frame in 3 of the take's 120 frames/.test(shown.note),
    `decimated report: the 3D view shows one frame in 3 and says so (${JSON.stringify(shown)})`);
  await checkSelection(decimated, 'decimated report');
  await decimated.close();

  // A wand-calibrated take whose gaps are filled: the wand-length histogram, the wand coverage
  // pictures and the filled samples by method.
  const wand = join(out, 'tiny-wand');
  hamilton('synth', '--preset', 'tiny', '--seed', '2', '--calibration', 'wand', '--out', wand);
  hamilton('calibrate', wand);
  hamilton('reconstruct', wand, '--fill-gaps', '1000', '--fill-method', 'spline');
  hamilton('report', wand);
  const wandPage = await openPage(browser, join(wand, 'results', 'report', 'index.html'), 'wand report');
  await checkCharts(wandPage, 'wand report', { minimum: 3 });
  await checkSection(wandPage, 'wand report', { images: calibratedCameras(wand), histogram: true, fillMethods: ['spline'] });
  await sectionShot(wandPage, 'calibration', join(out, 'report-calibration-wand.png'));
  await sectionShot(wandPage, 'reconstruction', join(out, 'report-reconstruction-fills.png'));
  await wandPage.close();

  if (args.c3d && existsSync(args.c3d)) {
    const view = join(out, 'view.html');
    hamilton('view', args.c3d, '--out', view, '--no-open');
    const viewPage = await openPage(browser, view, 'view', { offline: out });
    await checkViewer(viewPage, 'view', { markers: true });
    await checkCharts(viewPage, 'view', { minimum: 5 });
    await viewPage.screenshot({ path: join(out, 'view.png') });
    await viewPage.screenshot({ path: join(out, 'view-full.png'), fullPage: true });
    await viewPage.close();
  } else {
    console.log(`     view: skipped, no C3D at ${args.c3d} (../shared/data absent)`);
  }
} catch (error) {
  check(false, String(error && error.stack ? error.stack : error));
} finally {
  await browser.close();
}
console.log(`screenshots in ${out}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
