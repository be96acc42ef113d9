#!/usr/bin/env node
// The spec-level dump (docs/CONFORMANCE.md) with the JavaScript parser generated from motn.ksy.
//   node tools/parsers/javascript/spec_dump.js FILE      (tools/parse javascript FILE runs this)
//   node tools/parsers/javascript/spec_dump.js --walk N FILE   parse FILE and walk every entry's
//        keys N times (tools/bench); prints {"keys": K, "seconds": least CPU seconds of a walk}
// One JSON line for the header, then one per entry; exit 0 when the dump was printed,
// 2 when FILE cannot be read.
"use strict";
const fs = require("fs");
const path = require("path");

const ROOT = path.resolve(__dirname, "..", "..", "..");
const MODULES = path.join(ROOT, "tools", "node_modules");
const KaitaiStream = require(path.join(MODULES, "kaitai-struct", "KaitaiStream.js"));

// The parser loaded with the runtime that keeps each validation error's spec path, and that
// path put into the field name Python's MotnError uses: the same as tools/dump.js's.
const dumpTool = require(path.join(ROOT, "tools", "dump.js"));
const loadParser = () => dumpTool.loadParser(path.join(ROOT, "generated", "javascript"));
const { fieldName } = dumpTool;

function errorName(err) {
  if (err && err.srcPath) return fieldName(err.srcPath);
  if (err instanceof KaitaiStream.EOFError || err instanceof RangeError) return "(end of stream)";
  return `(${(err && err.name) || "Error"})`;
}

// JSON as Python's json.dumps(separators=(",", ":"), ensure_ascii=True) writes it.
const json = (obj) => JSON.stringify(obj).replace(/[\u007f-\uffff]/g,
  (c) => (c === "\u007f" ? c : "\\u" + c.charCodeAt(0).toString(16).padStart(4, "0")));
const hex = (bytes) => Buffer.from(bytes).toString("hex");
const KINDS = ["keyframed", "sampled", "prop"];
const CHANNELS = ["pos", "rot"];
const AXES = ["x", "y", "z"];

function recordHead(frameInfo, rigInfo) {
  return {
    kind: KINDS[rigInfo === 0xffff ? 2 : rigInfo & 0x8000 ? 1 : 0], frame_info: frameInfo, rig_info: rigInfo,
    frame_count: frameInfo & 0x7fff, rig: rigInfo & 0x7fff,
  };
}

function keyframed(body) {
  const tracks = [];
  for (const set of body.block1.channelSets) {
    if (set.isTerminator) continue;
    for (const ch of set.channels) {
      tracks.push({
        bone_id: ch.boneId, channel: CHANNELS[ch.channel], axis: AXES[ch.axis],
        keyframes: ch.keys.map((k) => ({ frame: k.frame, flags: k.code, words: Array.from(k.words) })),
      });
    }
  }
  return { ofs_blocks: [body.ofsBlock2, body.ofsBlock3, body.ofsBlock4, body.ofsBlock5], tracks };
}

function sampled(body) {
  const frames = body.frames.map((f) => ({
    root_position: Array.from(f.rootPosition), root_rotation: Array.from(f.rootRotation),
    bones: f.bones.filter((s) => s.mask.isPresent).map((s) => ({ bone_id: s.boneId, angles: Array.from(s.angles) })),
  }));
  return {
    len_frame: body.lenFrame, mask_bones_0_31: body.maskBones031, mask_bones_32_47: body.maskBones3247,
    unknown_0c: body.unknown0c, frames,
  };
}

function prop(body) {
  const nodes = body.nodes.map((node, k) => {
    const arrays = body.arrays[k];
    return {
      ofs_scales: node.ofsScales, scale: Array.from(node.scale),
      rotation: node.rotation.map((r) => ({ ofs_angles: r.ofsAngles, angle: r.angle })),
      position: node.position.map((p) => ({ ofs_positions: p.ofsPositions, position: p.position })),
      scales: node.ofsScales !== 0 ? Array.from(arrays.scales) : null,
      angles: arrays.angles.map((a) => (a.ofsAngles !== 0 ? Array.from(a.samples) : null)),
    };
  });
  return {
    unknown_04: body.unknown04, unknown_06: body.unknown06, num_nodes: body.numNodes,
    unknown_0a: body.unknown0a, nodes,
  };
}

const BODIES = { keyframed, sampled, prop };

