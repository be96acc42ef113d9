#!/usr/bin/env node
// Dump a MOTN file with the JavaScript parser that the compiler generated from motn.ksy.
//   node tools/dump.js FILE                    print the conformance layout, one JSON line:
//                                              {"sequences": [{index, name, kind, frame_count, tracks}]},
//                                              each track {bone_id, channel, axis, keyframes}, each key
//                                              {frame, flags, words} (the raw words, no decoded values);
//                                              a sequence that fails has "error" instead of "tracks".
//                                              It is not the `motn dump` layout (docs/DUMP-JSON.md), which
//                                              lists records once and adds values and slopes.
//   node tools/dump.js --parser DIR FILE       use DIR/Motn.js instead of generated/javascript/Motn.js
//   node tools/dump.js --parser DIR --positions FILE
//                                              DIR holds a debug build (ksc.js --target javascript --debug):
//                                              read every object and report fields without start/end positions
// The resolution of tracks, keys and words is the spec's (its types and instances); this script only walks them.
"use strict";
const fs = require("fs");
const path = require("path");

const ROOT = path.resolve(__dirname, "..");
const KaitaiStream = require(path.join(__dirname, "node_modules", "kaitai-struct", "KaitaiStream.js"));

// The generated code passes each validation error its stream and the spec path of the field
// ("/types/keyframed_body/seq/7"), but the runtime's error classes drop both; keep them.
function keepingSourcePaths(KS) {
  const wrapped = {};
  for (const name of Object.keys(KS)) {
    const Base = KS[name];
    if (!/^Validation\w+Error$/.test(name) || typeof Base !== "function") continue;
    wrapped[name] = function (...args) {
      const err = new Base(...args.slice(0, Base.length));
      err.io = args[Base.length];
      err.srcPath = args[Base.length + 1];
      return err;
    };
  }
  return new Proxy(KS, { get: (target, prop) => (prop in wrapped ? wrapped[prop] : target[prop]) });
}

let ksyCache = null;
// "/types/keyframed_body/seq/7" -> "keyframed_body.check_block3_end", the name Python's MotnError uses.
function fieldName(srcPath) {
  if (!srcPath) return null;
  if (ksyCache === null) {
    const yaml = require(path.join(__dirname, "node_modules", "js-yaml"));
    ksyCache = yaml.load(fs.readFileSync(path.join(ROOT, "motn.ksy"), "utf8"));
  }
  const parts = srcPath.split("/").filter(Boolean);
  const names = [];
  let node = ksyCache;
  try {
    for (let i = 0; i + 1 < parts.length; i += 2) {
      const [key, sub] = [parts[i], parts[i + 1]];
      if (key === "types") names.push(sub), (node = node.types[sub]);
      else if (key === "seq") (node = node.seq[Number(sub)]), names.push(node.id);
      else if (key === "instances") names.push(sub), (node = node.instances[sub]);
    }
  } catch (err) {
    return srcPath;
  }
  return names.length ? names.join(".") : srcPath;
}

// Motn.js requires 'kaitai-struct/KaitaiStream', which Node cannot resolve from generated/;
// hand it the runtime pinned in tools/node_modules instead.
function loadParser(dir) {
  const file = path.resolve(dir, "Motn.js");
  const module = { exports: {} };
  const runtime = keepingSourcePaths(KaitaiStream);
  const localRequire = (name) => (name === "kaitai-struct/KaitaiStream" ? runtime : require(name));
  new Function("exports", "require", "module", fs.readFileSync(file, "utf8"))(module.exports, localRequire, module);
  return module.exports.Motn;
}

function errorText(err) {
  const text = err && err.name && err.message ? `${err.name}: ${err.message}` : String(err);
  const field = err && fieldName(err.srcPath);
  return field ? `field ${field}: ${text}` : text;
}

// Enum values are numbers; the enum objects map them back to upper-case names.
const enumName = (table, value) => String(table[value]).toLowerCase();

// One key per frame (code 1: one word, the value), as the Python library's sampled and prop tracks.
const perFrame = (words) => words.map((w, i) => ({ frame: i, flags: 1, words: [w & 0xffff] }));

function sampledTracks(record) {
  const frames = record.body.frames;
  const columns = [];  // [bone_id, channel, axis, word of a frame]
  "xyz".split("").forEach((a, i) => columns.push([0, "pos", a, (f) => f.rootPosition[i]]));
  "xyz".split("").forEach((a, i) => columns.push([0, "rot", a, (f) => f.rootRotation[i]]));
  for (const slot of frames.length ? frames[0].bones : []) {
    if (!slot.mask.isPresent) continue;
    const n = slot.boneId;
    // A hinge bone's one angle is a rotation about z (docs/SEMANTICS.md).
    const axes = slot.mask.isHinge ? ["z"] : ["x", "y", "z"];
    axes.forEach((a, i) => columns.push([n, "rot", a, (f) => f.bones[n].angles[i]]));
  }
  return columns.map(([bone, channel, axis, get]) => ({
    bone_id: bone, channel, axis, keyframes: perFrame(frames.map(get)),
  }));
}

