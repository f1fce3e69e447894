// Per-vertex scalar fields the surface can be coloured by, and their colour maps.
// Displacement is computed here from positions; speed is the server's field when
// it sends one, else estimated from two frames; strain and the damper extension
// (the plastic part) come from the server (scene.fields, docs/live.md).

/** The fields the page offers, keyed by the name used in the GUI and in scene.fields. */
/** floor: the smallest colour range, per metre of object size (lengths) or absolute (ratios). */
export const FIELDS = {
  displacement: { label: 'displacement |x - x0| (m)', signed: false, floor: 1e-3, perSize: true },
  speed: { label: 'speed |v| (m/s)', signed: false, floor: 1e-3, perSize: true },
  strain: { label: 'strain (l - L) / L', signed: true, floor: 1e-3, perSize: false },
  plastic: { label: 'damper extension (l - l_v) / L, plastic', signed: true, floor: 1e-3, perSize: false },
};

/** Names of the fields available for a scene (displacement and speed always are). */
export function availableFields(scene) {
  const sent = scene.fields ?? [];
  return Object.keys(FIELDS).filter((name) => name === 'displacement' || name === 'speed' || sent.includes(name));
}

/**
 * Writes field `name` for every surface vertex into `out` ([n_s]).
 * @param {string} name a key of FIELDS
 * @param {{positions:Float32Array, fields:Float32Array[], time:number}} frame latest frame
 * @param {{positions:Float32Array, time:number}|null} previous the frame before (for speed)
 * @param {Float32Array} rest [3 n_s] rest positions
 * @param {string[]} sent scene.fields
 */
export function computeField(name, frame, previous, rest, sent, out) {
  const index = sent.indexOf(name);
  if (index >= 0) {
    out.set(frame.fields[index]);
    return;
  }
  const x = frame.positions;
  if (name === 'displacement') {
    for (let i = 0; i < out.length; ++i) {
      out[i] = Math.hypot(x[3 * i] - rest[3 * i], x[3 * i + 1] - rest[3 * i + 1], x[3 * i + 2] - rest[3 * i + 2]);
    }
  } else if (name === 'speed' && previous && frame.time > previous.time) {
    const p = previous.positions;
    const inv = 1 / (frame.time - previous.time);
    for (let i = 0; i < out.length; ++i) {
      out[i] = inv * Math.hypot(x[3 * i] - p[3 * i], x[3 * i + 1] - p[3 * i + 1], x[3 * i + 2] - p[3 * i + 2]);
    }
  } else {
    out.fill(0);  // speed before a second frame, or a field the server does not send
  }
}

/**
 * Colour range that follows the data: grows at once, shrinks slowly, so the
 * colours neither flicker nor stay saturated after the object relaxes.
 */
export class AutoRange {
  constructor() {
    this.max = 0;
  }

  /**
   * Folds in the field's values; returns the half-width (signed) or top (unsigned) of the range,
   * at least `floor` so that rounding noise at rest does not fill the colour map.
   */
  update(values, floor) {
    let top = 0;
    for (let i = 0; i < values.length; ++i) top = Math.max(top, Math.abs(values[i]));
    this.max = Math.max(top, 0.97 * this.max, floor);
    return this.max;
  }
}

/** The colour-range floor of a field for an object of `size` m. */
export function floorOf(name, size) {
  const f = FIELDS[name];
  return f.perSize ? f.floor * size : f.floor;
}

// Ordered stops: from a neutral grey (at rest) through yellow and orange to dark red
// for magnitudes, and blue-grey-red for signed fields.
const SEQUENTIAL = [[0.78, 0.8, 0.84], [0.99, 0.88, 0.45], [0.98, 0.6, 0.25], [0.87, 0.25, 0.2], [0.55, 0.05, 0.15]];
const DIVERGING = [[0.23, 0.30, 0.75], [0.55, 0.69, 0.99], [0.87, 0.87, 0.87], [0.96, 0.6, 0.48], [0.71, 0.02, 0.15]];

function ramp(stops, t, out, offset) {
  const s = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(s), stops.length - 2);
  const f = s - i;
  for (let c = 0; c < 3; ++c) out[offset + c] = stops[i][c] + f * (stops[i + 1][c] - stops[i][c]);
}

/** Maps a value to RGB (0..1) written at out[offset..offset+2]. */
export function colourOf(value, range, signed, out, offset) {
  if (signed) ramp(DIVERGING, 0.5 + 0.5 * value / range, out, offset);
  else ramp(SEQUENTIAL, value / range, out, offset);
}

/** CSS gradient of a field's map, for the legend. */
export function legendGradient(signed) {
  const stops = (signed ? DIVERGING : SEQUENTIAL).map(
    (c, i, all) => `rgb(${c.map((v) => Math.round(255 * v)).join(',')}) ${(100 * i) / (all.length - 1)}%`,
  );
  return `linear-gradient(to right, ${stops.join(', ')})`;
}