function record(entry, bytes) {
  try {
    const rec = entry.record;
    const out = recordHead(rec.frameInfo, rec.rigInfo);
    return Object.assign(out, BODIES[out.kind](rec.body));
  } catch (err) {
    const ofs = entry.ofsRecord;
    const out = ofs >= 0 && ofs <= bytes.length - 4
      ? recordHead(bytes[ofs] | (bytes[ofs + 1] << 8), bytes[ofs + 2] | (bytes[ofs + 3] << 8))
      : { kind: null, frame_info: null, rig_info: null, frame_count: null, rig: null };
    out.error = errorName(err);
    return out;
  }
}

function extra(entry) {
  try {
    const block = entry.extra;
    const commands = block.commands.map((c) => ({ opcode: c.opcode, operands: c.isKnown ? hex(c.operands) : null }));
    let events = null;
    if (block.commands[block.commands.length - 1].isEventList) {
      events = block.events.map((e) => ({
        frame: e.frame, event_type: e.eventType, param: e.param,
        arg: !e.isTerminator && e.isKnownType ? hex(e.arg) : null,
      }));
    }
    return {
      flags: block.flags, unknown_04: block.unknown04, unknown_08: block.unknown08, commands, events,
      tail: block.hasTail ? hex(block.tail) : null,
    };
  } catch (err) {
    return { error: errorName(err) };
  }
}

function entryLine(entry, bytes) {
  const out = { index: entry.index };
  try {
    out.name = entry.name;
  } catch (err) {
    out.name = null;
    out.name_error = errorName(err);
  }
  out.ofs_record_rel = entry.ofsRecordRel;
  out.ofs_extra = entry.ofsExtra;
  out.record = record(entry, bytes);
  out.extra = extra(entry);
  return json(out);
}

// Touch every entry's keys (frame, code, words), or the per-frame words of sampled and prop records.
function walk(Motn, bytes) {
  let n = 0;
  for (const entry of new Motn(new KaitaiStream(bytes)).entries) {
    const rec = entry.record;
    const body = rec.body;
    if (rec.kind === Motn.RecordKind.KEYFRAMED) {
      for (const set of body.block1.channelSets) {
        for (const ch of set.channels) {
          for (const k of ch.keys) {
            k.frame; k.code; k.words;
            n++;
          }
        }
      }
    } else if (rec.kind === Motn.RecordKind.SAMPLED) {
      for (const f of body.frames) for (const b of f.bones) if (b.mask.isPresent) b.angles;
    } else {
      for (const a of body.arrays) for (const x of a.angles) if (x.ofsAngles) x.samples;
    }
  }
  return n;
}

function timedWalks(bytes, repeat) {
  const Motn = loadParser();
  let best = Infinity;
  let keys = 0;
  for (let i = 0; i < repeat; i++) {
    const t = process.cpuUsage();
    keys = walk(Motn, bytes);
    const d = process.cpuUsage(t);
    best = Math.min(best, (d.user + d.system) / 1e6);
  }
  return { keys, seconds: best };
}

function main() {
  const args = process.argv.slice(2);
  if (args.length === 3 && args[0] === "--walk") {
    console.log(JSON.stringify(timedWalks(new Uint8Array(fs.readFileSync(args[2])), Number(args[1]))));
    return 0;
  }
  if (args.length !== 1) {
    console.error("usage: spec_dump.js FILE");
    return 2;
  }
  let bytes;
  try {
    bytes = new Uint8Array(fs.readFileSync(args[0]));
  } catch (err) {
    console.error(`spec_dump.js: error: cannot read ${args[0]}: ${err.message}`);
    return 2;
  }
  const Motn = loadParser();
  const head = { format: "motn-spec-dump", version: 1, size: bytes.length };
  let entries;
  try {
    const root = new Motn(new KaitaiStream(bytes));
    const h = root.header;
    head.header = {
      ofs_sequence_table: h.ofsSequenceTable, ofs_name_table: h.ofsNameTable, ofs_data: h.ofsData,
      attributes: h.attributes, len_file: h.lenFile,
    };
    head.num_entries = h.numEntries;
    entries = root.entries;
  } catch (err) {
    delete head.header;
    delete head.num_entries;
    head.error = errorName(err);
    process.stdout.write(json(head) + "\n");
    return 0;
  }
  const lines = [json(head)];
  for (const entry of entries) lines.push(entryLine(entry, bytes));
  process.stdout.write(lines.join("\n") + "\n");
  return 0;
}

process.exitCode = main();
