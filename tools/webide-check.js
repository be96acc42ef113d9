#!/usr/bin/env node
// The Kaitai Web IDE's pipeline in headless Chromium: serve the pinned compiler, runtime and
// js-yaml from tools/node_modules and motn.ksy on the loopback address, compile the spec in the
// page with the compiler's JavaScript build in debug mode, parse each FILE with the result and
// walk it (tools/webide-walk.js): every object and instance expanded, every field's byte range
// checked. Prints one JSON report: {"compile": {...}, "files": {FILE: report}, "console": [...]}.
//   node tools/webide-check.js [--release] [--parse-only] FILE...
// --release drops each entry's parsed record after its walk (for the 1.8 MB retail file);
// --parse-only times parsing the header, tables and every entry's record instead of walking
// (what the viewer does at open, with the IDE's debug build; for tools/bench).
// Used by tests/test_webide_browser.py; the browser: $MOTN_CHROMIUM, else /usr/bin/chromium.
"use strict";
const fs = require("fs");
const http = require("http");
const path = require("path");
const { chromium } = require(path.join(__dirname, "node_modules", "playwright-core"));

const ROOT = path.resolve(__dirname, "..");
const MODULES = path.join(__dirname, "node_modules");
const SERVED = {
  "/runtime.js": path.join(MODULES, "kaitai-struct", "KaitaiStream.js"),
  "/js-yaml.js": path.join(MODULES, "js-yaml", "dist", "js-yaml.min.js"),
  "/compiler.js": path.join(MODULES, "kaitai-struct-compiler", "kaitai-struct-compiler.js"),
  "/walk.js": path.join(__dirname, "webide-walk.js"),
  "/motn.ksy": path.join(ROOT, "motn.ksy"),
};
const PAGE = `<!doctype html><meta charset="utf-8"><title>motn.ksy, Web IDE pipeline</title>
<script src="/runtime.js"></script><script src="/js-yaml.js"></script>
<script src="/compiler.js"></script><script src="/walk.js"></script>`;

function serve(files) {
  const routes = { ...SERVED };
  files.forEach((f, i) => { routes[`/file/${i}`] = path.resolve(f); });
  const server = http.createServer((req, res) => {
    if (req.url === "/favicon.ico") { res.writeHead(204); res.end(); return; }
    if (req.url === "/") {
      res.writeHead(200, { "content-type": "text/html" });
      res.end(PAGE);
      return;
    }
    const file = routes[req.url];
    if (!file) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { "content-type": req.url.endsWith(".js") ? "text/javascript" : "application/octet-stream" });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

async function main() {
  const args = process.argv.slice(2);
  const release = args.includes("--release");
  const parseOnly = args.includes("--parse-only");
  const files = args.filter((a) => a !== "--release" && a !== "--parse-only");
  if (!files.length) throw new Error("usage: node tools/webide-check.js [--release] FILE...");
  const server = await serve(files);
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({ executablePath: process.env.MOTN_CHROMIUM || "/usr/bin/chromium",
                                          args: ["--no-sandbox"] });
  const out = { console: [], pageErrors: [], files: {} };
  try {
    const page = await browser.newPage();
    page.on("console", (m) => { if (m.type() === "error") out.console.push(m.text()); });
    page.on("pageerror", (e) => out.pageErrors.push(String(e)));
    await page.goto(base + "/");
    out.compile = await page.evaluate(async () => window.compileSpec(await (await fetch("/motn.ksy")).text()));
    for (let i = 0; i < files.length; i++) {
      out.files[files[i]] = await page.evaluate(async ([url, rel, parse]) => {
        const bytes = new Uint8Array(await (await fetch(url)).arrayBuffer());
        return parse ? window.parseFile(bytes) : window.walkFile(bytes, rel);
      }, [`/file/${i}`, release, parseOnly]);
    }
  } finally {
    await browser.close();
    server.close();
  }
  process.stdout.write(JSON.stringify(out));
}

main().catch((err) => {
  console.error(err && err.stack ? err.stack : String(err));
  process.exit(2);
});