function propTracks(record) {
  const body = record.body;
  const ns = body.numSamples;
  const tracks = [];
  body.nodes.forEach((node, k) => {
    const arrays = body.arrays[k];
    const constant = (w) => Array.from({ length: ns }, () => w);
    const add = (channel, axis, words) =>
      tracks.push({ bone_id: null, node_index: k, channel, axis, keyframes: perFrame(words) });
    [0, 1, 2].forEach((i) => add("pos", "xyz"[i], constant(node.position[i].position)));
    [0, 1, 2].forEach((i) => add("rot", "xyz"[i], node.rotation[i].ofsAngles
      ? Array.from(arrays.angles[i].samples) : constant(node.rotation[i].angle)));
    [0, 1, 2].forEach((i) => add("scale", "xyz"[i], node.ofsScales
      ? Array.from({ length: ns }, (_, j) => arrays.scales[3 * j + i]) : constant(node.scale[i])));
  });
  return tracks;
}

function dumpTracks(Motn, record) {
  if (record.kind === Motn.RecordKind.SAMPLED) return sampledTracks(record);
  if (record.kind === Motn.RecordKind.PROP) return propTracks(record);
  const tracks = [];
  for (const set of record.body.block1.channelSets) {
    if (set.isTerminator) continue;
    for (const ch of set.channels) {
      tracks.push({
        bone_id: ch.boneId,
        channel: enumName(Motn.ChannelKind, ch.channel),
        axis: enumName(Motn.Axis, ch.axis),
        keyframes: ch.keys.map((key) => ({ frame: key.frame, flags: key.code, words: Array.from(key.words) })),
      });
    }
  }
  return tracks;
}

// A record that fails to parse: the spec's record type read again up to the failing field, so its
// leading fields (frame_info, rig_info) and the instances computed from them are available.
function partialRecord(Motn, entry) {
  const io = entry._root._io;
  const saved = io.pos;
  const record = Object.create(Motn.Record.prototype);
  try {
    io.seek(entry.ofsRecord);
    Motn.Record.call(record, io, entry, entry._root, entry.ofsRecord);
    if ("_debug" in record) record._read();
  } catch (err) {
    // Expected: the same error as before; what was read before it stays on `record`.
  } finally {
    io.seek(saved);
  }
  return record;
}

// A debug build (what the Web IDE compiles) leaves the top-level read to the caller.
function openRoot(Motn, bytes) {
  const root = new Motn(new KaitaiStream(bytes));
  if ("_debug" in root) root._read();
  return root;
}

function dump(Motn, bytes) {
  const root = openRoot(Motn, bytes);
  const sequences = root.entries.map((entry) => {
    const seq = { index: entry.index, name: entry.name };
    try {
      const record = entry.record;
      seq.kind = enumName(Motn.RecordKind, record.kind);
      seq.frame_count = record.numFrames;
      seq.tracks = dumpTracks(Motn, record);
    } catch (err) {
      const partial = partialRecord(Motn, entry);
      seq.kind = partial.rigInfo === undefined ? null : enumName(Motn.RecordKind, partial.kind);
      seq.frame_count = partial.frameInfo === undefined ? null : partial.numFrames;
      delete seq.tracks;
      seq.error = errorText(err);
    }
    return seq;
  });
  return { sequences };
}

// ---- debug builds: every field must carry its start and end position -------------------------

const isStruct = (v) => v !== null && typeof v === "object" && "_io" in v && "_root" in v;

// Parameters are own properties too but read no bytes; the debug map never lists them.
function paramNames(obj) {
  const src = obj.constructor.toString();
  const m = /^function\s*\w*\s*\(([^)]*)\)/.exec(src);
  return new Set(m ? m[1].split(",").map((s) => s.trim()).filter((s) => s && !s.startsWith("_")) : []);
}

function instanceNames(obj) {
  const names = [];
  for (const [name, desc] of Object.entries(Object.getOwnPropertyDescriptors(Object.getPrototypeOf(obj)))) {
    if (desc.get) names.push(name);
  }
  return names;
}

