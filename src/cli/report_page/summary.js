// The report page's summary (src/cli/report_page/report.html): tables from
// the embedded report (report.json of `basso run`, simulate's report, or
// nothing for `basso view`). Only reads what the report holds.
window.bassoSummary = function (data, root) {
  'use strict';
  const r = data.report;
  const el = (tag, text, cls) => {
    const e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    if (cls) e.className = cls;
    return e;
  };
  const fmt = (v, digits) => typeof v === 'number' ? (Number.isInteger(v) ? String(v) :
    v.toPrecision(digits || 4).replace(/\.?0+$/, '').replace(/\.?0+e/, 'e')) : v === null ? '-' :
    Array.isArray(v) ? v.map((x) => fmt(x)).join(', ') : typeof v === 'object' ? JSON.stringify(v) : String(v);
  const minutes = (s) => typeof s === 'number' ? (s / 60).toFixed(1) + ' min' : '-';
  function table(head, rows) {
    const t = el('table');
    const tr = el('tr');
    head.forEach((h) => tr.append(el('th', h)));
    t.append(tr);
    for (const row of rows) {
      const line = el('tr');
      row.forEach((v) => line.append(el('td', fmt(v), typeof v === 'number' ? 'n' : undefined)));
      t.append(line);
    }
    return t;
  }
  // Plain key/value rows of an object; nested objects flattened as a.b.
  function pairs(obj, prefix, out) {
    out = out || [];
    for (const k in obj) {
      const v = obj[k];
      if (v && typeof v === 'object' && !Array.isArray(v)) pairs(v, prefix + k + '.', out);
      else if (!Array.isArray(v) || v.length <= 12) out.push([prefix + k, v]);
    }
    return out;
  }
  const section = (title, content) => { root.append(el('h2', title)); root.append(content); };

  const shown = data.surfaces.map((s) => s.label + ' (' + s.source_cols + ' x ' + s.source_rows +
    ' cells, shown every ' + s.stride + (s.stride === 1 ? ' cell' : ' cells') + ')').join('; ');
  root.append(el('p', 'Surfaces: ' + shown + '.'));
  if (!r) return;
  if (data.kind !== 'job') {
    section('Report', table(['', ''], pairs(r, '')));
    if (Array.isArray(r.warnings) && r.warnings.length) {
      const list = el('ul');
      r.warnings.slice(0, 50).forEach((w) => list.append(el('li', fmt(w), 'warn')));
      section('Warnings', list);
    }
    return;
  }
  section('Operations', table(
    ['#', 'operation', 'tool', 'cutter', 'T', 'estimated', 'simulated', 'cut length', 'rapids',
     'files', 'leftover max', 'leftover mean', 'gouge max', 'warnings'],
    r.operations.map((op, k) => [k + 1, op.name, op.tool, op.cutter, op.tool_number,
      minutes(op.estimated_s), minutes(op.simulated.accelerated_s),
      (op.cut_length_mm / 1000).toFixed(2) + ' m', (op.rapid_length_mm / 1000).toFixed(2) + ' m',
      op.files.join(', '), op.after.max_leftover_mm, op.after.mean_leftover_mm,
      op.after.max_gouge_mm, op.simulated.warnings])));
  const d = r.deviation;
  section('Deviation of the final cut (mm)', table(
    ['max gouge', 'gouged cells', 'max leftover', 'mean leftover', 'p95 leftover', 'leftover cells',
     'cells inside the boundary'],
    [[d.max_gouge_mm, d.gouged_cells, d.max_leftover_mm, d.mean_leftover_mm, d.p95_leftover_mm,
      d.leftover_cells, d.cells_inside_boundary]]));
  section('Relief', table(['', ''], pairs(r.relief, '').concat(pairs(r.machine_grid, 'machine grid.'),
    pairs(r.stock, 'stock.'), [['post', r.post], ['tolerance_mm', r.tolerance_mm], ['die', r.die]])));
  if (r.detail) section('Detail', table(['', ''], pairs(r.detail, '')));
  const total = r.steps.reduce((a, s) => a + s.seconds, 0);
  section('Step times', table(['step', 'seconds'],
    r.steps.map((s) => [s.name, Number(s.seconds.toFixed(3))]).concat([['total', Number(total.toFixed(3))]])));
  section('G-code', table(['file', 'bytes', 'lines'], r.gcode.map((g) => [g.file, g.bytes, g.lines])));
  const warnings = r.operations.filter((op) => op.simulated.warnings > 0)
    .map((op) => op.name + ': ' + op.simulated.warnings + ' simulator warnings (see basso simulate --report)');
  if (d.max_gouge_mm > r.tolerance_mm) warnings.push('the cut gouges ' + fmt(d.max_gouge_mm) + ' mm');
  const list = el('ul');
  (warnings.length ? warnings : ['none']).forEach((w) => list.append(el('li', w, warnings.length ? 'warn' : '')));
  section('Warnings', list);
  section('Files', el('p', r.outputs.join(', ')));
};
