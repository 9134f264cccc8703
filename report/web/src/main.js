// The page: reads the JSON that the C++ side embedded (<script id="hamilton-data">), builds the 3D
// viewer and the sections, then reads the point tracks (<script id="hamilton-tracks">, after this
// script). window.__hamiltonReady turns true when everything is drawn;
// window.__hamiltonErrors lists every error seen (the browser test fails on any).
import { createViewer } from './viewer.js';
import { renderSection } from './sections.js';
import { resizeCharts, timeChart } from './chart.js';
import { element } from './data.js';
import { Tracks } from './tracks.js';

window.__hamiltonErrors = [];
window.__hamiltonCharts = [];
window.__hamiltonReady = false;
window.addEventListener('error', (e) => window.__hamiltonErrors.push(String(e.message || e)));
window.addEventListener('unhandledrejection', (e) => window.__hamiltonErrors.push(String(e.reason)));

// The selected marker's residual over the take, binned to at most 2,000 points.
function residualSeries(viewer, m) {
  const frames = viewer.scene.num_frames;
  const step = Math.max(1, Math.ceil(frames / 2000));
  const n = Math.ceil(frames / step);
  const time = new Float32Array(n);
  const values = new Float32Array(n).fill(NaN);
  for (let b = 0; b < n; ++b) {
    let sum = 0;
    let count = 0;
    for (let f = b * step; f < Math.min(frames, (b + 1) * step); ++f) {
      const r = viewer.residuals[f * viewer.M + m];
      if (r > 0) sum += r, ++count;
    }
    time[b] = (b * step) / viewer.rate;
    if (count) values[b] = sum / count;
  }
  return { time, values };
}

// What a decimated 3D view shows (report/scene.h, SceneFrameStep).
function decimationNote(scene) {
  const hz = (v) => `${Number(v.toPrecision(4))} Hz`;
  return `Shown at ${hz(scene.rate_hz)} of ${hz(scene.take_rate_hz)}: one frame in ${scene.frame_step} of the take's ` +
    `${scene.take_frames} frames (${scene.num_frames} frames, the 3D view's budget). The charts and tables use every frame.`;
}

function viewerSection(app, scene) {
  const section = element('section', { id: 'viewer' }, element('h2', { text: '3D view' }));
  app.append(section);
  if (!scene.num_frames) {
    section.append(element('p', { class: 'note', text: 'Nothing to show in 3D: no markers, skeleton or cameras.' }));
  }
  if (scene.frame_step > 1) section.append(element('p', { class: 'note', id: 'viewer-rate', text: decimationNote(scene) }));
  const viewer = createViewer(section, scene);
  const panel = element('div', { class: 'selection' });
  section.append(panel);
  let plot = null;
  viewer.onSelect = (m) => {
    if (plot) plot.destroy(), (plot = null);
    panel.replaceChildren();
    if (m < 0) return;
    const { time, values } = residualSeries(viewer, m);
    plot = timeChart(panel, { title: `${viewer.labels[m]}: residual`, unit: 'mm', time, names: [viewer.labels[m]], series: [values], height: 160 });
  };
  window.__hamiltonViewer = viewer;
  return viewer;
}

// Milliseconds since navigation at each step of main(), for the benchmark.
window.__hamiltonTimings = {};
function mark(step) {
  window.__hamiltonTimings[step] = Math.round(performance.now());
}

async function main() {
  mark('script');
  const data = JSON.parse(document.getElementById('hamilton-data').textContent);
  mark('json');
  const app = document.getElementById('app');
  document.title = data.title;
  app.append(element('header', {}, element('h1', { text: data.title }), element('p', { class: 'subtitle', text: data.subtitle })));
  const nav = element('nav', {}, element('a', { href: '#viewer', text: '3D view' }),
    ...data.sections.map((s) => element('a', { href: `#${s.id}`, text: s.title })));
  app.append(nav);
  // The viewer first: its shaders compile in the GPU process while this thread draws the charts
  // and decodes the tracks.
  const viewer = viewerSection(app, data.scene);
  mark('viewer');
  const plots = [];
  for (const section of data.sections) plots.push(...renderSection(app, section));
  resizeCharts(plots);
  mark('sections');
  // The tracks follow this script in the page: the browser parses them while the above runs.
  if (document.readyState === 'loading') await new Promise((done) => document.addEventListener('DOMContentLoaded', done));
  mark('parsed');
  const spec = JSON.parse(document.getElementById('hamilton-tracks').textContent);
  const codec = { step: data.scene.track_step_m, residualStep: data.scene.residual_step_mm };
  const tracks = {
    markers: new Tracks(spec.markers, true, codec),
    segments: new Tracks(spec.segments, false, codec),
  };
  tracks.markers.ensure(0);
  tracks.segments.ensure(0);
  viewer.setTracks(tracks);
  mark('tracks');
  // The other chunks in the background, one per task, so that the page stays responsive.
  const next = () => {
    try {
      if (tracks.markers.decodeNext() || tracks.segments.decodeNext()) setTimeout(next, 0);
      else mark('all_tracks');
    } catch (error) {
      window.__hamiltonErrors.push(String(error));
    }
  };
  setTimeout(next, 0);
  requestAnimationFrame(() => requestAnimationFrame(() => { mark('ready'); window.__hamiltonReady = true; }));
}

main().catch((error) => {
  window.__hamiltonErrors.push(String(error && error.stack ? error.stack : error));
  document.body.prepend(element('pre', { class: 'error', text: `The report could not be drawn: ${error}` }));
});
