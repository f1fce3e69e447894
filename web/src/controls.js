// The control panel (lil-gui): simulation (pause, step, reset, speed), material
// (k1, c1, c2 while it runs), tools (mouse mode, pull stiffness, indenter radius)
// and view (colour field, edges). Parameter changes go out as `param` messages.

import GUI from 'lil-gui';
import { FIELDS } from './fields.js';

/** Material and speed sliders sent as `param` messages, with their ranges as multiples of the start value. */
const PARAMS = [
  { name: 'k1', label: 'k1 (N/m)', low: 0.1, high: 5 },
  { name: 'c1', label: 'c1 (N s/m)', low: 0.1, high: 5 },
  { name: 'c2', label: 'c2 (N s/m)', low: 0.1, high: 5 },
];

/** Sends `value` at most every `ms`, and always the last one. */
function throttled(ms, fn) {
  let last = 0, timer = null, pending;
  return (value) => {
    pending = value;
    const wait = last + ms - performance.now();
    if (wait <= 0) {
      last = performance.now();
      fn(pending);
    } else if (!timer) {
      timer = setTimeout(() => {
        timer = null;
        last = performance.now();
        fn(pending);
      }, wait);
    }
  };
}

export class Controls {
  /**
   * @param {(message:object) => boolean} send
   * @param {object} settings shared state: mode, radius, field, edges (read by the picker and main)
   * @param {{onField:(name:string)=>void, onEdges:(on:boolean)=>void}} hooks
   */
  constructor(send, settings, hooks) {
    this.send = send;
    this.settings = settings;
    this.hooks = hooks;
    this.values = { paused: false, stepCount: 1, speed: 1, pull_stiffness: 10, k1: 1, c1: 1, c2: 1 };
    this.gui = new GUI({ title: 'rheo live' });
    this.buildSimulation();
    this.material = this.gui.addFolder('Material (whole object)');
    this.buildTools();
    this.buildView();
  }

  param(name) {
    return throttled(100, (value) => this.send({ type: 'param', name, value }));
  }

  buildSimulation() {
    const f = this.gui.addFolder('Simulation');
    const v = this.values;
    this.pausedCtl = f.add(v, 'paused').name('pause').onChange((on) => this.send({ type: on ? 'pause' : 'resume' }));
    const actions = {
      step: () => this.send({ type: 'step', n: Math.max(1, Math.round(v.stepCount)) }),
      reset: () => this.send({ type: 'reset' }),
    };
    f.add(v, 'stepCount', 1, 1000, 1).name('steps per click');
    this.stepCtl = f.add(actions, 'step').name('step (while paused)');
    f.add(actions, 'reset').name('reset to rest');
    this.speedCtl = f.add(v, 'speed', 0.05, 4, 0.05).name('speed factor').onChange(this.param('speed'));
  }

  buildTools() {
    const f = this.gui.addFolder('Tools');
    const s = this.settings;
    f.add(s, 'mode', { 'orbit (Shift: pull, Ctrl/Alt: press)': 'orbit', 'left-drag pulls': 'pull', 'left-drag presses': 'press' })
      .name('mouse');
    this.pullCtl = f.add(this.values, 'pull_stiffness', 0.5, 100, 0.5).name('pull stiffness x k1')
      .onChange(this.param('pull_stiffness'));
    this.radiusCtl = f.add(s, 'radius', 0.01, 10).name('indenter radius (m)');
  }

  buildView() {
    const f = this.gui.addFolder('View');
    const s = this.settings;
    this.fieldCtl = f.add(s, 'field', {}).name('colour by').onChange((name) => this.hooks.onField(name));
    f.add(s, 'edges').name('show edges').onChange((on) => this.hooks.onEdges(on));
  }

  /** A new scene: material slider ranges from its parameters, the fields it offers, indenter size. */
  setScene(scene, fields, size) {
    for (const c of [...this.material.controllers]) c.destroy();
    const p = scene.params;
    for (const { name, label, low, high } of PARAMS) {
      if (typeof p[name] !== 'number') continue;
      this.values[name] = p[name];
      this.material.add(this.values, name, p[name] * low, p[name] * high).name(label).onChange(this.param(name));
    }
    this.fieldCtl.options(Object.fromEntries(fields.map((name) => [FIELDS[name].label, name])));
    if (!fields.includes(this.settings.field)) this.settings.field = fields[0];
    this.fieldCtl.setValue(this.settings.field);
    this.radiusCtl.min(size / 200).max(size / 3);
    // A tenth of the object's size at first: wider than a lattice spacing, so it cannot slip between vertices.
    const r = this.settings.radius || size / 10;
    this.settings.radius = Math.min(Math.max(r, size / 200), size / 3);
    this.radiusCtl.updateDisplay();
    this.setParams(p);
  }

  /** Shows the server's parameter values without sending them back. */
  setParams(p) {
    this.serverParams = p;
    for (const name of ['paused', 'speed', 'pull_stiffness', ...PARAMS.map((q) => q.name)]) {
      if (p[name] !== undefined) this.values[name] = p[name];
    }
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
    this.stepCtl.enable(this.values.paused);
  }

  /** The server refused a change (an error naming `param`, `pause`, ...): show its values again. */
  refused() {
    if (this.serverParams) this.setParams(this.serverParams);
  }
}
