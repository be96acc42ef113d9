#!/usr/bin/env node
// Drives the official Kaitai Struct compiler (npm package, programmatic API only).
//   node tools/ksc.js               regenerate generated/python, generated/javascript and docs/motn.svg
//   node tools/ksc.js --check       exit 1 naming every stale or missing generated file (docs/motn.svg too)
//   node tools/ksc.js --all-targets compile for every target, normal and debug mode
//   node tools/ksc.js --target LANG [--debug] --out DIR   one target into DIR
//   node tools/ksc.js --diagram FILE   render the spec diagram to FILE (as regenerate does to docs/motn.svg)
"use strict";
const childProcess = require("child_process");
const crypto = require("crypto");
const fs = require("fs");
const path = require("path");
const yaml = require("js-yaml");
const compiler = require("kaitai-struct-compiler");

const ROOT = path.resolve(__dirname, "..");
const SPEC = path.join(ROOT, "motn.ksy");
// Targets whose output is committed under generated/, by compiler language name.
const COMMITTED = { python: "generated/python", javascript: "generated/javascript" };
// The spec as a picture: the compiler's graphviz output rendered by Graphviz `dot`.
const DIAGRAM = "docs/motn.svg";
const DOT_MISSING = "Graphviz `dot` is not installed (Debian: apt-get install graphviz)";

function loadSpec() {
  return yaml.load(fs.readFileSync(SPEC, "utf8"));
}

// The Scala.js build wraps the real error; walk the causes so the message names it.
function describe(err) {
  if (Array.isArray(err)) return err.map(describe).join("\n");
  const parts = [];
  for (let e = err; e && parts.length < 8; e = e.jl_Throwable__f_e) parts.push(String(e));
  return parts.join(" <- caused by ");
}

async function compile(lang, debug) {
  try {
    return await compiler.compile(lang, loadSpec(), null, debug);
  } catch (err) {
    throw new Error(`motn.ksy failed to compile for ${lang}${debug ? " (debug)" : ""}: ${describe(err)}`);
  }
}

async function expectedFiles() {
  const files = {};
  for (const [lang, dir] of Object.entries(COMMITTED)) {
    const out = await compile(lang, false);
    for (const [name, text] of Object.entries(out)) files[path.join(dir, name)] = text;
  }
  return files;
}

// Python's bytecode cache is not output of the compiler (git ignores it too): whatever imports the
// generated parser from the source tree may leave one there.
const NOT_OUTPUT = new Set(["__pycache__"]);

function listDir(rel) {
  const abs = path.join(ROOT, rel);
  return fs.existsSync(abs)
    ? fs.readdirSync(abs).filter((n) => !NOT_OUTPUT.has(n)).map((n) => path.join(rel, n))
    : [];
}

// ---- docs/motn.svg ------------------------------------------------------------------------------
// The SVG records the SHA-256 of the graphviz source it was rendered from. Freshness is judged on
// that digest, not on the SVG bytes: dot's layout measures text with whatever fonts the machine
// has, so the same source can render differently elsewhere, while the source is the compiler's.

async function diagramSource() {
  const out = await compile("graphviz", false);
  const names = Object.keys(out);
  if (names.length !== 1) throw new Error(`graphviz target gave ${names.length} files, expected 1`);
  return out[names[0]];
}

const sha256 = (text) => crypto.createHash("sha256").update(text, "utf8").digest("hex");
const stampLine = (digest) => `<!-- Rendered from motn.ksy by tools/regen: graphviz source sha256 ${digest} -->`;
const STAMP_RE = /^<!-- Rendered from motn\.ksy by tools\/regen: graphviz source sha256 ([0-9a-f]{64}) -->$/m;

// The SVG for `source`, or null when dot is not installed.
function renderSvg(source) {
  // -q: the compiler's graph names table ports that value instances lack; dot warns about each.
  const res = childProcess.spawnSync("dot", ["-q", "-Tsvg"], { input: source, encoding: "utf8", maxBuffer: 64 << 20 });
  if (res.error && res.error.code === "ENOENT") return null;
  if (res.error) throw new Error(`dot failed: ${res.error.message}`);
  if (res.status !== 0) throw new Error(`dot failed (exit ${res.status}): ${res.stderr.trim()}`);
  const svg = res.stdout;
  // The stamp goes after the XML declaration and doctype, before the <svg> element.
  const at = svg.indexOf("<svg");
  if (at < 0) throw new Error("dot output has no <svg> element");
  return svg.slice(0, at) + stampLine(sha256(source)) + "\n" + svg.slice(at);
}

// "fresh", or why docs/motn.svg is not.
function diagramState(source) {
  const abs = path.join(ROOT, DIAGRAM);
  if (!fs.existsSync(abs)) return "missing";
  const m = STAMP_RE.exec(fs.readFileSync(abs, "utf8"));
  if (!m) return "has no source stamp, so it was not made by tools/regen";
  return m[1] === sha256(source) ? "fresh" : "rendered from an older motn.ksy";
}

function writeAtomic(abs, text) {
  fs.mkdirSync(path.dirname(abs), { recursive: true });
  const tmp = `${abs}.tmp-${process.pid}`;
  fs.writeFileSync(tmp, text);
  fs.renameSync(tmp, abs);
}

