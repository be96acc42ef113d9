// Runs in the browser page of tools/webide-check.js: what the Kaitai Web IDE does with motn.ksy.
// compileSpec() compiles the spec with the JavaScript build of the compiler in debug mode and
// evaluates the result; walkFile() parses a file with it, expands every object and every
// instance (as a user expanding each node of the IDE's tree) and checks that every field read
// from the file has its start and end (the IDE's byte ranges). Getter errors are reported with
// the ksy field they name.
"use strict";
(function () {
  var KS = window.KaitaiStream;
  var fields = {};  // Kaitai source path -> ksy field name ("/types/keyframed_body/seq/9")

  // The runtime's validation errors drop the stream and spec path the generated code passes.
  Object.keys(KS).forEach(function (name) {
    var Base = KS[name];
    if (!/^Validation\w+Error$/.test(name) || typeof Base !== "function") return;
    var Keeping = function () {
      var args = Array.prototype.slice.call(arguments);
      var err = new (Function.prototype.bind.apply(Base, [null].concat(args.slice(0, Base.length))))();
      err.srcPath = args[Base.length + 1];
      return err;
    };
    Keeping.prototype = Base.prototype;
    KS[name] = Keeping;
  });

  function fieldOf(err) {
    return err && err.srcPath ? fields[err.srcPath] || err.srcPath : null;
  }

  window.compileSpec = async function (ksyText) {
    var spec = jsyaml.load(ksyText);
    var addType = function (prefix, name, type) {
      (type.seq || []).forEach(function (attr, i) { fields[prefix + "/seq/" + i] = name + "." + attr.id; });
    };
    addType("", "motn", spec);
    Object.keys(spec.types || {}).forEach(function (n) { addType("/types/" + n, n, spec.types[n]); });
    var t0 = performance.now();
    var out = await KaitaiStructCompiler.compile("javascript", spec, null, true);
    var names = Object.keys(out);
    window.Motn = {};
    names.forEach(function (n) { new Function(out[n])(); });  // the UMD wrapper sets window.Motn.Motn
    return { files: names, compile_ms: performance.now() - t0, debug: String(out[names[0]]).indexOf("_debug") >= 0 };
  };

  var isStruct = function (v) { return v !== null && typeof v === "object" && "_io" in v && "_root" in v; };

  function instanceNames(obj) {
    var d = Object.getOwnPropertyDescriptors(Object.getPrototypeOf(obj));
    return Object.keys(d).filter(function (n) { return d[n].get; });
  }

  function paramNames(obj) {
    var m = /^function\s*\w*\s*\(([^)]*)\)/.exec(obj.constructor.toString());
    return m ? m[1].split(",").map(function (s) { return s.trim(); }).filter(function (s) { return s && s[0] !== "_"; }) : [];
  }

  // Parse `bytes` as the viewer does at open, with the debug build: the header and tables, and
  // every entry's record once (dropped after), for the bench's comparison with the viewer.
  window.parseFile = function (bytes) {
    var t0 = performance.now();
    var root = new window.Motn.Motn(new KS(bytes.buffer));
    root._read();
    var n = 0;
    root.entries.forEach(function (entry) {
      entry.name;  // eslint-disable-line no-unused-expressions
      try { entry.record; n++; } catch (err) { /* a damaged record: counted out */ }  // eslint-disable-line no-unused-expressions
      delete entry._m_record;
    });
    return { ms: performance.now() - t0, records: n };
  };

  // Parse `bytes` and walk it. release: after an entry is walked, drop its parsed record so a
  // large file's tree is not all in memory at once (the data section still is, as in the IDE).
  window.walkFile = function (bytes, release) {
    var Motn = window.Motn.Motn;
    var t0 = performance.now();
    var root = new Motn(new KS(bytes.buffer));
    var report = { objects: 0, fields: 0, instances: 0, missing: [], failures: [] };
    try { root._read(); } catch (err) {
      report.failures.push({ where: "motn", field: fieldOf(err), message: String(err.message || err) });
      return report;
    }
    var seen = new WeakSet();
    var span = function (where, info) {
      report.fields++;
      if (!info || typeof info.start !== "number" || typeof info.end !== "number" || info.start > info.end) {
        if (report.missing.length < 50) report.missing.push(where);
      }
    };
    var visit = function (obj, where, skip) {
      if (seen.has(obj)) return;
      seen.add(obj);
      report.objects++;
      var dbg = obj._debug;
      if (!dbg) { report.missing.push(where + " (no _debug)"); return; }
      instanceNames(obj).forEach(function (name) {
        try { obj[name]; } catch (err) {  // eslint-disable-line no-unused-expressions
          report.failures.push({ where: where + "." + name, field: fieldOf(err), message: String(err.message || err) });
        }
      });
      var params = paramNames(obj);
      var children = [];
      Object.keys(obj).forEach(function (key) {
        if (params.indexOf(key) >= 0 || (key[0] === "_" && key.slice(0, 3) !== "_m_")) return;
        var value = obj[key];
        if (value === undefined) return;
        var name = key.slice(0, 3) === "_m_" ? key.slice(3) : key;
        var info = dbg[key];
        var isParseInstance = key.slice(0, 3) === "_m_" && info && "start" in info;
        if (key.slice(0, 3) !== "_m_" || isParseInstance) {
          if (isParseInstance) report.instances++;
          span(where + "." + name, info);
          if (Array.isArray(value)) {
            value.forEach(function (item, i) { span(where + "." + name + "[" + i + "]", info && info.arr && info.arr[i]); });
          }
        }
        children.push([value, where + "." + name]);
      });
      children.forEach(function (c) {
        if (skip && c[1] === skip) return;
        if (Array.isArray(c[0])) c[0].forEach(function (item, i) { if (isStruct(item)) visit(item, c[1] + "[" + i + "]"); });
        else if (isStruct(c[0])) visit(c[0], c[1]);
      });
    };
    // Every root instance is touched; the entries are walked one by one after the rest, each
    // released after its walk when asked.
    visit(root, "motn", "motn.entries");
    (root._m_entries || []).forEach(function (entry, i) {
      visit(entry, "motn.entries[" + i + "]");
      if (release) { delete entry._m_record; delete entry._m_extra; }
    });
    report.ms = performance.now() - t0;
    return report;
  };
})();
