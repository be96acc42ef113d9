#!/usr/bin/env node
// Validates glTF 2.0 files with the Khronos glTF-Validator (npm gltf-validator, pinned in package.json).
//   node tools/gltf-validate.js FILE...
// Prints one JSON object per file (name, errors, warnings, infos, hints, the first issues) on a line
// and exits 1 if any file has an error or a warning, 2 if a file cannot be read.
"use strict";
const fs = require("fs");
const validator = require("gltf-validator");

async function validate(path) {
  const bytes = new Uint8Array(fs.readFileSync(path));
  // Our exports embed their buffer (data: URI) or are GLB: no external resource to load.
  const report = await validator.validateBytes(bytes, { maxIssues: 50 });
  const issues = report.issues;
  return {
    file: path,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages.slice(0, 10).map((m) => `${m.severity} ${m.code} ${m.pointer || ""}: ${m.message}`),
  };
}

async function main(paths) {
  if (paths.length === 0) {
    process.stderr.write("usage: node tools/gltf-validate.js FILE...\n");
    return 2;
  }
  let status = 0;
  for (const path of paths) {
    let result;
    try {
      result = await validate(path);
    } catch (err) {
      process.stderr.write(`${path}: ${err && err.message ? err.message : err}\n`);
      return 2;
    }
    process.stdout.write(JSON.stringify(result) + "\n");
    if (result.errors > 0 || result.warnings > 0) status = 1;
  }
  return status;
}

main(process.argv.slice(2)).then((code) => process.exit(code));