async function regenerateDiagram() {
  const source = await diagramSource();
  const svg = renderSvg(source);
  if (svg === null) {
    const state = diagramState(source);
    console.error(`${DIAGRAM} NOT regenerated: ${DOT_MISSING}.` +
      (state === "fresh" ? " It is still fresh." : ` It is ${state}; tools/regen --check will fail.`));
    return;
  }
  writeAtomic(path.join(ROOT, DIAGRAM), svg);
  console.log(`regenerated ${DIAGRAM} (${dotVersion() || "dot"})`);
}

async function diagramTo(args) {
  const out = args[args.indexOf("--diagram") + 1];
  if (!out) throw new Error("usage: --diagram FILE");
  const svg = renderSvg(await diagramSource());
  if (svg === null) throw new Error(`cannot render the diagram: ${DOT_MISSING}`);
  writeAtomic(path.resolve(out), svg);
  console.log(`wrote ${out}`);
}

function dotVersion() {
  const res = childProcess.spawnSync("dot", ["-V"], { encoding: "utf8" });
  return res.status === 0 ? res.stderr.trim() : null;
}

async function regenerate() {
  const files = await expectedFiles();
  for (const dir of Object.values(COMMITTED)) {
    for (const old of listDir(dir)) if (!(old in files)) fs.rmSync(path.join(ROOT, old));
    fs.mkdirSync(path.join(ROOT, dir), { recursive: true });
  }
  for (const [rel, text] of Object.entries(files)) fs.writeFileSync(path.join(ROOT, rel), text);
  console.log(`regenerated ${Object.keys(files).sort().join(", ")} from motn.ksy (compiler ${compiler.version})`);
  await regenerateDiagram();
}

async function check() {
  const files = await expectedFiles();
  const stale = [];
  for (const [rel, text] of Object.entries(files)) {
    const abs = path.join(ROOT, rel);
    if (!fs.existsSync(abs)) stale.push(`${rel} (missing)`);
    else if (fs.readFileSync(abs, "utf8") !== text) stale.push(`${rel} (differs from motn.ksy)`);
  }
  for (const dir of Object.values(COMMITTED)) {
    for (const rel of listDir(dir)) if (!(rel in files)) stale.push(`${rel} (not produced by the compiler)`);
  }
  const diagram = diagramState(await diagramSource());
  if (diagram !== "fresh") stale.push(`${DIAGRAM} (${diagram})`);
  if (stale.length) {
    console.error("generated files are stale; run tools/regen:\n  " + stale.join("\n  "));
    process.exit(1);
  }
  console.log(`generated/ and ${DIAGRAM} are fresh (${Object.keys(files).length + 1} files, compiler ${compiler.version})`);
}

// Compiler 0.11 leaves debug mode of repeated parametrized types unimplemented
// in these two backends (scala.NotImplementedError); docs/FORMAT.md explains.
// Only that exact error is tolerated, and a target that starts to pass must
// be taken off the list.
const KNOWN_UNIMPLEMENTED = new Set(["nim debug", "rust debug"]);

async function allTargets() {
  let failures = 0;
  for (const lang of compiler.languages) {
    for (const debug of [false, true]) {
      const label = `${lang}${debug ? " debug" : ""}`;
      const known = KNOWN_UNIMPLEMENTED.has(label);
      try {
        const out = await compile(lang, debug);
        if (known) {
          failures++;
          console.error(`FAIL ${label} now compiles: remove it from KNOWN_UNIMPLEMENTED in tools/ksc.js`);
        } else console.log(`ok   ${label}: ${Object.keys(out).length} file(s)`);
      } catch (err) {
        if (known && /NotImplementedError/.test(err.message)) {
          console.log(`known ${label}: compiler backend lacks debug mode for repeated parametrized types`);
        } else {
          failures++;
          console.error(`FAIL ${err.message}`);
        }
      }
    }
  }
  console.log(`${compiler.languages.length} targets x 2 modes, ${failures} failure(s)`);
  if (failures) process.exit(1);
}

async function oneTarget(args) {
  const lang = args[args.indexOf("--target") + 1];
  const outIdx = args.indexOf("--out");
  if (!lang || outIdx < 0 || !args[outIdx + 1]) throw new Error("usage: --target LANG [--debug] --out DIR");
  const out = await compile(lang, args.includes("--debug"));
  const dir = path.resolve(args[outIdx + 1]);
  fs.mkdirSync(dir, { recursive: true });
  for (const [name, text] of Object.entries(out)) fs.writeFileSync(path.join(dir, name), text);
  console.log(`wrote ${Object.keys(out).join(", ")} to ${dir}`);
}

async function main() {
  const args = process.argv.slice(2);
  if (args.includes("--help") || args.includes("-h")) {
    const lines = fs.readFileSync(__filename, "utf8").split("\n").slice(1);
    console.log(lines.slice(0, lines.findIndex((l) => !l.startsWith("//"))).join("\n").replace(/^\/\/ ?/gm, ""));
  } else if (args.includes("--check")) await check();
  else if (args.includes("--all-targets")) await allTargets();
  else if (args.includes("--target")) await oneTarget(args);
  else if (args.includes("--diagram")) await diagramTo(args);
  else await regenerate();
}

main().catch((err) => {
  console.error(err.message || String(err));
  process.exit(1);
});
