// A sweep's page: the plot-sweep views (the C++ side aggregated them with the same code as
// `slungsim plot-sweep`: mean over the rows sharing an x value as a line with points, min-max
// as a band, one line per hue value) chosen with three selectors, and the results table, sorted
// by a click on a column's head (numbers as numbers), each run's id linking to its page or its
// summary.json.
(function () {
  'use strict';
  var S = (window.SlungsimReport = window.SlungsimReport || {});

  function options(select, values, labelOf) {
    values.forEach(function (v) { select.appendChild(S.el('option', { value: v, text: labelOf ? labelOf(v) : v })); });
  }

  function unique(a) { return a.filter(function (v, i) { return a.indexOf(v) === i; }); }

  function chartOf(view, width) {
    var x = view.numeric_x ? view.x_values : view.x_labels.map(function (_, i) { return i; });
    var series = [{ label: view.x }], columns = [x], bands = [];
    view.series.forEach(function (s, k) {
      var colour = S.palette[k % S.palette.length], name = view.hue ? view.hue + ' = ' + s.hue : view.y;
      series.push({ label: name + ' (mean)', stroke: colour, width: 2, points: { show: true, size: 6 }, spanGaps: false });
      series.push({ label: 'max', stroke: colour, width: 0.5, dash: [4, 4], points: { show: false } });
      series.push({ label: 'min', stroke: colour, width: 0.5, dash: [4, 4], points: { show: false } });
      columns.push(s.mean, s.max, s.min);
      var base = 1 + 3 * k;
      bands.push({ series: [base + 1, base + 2], fill: colour + '22' });  // max over min
    });
    var xAxis = { label: view.x };
    if (!view.numeric_x) {
      xAxis.values = function (u, splits) { return splits.map(function (v) { return Number.isInteger(v) ? (view.x_labels[v] || '') : ''; }); };
      xAxis.splits = function () { return x; };
    }
    var opts = {
      width: width, height: 360, series: series, bands: bands,
      scales: { x: { time: false, distr: view.log_x ? 3 : 1 } },
      axes: [xAxis, { label: view.y, size: 70 }],
      cursor: { drag: { x: true, y: false } }
    };
    return { opts: opts, columns: columns };
  }

  function viewsSection(data) {
    var sec = S.section('views', 'Metric against swept key (plot-sweep)');
    var views = data.views;
    if (!views.length) { sec.appendChild(S.el('p', { text: 'No metric has a value in any completed run.' })); return; }
    var ySel = S.el('select', { id: 'sweep-y' }), xSel = S.el('select', { id: 'sweep-x' }), hueSel = S.el('select', { id: 'sweep-hue' });
    options(ySel, unique(views.map(function (v) { return v.y; })));
    options(xSel, data.experiment.swept_keys);
    options(hueSel, [''].concat(data.experiment.swept_keys), function (v) { return v || '(none)'; });
    var preferred = views.filter(function (v) { return /settling_time_s$|peak_rad$/.test(v.y); })[0];
    if (preferred) ySel.value = preferred.y;
    if (data.experiment.swept_keys.length > 1) hueSel.value = data.experiment.swept_keys[1];  // as plot-sweep --hue
    sec.appendChild(S.el('div', { class: 'sweep-controls' }, [
      S.el('label', {}, ['y ', ySel]), S.el('label', {}, ['x ', xSel]), S.el('label', {}, ['hue ', hueSel])]));
    var wrap = S.el('div', { class: 'plot', 'data-plot': 'sweep' }), note = S.el('p', { class: 'hint' });
    sec.appendChild(wrap);
    sec.appendChild(note);
    var chart = null;
    function show() {
      var view = views.filter(function (v) { return v.y === ySel.value && v.x === xSel.value && v.hue === hueSel.value; })[0];
      if (chart) { chart.destroy(); chart = null; }
      wrap.querySelectorAll('p').forEach(function (p) { p.remove(); });
      if (!view) { wrap.appendChild(S.el('p', { text: 'No view for this choice (x and hue must differ).' })); return; }
      var c = chartOf(view, Math.min(1000, Math.max(400, sec.clientWidth)));
      c.opts.hooks = { draw: [function (u) { wrap.setAttribute('data-ink', String(S.ink(u))); }] };  // uPlot draws in a microtask
      chart = new uPlot(c.opts, c.columns, wrap);
      note.textContent = view.rows_used + ' runs used' + (view.note ? '; ' + view.note : '') + '.';
    }
    [ySel, xSel, hueSel].forEach(function (s) { s.addEventListener('change', show); });
    show();
  }

  function compare(a, b) {
    var x = parseFloat(a), y = parseFloat(b);
    var na = a !== '' && isFinite(a), nb = b !== '' && isFinite(b);
    if (na && nb) return x - y;
    if (na !== nb) return na ? -1 : 1;  // numbers before text and empty cells
    return a < b ? -1 : a > b ? 1 : 0;
  }

  function resultsSection(data) {
    var sec = S.section('results', 'Results table');
    var r = data.results, links = {};
    data.runs.forEach(function (run) { links[run.id] = run; });
    sec.appendChild(S.el('p', { class: 'hint', text: r.file + ': ' + r.rows.length + ' runs. Click a column head to sort; a run id opens its page (`slungsim report DIR --runs` writes them) or its summary.json.' }));
    var table = S.el('table', { class: 'results', id: 'results-table' }), head = S.el('tr'), body = S.el('tbody');
    table.appendChild(S.el('thead', {}, [head]));
    table.appendChild(body);
    var idCol = r.header.indexOf('id'), statusCol = r.header.indexOf('status'), rows = r.rows.slice(), sortCol = -1, dir = 1;
    function fill() {
      body.textContent = '';
      rows.forEach(function (row) {
        var tr = S.el('tr');
        if (statusCol >= 0 && row[statusCol] !== 'completed') tr.className = 'warn';
        row.forEach(function (cell, c) {
          var numeric = cell !== '' && isFinite(cell);
          var td = S.el('td', { class: numeric ? 'num' : '' });
          if (c === idCol && links[cell]) td.appendChild(S.el('a', { href: links[cell].link, text: cell }));
          else td.textContent = numeric ? S.fmt(parseFloat(cell)) : cell;
          if (numeric) td.title = cell;
          tr.appendChild(td);
        });
        body.appendChild(tr);
      });
    }
    r.header.forEach(function (name, c) {
      var th = S.el('th', { text: name });
      th.addEventListener('click', function () {
        dir = sortCol === c ? -dir : 1;
        sortCol = c;
        rows.sort(function (a, b) { return dir * compare(a[c], b[c]); });
        head.querySelectorAll('th').forEach(function (h) { h.className = ''; });
        th.className = dir > 0 ? 'sorted-asc' : 'sorted-desc';
        fill();
      });
      head.appendChild(th);
    });
    fill();
    sec.appendChild(S.el('div', { class: 'table-wrap' }, [table]));
  }

  S.sweepPage = function (data) {
    viewsSection(data);
    resultsSection(data);
    var e = data.experiment, sec = S.section('experiment', 'Experiment');
    sec.appendChild(S.kvTable({ name: e.name, source: e.source, base: e.base, swept_keys: e.swept_keys, runs: e.runs, hash: e.hash, report: data.generator }));
  };
})();
