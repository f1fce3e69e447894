// Text over the view: connection banner, step and time, colour legend, errors.

function format(value, digits = 3) {
  if (value === null || value === undefined || Number.isNaN(value)) return '-';
  const a = Math.abs(value);
  if (a !== 0 && (a < 1e-3 || a >= 1e4)) return value.toExponential(2);
  return value.toFixed(digits);
}

export class Hud {
  constructor(doc) {
    this.banner = doc.getElementById('banner');
    this.info = doc.getElementById('info');
    this.legendBox = doc.getElementById('legend');
    this.errors = doc.getElementById('errors');
    this.title = '';
    this.lastFrame = null;
    this.frameTimes = [];
  }

  /** Connection state: 'connecting', 'open' or 'closed', with a sentence. */
  status(state, text) {
    this.banner.className = `banner ${state}`;
    this.banner.textContent = state === 'closed' ? `Not connected to rheo serve: ${text}` : text;
    this.banner.hidden = state === 'open';
  }

  setScene(scene) {
    const n = scene.surface_vertices.length, t = scene.triangles.length / 3;
    const engine = scene.engine ? `, engine ${scene.engine}` + (scene.threads ? ` x${scene.threads}` : '') : '';
    this.title = `${scene.scenario ?? 'scene'}: ${scene.vertex_count} vertices, ${n} on the surface, ${t} triangles${engine}`;
  }

  frame(frame) {
    const now = performance.now();
    this.frameTimes.push(now);
    while (this.frameTimes[0] < now - 1000) this.frameTimes.shift();
    this.lastFrame = frame;
  }

  stats(s) {
    const f = this.lastFrame;
    const lines = [
      this.title,
      `step ${s.step ?? f?.step ?? '-'}   t = ${format(s.time ?? f?.time, 3)} s   ${this.frameTimes.length} frames/s`,
      `real-time factor ${format(s.realtime_factor, 2)}   lateness p99 ${format(s.lateness_p99_ms, 3)} ms   ` +
        `frame latency p99 ${format(s.frame_latency_p99_ms, 2)} ms` + (s.paused ? '   PAUSED' : ''),
      'drag: orbit   right-drag: pan   wheel: zoom   Shift+drag: pull   Ctrl/Alt+drag: press',
    ];
    this.info.textContent = lines.join('\n');
  }

  legend(label, gradient, low, high) {
    this.legendBox.querySelector('.label').textContent = label;
    this.legendBox.querySelector('.bar').style.background = gradient;
    this.legendBox.querySelector('.low').textContent = format(low);
    this.legendBox.querySelector('.high').textContent = format(high);
  }

  /** Shows an error for a few seconds. */
  error(message) {
    const line = document.createElement('div');
    line.textContent = message;
    this.errors.appendChild(line);
    while (this.errors.children.length > 4) this.errors.firstChild.remove();
    setTimeout(() => line.remove(), 6000);
  }
}
