// Field computation and colour maps of web/src/fields.js on small hand-checked cases.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { AutoRange, availableFields, colourOf, computeField, floorOf } from '../../../web/src/fields.js';

const rest = new Float32Array([0, 0, 0, 1, 0, 0]);

test('displacement is |x - x0| per vertex', () => {
  const out = new Float32Array(2);
  computeField('displacement', { positions: new Float32Array([3, 4, 0, 1, 0, 2]), fields: [], time: 1 }, null, rest, [], out);
  assert.deepEqual([...out], [5, 2]);
});

test('speed uses the server field when sent, else the change between two frames', () => {
  const out = new Float32Array(2);
  const sent = ['speed', 'strain'];
  const frame = { positions: new Float32Array([0, 0, 1, 1, 0, 0]), fields: [new Float32Array([7, 8]), new Float32Array([1, 1])], time: 0.5 };
  computeField('speed', frame, null, rest, sent, out);
  assert.deepEqual([...out], [7, 8]);
  const previous = { positions: new Float32Array([0, 0, 0, 1, 0, 0]), time: 0.25 };
  computeField('speed', { ...frame, fields: [] }, previous, rest, [], out);
  assert.deepEqual([...out], [4, 0]);
});

test('only fields the server sends are offered, besides displacement and speed', () => {
  assert.deepEqual(availableFields({ fields: [] }), ['displacement', 'speed']);
  assert.deepEqual(availableFields({ fields: ['speed', 'strain', 'plastic'] }), ['displacement', 'speed', 'strain', 'plastic']);
});

test('the colour range grows at once, shrinks slowly and keeps its floor', () => {
  const range = new AutoRange();
  assert.equal(range.update(new Float32Array([0, 0]), floorOf('displacement', 10)), 0.01);
  assert.equal(range.update(new Float32Array([-3, 2]), 0.01), 3);
  const next = range.update(new Float32Array([0]), 0.01);
  assert.ok(next < 3 && next > 2.8, `${next}`);
});

test('signed maps put zero in the middle, unsigned at the start', () => {
  const a = new Float32Array(3), b = new Float32Array(3), c = new Float32Array(3);
  colourOf(-1, 1, true, a, 0);
  colourOf(0, 1, true, b, 0);
  colourOf(1, 1, true, c, 0);
  assert.ok(a[2] > a[0] && c[0] > c[2], 'negative is blue, positive red');
  assert.ok(Math.abs(b[0] - b[2]) < 1e-6, 'zero is grey');
  const lo = new Float32Array(3), hi = new Float32Array(3);
  colourOf(0, 1, false, lo, 0);
  colourOf(5, 1, false, hi, 0);
  assert.ok(hi[2] < lo[2], 'saturates at the warm end');
});
