#!/usr/bin/env node
// Build the scripts that `motn view` inlines into its page (package data of motn_kaitai/viewer/).
//   node tools/viewer-bundle.js           write motn_kaitai/viewer/bundle/vendor.js and vendor.css
//   node tools/viewer-bundle.js --check   exit 1 if they are stale or missing (CI; tools/regen --check)
// vendor.js is, in order: the kaitai-struct runtime and uPlot from tools/node_modules (pinned in
// package-lock.json, with their licences), generated/javascript/Motn.js as the compiler wrote it,
// and MOTN_KSY_FIELDS, the spec path of every seq field ("/types/keyframed_body/seq/9") with its
// ksy name and byte width, so the page names a failing field as the Python library does.
// vendor.css is uPlot's stylesheet. tools/regen runs this after regenerating generated/.
"use strict";
const fs = require("fs");
const path = require("path");
const yaml = require("js-yaml");

const ROOT = path.resolve(__dirname, "..");
const MODULES = path.join(__dirname, "node_modules");
const OUT_DIR = "motn_kaitai/viewer/bundle";
const WIDTHS = { u1: 1, s1: 1, u2: 2, s2: 2, u4: 4, s4: 4, u8: 8, s8: 8 };

function read(rel, base = ROOT) {
  return fs.readFileSync(path.join(base, rel), "utf8");
}

function version(pkg) {
  return JSON.parse(read(path.join(pkg, "package.json"), MODULES)).version;
}

// Every seq field of motn.ksy by its Kaitai source path: [ksy name, width of one scalar element].
function ksyFields() {
  const spec = yaml.load(read("motn.ksy"));
  const fields = {};
  const addType = (prefix, name, type) => {
    (type.seq || []).forEach((attr, i) => {
      const width = typeof attr.type === "string" ? WIDTHS[attr.type] || 0 : 0;
      fields[`${prefix}/seq/${i}`] = [`${name}.${attr.id}`, width];
    });
  };
  addType("", "motn", spec);
  for (const [name, type] of Object.entries(spec.types || {})) addType(`/types/${name}`, name, type);
  return fields;
}

// A script inlined in an HTML <script> element must not contain "</script".
function inlineSafe(text) {
  return text.replace(/<\/(script)/gi, "<\\/$1");
}

function comment(text) {
  return "/*\n" + text.replace(/\*\//g, "* /").trimEnd() + "\n*/\n";
}

function expectedFiles() {
  const ks = version("kaitai-struct");
  const up = version("uplot");
  const head = comment(
    "Built by tools/viewer-bundle.js (tools/regen) for `motn view`; do not edit.\n" +
    `kaitai-struct ${ks} (Apache-2.0), uplot ${up} (MIT), generated/javascript/Motn.js from motn.ksy.`);
  const js = [
    head,
    comment(`kaitai-struct ${ks} runtime, https://github.com/kaitai-io/kaitai_struct_javascript_runtime\n\n` +
      read("kaitai-struct/LICENSE", MODULES)),
    read("kaitai-struct/KaitaiStream.js", MODULES),
    comment(`uPlot ${up}, https://github.com/leeoniya/uPlot\n\n` + read("uplot/LICENSE", MODULES)),
    read("uplot/dist/uPlot.iife.min.js", MODULES),
    comment("generated/javascript/Motn.js"),
    read("generated/javascript/Motn.js"),
    comment("motn.ksy seq fields by Kaitai source path: [ksy field, scalar width in bytes]"),
    `var MOTN_KSY_FIELDS = ${JSON.stringify(ksyFields())};\n`,
  ].map((part) => (part.endsWith("\n") ? part : part + "\n")).join("");
  const css = head + read("uplot/dist/uPlot.min.css", MODULES) + "\n";
  return { [`${OUT_DIR}/vendor.js`]: inlineSafe(js), [`${OUT_DIR}/vendor.css`]: css };
}

function main() {
  const files = expectedFiles();
  if (process.argv.includes("--check")) {
    const stale = Object.entries(files)
      .filter(([rel, text]) => !fs.existsSync(path.join(ROOT, rel)) || read(rel) !== text)
      .map(([rel]) => rel);
    if (stale.length) {
      console.error("the viewer's bundled scripts are stale; run tools/regen:\n  " + stale.join("\n  "));
      process.exit(1);
    }
    console.log(`${OUT_DIR} is fresh (${Object.keys(files).length} files)`);
    return;
  }
  fs.mkdirSync(path.join(ROOT, OUT_DIR), { recursive: true });
  for (const [rel, text] of Object.entries(files)) {
    const abs = path.join(ROOT, rel);
    const tmp = `${abs}.tmp-${process.pid}`;
    fs.writeFileSync(tmp, text);
    fs.renameSync(tmp, abs);
  }
  console.log(`wrote ${Object.keys(files).join(", ")}`);
}

main();
