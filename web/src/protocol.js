// The wire protocol of `rheo serve` (docs/live.md): decoding of the binary
// frames and the WebSocket connection with reconnect. No DOM, no three.js.

/** 'R','H','E','F' read as a little-endian u32. */
export const FRAME_MAGIC = 0x46454852;
/** The frame layout this page reads. */
export const FRAME_VERSION = 1;
/** Bytes before the positions: magic, version, step, sim time, wall time, count, field count. */
export const FRAME_HEADER_BYTES = 40;

/**
 * Decodes one binary frame.
 * @param {ArrayBuffer} buffer the message
 * @param {number} fieldCount fields the scene announced (scene.fields.length)
 * @returns {{step:number, time:number, wallTime:number, count:number,
 *   positions:Float32Array, fields:Float32Array[]}} positions [3 count] m, fields [field][count]
 * @throws {Error} naming what is wrong (magic, version, size)
 */
export function decodeFrame(buffer, fieldCount) {
  if (buffer.byteLength < FRAME_HEADER_BYTES) {
    throw new Error(`frame of ${buffer.byteLength} bytes is shorter than its ${FRAME_HEADER_BYTES}-byte header`);
  }
  const view = new DataView(buffer);
  const magic = view.getUint32(0, true);
  if (magic !== FRAME_MAGIC) throw new Error(`frame magic 0x${magic.toString(16)} is not 'RHEF'`);
  const version = view.getUint32(4, true);
  if (version !== FRAME_VERSION) throw new Error(`frame version ${version}, this page reads ${FRAME_VERSION}`);
  const count = view.getUint32(32, true);
  const fields = view.getUint32(36, true);
  if (fields !== fieldCount) throw new Error(`frame has ${fields} fields, the scene announced ${fieldCount}`);
  const expected = FRAME_HEADER_BYTES + 4 * count * (3 + fields);
  if (buffer.byteLength !== expected) {
    throw new Error(`frame of ${buffer.byteLength} bytes, ${count} vertices and ${fields} fields need ${expected}`);
  }
  const positions = new Float32Array(buffer, FRAME_HEADER_BYTES, 3 * count);
  const blocks = [];
  for (let f = 0; f < fields; ++f) {
    blocks.push(new Float32Array(buffer, FRAME_HEADER_BYTES + 4 * count * (3 + f), count));
  }
  return {
    step: Number(view.getBigUint64(8, true)),
    time: view.getFloat64(16, true),
    wallTime: view.getFloat64(24, true),
    count,
    positions,
    fields: blocks,
  };
}

/** Checks the parts of a scene message the page relies on; throws naming the field. */
export function checkScene(scene) {
  const need = (name, ok) => {
    if (!ok) throw new Error(`scene message: field '${name}' is missing or malformed`);
  };
  const n = Array.isArray(scene.surface_vertices) ? scene.surface_vertices.length : -1;
  need('surface_vertices', n >= 0);
  need('positions', Array.isArray(scene.positions) && scene.positions.length === 3 * n);
  need('rest_positions', Array.isArray(scene.rest_positions) && scene.rest_positions.length === 3 * n);
  need('triangles', Array.isArray(scene.triangles) && scene.triangles.length % 3 === 0);
  need('params', scene.params !== null && typeof scene.params === 'object');
  for (const name of ['fixed', 'edges', 'loads', 'fields']) {
    need(name, scene[name] === undefined || Array.isArray(scene[name]));
  }
  return scene;
}

/**
 * One WebSocket to the simulator, reopened after it closes.
 * Handlers (all optional): onScene(scene), onFrame(frame), onMessage(json)
 * for every other JSON message, onStatus({state, text}) with state one of
 * 'connecting', 'open', 'closed'.
 */
export class Connection {
  /** @param {string} url ws:// address of /ws @param {object} handlers */
  constructor(url, handlers) {
    this.url = url;
    this.handlers = handlers;
    this.socket = null;
    this.fieldCount = 0;
    this.retryMs = 500;
    this.timer = null;
    this.open();
  }

  /** Sends one client message (an object, sent as JSON); false when not connected. */
  send(message) {
    if (!this.socket || this.socket.readyState !== WebSocket.OPEN) return false;
    this.socket.send(JSON.stringify(message));
    return true;
  }

  /** True while the socket is open. */
  get connected() {
    return this.socket !== null && this.socket.readyState === WebSocket.OPEN;
  }

  open() {
    this.timer = null;
    this.status('connecting', `connecting to ${this.url}`);
    const socket = new WebSocket(this.url);
    socket.binaryType = 'arraybuffer';
    socket.onopen = () => {
      this.retryMs = 500;
      this.status('open', 'connected');
    };
    socket.onmessage = (event) => this.receive(event.data);
    socket.onclose = (event) => this.closed(event);
    this.socket = socket;
  }

  receive(data) {
    try {
      if (data instanceof ArrayBuffer) {
        this.handlers.onFrame?.(decodeFrame(data, this.fieldCount));
        return;
      }
      const message = JSON.parse(data);
      if (message.type === 'scene') {
        checkScene(message);
        this.fieldCount = (message.fields ?? []).length;
        this.handlers.onScene?.(message);
      } else {
        this.handlers.onMessage?.(message);
      }
    } catch (error) {
      this.handlers.onMessage?.({ type: 'error', message: `page: ${error.message}` });
    }
  }

  closed(event) {
    this.socket = null;
    const why = event.reason ? `: ${event.reason}` : event.code === 1006 ? ' (server stopped or unreachable)' : '';
    const seconds = (this.retryMs / 1000).toFixed(1);
    this.status('closed', `connection closed${why}; retrying in ${seconds} s`);
    this.timer = setTimeout(() => this.open(), this.retryMs);
    this.retryMs = Math.min(this.retryMs * 2, 8000);
  }

  status(state, text) {
    this.handlers.onStatus?.({ state, text });
  }
}
