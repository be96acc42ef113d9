// The viewer's access to a MOTN file: everything through the parser the Kaitai Struct compiler
// generated from motn.ksy (window.Motn.Motn, bundled) on the kaitai-struct runtime. This module
// walks the spec's objects and turns its errors into the library's wording; it reads no bytes.
"use strict";
var MotnReader = (function () {
  var KS = window.KaitaiStream;
  var MotnParser = window.Motn.Motn;
  var FIELDS = window.MOTN_KSY_FIELDS || {};
  // From the library when the page is built: check messages, bone names per rig, hinge axis.
  var CONTEXT = window.MOTN_CONTEXT || { checkMessages: {}, boneNames: {}, hingeAxis: "z" };

  // The generated code passes each validation error its stream and spec path, which the
  // runtime's error classes drop; keep both (as tools/dump.js does under Node).
  Object.keys(KS).forEach(function (name) {
    var Base = KS[name];
    if (!/^Validation\w+Error$/.test(name) || typeof Base !== "function" || Base.motnKeeps) return;
    var Keeping = function () {
      var args = Array.prototype.slice.call(arguments);
      var err = new (Function.prototype.bind.apply(Base, [null].concat(args.slice(0, Base.length))))();
      err.io = args[Base.length];
      err.srcPath = args[Base.length + 1];
      return err;
    };
    Keeping.prototype = Base.prototype;
    Keeping.motnKeeps = true;
    KS[name] = Keeping;
  });

  // The library's MotnError text: "sequence 'NAME', field F, offset 0xN: reason".
  function pyRepr(text) {
    var quote = text.indexOf("'") >= 0 && text.indexOf('"') < 0 ? '"' : "'";
    return quote + text.replace(/\\/g, "\\\\").split(quote).join("\\" + quote) + quote;
  }
  function errorText(sequence, field, offset, reason) {
    var where = [];
    if (sequence !== null && sequence !== undefined) {
      where.push(typeof sequence === "string" ? "sequence " + pyRepr(sequence) : "sequence #" + sequence);
    }
    if (field) where.push("field " + field);
    if (offset !== null && offset !== undefined) where.push("offset 0x" + offset.toString(16));
    return (where.length ? where.join(", ") + ": " : "") + reason;
  }

  // Checks on bits of the field read just before them: how far back that field starts.
  var BITS_CHECKED = { "channel_set.check_reserved_bits": 2, "track_codes.check_unused_bits": 1 };

  // A parser error as {field, offset, reason}. base: absolute offset of byte 0 of the record's
  // block-1 substream (record + 0x0C), which the generated code reads from a copy.
  function describe(err, recordOfs, frameCount) {
    var known = err && err.srcPath ? FIELDS[err.srcPath] : null;
    var field = known ? known[0] : null;
    var offset = null;
    if (err && err.io && typeof err.io.pos === "number") {
      var inBlock1 = field && /^(channel_list|channel_set)\./.test(field);
      offset = err.io.pos + (inBlock1 && recordOfs !== null ? recordOfs + 12 : 0);
      // The library points at the field read, not past it: a scalar's width back; a check on
      // bits of what was just read, at the word or byte holding them; other checks, where the
      // block really ends.
      if (BITS_CHECKED[field]) offset -= BITS_CHECKED[field];
      else if (field === "track_frames.inner") offset -= frameCount > 255 ? 2 : 1;  // the element
      else if (!/\.check_/.test(field || "")) offset -= known ? known[1] : 0;
    }
    var reason;
    if (field && CONTEXT.checkMessages[field]) reason = CONTEXT.checkMessages[field];
    else if (err && /^Validation/.test(err.name || "")) reason = "validation failed: " + err.message;
    else if (err && err.name === "EOFError") reason = "data ends early (" + err.message + ")";
    else if (err instanceof RangeError && /call stack/.test(err.message)) reason = "structure nests too deeply";
    else reason = (err && err.name ? err.name + ": " : "") + (err && err.message ? err.message : String(err));
    if (offset === null && recordOfs !== null) offset = recordOfs;
    return { field: field || (recordOfs !== null ? "record" : null), offset: offset, reason: reason };
  }

  function boneName(boneId, rig) {
    var names = CONTEXT.boneNames[rig];
    return (names && names[boneId]) || null;
  }

  var KIND = ["keyframed", "sampled", "prop"];

  // The record at `ofs` parsed afresh (not cached on the entry, so the file's objects stay
  // small); on failure the partly read record (frame and rig words) and the error.
  function parseRecord(root, entry, ofs) {
    var io = root._io;
    var record = Object.create(MotnParser.Record.prototype);
    var error = null;
    try {
      io.seek(ofs);
      MotnParser.Record.call(record, io, entry, root, ofs);
    } catch (err) {
      error = err;
    }
    return { record: record, error: error };
  }

  // Tracks and keys of a parsed record, as `motn list` counts them.
  function counts(record) {
    var body = record.body;
    if (record.kind === MotnParser.RecordKind.KEYFRAMED) {
      var tracks = 0, keys = 0;
      body.block1.channelSets.forEach(function (set) { if (!set.isTerminator) tracks += set.numChannels; });
      body.numInnerKeys.forEach(function (n) { keys += n + 2; });
      return [tracks, keys];
    }
    if (record.kind === MotnParser.RecordKind.SAMPLED) return [body.numWords, body.numWords * record.numFrames];
    return [9 * body.numNodes, 9 * body.numNodes * body.numSamples];
  }

  // A record's first two words (frame word, rig word) through the generated record type, read
  // from a 4-byte copy: the body's read stops at once, and kind, numFrames and rigId work.
  function recordHead(buffer, root, entry, ofs) {
    var head = Object.create(MotnParser.Record.prototype);
    var limit = Error.stackTraceLimit;
    Error.stackTraceLimit = 0;  // the expected error's stack is never read: do not collect it
    try {
      MotnParser.Record.call(head, new KS(buffer.slice(ofs, ofs + 4)), entry, root, ofs);
    } catch (err) { /* expected: the body is not in the copy */ }
    Error.stackTraceLimit = limit;
    return head;
  }

  // Open a file: header, tables and names through the generated parser, and each distinct
  // record's first two words (kind, rig, frames). Tracks, keys and errors come from check():
  // the rows have tracks/keys/error null and `checked` false until then. Throws
  // Error(message) for a file that cannot be listed at all.
  function open(buffer, name) {
    var bytes = new Uint8Array(buffer);
    if (bytes.length === 0) throw new Error((name || "the file") + " is empty (0 bytes): not a MOTN file");
    var root, entries;
    try {
      root = new MotnParser(new KS(buffer));
      entries = root.entries;
      entries.forEach(function (e) { e.name; });  // eslint-disable-line no-unused-expressions
    } catch (err) {
      var d = describe(err, null, 0);
      throw new Error((name || "the file") + " is not a readable MOTN file (" + bytes.length.toLocaleString("en-US")
        + " bytes): " + errorText(null, d.field, d.offset, d.reason));
    }
    var byRecord = new Map();
    var rows = entries.map(function (entry, index) {
      var ofs = entry.ofsRecord;
      var rec = byRecord.get(ofs);
      if (rec === undefined) {
        var r = recordHead(buffer, root, entry, ofs);
        rec = { ofs: ofs, entry: entry, kind: KIND[r.kind] || "keyframed", rig: r.rigId, frames: r.numFrames,
                rows: [], tracks: null, keys: null, fault: null };
        byRecord.set(ofs, rec);
      }
      var row = { index: index, name: entry.name, kind: rec.kind, rig: rec.rig, frame_count: rec.frames,
                  tracks: null, keys: null, data_ofs: entry.ofsRecordRel, error: null, checked: false };
      rec.rows.push(row);
      return row;
    });
    byRecord.forEach(function (rec) {
      rec.rows.forEach(function (row) {
        row.shared = rec.rows.filter(function (o) { return o !== row; }).map(function (o) { return o.name; });
      });
    });
    return { name: name, size: bytes.length, root: root, entries: entries, rows: rows,
             unchecked: Array.from(byRecord.values()) };
  }

  // Parse unchecked records through the generated parser for about `budgetMs` (each record
  // once, dropped after): fills tracks, keys and error of their rows, as `motn list` counts
  // them. Returns the rows it filled; file.unchecked is empty when all are done.
  function check(file, budgetMs) {
    var t0 = performance.now(), done = [];
    while (file.unchecked.length && performance.now() - t0 < budgetMs) {
      var rec = file.unchecked.shift();
      var parsed = parseRecord(file.root, rec.entry, rec.ofs);
      var c = parsed.error ? [null, null] : counts(parsed.record);
      var fault = parsed.error ? describe(parsed.error, rec.ofs, parsed.record.numFrames) : null;
      rec.rows.forEach(function (row) {
        row.tracks = c[0];
        row.keys = c[1];
        row.error = fault ? errorText(row.name, fault.field, fault.offset, fault.reason) : null;
        row.checked = true;
        done.push(row);
      });
    }
    return done;
  }

  var enumName = function (table, value) { return String(table[value]).toLowerCase(); };

  // The tracks of entry `index`: keyframed {bone_id, channel, axis, keys: [{frame, code, words}]};
  // sampled and prop {bone_id, channel, axis, encoding, words (one per frame)}; rows in the
  // library's track order. Throws Error(the list's message) for a damaged record.
  function tracks(file, index) {
    var entry = file.entries[index];
    var parsed = parseRecord(file.root, entry, entry.ofsRecord);
    var record = parsed.record;
    if (parsed.error) {
      var d = describe(parsed.error, entry.ofsRecord, record.numFrames);
      throw new Error(errorText(entry.name, d.field, d.offset, d.reason));
    }
    var out = [];
    var body = record.body;
    if (record.kind === MotnParser.RecordKind.KEYFRAMED) {
      body.block1.channelSets.forEach(function (set) {
        if (set.isTerminator) return;
        set.channels.forEach(function (ch) {
          out.push({ bone_id: ch.boneId, channel: enumName(MotnParser.ChannelKind, ch.channel),
                     axis: enumName(MotnParser.Axis, ch.axis),
                     keys: ch.keys.map(function (k) { return { frame: k.frame, code: k.code, words: k.words }; }) });
        });
      });
    } else if (record.kind === MotnParser.RecordKind.SAMPLED) {
      var frames = body.frames;
      var col = function (bone, channel, axis, encoding, get, hinge) {
        out.push({ bone_id: bone, channel: channel, axis: axis, encoding: encoding, hinge: !!hinge,
                   words: frames.map(get) });
      };
      [0, 1, 2].forEach(function (i) { col(0, "pos", "xyz"[i], "binary16", function (f) { return f.rootPosition[i]; }); });
      [0, 1, 2].forEach(function (i) { col(0, "rot", "xyz"[i], "angle16", function (f) { return f.rootRotation[i]; }); });
      (frames.length ? frames[0].bones : []).forEach(function (slot) {
        if (!slot.mask.isPresent) return;
        var n = slot.boneId;
        // A hinge bone's one angle turns about the axis the library names (layout.HINGE_AXIS).
        (slot.mask.isHinge ? [CONTEXT.hingeAxis] : ["x", "y", "z"]).forEach(function (a, i) {
          col(n, "rot", a, "angle16", function (f) { return f.bones[n].angles[i]; }, slot.mask.isHinge);
        });
      });
    } else {
      var ns = body.numSamples;
      var constant = function (w) { var a = []; for (var j = 0; j < ns; j++) a.push(w); return a; };
      body.nodes.forEach(function (node, k) {
        var arrays = body.arrays[k];
        var add = function (channel, axis, encoding, words) {
          out.push({ bone_id: -1, node_index: k, channel: channel, axis: axis, encoding: encoding, words: words });
        };
        [0, 1, 2].forEach(function (i) { add("pos", "xyz"[i], "binary16", constant(node.position[i].position)); });
        [0, 1, 2].forEach(function (i) {
          add("rot", "xyz"[i], "angle16", node.rotation[i].ofsAngles
            ? Array.from(arrays.angles[i].samples) : constant(node.rotation[i].angle));
        });
        [0, 1, 2].forEach(function (i) {
          var words = [];
          for (var j = 0; j < ns; j++) words.push(node.ofsScales ? arrays.scales[3 * j + i] : node.scale[i]);
          add("scale", "xyz"[i], "binary16", words);
        });
      });
    }
    return { kind: KIND[record.kind], rig: record.rigId, frames: record.numFrames, tracks: out };
  }

  // Every track's values at frames 0 .. frames-1 (metres, radians, scale factors), as
  // Sequence.sample(): keyframed curves evaluated, sampled and prop values as stored.
  function sample(file, index) {
    var t = tracks(file, index);
    return {
      kind: t.kind, rig: t.rig, frames: t.frames,
      tracks: t.tracks.map(function (tr) {
        var values = tr.keys
          ? MotnCurves.sampleTrack(tr.keys, t.frames, tr.channel === "rot" ? MotnCurves.TWO_PI : 1)
          : MotnCurves.frameValues(tr.words, tr.encoding, t.frames);
        return { bone_id: tr.bone_id, node_index: tr.node_index === undefined ? null : tr.node_index,
                 channel: tr.channel, axis: tr.axis, hinge: !!tr.hinge,
                 keyFrames: tr.keys ? tr.keys.map(function (k) { return k.frame; }) : null, values: values };
      }),
    };
  }

  // The entry's extra-data events [{frame, type, param, arg}] (terminator excluded), or
  // {error} when its block does not parse.
  function events(file, index) {
    var entry = file.entries[index];
    try {
      var block = entry.extra;
      var list = block.events || [];
      return { events: list.filter(function (e) { return !e.isTerminator; }).map(function (e) {
        return { frame: e.frame, type: e.eventType, param: e.param, arg: Array.from(e.arg || []) };
      }) };
    } catch (err) {
      var d = describe(err, null, 0);
      return { events: [], error: errorText(entry.name, d.field, d.offset, d.reason) };
    }
  }

  return { open: open, check: check, tracks: tracks, sample: sample, events: events, boneName: boneName,
           errorText: errorText };
})();
