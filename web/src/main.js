// Wires the page together: the connection feeds the view, the plots and the
// panel; the picker and the panel send the user's actions back. `window.rheo`
// exposes counters and a projection for the end-to-end test (tests/web).

import { Connection } from './protocol.js';
import { View } from './scene.js';
import { Picker } from './picking.js';
import { Controls } from './controls.js';
import { Plots } from './plots.js';
import { FIELDS, AutoRange, availableFields, colourOf, computeField, floorOf, legendGradient } from './fields.js';
import { Hud } from './hud.js';

const settings = { mode: 'orbit', radius: 0, field: 'displacement', edges: true };
const hud = new Hud(document);
const view = new View(document.getElementById('view'));
const plots = new Plots(document.getElementById('plots'));

let scene = null, rest = null, values = null, colours = null;
let frame = null, previous = null;
const range = new AutoRange();

const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
const send = (message) => connection.send(message);
const picker = new Picker(view, send, settings);
const controls = new Controls(send, settings, {
  onField: () => {
    range.max = 0;
    recolour();
  },
  onEdges: (on) => view.setEdgesVisible(on),
});

/** Test and debugging hooks; nothing in the page reads them. */
const rheo = {
  framesReceived: 0,
  frameStep: null,
  scenesReceived: 0,
  scene: null,
  params: null,
  stats: null,
  errors: [],
  status: 'connecting',
  /** CSS pixel position of a vertex id (must be a surface vertex). */
  project: (vertexId) => view.project(scene.surface_vertices.indexOf(vertexId)),
  /** The tool being dragged now ('pull', 'press') or null. */
  tool: () => picker.drag?.tool ?? null,
  /** Vertex id last grabbed, or null. */
  picked: () => (picker.picked < 0 ? null : scene.surface_vertices[picker.picked]),
  send,
};
window.rheo = rheo;

function onScene(message) {
  scene = message;
  rheo.scene = message;
  rheo.scenesReceived += 1;
  const n = scene.surface_vertices.length;
  rest = Float32Array.from(scene.rest_positions);
  values = new Float32Array(n);
  colours = new Float32Array(3 * n);
  previous = null;
  // Until the first frame: the scene's positions, and zero for the server's fields.
  const fields = (scene.fields ?? []).map(() => new Float32Array(n));
  frame = { step: scene.step ?? 0, time: scene.time ?? 0, positions: Float32Array.from(scene.positions), fields };
  view.setScene(scene);
  view.setEdgesVisible(settings.edges);
  picker.setScene(scene);
  controls.setScene(scene, availableFields(scene), view.size);
  hud.setScene(scene);
  range.max = 0;
  recolour();
}

function onFrame(next) {
  if (!scene) return;
  if (next.count !== scene.surface_vertices.length) {
    hud.error(`frame of ${next.count} vertices for a scene of ${scene.surface_vertices.length}`);
    return;
  }
  if (frame && next.time > frame.time) previous = frame;
  if (frame && next.time < frame.time) previous = null;  // reset
  frame = next;
  rheo.framesReceived += 1;
  rheo.frameStep = next.step;
  recolour();
  picker.refresh();
  hud.frame(frame);
}

function recolour() {
  if (!scene || !frame || frame.fields.length !== (scene.fields ?? []).length) return;
  computeField(settings.field, frame, previous, rest, scene.fields ?? [], values);
  const top = range.update(values, floorOf(settings.field, view.size));
  const signed = FIELDS[settings.field].signed;
  for (let i = 0; i < values.length; ++i) colourOf(values[i], top, signed, colours, 3 * i);
  view.update(frame.positions, colours, frame.time);
  hud.legend(FIELDS[settings.field].label, legendGradient(signed), signed ? -top : 0, top);
}

function onMessage(message) {
  switch (message.type) {
    case 'stats':
      rheo.stats = message;
      plots.add(message);
      hud.stats(message);
      break;
    case 'params':
      rheo.params = message.params;
      controls.setParams(message.params);
      break;
    case 'state':
      rheo.state = message;
      break;
    case 'error':
      rheo.errors.push(message.message);
      hud.error(message.message);
      if (/^(param|pause|resume|step)\b/.test(message.message)) controls.refused();
      if (/^(grab|drag|press)\b/.test(message.message)) picker.cancel();
      break;
    default:
      break;
  }
}

const connection = new Connection(url, {
  onScene,
  onFrame,
  onMessage,
  onStatus: ({ state, text }) => {
    rheo.status = state;
    hud.status(state, text);
  },
});
