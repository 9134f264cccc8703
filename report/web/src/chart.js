// Time-series charts with uPlot: small and fast for long series (a 2,000-point overview of 50
// markers draws in milliseconds). Every chart registers itself in window.__hamiltonCharts so that
// the browser test can check that each has its series.
import uPlot from 'uplot';
import { colour, element } from './data.js';

function toArray(values) {
  return Array.from(values, (v) => (Number.isFinite(v) ? v : null));
}

// `time` and each of `series` are Float32Arrays of one length; `names` label the series.
export function timeChart(container, { title, unit, time, names, series, height = 220 }) {
  const box = element('div', { class: 'chart' });
  container.append(box);
  const data = [toArray(time), ...series.map(toArray)];
  const points = data.slice(1).reduce((n, s) => n + s.filter((v) => v !== null).length, 0);
  const options = {
    title,
    width: Math.max(320, box.clientWidth || container.clientWidth || 800),
    height,
    scales: { x: { time: false } },
    axes: [{ label: 's' }, { label: unit }],
    legend: { show: names.length <= 12 },
    series: [{ label: 'time (s)' }].concat(
      names.map((name, i) => ({ label: name, stroke: colour(i), width: 1, spanGaps: false })),
    ),
  };
  const plot = new uPlot(options, data, box);
  window.__hamiltonCharts.push({ kind: 'chart', title, series: names.length, points });
  return plot;
}

// Keeps charts as wide as their boxes.
export function resizeCharts(plots) {
  window.addEventListener('resize', () => {
    for (const plot of plots) {
      const width = plot.root.parentElement.clientWidth;
      if (width > 0) plot.setSize({ width, height: plot.height });
    }
  });
}
