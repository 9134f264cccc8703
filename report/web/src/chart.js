// Time-series charts with uPlot: small and fast for long series (a 2,000-point overview of 50
// markers draws in milliseconds). Every chart registers itself in window.__hamiltonCharts so that
// the browser test can check that each has its series.
import uPlot from 'uplot';
import { colour, element } from './data.js';

// A 2D canvas drawn on the CPU. Chromium puts 2D canvases on the GPU by default; where the GPU
// is software (SwiftShader: headless, virtual machines, remote desktops) a chart of 50 series of
// 2,000 points then takes seconds to paint, against milliseconds on the CPU. uPlot makes its
// canvas itself, so getContext is asked for willReadFrequently (which keeps a canvas on the CPU)
// while it is built.
export function withCpuCanvas(build) {
  const original = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function getContext(type, options) {
    return original.call(this, type, type === '2d' ? { ...options, willReadFrequently: true } : options);
  };
  try {
    return build();
  } finally {
    HTMLCanvasElement.prototype.getContext = original;
  }
}

function toArray(values) {
  return Array.from(values, (v) => (Number.isFinite(v) ? v : null));
}

// `time` and each of `series` are Float32Arrays of one length; `names` label the series. `xUnit`
// names the x axis (seconds unless said otherwise); `bars` draws the series as bars (a histogram,
// `time` holding the bins' centres).
export function timeChart(container, { title, unit, time, names, series, height = 220, xUnit = 's', bars = false }) {
  const box = element('div', { class: 'chart' });
  container.append(box);
  const data = [toArray(time), ...series.map(toArray)];
  const points = data.slice(1).reduce((n, s) => n + s.filter((v) => v !== null).length, 0);
  const options = {
    title,
    width: Math.max(320, box.clientWidth || container.clientWidth || 800),
    height,
    scales: { x: { time: false } },
    axes: [{ label: xUnit }, { label: unit }],
    legend: { show: names.length <= 12 },
    series: [{ label: xUnit === 's' ? 'time (s)' : xUnit }].concat(
      names.map((name, i) => (bars
        ? { label: name, stroke: colour(i), fill: colour(i), width: 1, paths: uPlot.paths.bars({ size: [0.9, 100] }) }
        : { label: name, stroke: colour(i), width: 1, spanGaps: false })),
    ),
  };
  const plot = withCpuCanvas(() => new uPlot(options, data, box));
  window.__hamiltonCharts.push({ kind: bars ? 'histogram' : 'chart', title, series: names.length, points });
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
