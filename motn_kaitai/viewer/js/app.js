// The page: the sequence list, a sequence's curves, events and 3-D preview, and window.motn.
"use strict";
(function () {
  performance.mark("motn-script");
  var DATA = JSON.parse(document.getElementById("motn-data").textContent);
  var COLOURS = ["#d33", "#2a2", "#36c", "#c60", "#909", "#088"];
  var $ = function (id) { return document.getElementById(id); };
  var state = { file: null, current: null, sample: null, unit: "rad", plots: [], playing: false, generation: 0 };
  var CHECK_SLICE_MS = 100;
  var preview = new MotnPreview.Preview($("preview"));

  function escapeHtml(text) {
    return String(text).replace(/[&<>"']/g, function (c) {
      return { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" }[c];
    });
  }

  function showMessage(text, isError) {
    var box = $("message");
    box.textContent = text || "";
    box.className = text ? (isError ? "error" : "note") : "";
  }

  function base64Bytes(text) {
    if (typeof Uint8Array.fromBase64 === "function") return Uint8Array.fromBase64(text).buffer;
    var raw = atob(text);
    var out = new Uint8Array(raw.length);
    for (var i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
    return out.buffer;
  }

  function labelOf(boneId, rig) {
    var name = MotnReader.boneName(boneId, rig === undefined && state.current ? state.current.rig : rig);
    return name ? boneId + " " + name : "bone " + boneId;
  }

  // ---- the list ----------------------------------------------------------------------------------
  function fillFilters(rows) {
    var rigs = Array.from(new Set(rows.map(function (r) { return r.rig; }))).sort(function (a, b) { return a - b; });
    $("rig").innerHTML = '<option value="">every rig</option>' + rigs.map(function (r) {
      return '<option value="' + r + '">rig ' + r + "</option>";
    }).join("");
  }

  function visibleRows() {
    var rows = state.file ? state.file.rows : [];
    var text = $("search").value.trim().toLowerCase();
    var kind = $("kind").value, rig = $("rig").value;
    return rows.filter(function (r) {
      if (text && r.name.toLowerCase().indexOf(text) < 0) return false;
      if (kind === "damaged") { if (!r.error) return false; } else if (kind && r.kind !== kind) return false;
      return !(rig !== "" && String(r.rig) !== rig);
    });
  }

  // The list is virtual: only the rows in view (and a few around) are in the document, so
  // opening a file of thousands of entries costs no large layout. A damaged entry takes two
  // lines (its error under it).
  var ROW_H = 20, OVERSCAN = 10;

  function rowHtml(r) {
    var cls = (r.error ? "damaged" : "") + (state.current && state.current.index === r.index ? " chosen" : "");
    var shared = r.shared.length ? escapeHtml(r.shared.slice(0, 3).join(", ") + (r.shared.length > 3 ? ", +" + (r.shared.length - 3) : "")) : "";
    return '<tr data-index="' + r.index + '" class="' + cls + '"><td class="num">' + r.index + '</td><td class="name" title="' + escapeHtml(r.name) + '">'
      + escapeHtml(r.name) + "</td><td>" + r.kind + '</td><td class="num">' + r.rig + '</td><td class="num">'
      + r.frame_count + "</td>"
      + (r.error ? '<td colspan="2" class="err">damaged</td>'
        : '<td class="num">' + (r.checked ? r.tracks : "&hellip;") + '</td><td class="num">'
          + (r.checked ? r.keys : "&hellip;") + "</td>")
      + '<td class="shared" title="' + shared + '">' + shared + "</td></tr>"
      + (r.error ? '<tr class="errline" data-error="' + r.index + '"><td></td><td colspan="7" title="' + escapeHtml(r.error) + '">'
        + escapeHtml(r.error) + "</td></tr>" : "");
  }

  function renderList() {
    var rows = visibleRows();
    var tops = new Array(rows.length + 1);
    tops[0] = 0;
    for (var i = 0; i < rows.length; i++) tops[i + 1] = tops[i] + (rows[i].error ? 2 : 1) * ROW_H;
    state.shown = rows;
    state.tops = tops;
    $("spacer").style.height = tops[rows.length] + "px";
    drawWindow();
    $("count").textContent = rows.length + " of " + (state.file ? state.file.rows.length : 0) + " sequences";
  }

  // The first row whose bottom is below y (binary search over the rows' tops).
  function rowAt(y) {
    var tops = state.tops, lo = 0, hi = tops.length - 1;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (tops[mid + 1] <= y) lo = mid + 1; else hi = mid; }
    return lo;
  }

  function drawWindow() {
    var box = $("scroll"), rows = state.shown || [];
    var first = Math.max(0, rowAt(box.scrollTop) - OVERSCAN);
    var last = Math.min(rows.length, rowAt(box.scrollTop + (box.clientHeight || 800)) + OVERSCAN + 1);
    $("rows").innerHTML = rows.slice(first, last).map(rowHtml).join("");
    $("rows-table").style.transform = "translateY(" + (state.tops[first] || 0) + "px)";
  }

  // The chosen row marked in place (the rows in the document are redrawn as the list scrolls).
  function markChosen() {
    Array.prototype.forEach.call(document.querySelectorAll("#rows tr.chosen"), function (tr) { tr.classList.remove("chosen"); });
    var tr = state.current && document.querySelector('#rows tr[data-index="' + state.current.index + '"]');
    if (tr) tr.classList.add("chosen");
  }

  // ---- a sequence --------------------------------------------------------------------------------
  function clearPlots() {
    if (observer) observer.disconnect();
    state.plots.forEach(function (p) { p.destroy(); });
    state.plots = [];
    $("curves").innerHTML = "";
  }

  function groupKey(t) { return t.node_index !== null ? "node " + t.node_index : labelOf(t.bone_id); }

  // One chart per bone (or prop node), its tracks as curves and its keys as dots. The first
  // EAGER_CHARTS are drawn at once, the others when scrolled near (a 63-track sequence has 20).
  var EAGER_CHARTS = 4;
  var observer = "IntersectionObserver" in window ? new IntersectionObserver(function (seen) {
    seen.forEach(function (e) { if (e.isIntersecting && e.target.motnDraw) e.target.motnDraw(); });
  }, { rootMargin: "400px" }) : null;

  function drawCurves() {
    clearPlots();
    var sample = state.sample;
    if (!sample) return;
    var groups = [], byKey = {};
    sample.tracks.forEach(function (t) {
      var key = groupKey(t);
      if (!byKey[key]) { byKey[key] = []; groups.push(key); }
      byKey[key].push(t);
    });
    var x = [];
    for (var f = 0; f < sample.frames; f++) x.push(f);
    var width = Math.max(320, $("curves").clientWidth - 8);
    // Built off the document and attached once: each chart attached on its own would lay
    // the page out again.
    var holder = document.createElement("div");
    groups.forEach(function (key, g) {
      var tracks = byKey[key];
      var box = document.createElement("div");
      box.className = "group";
      var units = Array.from(new Set(tracks.map(function (t) { return unitOf(t); }))).join(", ");
      box.innerHTML = "<h4>" + escapeHtml(key) + ' <span class="unit">(' + units + ")</span> "
        + tracks.map(function (t, i) {
          return '<span style="color:' + COLOURS[i % COLOURS.length] + '">' + t.channel + "." + t.axis
            + (t.hinge ? " (hinge)" : "") + "</span>";
        }).join(" ") + '</h4><div class="chart"></div>';
      holder.appendChild(box);
      var chart = box.lastChild;
      chart.motnDraw = function () {
        chart.motnDraw = null;
        if (observer) observer.unobserve(chart);
        chart.classList.add("drawn");
        state.plots.push(new uPlot(chartOptions(tracks, width), chartData(x, tracks), chart));
      };
      if (g < EAGER_CHARTS || !observer) chart.motnDraw();
      else observer.observe(chart);
    });
    $("curves").appendChild(holder);
  }

  function chartData(x, tracks) {
    var data = [x];
    tracks.forEach(function (t) {
      var ys = Array.prototype.map.call(t.values, function (v) {
        return isFinite(v) ? MotnCurves.shown(v, t.channel, state.unit) : null;
      });
      data.push(ys);
      if (t.keyFrames) {  // the keys, marked on the curve
        var marks = ys.map(function () { return null; });
        t.keyFrames.forEach(function (kf) { if (kf >= 0 && kf < ys.length) marks[kf] = ys[kf]; });
        data.push(marks);
      }
    });
    return data;
  }

  function chartOptions(tracks, width) {
    var series = [{ label: "frame" }];
    tracks.forEach(function (t, i) {
      var colour = COLOURS[i % COLOURS.length];
      series.push({ label: t.channel + "." + t.axis, stroke: colour, width: 1.25, points: { show: false } });
      if (t.keyFrames) {
        series.push({ label: "keys", stroke: colour, paths: function () { return null; },
                      points: { show: true, size: 5, fill: colour } });
      }
    });
    return { width: width, height: 120, series: series, legend: { show: false },
             cursor: { drag: { x: false, y: false } }, scales: { x: { time: false } } };
  }

  function unitOf(t) {
    if (t.channel === "pos") return "m";
    if (t.channel === "scale") return "factor";
    return state.unit;
  }

  var EVENT_NAMES = { 4: "footstep" };

  function drawEvents(result, frames) {
    var box = $("events");
    if (result.error) { box.innerHTML = '<p class="err">' + escapeHtml(result.error) + "</p>"; return; }
    if (!result.events.length) { box.innerHTML = '<p class="quiet">no events in this entry\'s extra data</p>'; return; }
    var span = Math.max(frames - 1, 1);
    box.innerHTML = '<div class="track">' + result.events.map(function (e) {
      var name = EVENT_NAMES[e.type] || "event 0x" + e.type.toString(16);
      var left = Math.min(100, Math.max(0, 100 * e.frame / span));
      return '<span class="tick" style="left:' + left.toFixed(2) + '%" title="frame ' + e.frame + ": " + name
        + " (type 0x" + e.type.toString(16) + ", param " + e.param + ')">' + escapeHtml(name) + " @" + e.frame + "</span>";
    }).join("") + "</div>";
  }

  function setFrame(f) {
    preview.frame = f;
    $("frame").value = f;
    $("frameno").textContent = "frame " + f + " / " + Math.max((state.sample ? state.sample.frames : 1) - 1, 0);
    preview.draw();
  }

  function findRow(which) {
    var rows = state.file ? state.file.rows : [];
    var row = typeof which === "number" ? rows[which]
      : rows.filter(function (r) { return r.name === which; })[0];
    if (!row) throw new Error("no sequence " + JSON.stringify(which) + " in " + (state.file ? state.file.name : "the page"));
    return row;
  }

  function select(which) {
    var row = findRow(which);
    state.current = row;
    stop();
    $("detail-title").textContent = "#" + row.index + " " + row.name;
    markChosen();
    if (row.error) {
      state.sample = null;
      clearPlots();
      $("detail-info").textContent = row.kind + ", rig " + row.rig + ", " + row.frame_count + " frames";
      $("detail-error").textContent = row.error;
      $("events").innerHTML = "";
      preview.setSample({ frames: 0, tracks: [] }, labelOf);
      return;
    }
    $("detail-error").textContent = "";
    var sample;
    try {
      sample = MotnReader.sample(state.file, row.index);
    } catch (err) {  // a damaged record not checked yet: the same message the list will show
      state.sample = null;
      clearPlots();
      $("detail-error").textContent = err.message;
      return;
    }
    state.sample = sample;
    $("detail-info").textContent = row.kind + ", rig " + row.rig + ", " + row.frame_count + " frames ("
      + (row.frame_count / 30).toFixed(2) + " s at 30 fps), " + row.tracks + " tracks, " + row.keys + " keys"
      + (row.shared.length ? "; record shared with " + row.shared.join(", ") : "");
    var t0 = performance.now();
    drawCurves();
    var t1 = performance.now();
    drawEvents(MotnReader.events(state.file, row.index), sample.frames);
    preview.setSample(sample, labelOf);
    window.motn.selectTimings = { curves_ms: t1 - t0, rest_ms: performance.now() - t1 };
    $("frame").max = Math.max(sample.frames - 1, 0);
    setFrame(0);
  }

  // ---- playback at 30 fps ------------------------------------------------------------------------
  function stop() { state.playing = false; $("play").textContent = "play"; }
  function play() {
    if (!state.sample || state.sample.frames < 2) return;
    state.playing = true;
    $("play").textContent = "pause";
    var start = performance.now(), first = preview.frame;
    var tick = function (now) {
      if (!state.playing) return;
      setFrame((first + Math.floor((now - start) * 30 / 1000)) % state.sample.frames);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  // ---- opening files -----------------------------------------------------------------------------
  function openBuffer(buffer, name) {
    return new Promise(function (resolve, reject) {
      var t0 = performance.now();
      try {
        state.file = MotnReader.open(buffer, name);
      } catch (err) {
        state.file = null;
        state.current = null;
        state.sample = null;
        clearPlots();
        renderList();
        $("filename").textContent = name || "";
        $("detail-title").textContent = "";
        $("detail-info").textContent = "";
        $("detail-error").textContent = "";
        showMessage(err.message, true);
        reject(err);
        return;
      }
      var t1 = performance.now();
      var generation = ++state.generation;
      state.current = null;
      state.sample = null;
      clearPlots();
      $("filename").textContent = name + " (" + state.file.size.toLocaleString("en-US") + " bytes)";
      showMessage("", false);
      fillFilters(state.file.rows);
      renderList();
      $("detail-title").textContent = "choose a sequence";
      $("detail-info").textContent = "";
      $("detail-error").textContent = "";
      $("events").innerHTML = "";
      preview.setSample({ frames: 0, tracks: [] }, labelOf);
      performance.mark("motn-list-shown");
      var listed = performance.now(), busy = 0, slices = 0;
      // Then every record through the parser in slices of CHECK_SLICE_MS, the page staying
      // responsive: tracks and keys fill in, damaged entries get their error.
      var slice = function () {
        if (generation !== state.generation) return;  // another file was opened meanwhile
        var s0 = performance.now();
        MotnReader.check(state.file, CHECK_SLICE_MS);
        busy += performance.now() - s0;
        slices++;
        if (state.file.unchecked.length) { setTimeout(slice, 0); return; }
        var bad = state.file.rows.filter(function (r) { return r.error; }).length;
        if (bad) renderList();
        else drawWindow();
        showMessage(bad ? bad + " damaged " + (bad === 1 ? "entry is" : "entries are")
          + " listed with the error; the rest of the file reads normally" : "", bad > 0);
        performance.mark("motn-list-checked");
        window.motn.timings = { open_ms: t1 - t0, list_ms: listed - t0, checked_ms: performance.now() - t0,
                               check_busy_ms: busy, check_slices: slices };
        resolve(window.motn.sequences());
      };
      slice();
    });
  }

  function openFromUser(file) {
    file.arrayBuffer().then(function (buffer) { return openBuffer(buffer, file.name); })
      .catch(function () { /* the message is shown in the page */ });
  }

  // ---- window.motn -------------------------------------------------------------------------------
  var plain = function (row) {
    return { index: row.index, name: row.name, kind: row.kind, rig: row.rig, frame_count: row.frame_count,
             tracks: row.tracks, keys: row.keys, data_ofs: row.data_ofs, error: row.error, shared: row.shared.slice(),
             checked: row.checked };
  };
  window.motn = {
    open: function (buffer, name) { return openBuffer(buffer, name || "file"); },
    sequences: function () { return state.file ? state.file.rows.map(plain) : []; },
    sample: function (which) {
      var row = findRow(which);
      if (row.error) throw new Error(row.error);
      return { tracks: MotnReader.sample(state.file, row.index).tracks.map(function (t) {
        return { bone_id: t.bone_id, node_index: t.node_index, channel: t.channel, axis: t.axis,
                 values: Array.from(t.values) };
      }) };
    },
    select: function (which) {
      return new Promise(function (resolve) {
        select(which);
        requestAnimationFrame(function () { resolve(state.current ? plain(state.current) : null); });
      });
    },
    message: function () { return $("message").textContent; },
    timings: null,
  };

  // ---- wiring ------------------------------------------------------------------------------------
  ["search", "kind", "rig"].forEach(function (id) { $(id).addEventListener("input", renderList); });
  var drawPending = false;
  $("scroll").addEventListener("scroll", function () {
    if (drawPending) return;
    drawPending = true;
    requestAnimationFrame(function () { drawPending = false; drawWindow(); });
  });
  $("rows").addEventListener("click", function (e) {
    var tr = e.target.closest("tr[data-index]");
    if (tr) select(Number(tr.getAttribute("data-index")));
  });
  $("picker").addEventListener("change", function (e) { if (e.target.files[0]) openFromUser(e.target.files[0]); });
  $("sample-button").addEventListener("click", function () {
    openBuffer(base64Bytes(DATA.sample.base64), DATA.sample.name).catch(function () {});
  });
  $("play").addEventListener("click", function () { if (state.playing) stop(); else play(); });
  $("frame").addEventListener("input", function (e) { stop(); setFrame(Number(e.target.value)); });
  document.querySelectorAll("input[name=unit]").forEach(function (r) {
    r.addEventListener("change", function (e) { state.unit = e.target.value; drawCurves(); });
  });
  document.addEventListener("dragover", function (e) { e.preventDefault(); document.body.classList.add("dropping"); });
  document.addEventListener("dragleave", function () { document.body.classList.remove("dropping"); });
  document.addEventListener("drop", function (e) {
    e.preventDefault();
    document.body.classList.remove("dropping");
    if (e.dataTransfer.files[0]) openFromUser(e.dataTransfer.files[0]);
  });

  var initial = DATA.file ? openBuffer(base64Bytes(DATA.file.base64), DATA.file.name).then(function () {}, function () {})
    : Promise.resolve(showMessage("open a MOTN file (file picker, or drop it on the page), or the bundled sample", false));
  window.motn.ready = initial.then(function () { return window.motn; });
})();
