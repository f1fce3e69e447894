// The sliding window behind the live plots (web/src/plots.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Window, tickLabel } from '../../../web/src/plots.js';

test('keeps the last `seconds` of samples, a missing key is a gap (null)', () => {
  const w = new Window(['a', 'b'], 10);
  for (let t = 0; t <= 25; t += 5) w.push(t, { a: t, b: t > 10 ? -t : undefined });
  assert.deepEqual(w.t, [15, 20, 25]);
  assert.deepEqual(w.columns.a, [15, 20, 25]);
  assert.deepEqual(w.columns.b, [-15, -20, -25]);
  w.push(26, { a: 1 });
  assert.deepEqual(w.t, [20, 25, 26]);
  assert.deepEqual(w.columns.b, [-20, -25, null]);
});

test('tick labels keep three digits and switch to exponents for tiny values', () => {
  assert.deepEqual([0, 1.23456, 250, 0.0125, 3.2e-6, -4e-7, 123456].map(tickLabel),
    ['0', '1.23', '250', '0.0125', '3.2e-6', '-4.0e-7', '1.2e+5']);
});
