#!/usr/bin/env node
// Time DashGL's hand-written Node parser (github DashGL/Tool-ShenmueMotn, nodejs/main.js, MIT)
// on every keyframed entry of FILE, for tools/bench. Its code is not part of this project:
// the bench passes the path of a checkout's main.js, and this script runs that file as it is
// in a sandbox whose `require('fs').readFileSync` returns FILE and whose console is silent,
// then calls its own readMotion() and parseAnimation(i) for each keyframed entry.
//   node tools/parsers/javascript/dashgl_walk.js MAIN_JS FILE N
// prints {"entries": E, "failed": F, "seconds": least CPU seconds of a pass over all entries}
"use strict";
const fs = require("fs");
const vm = require("vm");

function main() {
  const [mainJs, file, n] = process.argv.slice(2);
  if (!mainJs || !file) {
    console.error("usage: dashgl_walk.js MAIN_JS FILE [N]");
    return 2;
  }
  const data = fs.readFileSync(file);
  const silent = { log() {}, error() {}, warn() {} };
  const context = vm.createContext({
    require: (name) => (name === "fs" ? { readFileSync: () => Buffer.from(data) } : require(name)),
    console: silent, Buffer, Math, JSON, Array, Uint8Array, DataView, String, Number, Object,
  });
  vm.runInContext(fs.readFileSync(mainJs, "utf8"), context, { filename: mainJs });
  // The keyframed entries: rig word bit 15 clear (the others are not what parseAnimation reads).
  const keyframed = vm.runInContext("MEM.seq_list.map((s, i) => [i, MEM.view.getUint16(s.dataOfs + 2, true)])",
    context).filter(([, rig]) => !(rig & 0x8000)).map(([i]) => i);
  context.__entries = keyframed;
  let best = Infinity;
  let failed = 0;
  for (let r = 0; r < Number(n || 1); r++) {
    const t = process.cpuUsage();
    failed = vm.runInContext(`{ let failed = 0; readMotion();
      for (const i of __entries) { try { parseAnimation(i); } catch (err) { failed++; } } failed; }`, context);
    const d = process.cpuUsage(t);
    best = Math.min(best, (d.user + d.system) / 1e6);
  }
  console.log(JSON.stringify({ entries: keyframed.length, failed, seconds: best }));
  return 0;
}

process.exitCode = main();
