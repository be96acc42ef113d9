// The 3-D point preview: the root and the IK targets (every bone with position channels: only
// the targets carry positions, docs/SEMANTICS.md) at their stored positions, the rotations
// of those bones as small axis triads (R = Rz*Ry*Rx), on a canvas with an orbit camera (drag to
// turn, wheel to zoom). The game solves the limbs from these targets; the preview does not.
"use strict";
var MotnPreview = (function () {
  var AXIS_COLOURS = ["#d33", "#2a2", "#36c"];
  var TRIAD = 0.12;  // metres

  function Preview(canvas) {
    this.canvas = canvas;
    this.yaw = 0.6;
    this.pitch = 0.35;
    this.distance = 4;
    this.points = [];
    this.frame = 0;
    this.centre = [0, 0.8, 0];
    var self = this, drag = null;
    canvas.addEventListener("pointerdown", function (e) { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener("pointerup", function () { drag = null; });
    canvas.addEventListener("pointermove", function (e) {
      if (!drag) return;
      self.yaw += (e.clientX - drag[0]) * 0.01;
      self.pitch = Math.max(-1.5, Math.min(1.5, self.pitch + (e.clientY - drag[1]) * 0.01));
      drag = [e.clientX, e.clientY];
      self.draw();
    });
    canvas.addEventListener("wheel", function (e) {
      e.preventDefault();
      self.distance = Math.max(0.5, Math.min(50, self.distance * Math.exp(e.deltaY * 0.001)));
      self.draw();
    }, { passive: false });
  }

  // sample: MotnReader.sample() output. Builds per point a position and rotation per frame.
  Preview.prototype.setSample = function (sample, labelOf) {
    var byBone = {};
    sample.tracks.forEach(function (t) {
      var key = t.node_index !== null ? "n" + t.node_index : "b" + t.bone_id;
      (byBone[key] = byBone[key] || { bone: t.bone_id, node: t.node_index, pos: {}, rot: {} });
      if (t.channel === "pos") byBone[key].pos[t.axis] = t.values;
      if (t.channel === "rot") byBone[key].rot[t.axis] = t.values;
    });
    var points = [];
    Object.keys(byBone).forEach(function (key) {
      var b = byBone[key];
      var isProp = b.node !== null && b.node !== undefined;
      if (!isProp && b.bone !== 0 && !Object.keys(b.pos).length) return;  // a target has a position
      points.push({ label: isProp ? "node " + b.node : labelOf(b.bone), bone: b.bone, pos: b.pos, rot: b.rot });
    });
    this.points = points;
    this.frames = sample.frames;
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    var self = this;
    for (var f = 0; f < sample.frames; f++) {
      points.forEach(function (p) {
        var v = self.position(p, f);
        for (var i = 0; i < 3; i++) if (isFinite(v[i])) { lo[i] = Math.min(lo[i], v[i]); hi[i] = Math.max(hi[i], v[i]); }
      });
    }
    if (!isFinite(lo[0])) { lo = [-1, 0, -1]; hi = [1, 1.6, 1]; }
    this.centre = [0, 1, 2].map(function (i) { return (lo[i] + hi[i]) / 2; });
    var span = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1);
    this.distance = 1.5 * span;
    this.frame = 0;
    this.draw();
  };

  Preview.prototype.position = function (p, f) {
    return ["x", "y", "z"].map(function (a) { return p.pos[a] ? p.pos[a][f] : 0; });
  };

  // World (y up) -> canvas pixels through the orbit camera; null behind the camera.
  Preview.prototype.project = function (v) {
    var w = this.canvas.width, h = this.canvas.height;
    var x = v[0] - this.centre[0], y = v[1] - this.centre[1], z = v[2] - this.centre[2];
    var cy = Math.cos(this.yaw), sy = Math.sin(this.yaw), cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    var x1 = cy * x - sy * z, z1 = sy * x + cy * z;
    var y2 = cp * y - sp * z1, z2 = sp * y + cp * z1;
    var depth = this.distance - z2;
    if (depth <= 0.05) return null;
    var scale = 0.9 * Math.min(w, h) / depth;
    return [w / 2 + x1 * scale, h / 2 - y2 * scale];
  };

  Preview.prototype.draw = function () {
    var ctx = this.canvas.getContext("2d");
    var w = this.canvas.width, h = this.canvas.height, self = this, f = this.frame;
    ctx.clearRect(0, 0, w, h);
    ctx.strokeStyle = "#ddd";
    ctx.lineWidth = 1;
    for (var g = -5; g <= 5; g++) {  // a 2 m floor grid at y = 0
      this.line(ctx, [g * 0.2, 0, -1], [g * 0.2, 0, 1]);
      this.line(ctx, [-1, 0, g * 0.2], [1, 0, g * 0.2]);
    }
    var root = this.points.filter(function (p) { return p.bone === 0; })[0];
    var rootPos = root ? this.position(root, f) : null;
    this.points.forEach(function (p) {
      var v = self.position(p, f);
      if (rootPos && p !== root) { ctx.strokeStyle = "rgba(120,120,120,0.35)"; self.line(ctx, rootPos, v); }
      var axes = ["x", "y", "z"];
      if (axes.some(function (a) { return p.rot[a]; })) {
        var r = axes.map(function (a) { return p.rot[a] ? p.rot[a][f] : 0; });
        MotnCurves.eulerMatrix(r[0], r[1], r[2]).forEach(function (col, i) {
          ctx.strokeStyle = AXIS_COLOURS[i];
          ctx.lineWidth = 2;
          self.line(ctx, v, [v[0] + TRIAD * col[0], v[1] + TRIAD * col[1], v[2] + TRIAD * col[2]]);
          ctx.lineWidth = 1;
        });
      }
      var s = self.project(v);
      if (!s) return;
      ctx.fillStyle = p.bone === 0 ? "#000" : "#c60";
      ctx.beginPath();
      ctx.arc(s[0], s[1], 4, 0, 2 * Math.PI);
      ctx.fill();
      ctx.fillStyle = "#444";
      ctx.font = "11px sans-serif";
      ctx.fillText(p.label, s[0] + 6, s[1] - 6);
    });
  };

  Preview.prototype.line = function (ctx, a, b) {
    var p = this.project(a), q = this.project(b);
    if (!p || !q) return;
    ctx.beginPath();
    ctx.moveTo(p[0], p[1]);
    ctx.lineTo(q[0], q[1]);
    ctx.stroke();
  };

  return { Preview: Preview };
})();
