#!/usr/bin/env node
// Drive a `motn view` page in headless Chromium (Debian's /usr/bin/chromium through the pinned
// playwright-core; nothing is downloaded) and print what it saw as JSON. Used by
// tests/test_viewer_browser.py and tools/bench.
//   node tools/viewer-browser.js JOB.json
// JOB: {"page": "/abs/page.html", "steps": [STEP...], "width": 1400, "height": 900}
// Each STEP gives one entry of "results":
//   {"op": "sequences"}                        window.motn.sequences()
//   {"op": "sample", "names": [NAME...]}       {NAME: window.motn.sample(NAME) or {"error": message}};
//                                              non-finite values as the strings "NaN", "Infinity", "-Infinity"
//   {"op": "open", "file": PATH, "name": N}    window.motn.open(bytes of PATH, N): {"ok", "error"}
//   {"op": "select", "name": NAME}             window.motn.select(NAME) and the time it took (ms)
//   {"op": "eval", "expr": JS}                 the value of the expression JS (ad hoc measurements)
//   {"op": "message"}                          the page's message line
//   {"op": "dom", "selector": CSS}             the number of elements matching CSS and their texts
//   {"op": "screenshot", "path": PNG}          a screenshot of the viewport
//   {"op": "metrics"}                          timings: navigation to the list shown and to every record
//                                              checked, the page's own timings, JS heap after a GC,
//                                              the main thread's busy time (task_ms, script_ms, layout_ms)
// Besides "results" it prints "console" (console errors and warnings) and "pageErrors" (uncaught).
// The browser: $MOTN_CHROMIUM, else /usr/bin/chromium.
"use strict";
const fs = require("fs");
const path = require("path");
const { chromium } = require(path.join(__dirname, "node_modules", "playwright-core"));

const EXECUTABLE = process.env.MOTN_CHROMIUM || "/usr/bin/chromium";

async function launch() {
  // --no-sandbox: CI and these machines run as root, where Chromium's sandbox refuses to start.
  return chromium.launch({ executablePath: EXECUTABLE, args: ["--no-sandbox", "--enable-precise-memory-info"] });
}

async function step(page, s, cdp) {
  switch (s.op) {
    case "sequences":
      return page.evaluate(() => window.motn.sequences());
    case "sample":
      return page.evaluate((names) => {
        const out = {};
        for (const n of names) {
          try {
            out[n] = window.motn.sample(n);
            // JSON has no NaN or Infinity (binary16 words can be either): as strings "NaN", "Infinity".
            for (const t of out[n].tracks) t.values = t.values.map((v) => (Number.isFinite(v) ? v : String(v)));
          } catch (err) { out[n] = { error: String(err.message || err) }; }
        }
        return out;
      }, s.names);
    case "open": {
      const b64 = fs.readFileSync(s.file).toString("base64");
      return page.evaluate(async ([text, name]) => {
        const raw = atob(text);
        const bytes = new Uint8Array(raw.length);
        for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
        try { await window.motn.open(bytes.buffer, name); return { ok: true, error: null }; }
        catch (err) { return { ok: false, error: String(err.message || err) }; }
      }, [b64, s.name || path.basename(s.file)]);
    }
    case "select":
      return page.evaluate(async (name) => {
        const t0 = performance.now();
        const row = await window.motn.select(name);
        // Two animation frames: the curves and the preview are on screen.
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        return { row, ms: performance.now() - t0, plots: document.querySelectorAll("#curves .uplot").length };
      }, s.name);
    case "eval":  // an expression, for ad hoc measurements
      return page.evaluate(s.expr);
    case "message":
      return page.evaluate(() => window.motn.message());
    case "dom":
      return page.evaluate((sel) => Array.from(document.querySelectorAll(sel)).map((e) => e.textContent), s.selector);
    case "screenshot":
      await page.screenshot({ path: s.path });
      return s.path;
    case "metrics": {
      await cdp.send("HeapProfiler.collectGarbage");
      const heap = await cdp.send("Runtime.getHeapUsage");
      const busy = {};
      for (const m of (await cdp.send("Performance.getMetrics")).metrics) busy[m.name] = m.value;
      const timing = await page.evaluate(() => {
        const mark = performance.getEntriesByName("motn-list-shown").pop();
        const checked = performance.getEntriesByName("motn-list-checked").pop();
        return { list_shown_ms: mark ? mark.startTime : null, list_checked_ms: checked ? checked.startTime : null,
                 page_timings: window.motn.timings,
                 html_bytes: document.documentElement.outerHTML.length };
      });
      return Object.assign(timing, { heap_used_mb: heap.usedSize / 1e6, heap_total_mb: heap.totalSize / 1e6,
        // the page's main thread since navigation: every task, of it scripts and layout (ms)
        task_ms: busy.TaskDuration * 1e3, script_ms: busy.ScriptDuration * 1e3, layout_ms: busy.LayoutDuration * 1e3 });
    }
    default:
      throw new Error(`unknown step ${JSON.stringify(s)}`);
  }
}

async function main() {
  const job = JSON.parse(fs.readFileSync(process.argv[2], "utf8"));
  const browser = await launch();
  const out = { console: [], pageErrors: [], results: [] };
  try {
    const page = await browser.newPage({ viewport: { width: job.width || 1400, height: job.height || 900 } });
    page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") out.console.push(`${m.type()}: ${m.text()}`); });
    page.on("pageerror", (e) => out.pageErrors.push(String(e && e.stack ? e.stack : e)));
    page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) out.console.push(`request: ${r.url()}`); });
    const cdp = await page.context().newCDPSession(page);
    await cdp.send("Performance.enable");  // main-thread busy times, for the bench on a shared machine
    await page.goto("file://" + path.resolve(job.page));
    await page.evaluate(() => window.motn.ready);
    for (const s of job.steps || []) out.results.push(await step(page, s, cdp));
  } finally {
    await browser.close();
  }
  process.stdout.write(JSON.stringify(out));
}

main().catch((err) => {
  console.error(err && err.stack ? err.stack : String(err));
  process.exit(2);
});
