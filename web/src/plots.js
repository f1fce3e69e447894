// Live plots (uPlot) over a sliding window of wall time: the picked point's
// displacement and the tool force, the kinetic energy, and the real-time factor
// with the step lateness (p99 over the last second), all from `stats` messages.

import uPlot from 'uplot';

/** Seconds of history each plot shows. */
export const WINDOW_S = 30;

const CHARTS = [
  {
    title: 'picked point and tool',
    series: [
      { label: 'displacement (mm)', stroke: '#4fc3f7', scale: 'mm', key: 'picked_mm' },
      { label: 'tool force (N)', stroke: '#ffb000', scale: 'N', key: 'tool_force' },
    ],
  },
  { title: 'energy', series: [{ label: 'kinetic energy (J)', stroke: '#9ccc65', scale: 'J', key: 'kinetic_energy' }] },
  {
    title: 'timing',
    series: [
      { label: 'real-time factor', stroke: '#ce93d8', scale: 'rtf', key: 'realtime_factor' },
      { label: 'lateness p99 (ms)', stroke: '#ef5350', scale: 'ms', key: 'lateness_p99_ms' },
    ],
  },
];

/** Columns of a sliding window: t and one array per series key. */
export class Window {
  constructor(keys, seconds) {
    this.seconds = seconds;
    this.t = [];
    this.columns = Object.fromEntries(keys.map((k) => [k, []]));
  }

  /** Appends a sample (missing keys: null, a gap) and drops what left the window. */
  push(t, sample) {
    this.t.push(t);
    for (const [k, column] of Object.entries(this.columns)) column.push(sample[k] ?? null);
    let drop = 0;
    while (drop < this.t.length && this.t[drop] < t - this.seconds) ++drop;
    if (drop > 0) {
      this.t.splice(0, drop);
      for (const column of Object.values(this.columns)) column.splice(0, drop);
    }
  }
}

/** Tick label: three significant digits, exponent form for very small or large values. */
export function tickLabel(v) {
  if (v === null) return '';
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a < 1e-3 || a >= 1e5) return v.toExponential(1);
  return String(Number(v.toPrecision(3)));
}

function axisFor(s, side) {
  return {
    scale: s.scale, side, stroke: s.stroke, grid: { stroke: '#ffffff14' }, ticks: { stroke: '#ffffff30' }, size: 56,
    values: (u, splits) => splits.map(tickLabel),
  };
}

export class Plots {
  /** @param {HTMLElement} container where the charts go, side by side */
  constructor(container) {
    this.container = container;
    this.window = new Window(CHARTS.flatMap((c) => c.series.map((s) => s.key)), WINDOW_S);
    this.t0 = performance.now() / 1000;
    this.charts = CHARTS.map((chart) => this.make(chart));
    window.addEventListener('resize', () => this.resize());
    this.resize();
  }

  make(chart) {
    const box = document.createElement('div');
    box.className = 'plot';
    this.container.appendChild(box);
    const axes = [
      { stroke: '#aab', grid: { stroke: '#ffffff14' }, ticks: { stroke: '#ffffff30' } },
      ...chart.series.map((s, i) => axisFor(s, i === 0 ? 3 : 1)),
    ];
    const options = {
      title: chart.title,
      width: 300,
      height: 150,
      scales: { x: { time: false }, ...Object.fromEntries(chart.series.map((s) => [s.scale, { auto: true }])) },
      axes,
      series: [{ label: 'wall time (s)' }, ...chart.series.map((s) => ({ label: s.label, stroke: s.stroke, scale: s.scale, width: 1.5 }))],
      legend: { live: false },
      cursor: { show: false },
    };
    return { plot: new uPlot(options, [[], ...chart.series.map(() => [])], box), chart, box };
  }

  /** Adds one stats message (picked displacement in m, or null). */
  add(stats) {
    const sample = { ...stats, picked_mm: stats.picked_displacement == null ? null : 1000 * stats.picked_displacement };
    this.window.push(performance.now() / 1000 - this.t0, sample);
    for (const { plot, chart } of this.charts) {
      plot.setData([this.window.t, ...chart.series.map((s) => this.window.columns[s.key])]);
    }
  }

  resize() {
    const width = Math.max(200, Math.floor(this.container.clientWidth / this.charts.length) - 8);
    const height = Math.max(100, this.container.clientHeight - 48);
    for (const { plot } of this.charts) plot.setSize({ width, height });
  }
}