function positions(Motn, bytes) {
  const root = openRoot(Motn, bytes);
  const counts = { objects: 0, fields: 0, instances: 0, classes: {} };
  if (!("_debug" in root)) return { ...counts, problems: ["the parser is not a debug build (no _debug map)"] };
  const problems = [];
  const seen = new Set();
  const checkSpan = (where, span, parentSpan) => {
    counts.fields++;
    if (!span || typeof span.start !== "number" || typeof span.end !== "number") {
      problems.push(`${where}: no start/end position`);
      return;
    }
    if (span.start > span.end) problems.push(`${where}: start ${span.start} > end ${span.end}`);
    const a = span.ioOffset + span.start;
    const b = span.ioOffset + span.end;
    if (a < 0 || b > bytes.length) problems.push(`${where}: [${a}, ${b}) outside the file`);
    if (parentSpan && (a < parentSpan[0] || b > parentSpan[1])) {
      problems.push(`${where}: [${a}, ${b}) outside its parent [${parentSpan[0]}, ${parentSpan[1]})`);
    }
  };
  const abs = (span) => (span && typeof span.start === "number" ? [span.ioOffset + span.start, span.ioOffset + span.end] : null);
  // Visit one struct; `span` is the absolute range of the field that holds it (null for the root).
  const visit = (obj, where, span) => {
    if (seen.has(obj)) return;
    seen.add(obj);
    counts.objects++;
    const cls = obj.constructor.name;
    counts.classes[cls] = (counts.classes[cls] || 0) + 1;
    const dbg = obj._debug;
    if (!dbg) {
      problems.push(`${where}: no _debug map`);
      return;
    }
    // Touch every instance first, as a user expanding it in the Web IDE would.
    for (const name of instanceNames(obj)) {
      try {
        obj[name];
      } catch (err) {
        problems.push(`${where}.${name}: ${errorText(err)}`);
      }
    }
    const params = paramNames(obj);
    const children = [];
    for (const key of Object.keys(obj)) {
      if (params.has(key) || (key.startsWith("_") && !key.startsWith("_m_"))) continue;
      const value = obj[key];
      if (value === undefined) continue;
      const field = key.startsWith("_m_") ? key.slice(3) : key;
      const info = dbg[key];
      if (!info) {
        problems.push(`${where}.${field}: missing from _debug`);
        continue;
      }
      const isParseInstance = key.startsWith("_m_") && "start" in info;
      if (key.startsWith("_m_") && !isParseInstance) {
        // A value instance reads no bytes; its children, if structs, are fields elsewhere in the tree.
        children.push([value, `${where}.${field}`, null]);
        continue;
      }
      if (isParseInstance) counts.instances++;
      // Seq fields nest inside the holder's range; a parse instance may point anywhere in its stream.
      checkSpan(`${where}.${field}`, info, isParseInstance ? null : span);
      if (Array.isArray(value) && info.arr) {
        value.forEach((item, i) => {
          checkSpan(`${where}.${field}[${i}]`, info.arr[i], abs(info));
          if (isStruct(item)) children.push([item, `${where}.${field}[${i}]`, abs(info.arr[i])]);
        });
      } else if (Array.isArray(value) && value.length) {
        problems.push(`${where}.${field}: array without per-element positions`);
      } else if (isStruct(value)) children.push([value, `${where}.${field}`, abs(info)]);
    }
    for (const [child, childWhere, childSpan] of children) {
      if (Array.isArray(child)) child.forEach((c, i) => isStruct(c) && visit(c, `${childWhere}[${i}]`, null));
      else if (isStruct(child)) visit(child, childWhere, childSpan);
    }
  };
  visit(root, "motn", null);
  return { ...counts, problems };
}

function main() {
  const args = process.argv.slice(2);
  if (args.includes("--help") || args.includes("-h") || !args.length) {
    const lines = fs.readFileSync(__filename, "utf8").split("\n").slice(1);
    console.log(lines.slice(0, lines.findIndex((l) => !l.startsWith("//"))).join("\n").replace(/^\/\/ ?/gm, ""));
    return args.length ? 0 : 2;
  }
  let parserDir = path.join(ROOT, "generated", "javascript");
  const pi = args.indexOf("--parser");
  if (pi >= 0) {
    parserDir = args[pi + 1];
    args.splice(pi, 2);
  }
  const wantPositions = args.includes("--positions");
  const files = args.filter((a) => a !== "--positions");
  if (files.length !== 1 || !parserDir) {
    console.error("usage: node tools/dump.js [--parser DIR] [--positions] FILE");
    return 2;
  }
  const Motn = loadParser(parserDir);
  const bytes = new Uint8Array(fs.readFileSync(files[0]));
  const result = wantPositions ? positions(Motn, bytes) : dump(Motn, bytes);
  process.stdout.write(JSON.stringify(result) + "\n");
  return wantPositions && result.problems.length ? 1 : 0;
}

// tools/parsers/javascript/spec_dump.js loads the parser and names fields the same way.
module.exports = { keepingSourcePaths, loadParser, fieldName };

if (require.main === module) {
  try {
    process.exitCode = main();
  } catch (err) {
    console.error(`dump.js: error: ${errorText(err)}`);
    process.exitCode = 2;
  }
}
