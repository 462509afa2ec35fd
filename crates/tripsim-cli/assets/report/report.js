// report.html's script: the charts (uPlot), the stand selector, the unit toggle and the
// sortable stands table. The data are tripsim's JSON block (#tripsim-data), in SI; the
// display units and their factors come with it (from the library's units).
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("tripsim-data").textContent);
  var system = "si";
  var trip = D.kind === "trip";
  var state = { view: "overview", stand: null, chart: null, busy: false };

  function unitOf(dim) { return D.units[dim][system]; }
  function label(s) {
    var u = unitOf(s.dim)[0];
    return s.label + (u ? " [" + u + "]" : "");
  }

  // The detail rows of every segment (a run: one; a trip: one per stand), in time order.
  var detail = { t_s: [] };
  D.series.forEach(function (s) { detail[s.key] = []; });
  D.segments.forEach(function (seg) {
    Array.prototype.push.apply(detail.t_s, seg.t_s);
    D.series.forEach(function (s) { Array.prototype.push.apply(detail[s.key], seg[s.key]); });
  });
  var t0 = D.overview.t_s[0], t1 = D.overview.t_s[D.overview.t_s.length - 1];

  // uPlot's data: time, then each series in the chosen unit system.
  function toData(cols, from, to) {
    from = from || 0;
    to = to === undefined ? cols.t_s.length : to;
    var out = [cols.t_s.slice(from, to)];
    D.series.forEach(function (s) {
      var f = unitOf(s.dim)[1];
      out.push(cols[s.key].slice(from, to).map(function (v) { return v === null ? null : v / f; }));
    });
    return out;
  }

  function clock(v) {
    var s = Math.round(v), h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
    return h + ":" + (m < 10 ? "0" : "") + m + ":" + (r < 10 ? "0" : "") + r;
  }

  function lowerBound(a, x) {
    var lo = 0, hi = a.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (a[mid] < x) { lo = mid + 1; } else { hi = mid; } }
    return lo;
  }

  function setData(data, reset) {
    state.busy = true;
    try { state.chart.setData(data, reset); } finally { state.busy = false; }
  }

  // Drag-zoomed over less than 60 % of the whole range: draw the detail rows in view (one
  // either side); zoomed out again: the overview.
  function onZoom(u) {
    if (state.busy || state.stand !== null) { return; }
    var x0 = u.scales.x.min, x1 = u.scales.x.max;
    if (x0 === null || x1 === null) { return; }
    if (x1 - x0 < 0.6 * (t1 - t0)) {
      var a = Math.max(0, lowerBound(detail.t_s, x0) - 1);
      var b = Math.min(detail.t_s.length, lowerBound(detail.t_s, x1) + 1);
      state.view = "detail";
      setData(toData(detail, a, b), false);
    } else if (state.view !== "overview") {
      state.view = "overview";
      setData(toData(D.overview), false);
    }
  }

  function showStand(k) {
    if (k === null || k === "" || k === undefined) {
      state.stand = null;
      state.view = "overview";
      setData(toData(D.overview), true);
      return;
    }
    var n = Number(k);
    var seg = D.segments.filter(function (s) { return s.stand === n; })[0];
    if (!seg) { return; }
    state.stand = n;
    state.view = "stand";
    setData(toData(seg), true);
  }

  function options(width) {
    var colors = ["#1f5fa8", "#c0392b"];
    var series = [{
      label: trip ? "clock time" : "time [s]",
      value: function (u, v) { return v == null ? "-" : (trip ? clock(v) : v.toFixed(3)); }
    }];
    var axes = [{
      label: trip ? "clock time from the start of the trip [h:mm:ss]" : "time [s]",
      values: trip ? function (u, splits) { return splits.map(clock); } : undefined,
      // Clock ticks at whole seconds, minutes and hours.
      incrs: trip ? [1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800]
        : undefined,
      size: 50
    }];
    var scales = { x: { time: false } };
    D.series.forEach(function (s, i) {
      var scale = s.dim === "length" ? "depth" : "load";
      series.push({ label: label(s), scale: scale, stroke: colors[i % colors.length], width: 1.25,
        points: { show: false } });
      axes.push({ label: label(s) + (scale === "depth" ? ", down" : ""), scale: scale,
        side: i === 0 ? 3 : 1, size: 70, stroke: colors[i % colors.length],
        grid: { show: i === 0 } });
      // Depth grows down the axis, as a depth is read.
      scales[scale] = scale === "depth" ? { dir: -1 } : {};
    });
    return {
      width: width, height: 440, series: series, axes: axes, scales: scales,
      cursor: {
        drag: { x: true, y: false },
        bind: {
          dblclick: function () { return function () { showStand(state.stand); return null; }; }
        }
      },
      hooks: { setScale: [function (u, key) { if (key === "x") { onZoom(u); } }] }
    };
  }

  function chartWidth() {
    var el = document.getElementById("chart-main");
    return Math.max(480, el.clientWidth || 1000);
  }

  function build() {
    var el = document.getElementById("chart-main");
    if (state.chart) { state.chart.destroy(); }
    var k = state.stand;
    state.stand = null;
    state.view = "overview";
    state.chart = new uPlot(options(chartWidth()), toData(D.overview), el);
    if (k !== null) { showStand(k); }
  }

  // The stands table: each number cell holds its SI value (data-v); its text is redrawn in
  // the unit system chosen.
  function redrawTable() {
    var table = document.getElementById("stands");
    if (!table) { return; }
    var heads = table.tHead.rows[0].cells;
    var dims = [];
    for (var i = 0; i < heads.length; i++) {
      var dim = heads[i].getAttribute("data-dim");
      dims.push(dim);
      var span = heads[i].querySelector(".unit");
      if (span) { span.textContent = "[" + unitOf(dim)[0] + "]"; }
    }
    var rows = table.tBodies[0].rows;
    for (var r = 0; r < rows.length; r++) {
      var cells = rows[r].cells;
      for (var c = 0; c < cells.length; c++) {
        var v = cells[c].getAttribute("data-v");
        if (v === null || v === "") { continue; }
        var u = unitOf(dims[c]);
        cells[c].textContent = (Number(v) / u[1]).toFixed(u[2]);
      }
    }
  }

  function sortBy(th) {
    var table = document.getElementById("stands");
    var body = table.tBodies[0];
    var col = th.cellIndex;
    var numeric = th.getAttribute("data-type") === "number";
    var dir = th.getAttribute("data-sort") === "asc" ? -1 : 1;
    var heads = table.tHead.rows[0].cells;
    for (var i = 0; i < heads.length; i++) { heads[i].removeAttribute("data-sort"); }
    th.setAttribute("data-sort", dir === 1 ? "asc" : "desc");
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = a.cells[col], y = b.cells[col];
      if (numeric) {
        var p = x.getAttribute("data-v"), q = y.getAttribute("data-v");
        // Empty cells last in either order.
        if (p === "" && q === "") { return 0; }
        if (p === "") { return 1; }
        if (q === "") { return -1; }
        return dir * (Number(p) - Number(q));
      }
      return dir * x.textContent.localeCompare(y.textContent);
    });
    rows.forEach(function (row) { body.appendChild(row); });
  }

  var table = document.getElementById("stands");
  if (table) {
    var heads = table.tHead.rows[0].cells;
    for (var i = 0; i < heads.length; i++) {
      heads[i].addEventListener("click", function (e) { sortBy(e.currentTarget); });
    }
  }
  var select = document.getElementById("stand-select");
  if (select) {
    select.addEventListener("change", function () { showStand(select.value); });
  }
  document.getElementById("reset-zoom").addEventListener("click", function () {
    if (select) { select.value = ""; }
    showStand(null);
  });
  var buttons = document.querySelectorAll(".units button");
  Array.prototype.forEach.call(buttons, function (b) {
    b.addEventListener("click", function () {
      system = b.getAttribute("data-system");
      Array.prototype.forEach.call(buttons, function (x) { x.classList.toggle("on", x === b); });
      redrawTable();
      build();
    });
  });
  window.addEventListener("resize", function () {
    if (state.chart) { state.chart.setSize({ width: chartWidth(), height: 440 }); }
  });
  build();

  // For the browser test and for scripting the page.
  window.tripsimReport = {
    data: D,
    chart: function () { return state.chart; },
    view: function () { return state.view; },
    points: function () { return state.chart.data[0].length; },
    showStand: function (k) { if (select) { select.value = k === null ? "" : String(k); } showStand(k); }
  };
})();
