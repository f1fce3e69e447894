// Frame decoding and scene checks of web/src/protocol.js against hand-built messages.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { FRAME_HEADER_BYTES, FRAME_MAGIC, checkScene, decodeFrame } from '../../../web/src/protocol.js';

/** A frame as docs/live.md lays it out, written field by field. */
function frame({ step = 7, time = 0.007, wall = 12.5, positions = [], fields = [], magic = FRAME_MAGIC, version = 1 }) {
  const count = positions.length / 3;
  const buffer = new ArrayBuffer(FRAME_HEADER_BYTES + 4 * (positions.length + fields.flat().length));
  const view = new DataView(buffer);
  view.setUint32(0, magic, true);
  view.setUint32(4, version, true);
  view.setBigUint64(8, BigInt(step), true);
  view.setFloat64(16, time, true);
  view.setFloat64(24, wall, true);
  view.setUint32(32, count, true);
  view.setUint32(36, fields.length, true);
  [...positions, ...fields.flat()].forEach((v, i) => view.setFloat32(FRAME_HEADER_BYTES + 4 * i, v, true));
  return buffer;
}

test('magic spells RHEF in memory', () => {
  const bytes = new Uint8Array(frame({}), 0, 4);
  assert.equal(String.fromCharCode(...bytes), 'RHEF');
});

test('decodes header, positions and field blocks', () => {
  const f = decodeFrame(frame({ step: 2 ** 40 + 3, time: 1.25, wall: 99.5, positions: [1, 2, 3, 4, 5, 6],
    fields: [[0.5, 0.25], [-1, 2]] }), 2);
  assert.equal(f.step, 2 ** 40 + 3);
  assert.equal(f.time, 1.25);
  assert.equal(f.wallTime, 99.5);
  assert.equal(f.count, 2);
  assert.deepEqual([...f.positions], [1, 2, 3, 4, 5, 6]);
  assert.deepEqual(f.fields.map((b) => [...b]), [[0.5, 0.25], [-1, 2]]);
});

test('rejects a wrong magic, version, field count or size', () => {
  assert.throws(() => decodeFrame(new ArrayBuffer(12), 0), /shorter than its 40-byte header/);
  assert.throws(() => decodeFrame(frame({ magic: 0x12345678 }), 0), /magic 0x12345678/);
  assert.throws(() => decodeFrame(frame({ version: 2 }), 0), /version 2/);
  assert.throws(() => decodeFrame(frame({ positions: [1, 2, 3], fields: [[1]] }), 3), /1 fields, the scene announced 3/);
  const cut = frame({ positions: [1, 2, 3, 4, 5, 6] }).slice(0, FRAME_HEADER_BYTES + 20);
  assert.throws(() => decodeFrame(cut, 0), /60 bytes, 2 vertices and 0 fields need 64/);
});

test('checkScene names the malformed field', () => {
  const good = { type: 'scene', surface_vertices: [4, 9], positions: [0, 0, 0, 1, 1, 1],
    rest_positions: [0, 0, 0, 1, 1, 1], triangles: [], params: { k1: 1 } };
  assert.equal(checkScene(good), good);
  assert.throws(() => checkScene({ ...good, positions: [0, 0, 0] }), /'positions'/);
  assert.throws(() => checkScene({ ...good, triangles: [0, 1] }), /'triangles'/);
  assert.throws(() => checkScene({ ...good, fixed: 3 }), /'fixed'/);
  assert.throws(() => checkScene({ ...good, params: null }), /'params'/);
});
