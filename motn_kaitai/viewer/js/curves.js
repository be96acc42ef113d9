// Curve evaluation for the viewer, written from docs/SEMANTICS.md ("The reading the library
// implements", "Evaluation"); it must give the numbers of motn_kaitai.evaluate (Sequence.sample()).
// Keys come from the generated parser (frame, 2-bit code, binary16 words); nothing here reads bytes.
"use strict";
var MotnCurves = (function () {
  var FPS = 30;                       // slopes are per second at 30 frames per second
  var TWO_PI = 2 * Math.PI;           // rotations are stored in revolutions; the API gives radians
  var ANGLE16 = TWO_PI / 65536;       // int16 angles: 0x10000 = one turn

  // IEEE binary16 bits -> number, exactly (subnormals, infinities and NaN included).
  function halfToFloat(bits) {
    var sign = bits & 0x8000 ? -1 : 1;
    var exp = (bits >> 10) & 0x1f;
    var frac = bits & 0x3ff;
    if (exp === 0) return sign * frac * Math.pow(2, -24);
    if (exp === 31) return frac ? NaN : sign * Infinity;
    return sign * (1024 + frac) * Math.pow(2, exp - 25);
  }

  // A key's [value, slope in, slope out] in stored units (metres or revolutions; slopes per
  // second). Code 0: no words, value 0 with flat tangents (option "zero"); 1: [value], flat;
  // 2: [slope, value], the slope on both sides; 3: [slope in, slope out, value].
  function keyParts(code, words) {
    if (code === 0) return [0, 0, 0];
    var value = halfToFloat(words[code - 1]);
    if (code === 1) return [value, 0, 0];
    return [value, halfToFloat(words[0]), halfToFloat(words[code - 2])];
  }

  // One keyframed track at frames 0 .. frameCount-1. keys: [{frame, code, words}] in file order;
  // scale: 1 for positions, 2*pi for rotations in radians. Between keys k and k+1 (frames f0 < f1)
  // the cubic Hermite segment with the out-slope of k and the in-slope of k+1, each times d/30;
  // keys on the same frame are a step (the later key holds at that frame); the value holds
  // after the last key. This is evaluate._sample_general, one track at a time.
  function sampleTrack(keys, frameCount, scale) {
    var fc = Math.max(frameCount | 0, 0);
    var out = new Float64Array(fc);
    var n = keys.length;
    if (n === 0 || fc === 0) return out;
    var order = [];
    for (var i = 0; i < n; i++) order.push(i);
    var clip = function (f) { return Math.min(Math.max(f, 0), fc - 1); };
    // Frames never decrease in a sound record; where they do, keys are taken in frame order
    // (a stable sort, as numpy's argsort(kind="stable")).
    order.sort(function (a, b) { return clip(keys[a].frame) - clip(keys[b].frame) || a - b; });
    var frames = [], clipped = [], values = [], sIn = [], sOut = [];
    order.forEach(function (j) {
      var p = keyParts(keys[j].code, keys[j].words);
      frames.push(keys[j].frame);
      clipped.push(clip(keys[j].frame));
      values.push(p[0] * scale);
      sIn.push(p[1] * scale);
      sOut.push(p[2] * scale);
    });
    var k = 0;
    for (var t = 0; t < fc; t++) {
      while (k + 1 < n && clipped[k + 1] <= t) k++;  // the last key at or before t
      var k1 = Math.min(k + 1, n - 1);
      var f0 = frames[k], d = frames[k1] - f0;
      var v0 = values[k];
      if (k < n - 1 && d > 0 && t > f0) {
        var u = (t - f0) / d, u2 = u * u, u3 = u2 * u;
        var m0 = sOut[k] * d / FPS, m1 = sIn[k1] * d / FPS;
        out[t] = (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * m0
          + (3 * u2 - 2 * u3) * values[k1] + (u3 - u2) * m1;
      } else {
        out[t] = v0;
      }
    }
    return out;
  }

  // Per-frame words as values: "angle16" int16 angles in radians, "binary16" floats as they are.
  function frameValues(words, encoding, count) {
    var out = new Float64Array(count);
    for (var i = 0; i < count; i++) {
      var w = words[i] & 0xffff;
      out[i] = encoding === "angle16" ? (w >= 0x8000 ? w - 0x10000 : w) * ANGLE16 : halfToFloat(w);
    }
    return out;
  }

  // Radians to the unit shown (positions and scales are never converted).
  function shown(value, channel, unit) {
    return channel === "rot" && unit === "deg" ? value * 180 / Math.PI : value;
  }

  // Column-major 3x3 rotation R = Rz * Ry * Rx (X applied first), the project's Euler order.
  function eulerMatrix(rx, ry, rz) {
    var cx = Math.cos(rx), sx = Math.sin(rx), cy = Math.cos(ry), sy = Math.sin(ry);
    var cz = Math.cos(rz), sz = Math.sin(rz);
    return [
      [cz * cy, sz * cy, -sy],                                      // image of the x axis
      [cz * sy * sx - sz * cx, sz * sy * sx + cz * cx, cy * sx],    // image of the y axis
      [cz * sy * cx + sz * sx, sz * sy * cx - cz * sx, cy * cx],    // image of the z axis
    ];
  }

  return { FPS: FPS, TWO_PI: TWO_PI, halfToFloat: halfToFloat, keyParts: keyParts,
           sampleTrack: sampleTrack, frameValues: frameValues, shown: shown, eulerMatrix: eulerMatrix };
})();
