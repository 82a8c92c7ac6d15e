// slungsim report page: reads the JSON the C++ side wrote (#report-data) and builds the page:
// a run's 3-D replay (replay.js), one uPlot chart per telemetry group with linked cursors and
// zoom, metrics, warnings, the resolved scenario, provenance and the video; a sweep's views and
// results table (sweep.js). When everything has drawn, <html> gets data-ready="1" and
// data-load-ms (performance.now(), ms since navigation started), and each chart's wrapper its
// data-ink (pixels drawn on its canvas), for the headless-browser test (tests/report/).
(function () {
  'use strict';
  var S = (window.SlungsimReport = window.SlungsimReport || {});
  var PALETTE = ['#1f6fd1', '#d1495b', '#2a9d55', '#e69f00', '#7b4fb8', '#17a2b8', '#8c564b', '#e377c2', '#555555', '#bcbd22'];
  S.palette = PALETTE;

  S.el = function (tag, attrs, children) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) {
      if (k === 'text') e.textContent = attrs[k];
      else if (k === 'class') e.className = attrs[k];
      else e.setAttribute(k, attrs[k]);
    });
    (children || []).forEach(function (c) { if (c != null) e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c); });
    return e;
  };
  var el = S.el;

  S.section = function (id, title) {
    var s = el('section', { id: id }, [el('h2', { text: title })]);
    document.getElementById('report-main').appendChild(s);
    document.getElementById('report-nav').appendChild(el('a', { href: '#' + id, text: title }));
    return s;
  };

  /// A number as text: integers as they are, others to 6 significant digits.
  S.fmt = function (v) {
    if (v === null || v === undefined) return '—';
    if (typeof v === 'number') return Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(6)));
    if (typeof v === 'boolean') return v ? 'yes' : 'no';
    if (Array.isArray(v)) return '[' + v.map(S.fmt).join(', ') + ']';
    if (typeof v === 'object') return JSON.stringify(v);
    return String(v);
  };

  /// Pixels of a chart's canvas in one of its series' colours (within 8 per channel: the core
  /// of an antialiased line keeps its colour): how much of the data it drew, not its axes.
  S.ink = function (chart) {
    var canvas = chart.root.querySelector('canvas');
    var colours = chart.series.slice(1).map(function (s) {
      var hex = typeof s.stroke === 'function' ? s.stroke(chart, 1) : s.stroke;
      return [1, 3, 5].map(function (k) { return parseInt(String(hex).substr(k, 2), 16); });
    });
    var px = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data, n = 0;
    for (var i = 0; i < px.length; i += 4) {
      for (var c = 0; c < colours.length; c++) {
        var k = colours[c];
        if (px[i + 3] > 200 && Math.abs(px[i] - k[0]) <= 8 && Math.abs(px[i + 1] - k[1]) <= 8 && Math.abs(px[i + 2] - k[2]) <= 8) { n++; break; }
      }
    }
    return n;
  };

  /// A key-value table from an object (nested objects flattened as a.b).
  S.kvTable = function (obj, prefix, isWarn) {
    var t = el('table', { class: 'kv' });
    (function add(o, p) {
      Object.keys(o).forEach(function (k) {
        var v = o[k], key = p ? p + '.' + k : k;
        if (v && typeof v === 'object' && !Array.isArray(v)) return add(v, key);
        var tr = el('tr', {}, [el('th', { text: key }), el('td', { class: typeof v === 'number' ? 'num' : '', text: S.fmt(v) })]);
        if (isWarn && isWarn(key, v)) tr.className = 'warn';
        t.appendChild(tr);
      });
    })(obj, prefix || '');
    return t;
  };

  /// Milestones of the page's load (ms since navigation), written to <html data-timings>.
  var marks = [];
  S.mark = function (name) { marks.push(name + '=' + performance.now().toFixed(0)); };
  S.mark('script');
  var data = JSON.parse(document.getElementById('report-data').textContent);
  S.data = data;
  S.mark('data');

  function header() {
    var h = document.getElementById('report-head');
    if (data.kind === 'sweep') {
      var e = data.experiment;
      h.appendChild(el('h1', { text: 'Sweep ' + e.name }));
      h.appendChild(el('div', { class: 'sub', text: e.runs + ' runs of ' + e.base + ' over ' + e.swept_keys.join(', ') }));
      return;
    }
    var s = data.summary, ok = s.status === 'completed';
    h.appendChild(el('h1', {}, [s.scenario + ' ', el('span', { class: 'status ' + (ok ? 'ok' : 'bad'), text: s.status })]));
    h.appendChild(el('div', { class: 'sub', text: 'controller ' + s.controller + (s.controller_preset ? ' (' + s.controller_preset + ')' : '') +
      ' · reference ' + s.reference + ' · seed ' + s.seed + ' · ' + S.fmt(s.simulated_time_s) + ' s simulated' +
      (s.overrides && s.overrides.length ? ' · --set ' + s.overrides.join(' ') : '') + (s.message ? ' · ' + s.message : '') }));
  }

  // ---- time series: one uPlot chart per telemetry group --------------------------------------
  var GROUP_TITLES = {
    position: 'Position', velocity: 'Velocity', attitude: 'Attitude', rates: 'Body rates', swing: 'Swing angles',
    swing_rates: 'Swing rates', hinge: 'Hinge angle', command: 'Command', rotors: 'Rotor forces', reference: 'Reference',
    load: 'Load position', wind: 'Wind at the vehicle', wind_at_load: 'Wind at the load', drag: 'Aerodynamic forces',
    links: 'Chain link ends', cable: 'Cable', other: 'Other'
  };

  function groupsOf(tel) {
    var groups = [], byKey = {};
    tel.columns.forEach(function (c, i) {
      if (c.group === 'time') return;
      if (!byKey[c.group]) { byKey[c.group] = { key: c.group, columns: [] }; groups.push(byKey[c.group]); }
      byKey[c.group].columns.push(i);
    });
    return groups;
  }

  function plots(section, tel, onPick) {
    section.appendChild(el('p', { class: 'hint', text: 'Drag across a chart to zoom every chart to that time span, double-click to zoom out; the cursor is shared; a click sets the replay time.' }));
    var grid = el('div', { class: 'plots' });
    section.appendChild(grid);
    var t = tel.values[0], charts = [], syncing = false;
    groupsOf(tel).forEach(function (g) {
      var cols = g.columns.map(function (i) { return tel.columns[i]; });
      var units = cols.map(function (c) { return c.unit; }).filter(function (u, i, a) { return a.indexOf(u) === i; });
      var meaning = cols.map(function (c) { return c.meaning; }).filter(Boolean)[0] || '';
      var wrap = el('div', { class: 'plot', 'data-plot': g.key }, [el('h3', {}, [(GROUP_TITLES[g.key] || g.key) + ' [' + units.join(', ') + '] ', el('span', { class: 'meaning', text: meaning })])]);
      grid.appendChild(wrap);
      var series = [{ label: 't [s]' }].concat(cols.map(function (c, k) {
        return { label: c.name + ' [' + c.unit + ']', stroke: PALETTE[k % PALETTE.length], width: 1.25, points: { show: false } };
      }));
      var opts = {
        width: Math.max(320, grid.clientWidth > 1100 ? (grid.clientWidth - 18) / 2 : grid.clientWidth), height: 230,
        series: series, scales: { x: { time: false } },
        axes: [{ label: 't [s]' }, { label: units.join(', '), size: 60 }],
        cursor: { sync: { key: 'slungsim-run' }, drag: { x: true, y: false }, y: false },
        legend: { live: true },
        hooks: {
          setScale: [function (u, key) {
            if (key !== 'x' || syncing) return;
            syncing = true;
            var x = u.scales.x;
            charts.forEach(function (o) { if (o !== u) o.setScale('x', { min: x.min, max: x.max }); });
            syncing = false;
          }]
        }
      };
      var chart = new uPlot(opts, [t].concat(g.columns.map(function (i) { return tel.values[i]; })), wrap);
      var downX = null;
      chart.over.addEventListener('mousedown', function (e) { downX = e.clientX; });
      chart.over.addEventListener('click', function (e) {
        if (downX !== null && Math.abs(e.clientX - downX) < 3 && chart.cursor.left >= 0) onPick(chart.posToVal(chart.cursor.left, 'x'));
      });
      charts.push(chart);
    });
    return charts;
  }

  /// Shows time t on every chart's cursor (the replay's slider calls it).
  function showTime(charts, t) {
    charts.forEach(function (u) {
      var x = u.scales.x;
      if (t < x.min || t > x.max) return;
      u.setCursor({ left: u.valToPos(t, 'x'), top: u.bbox.height / devicePixelRatio / 2 }, false);
    });
  }

  function inkCharts(charts) {
    charts.forEach(function (u) { u.root.parentNode.setAttribute('data-ink', String(S.ink(u))); });
  }

  // ---- the rest of a run's page ----------------------------------------------------------------
  function metrics() {
    var s = data.summary, sec = S.section('metrics', 'Metrics and warnings'), cols = el('div', { class: 'columns' });
    sec.appendChild(cols);
    cols.appendChild(el('div', {}, [el('h3', { text: 'Metrics' }), S.kvTable(s.metrics || {})]));
    var warn = function (key, v) {
      return (v === true) || (typeof v === 'number' && v > 0 && /failsafe$|share$/.test(key) && !/limit/.test(key));
    };
    var w = el('div', {}, [el('h3', { text: 'Warnings' }), S.kvTable(s.warnings || {}, '', warn)]);
    if (data.telemetry.non_finite_rows > 0) {
      w.appendChild(el('p', { class: 'warn', text: data.telemetry.non_finite_rows + ' telemetry rows from t = ' + data.telemetry.non_finite_from_s + ' s hold NaN/Inf (diverged); the plots and the replay end before them.' }));
    }
    cols.appendChild(w);
  }

  function scenario() {
    var sec = S.section('scenario', 'Scenario (resolved)');
    sec.appendChild(el('p', { class: 'hint', text: 'scenario.yaml of the run folder: every key as the run used it. `slungsim run` of this text reproduces the run.' }));
    sec.appendChild(el('pre', { class: 'yaml', text: data.scenario_yaml }));
  }

  function provenance() {
    var s = data.summary, sec = S.section('provenance', 'Provenance');
    var matches = s.scenario_sha256 === data.scenario_sha256_of_file;
    var p = {
      scenario: s.scenario, source: s.source, controller: s.controller, controller_preset: s.controller_preset,
      reference: s.reference, seed: s.seed, overrides: s.overrides, scenario_sha256: s.scenario_sha256,
      'scenario.yaml sha256': data.scenario_sha256_of_file + (matches ? ' (matches)' : ' (DIFFERS from the summary)'),
      status: s.status, simulated_time_s: s.simulated_time_s, ticks: s.ticks, wall_time_s: s.wall_time_s,
      real_time_factor: s.real_time_factor, build: s.build, rates: s.rates, report: data.generator
    };
    sec.appendChild(S.kvTable(p, '', function (key) { return key === 'scenario.yaml sha256' && !matches; }));
  }

  function video() {
    var v = data.video;
    if (!v) return;
    var sec = S.section('video', 'Video');
    sec.appendChild(el('video', { controls: '', preload: 'metadata', src: v.src, width: '960' }));
    sec.appendChild(el('p', { class: 'hint', text: v.file + (v.embedded ? ' (embedded, ' : ' (linked, ') + v.bytes + ' bytes)' }));
  }

  function footer() {
    var g = data.generator;
    document.getElementById('report-foot').textContent = 'slungsim ' + g.slungsim_version + ' (' + g.git_revision + ') report of ' + g.input_dir +
      ' · uPlot ' + g.uplot_version + ' · three.js ' + g.three_version;
  }

  var allCharts = [];
  function finished() {
    inkCharts(allCharts);
    S.mark('ready');
    document.documentElement.setAttribute('data-timings', marks.join(' '));
    document.documentElement.setAttribute('data-load-ms', performance.now().toFixed(1));
    document.documentElement.setAttribute('data-ready', '1');
  }

  function runPage() {
    var replaySec = S.section('replay', '3-D replay');
    var plotSec = S.section('plots', 'Telemetry');
    var charts = [], replay = null;
    charts = plots(plotSec, data.telemetry, function (t) { if (replay) replay.setTime(t); });
    allCharts = charts;
    S.mark('charts');
    metrics();
    scenario();
    provenance();
    video();
    footer();
    return S.startReplay(replaySec, data, function (t) { showTime(charts, t); }).then(function (r) { replay = r; });
  }

  function main() {
    header();
    var done = data.kind === 'sweep' ? Promise.resolve(S.sweepPage(data)) : runPage();
    if (data.kind === 'sweep') footer();
    done.then(finished, function (e) { window.slungsimRecordError('report: ' + (e && e.stack ? e.stack : e)); finished(); });
  }

  try { main(); } catch (e) { window.slungsimRecordError('report: ' + (e && e.stack ? e.stack : e)); finished(); }
})();
