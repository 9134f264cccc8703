// The report's sections: notes, tables, the marker x time picture and the charts, from the data
// the C++ side collected (report/report_data.h).
import { decodeBytes, decodeFloats, element } from './data.js';
import { timeChart } from './chart.js';

const STATUS_COLOURS = ['#3a9d5d', '#3b7dd8', '#e0a030', '#c0392b'];
const STATUS_NAMES = ['measured', 'filled', 'some missing', 'missing'];
// Codes 4 + k: filled by grid.fill_methods[k] (results/fills.csv).
const FILL_COLOURS = ['#7b4fc9', '#19a7b5', '#d65db1', '#8c6d31', '#5b6b7f', '#b5cf6b'];
const toRgb = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));

function table(spec) {
  const head = element('tr', {}, ...spec.columns.map((c) => element('th', { text: c })));
  const body = spec.rows.map((row) => element('tr', {}, ...row.map((c) => element('td', { text: c }))));
  const node = element('table', {}, element('thead', {}, head), element('tbody', {}, ...body));
  if (spec.rows.length <= 12) return element('div', { class: 'table' }, element('h3', { text: spec.title }), node);
  const details = element('details', { class: 'table' });
  details.append(element('summary', { text: `${spec.title} (${spec.rows.length} rows)` }), node);
  return details;
}

// One row per marker, one column per time bin, coloured by StatusCode: the cells are written into
// an image of bins x markers pixels, which is drawn scaled (two draw calls, not one per cell).
function statusColours(grid) {
  const methods = grid.fill_methods || [];
  const colours = STATUS_COLOURS.concat(methods.map((_, k) => FILL_COLOURS[k % FILL_COLOURS.length]));
  const names = STATUS_NAMES.map((n, i) => (i === 1 && methods.length ? 'filled (no method in fills.csv)' : n))
    .concat(methods.map((m) => `filled: ${m}`));
  return { colours, names, rgb: colours.map(toRgb) };
}

function statusGrid(container, grid) {
  const codes = decodeBytes(grid.codes);
  const palette = statusColours(grid);
  const rows = grid.markers.length;
  const rowHeight = Math.max(3, Math.min(12, Math.floor(600 / Math.max(1, rows))));
  const labelWidth = 90;
  const width = Math.max(400, container.clientWidth || 900);
  const canvas = element('canvas', { class: 'grid' });
  canvas.width = width;
  canvas.height = rowHeight * rows + 20;
  const g = canvas.getContext('2d', { willReadFrequently: true });
  const cells = new ImageData(Math.max(1, grid.bins), Math.max(1, rows));
  for (let i = 0; i < codes.length; ++i) {
    const [r, gr, b] = palette.rgb[codes[i]];
    cells.data.set([r, gr, b, 255], 4 * i);
  }
  const image = element('canvas');
  image.width = cells.width;
  image.height = cells.height;
  image.getContext('2d', { willReadFrequently: true }).putImageData(cells, 0, 0);
  g.imageSmoothingEnabled = false;
  g.drawImage(image, labelWidth, 0, width - labelWidth, rowHeight * rows);
  g.font = `${Math.min(11, rowHeight)}px sans-serif`;
  g.textBaseline = 'middle';
  g.fillStyle = '#333';
  if (rowHeight >= 8) for (let m = 0; m < rows; ++m) g.fillText(grid.markers[m], 2, m * rowHeight + rowHeight / 2);
  const seconds = (grid.bins * grid.frames_per_bin) / (grid.rate_hz || 1);
  g.fillStyle = '#333';
  g.fillText('0 s', labelWidth, canvas.height - 8);
  g.fillText(`${seconds.toFixed(2)} s`, width - 60, canvas.height - 8);
  const legend = element('div', { class: 'legend' },
    ...palette.names.map((name, i) => element('span', {},
      element('i', { style: `background:${palette.colours[i]}` }), name)));
  container.append(element('h3', { text: 'Markers over time: measured, filled, missing' }), canvas, legend);
  const used = new Set(codes);
  window.__hamiltonCharts.push({
    kind: 'grid', title: 'markers over time', series: grid.markers.length, points: codes.length,
    legend: palette.names, fill_methods_drawn: (grid.fill_methods || []).filter((_, k) => used.has(4 + k)),
  });
}

// Coverage pictures and the like: PNGs inlined as data URIs; each registers itself (decoded size)
// for the browser test once it has loaded.
function images(node, list) {
  if (!list || !list.length) return;
  const box = element('div', { class: 'images' });
  node.append(box);
  for (const spec of list) {
    const img = element('img', { alt: spec.title, title: spec.title });
    const record = { kind: 'image', title: spec.title, width: 0, height: 0, loaded: false };
    window.__hamiltonCharts.push(record);
    img.addEventListener('load', () => Object.assign(record, { loaded: true, width: img.naturalWidth, height: img.naturalHeight }));
    img.src = `data:image/png;base64,${spec.png}`;
    box.append(element('figure', {}, img, element('figcaption', { text: spec.title })));
  }
}

function flatten(object, prefix, rows) {
  for (const [key, value] of Object.entries(object)) {
    const name = prefix ? `${prefix}.${key}` : key;
    if (value !== null && typeof value === 'object' && !Array.isArray(value)) flatten(value, name, rows);
    else rows.push([name, Array.isArray(value) ? value.join(', ') : value === null ? 'null' : String(value)]);
  }
  return rows;
}

// Renders one section into `container`; returns its uPlot charts.
export function renderSection(container, section) {
  const node = element('section', { id: section.id }, element('h2', { text: section.title }));
  container.append(node);
  for (const note of section.notes) node.append(element('p', { class: 'note', text: note }));
  if (section.json) node.append(table({ title: 'Figures', columns: ['figure', 'value'], rows: flatten(section.json, '', []) }));
  for (const grid of section.grids) statusGrid(node, grid);
  const plots = [];
  const charts = element('div', { class: section.charts.length > 2 ? 'charts small' : 'charts' });
  node.append(charts);
  for (const chart of section.charts) {
    plots.push(timeChart(charts, {
      title: chart.title,
      unit: chart.unit,
      time: decodeFloats(chart.time_s),
      names: chart.names,
      series: chart.series.map(decodeFloats),
      height: section.charts.length > 2 ? 180 : 240,
      xUnit: chart.x_unit || 's',
      bars: !!chart.bars,
    }));
  }
  images(node, section.images);
  for (const spec of section.tables) node.append(table(spec));
  return plots;
}
