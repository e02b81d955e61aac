// graspfn's page: draw or drop a part, POST it to /api/view, show what comes back.
// Every number shown comes from the server: the analysis, the plans, the pictures and
// the animation's angles (θ, θ', φ before and after, computed with the exact transfer
// functions). The page only interpolates between the server's samples to draw frames.
'use strict';

(function () {
  const $ = (id) => document.getElementById(id);
  const fmt = (x, d = 2) => {
    if (x === null || x === undefined || !isFinite(x)) return '–';
    const s = Number(x).toFixed(d);
    return s === (-0).toFixed(d) ? (0).toFixed(d) : s;
  };
  const wrapDeg = (x, p) => {
    let r = x % p;
    if (r < 0) r += p;
    if (r >= p - 1e-9) r = 0;
    return r;
  };
  // A number with at most d decimals, trailing zeros trimmed (180, 97.4916).
  const trim = (x, d = 4) => fmt(x, d).replace(/\.?0+$/, '');
  const plural = (n, w) => n + ' ' + w + (n === 1 ? '' : 's');
  const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));

  // ---------------------------------------------------------------- state
  const state = {
    current: null, // {body, name, params, drawn}
    anims: [],
    seq: 0,
    width: 0, // the current part's largest diameter, for the center-of-mass slider
  };

  // ---------------------------------------------------------------- errors
  function showError(title, err) {
    const box = $('error');
    let html = '<strong>' + esc(title) + '</strong> ';
    if (err && typeof err === 'object') {
      html += esc(err.error || String(err));
      if (err.place) html += '<br><span class="place">at: <code>' + esc(err.place) + '</code></span>';
    } else {
      html += esc(String(err));
    }
    box.innerHTML = html;
    box.hidden = false;
    box.scrollIntoView({ block: 'nearest' });
  }
  function clearError() {
    $('error').hidden = true;
    $('error').textContent = '';
  }

  // ---------------------------------------------------------------- requests
  function query(params) {
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(params)) if (v !== undefined && v !== null && v !== '') q.set(k, v);
    const s = q.toString();
    return s ? '?' + s : '';
  }
  function readOptions() {
    return {
      element: $('opt-element').value.trim(),
      layer: $('opt-layer').value.trim(),
      units: $('opt-units').value.trim(),
    };
  }
  async function post(route, body, params) {
    // The server sniffs the format (or takes it from the name): the body goes as bytes,
    // never as text/plain, which it refuses as a cross-site form's type.
    const res = await fetch(route + query(params), {
      method: 'POST', body, headers: { 'Content-Type': 'application/octet-stream' },
    });
    if (!res.ok) {
      let err;
      try { err = await res.json(); } catch (e) { err = { error: res.status + ' ' + res.statusText }; }
      const title = {
        400: 'Bad input:', 413: 'Too large:', 422: 'Cannot be done:', 503: 'Server busy:', 504: 'Too slow:',
      }[res.status] || ('Error ' + res.status + ':');
      const e = new Error(err.error || title);
      e.api = err; e.title = title; e.status = res.status;
      throw e;
    }
    return res;
  }

  // The plans' tolerance class, from the sliders: the gripper angle error in degrees,
  // the center-of-mass error and the shape tolerance (every vertex within it of its
  // place) as shares of the part's width (sent as lengths).
  function tolerances() {
    const angle = Number($('tol-angle').value);
    const com = Number($('tol-com').value) / 100 * (state.width || 0);
    const shape = Number($('tol-shape').value) / 100 * (state.width || 0);
    return {
      angle_error: angle > 0 ? String(angle) : '',
      com_error: com > 0 ? String(com) : '',
      shape_tolerance: shape > 0 ? String(shape) : '',
    };
  }
  function resetTolerances() {
    $('tol-angle').value = '0';
    $('tol-com').value = '0';
    $('tol-shape').value = '0';
    $('tol-angle-out').textContent = '0.0';
    $('tol-com-out').textContent = '0.00';
    $('tol-shape-out').textContent = '0.00';
  }

  async function analyse(body, name, drawn, replan) {
    const params = Object.assign({ name }, readOptions());
    const starts = $('opt-starts').value.trim();
    if (!replan) resetTolerances();
    const seq = ++state.seq;
    clearError();
    $('busy').hidden = false;
    try {
      const res = await post('/api/view', body, Object.assign({ starts }, params, replan ? tolerances() : {}));
      const view = await res.json();
      if (seq !== state.seq) return;
      state.current = { body, name, params, drawn };
      show(view);
    } catch (e) {
      if (seq !== state.seq) return;
      // The results shown were of another part: take them away, not leave them under the error.
      for (const an of state.anims) an.stop();
      state.anims = [];
      $('results').hidden = true;
      delete document.body.dataset.shown;
      showError(e.title || 'Error:', e.api || e.message);
    } finally {
      if (seq === state.seq) $('busy').hidden = true;
    }
  }

  // Moving a slider plans again for the new class (after it rests for a moment).
  let replanTimer = null;
  for (const [id, out, digits] of [['tol-angle', 'tol-angle-out', 1], ['tol-com', 'tol-com-out', 2], ['tol-shape', 'tol-shape-out', 2]]) {
    $(id).addEventListener('input', () => {
      $(out).textContent = Number($(id).value).toFixed(digits);
      clearTimeout(replanTimer);
      replanTimer = setTimeout(() => {
        if (state.current) analyse(state.current.body, state.current.name, state.current.drawn, true);
      }, 250);
    });
  }

  // ---------------------------------------------------------------- downloads
  function saveBlob(blob, filename) {
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url; a.download = filename;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }
  function stem() {
    const n = (state.current && state.current.name) || 'part';
    return n.replace(/\.[^.]*$/, '').replace(/[^A-Za-z0-9._-]+/g, '_') || 'part';
  }
  async function download(route, extra, filename) {
    if (!state.current) return;
    clearError();
    try {
      const res = await post(route, state.current.body, Object.assign({}, state.current.params, extra));
      saveBlob(await res.blob(), filename);
    } catch (e) {
      showError(e.title || 'Error:', e.api || e.message);
    }
  }
  $('dl-json').addEventListener('click', () => download('/api/analyze', {}, stem() + '.analysis.json'));
  $('dl-report').addEventListener('click', () => {
    const starts = $('opt-starts').value.trim();
    download('/api/report', starts ? { starts } : {}, stem() + '-report.html');
  });
  $('dl-part').addEventListener('click', () => {
    if (state.current && state.current.drawn) saveBlob(new Blob([state.current.body], { type: 'application/json' }), 'drawn-polygon.json');
  });

  // ---------------------------------------------------------------- the drawing board
  const board = $('board');
  const UNIT = 24; // pixels per unit
  const W = 480, H = 360;
  const pts = []; // [x, y] in part units, y up
  let closed = false;
  const toPart = (px, py) => [px / UNIT, (H - py) / UNIT];
  const toPx = (p) => [p[0] * UNIT, H - p[1] * UNIT];
  const NS = 'http://www.w3.org/2000/svg';
  function el(name, attrs) {
    const e = document.createElementNS(NS, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  }
  (function drawGrid() {
    const g = $('board-grid');
    for (let x = 0; x <= W; x += UNIT / 2) {
      g.appendChild(el('line', { x1: x, y1: 0, x2: x, y2: H, class: (x % UNIT === 0) ? 'grid major' : 'grid minor' }));
    }
    for (let y = 0; y <= H; y += UNIT / 2) {
      g.appendChild(el('line', { x1: 0, y1: y, x2: W, y2: y, class: (y % UNIT === 0) ? 'grid major' : 'grid minor' }));
    }
    const a = $('board-axes');
    for (let u = 0; u <= W / UNIT; u += 5) {
      const t = el('text', { x: u * UNIT + 2, y: H - 3, class: 'axis-label' });
      t.textContent = String(u);
      a.appendChild(t);
    }
    for (let u = 5; u <= H / UNIT; u += 5) {
      const t = el('text', { x: 2, y: H - u * UNIT - 3, class: 'axis-label' });
      t.textContent = String(u);
      a.appendChild(t);
    }
  })();

  function snapped(evt) {
    const r = board.getBoundingClientRect();
    const px = (evt.clientX - r.left) * (W / r.width);
    const py = (evt.clientY - r.top) * (H / r.height);
    let p = toPart(px, py);
    const s = parseFloat($('snap').value);
    if (s > 0) p = p.map((v) => Math.round(v / s) * s);
    p = [Math.min(Math.max(p[0], 0), W / UNIT), Math.min(Math.max(p[1], 0), H / UNIT)];
    // Snap to the first vertex to close.
    let closes = false;
    if (pts.length >= 3) {
      const f = toPx(pts[0]);
      if (Math.hypot(f[0] - px, f[1] - py) <= 12) { p = pts[0].slice(); closes = true; }
    }
    return { p, closes };
  }

  function redraw(hover) {
    const d = pts.map((p, i) => (i ? 'L' : 'M') + toPx(p).map((v) => v.toFixed(1)).join(' ')).join('') + (closed ? 'Z' : '');
    const poly = $('board-poly');
    poly.setAttribute('d', d);
    poly.setAttribute('class', closed ? 'closed' : 'open');
    const verts = $('board-verts');
    verts.textContent = '';
    pts.forEach((p, i) => {
      const [x, y] = toPx(p);
      const first = i === 0;
      const c = el('circle', { cx: x, cy: y, r: first ? 6 : 4, class: first ? 'vert first' : 'vert' });
      if (first && hover && hover.closes) c.setAttribute('class', 'vert first closing');
      verts.appendChild(c);
    });
    const pv = $('board-preview');
    const cur = $('board-cursor');
    if (hover && !closed) {
      const [x, y] = toPx(hover.p);
      cur.setAttribute('cx', x); cur.setAttribute('cy', y);
      cur.setAttribute('visibility', 'visible');
      if (pts.length) {
        const [lx, ly] = toPx(pts[pts.length - 1]);
        pv.setAttribute('x1', lx); pv.setAttribute('y1', ly); pv.setAttribute('x2', x); pv.setAttribute('y2', y);
        pv.setAttribute('visibility', 'visible');
      } else pv.setAttribute('visibility', 'hidden');
      $('board-coords').textContent = '(' + fmt(hover.p[0], 2) + ', ' + fmt(hover.p[1], 2) + ')';
    } else {
      pv.setAttribute('visibility', 'hidden');
      cur.setAttribute('visibility', 'hidden');
    }
    $('undo').disabled = pts.length === 0;
    $('clear').disabled = pts.length === 0;
    $('close').disabled = closed || pts.length < 3;
    $('draw-status').textContent = closed
      ? 'Closed: ' + pts.length + ' vertices. Undo reopens it; Clear starts again.'
      : pts.length < 3
        ? 'Click to place vertices (' + pts.length + ' so far); snapping to the grid.'
        : pts.length + ' vertices: click the first vertex (or press Enter) to close the polygon.';
  }

  function closePolygon() {
    if (closed || pts.length < 3) return;
    closed = true;
    redraw();
    const part = { name: 'drawn polygon', polygon: pts.map((p) => [p[0], p[1]]) };
    $('dl-part').hidden = false;
    analyse(JSON.stringify(part), 'drawn polygon.json', true);
  }
  board.addEventListener('mousemove', (e) => redraw(snapped(e)));
  board.addEventListener('mouseleave', () => redraw());
  board.addEventListener('click', (e) => {
    if (closed) return;
    const s = snapped(e);
    if (s.closes) { closePolygon(); return; }
    const last = pts[pts.length - 1];
    if (last && Math.abs(last[0] - s.p[0]) < 1e-12 && Math.abs(last[1] - s.p[1]) < 1e-12) return;
    pts.push(s.p);
    redraw(s);
  });
  function undo() {
    if (closed) closed = false; else pts.pop();
    redraw();
  }
  function clearBoard() { pts.length = 0; closed = false; redraw(); }
  $('undo').addEventListener('click', undo);
  $('clear').addEventListener('click', clearBoard);
  $('close').addEventListener('click', closePolygon);
  document.addEventListener('keydown', (e) => {
    if (e.target && /INPUT|SELECT|TEXTAREA/.test(e.target.tagName)) return;
    if ((e.ctrlKey || e.metaKey) && e.key === 'z') { e.preventDefault(); undo(); }
    else if (e.key === 'Enter') closePolygon();
    else if (e.key === 'Escape') clearBoard();
  });
  redraw();

  // ---------------------------------------------------------------- files
  async function loadFile(file) {
    if (!file) return;
    const body = await file.arrayBuffer();
    $('dl-part').hidden = true;
    analyse(body, file.name, false);
  }
  $('file').addEventListener('change', (e) => { loadFile(e.target.files[0]); e.target.value = ''; });
  const drop = $('drop');
  ['dragenter', 'dragover'].forEach((t) => drop.addEventListener(t, (e) => { e.preventDefault(); drop.classList.add('over'); }));
  ['dragleave', 'drop'].forEach((t) => drop.addEventListener(t, (e) => { e.preventDefault(); drop.classList.remove('over'); }));
  drop.addEventListener('drop', (e) => { const f = e.dataTransfer.files[0]; loadFile(f); });
  // A file dropped anywhere else on the page is not opened by the browser.
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => { e.preventDefault(); if (e.target !== drop && e.dataTransfer.files[0]) loadFile(e.dataTransfer.files[0]); });

  fetch('/examples/').then((r) => r.json()).then(async (list) => {
    const sel = $('example');
    for (const n of list) { const o = document.createElement('option'); o.value = n; o.textContent = n; sel.appendChild(o); }
    // A newcomer sees a part at once: the flint stone, analysed, unless they already acted.
    const first = 'flint.json';
    if (list.includes(first) && state.seq === 0) {
      const body = await (await fetch('/examples/' + first)).text();
      if (state.seq !== 0) return;
      sel.value = first;
      analyse(body, first, false);
    }
  }).catch(() => {});
  $('example').addEventListener('change', async (e) => {
    const n = e.target.value;
    if (!n) return;
    try {
      const r = await fetch('/examples/' + encodeURIComponent(n));
      const body = await r.text();
      $('dl-part').hidden = true;
      analyse(body, n, false);
    } catch (err) { showError('Error:', err.message); }
  });
  fetch('/api/limits').then((r) => r.json()).then((l) => {
    $('limits').textContent = 'This server takes files up to ' + (l.body_limit_bytes / 1048576).toFixed(1) + ' MiB and computes for at most ' + l.time_limit_s + ' s.';
    $('version').textContent = l.version;
  }).catch(() => {});

  // ---------------------------------------------------------------- results
  function show(v) {
    const a = v.analysis;
    const u = a.units ? ' ' + a.units : '';
    $('part-name').textContent = v.name;
    $('summary').textContent = 'Convex hull of ' + a.hull.vertices + ' vertices, perimeter ' + fmt(a.hull.perimeter, 4) + u +
      '; center of mass (' + fmt(a.center_of_mass[0], 4) + ', ' + fmt(a.center_of_mass[1], 4) + ')' + u +
      '; area ' + fmt(a.area, 4) + (a.units ? ' ' + a.units + '²' : '') + '. Angles are jaw directions θ in degrees, counterclockwise, in the part\'s frame.';
    state.width = Math.max(0, ...a.diameter.extrema.map((e) => e.value));
    const made = (p) => {
      const c = p.certified_for || {};
      const parts = [];
      if (c.angle_error_deg > 0) parts.push('gripper errors of ±' + fmt(c.angle_error_deg) + '°');
      if (c.shape_tolerance > 0) parts.push('every vertex within ' + fmt(c.shape_tolerance, 4) + u + ' of its place (ending within ±' + fmt(p.final_within_deg) + '°)');
      if (c.com_error > 0) parts.push('a center of mass anywhere within ' + fmt(c.com_error, 4) + u + (c.shape_tolerance > 0 ? ' of where the shape moves it' : ''));
      return parts.length ? ' (made for ' + parts.join(' and ') + ')' : '';
    };
    const line = (pv, what) => pv.plan
      ? what + ': ' + pv.plan.actions_deg.length + ' action' + (pv.plan.actions_deg.length === 1 ? '' : 's') + ' at ' +
        pv.plan.actions_deg.map((x) => fmt(x) + '°').join(', ') + '; ends at θ = ' + fmt(pv.plan.final_deg) + '° up to ' +
        trim(pv.plan.symmetry_deg) + '°, margin ±' + fmt(pv.plan.margin_deg) + '°' + made(pv.plan)
      : what + ': no plan (' + pv.no_plan + ')';
    $('plan-summary').innerHTML = '<strong>' + esc(line(v.plans.squeeze, 'Squeeze plan')) + '</strong><br><strong>' +
      esc(line(v.plans.push_grasp, 'Push-grasp plan')) + '</strong>';

    const warn = $('warnings');
    if (v.warnings && v.warnings.length) {
      warn.innerHTML = '<strong>Warnings from the reader:</strong><ul>' + v.warnings.map((w) => '<li>' + esc(w) + '</li>').join('') + '</ul>';
      warn.hidden = false;
    } else warn.hidden = true;

    const pics = new Map(v.pictures.map((p) => [p.name, p.svg]));
    document.querySelectorAll('figure.pic').forEach((f) => {
      const name = f.dataset.picture;
      const svg = pics.get(name) || '';
      f.innerHTML = svg + '<figcaption>' + esc(name) + '</figcaption>';
    });

    $('table-diameter').innerHTML = functionTable(a.diameter, 'd', u);
    $('table-radius').innerHTML = functionTable(a.radius, 'r', u);
    $('table-squeeze').innerHTML = transferTable(a.squeeze);
    $('table-push').innerHTML = transferTable(a.push);
    $('table-push-grasp').innerHTML = transferTable(a.push_grasp);
    $('plan-squeeze').innerHTML = planTable('Squeeze plan', v.plans.squeeze);
    $('plan-push-grasp').innerHTML = planTable('Push-grasp plan', v.plans.push_grasp);

    $('results').hidden = false;
    for (const an of state.anims) an.stop();
    state.anims = [
      new Anim($('anim-squeeze'), v, v.animation.squeeze, v.plans.squeeze),
      new Anim($('anim-push-grasp'), v, v.animation.push_grasp, v.plans.push_grasp),
    ];
    document.body.dataset.shown = v.name;
  }

  const LIMIT = 200;
  function more(n, cols) {
    return n > LIMIT ? '<tr class="more"><td colspan="' + cols + '">… and ' + (n - LIMIT) + ' more (the analysis JSON lists every one)</td></tr>' : '';
  }
  function functionTable(f, sym, u) {
    let s = '<p class="muted">Period ' + trim(f.period_deg) + '°, symmetry ' + trim(f.symmetry_deg) + '°, ' + plural(f.extrema.length, 'extremum').replace('extremums', 'extrema') + ', ' + plural(f.ramps.length, 'ramp') + '.</p>';
    s += '<table class="extrema"><thead><tr><th>#</th><th>kind</th><th>θ (°)</th><th>' + sym + '(θ)' + esc(u) + '</th><th>contact</th><th>points</th></tr></thead><tbody>';
    f.extrema.slice(0, LIMIT).forEach((x, i) => {
      s += '<tr class="' + x.kind + '"><td class="num">' + (i + 1) + '</td><td class="kind">' + x.kind + '</td><td class="num">' + fmt(x.angle_deg) +
        '</td><td class="num">' + fmt(x.value, 5) + '</td><td>' + x.contact + '</td><td>' + x.points.map((p) => '(' + fmt(p[0], 3) + ', ' + fmt(p[1], 3) + ')').join(' ') + '</td></tr>';
    });
    s += more(f.extrema.length, 6);
    f.ramps.slice(0, LIMIT).forEach((r) => {
      s += '<tr class="ramp"><td></td><td class="kind">ramp</td><td class="num">[' + fmt(r.from_deg) + ', ' + fmt(r.to_deg) + ')</td><td class="num">' + fmt(r.value, 5) + '</td><td colspan="2">constant value</td></tr>';
    });
    return s + '</tbody></table>';
  }
  function transferTable(t) {
    let s = '<p class="muted">Period ' + trim(t.period_deg) + '°, symmetry ' + trim(t.symmetry_deg) + '°, ' + plural(t.pieces.length, 'piece') + '.</p>';
    s += '<table class="pieces"><thead><tr><th>#</th><th>kind</th><th>from θ (°)</th><th>to θ (°)</th><th>θ\' after</th></tr></thead><tbody>';
    t.pieces.slice(0, LIMIT).forEach((p, i) => {
      s += '<tr class="' + p.kind + '"><td class="num">' + (i + 1) + '</td><td class="kind">' + p.kind + '</td><td class="num">' + fmt(p.from_deg) +
        '</td><td class="num">' + fmt(p.to_deg) + '</td><td class="num">' + (p.kind === 'step' ? fmt(p.to_angle_deg) + '°' : 'θ\' = θ') + '</td></tr>';
    });
    return s + more(t.pieces.length, 5) + '</tbody></table>';
  }
  function planTable(title, pv) {
    let s = '<h3>' + esc(title) + '</h3>';
    if (!pv.plan) return s + '<p class="no-plan"><strong>No plan.</strong> ' + esc(pv.no_plan) + '</p>';
    const p = pv.plan;
    s += '<table class="plan"><tbody>' +
      '<tr><th>actions</th><td class="actions">' + p.actions_deg.length + ': ' + p.actions_deg.map((x) => '<span class="angle">' + fmt(x) + '°</span>').join(', ') + '</td></tr>' +
      '<tr><th>final jaw direction θ</th><td class="num final">' + fmt(p.final_deg) + '°</td></tr>' +
      '<tr><th>oriented up to</th><td class="num">' + trim(p.symmetry_deg) + '°</td></tr>' +
      '<tr><th>margin</th><td class="num">±' + fmt(p.margin_deg) + '° per action</td></tr>' +
      '<tr><th>verified</th><td>' + (p.verified ? 'yes: propagated through its transfer function, and simulated on the part by the independent check' : 'NO') + '</td></tr></tbody></table>';
    const period = p.kind === 'squeeze' ? 180 : 360;
    s += '<table class="stages"><thead><tr><th>action</th><th>gripper α (°)</th><th>interval (°)</th><th>before (width °)</th><th>after (width °)</th></tr></thead><tbody>';
    p.stages.forEach((st, i) => {
      const from = wrapDeg(st.interval_deg[0], period);
      const to = from + (st.interval_deg[1] - st.interval_deg[0]);
      s += '<tr><td class="num">' + (i + 1) + '</td><td class="num">' + fmt(st.action_deg) + '</td><td class="num">[' + fmt(from) + ', ' + fmt(to) + ')</td><td class="num">' +
        fmt(Math.max(0, st.input_deg[1] - st.input_deg[0])) + '</td><td class="num">' + fmt(Math.max(0, st.output_deg[1] - st.output_deg[0])) + '</td></tr>';
    });
    return s + '</tbody></table>';
  }

  // ---------------------------------------------------------------- the animation
  // Timeline of one action (seconds at 1×): the gripper turns to α with its jaws open,
  // the jaws close to touch, the part turns (push then squeeze for a push-grasp), a
  // pause, the jaws open. After the last action a pause, then it starts again.
  const T_TURN_GRIPPER = 0.5, T_CLOSE = 0.6, T_HOLD = 0.45, T_OPEN = 0.45, T_END = 1.6, T_SQUEEZE_CLOSE = 0.35;
  const turnTime = (deg) => 0.35 + Math.min(1.6, Math.abs(deg) / 90);
  const COLOURS = { fill: '#cfdbe8', line: '#3d4b5c', hull: '#7f7f7f', jaw: '#555555', push: '#e69f00', ink: '#222222', muted: '#666666', ghost: '#8c8c8c', turn: '#8a3d6a', com: '#222222' };

  class Anim {
    constructor(root, view, anim, pv) {
      this.root = root;
      this.view = view;
      this.anim = anim;
      this.canvas = root.querySelector('canvas');
      this.ctx = this.canvas.getContext('2d');
      this.playBtn = root.querySelector('.play');
      this.scrub = root.querySelector('.scrub');
      this.stageEl = root.querySelector('.stage');
      this.speedSel = root.querySelector('.speed');
      this.playing = true;
      this.t = 0;
      this.last = null;
      this.raf = null;
      const planLine = root.querySelector('.plan-line');
      if (!anim) {
        planLine.textContent = 'No plan: ' + (pv.no_plan || '');
        root.classList.add('none');
        this.layout(0);
        this.drawNoPlan(pv.no_plan || 'no plan');
        this.root.querySelector('.anim-controls').hidden = true;
        return;
      }
      root.classList.remove('none');
      this.root.querySelector('.anim-controls').hidden = false;
      planLine.textContent = anim.actions_deg.length + ' action' + (anim.actions_deg.length === 1 ? '' : 's') + ' at world angles ' +
        anim.actions_deg.map((x) => fmt(x) + '°').join(', ') + '; every part ends with the jaws at θ = ' + fmt(anim.final_deg) +
        '° in its frame (up to ' + trim(anim.symmetry_deg) + '°).';
      this.prepareGeometry();
      this.buildTimeline();
      this.layout(anim.starts_deg.length);
      this.onPlay = () => { this.playing = !this.playing; this.playBtn.textContent = this.playing ? 'Pause' : 'Play'; this.last = null; if (this.playing) this.loop(); };
      this.onRestart = () => { this.t = 0; this.last = null; this.draw(); };
      this.onScrub = () => { this.t = this.scrub.value / 1000 * this.total; this.playing = false; this.playBtn.textContent = 'Play'; this.draw(); };
      this.playBtn.textContent = 'Pause';
      this.playBtn.onclick = this.onPlay;
      this.root.querySelector('.restart').onclick = this.onRestart;
      this.scrub.oninput = this.onScrub;
      this.draw();
      this.loop();
    }
    stop() { if (this.raf) cancelAnimationFrame(this.raf); this.raf = null; this.playing = false; }

    prepareGeometry() {
      const g = this.view.geometry;
      const c = g.center_of_mass;
      this.loops = g.loops.map((l) => l.map((p) => [p[0] - c[0], p[1] - c[1]]));
      this.rmax = g.r_max;
      // Registration mark: towards the outline's farthest point.
      let best = [1, 0], bd = -1;
      for (const p of this.loops[0]) { const d = Math.hypot(p[0], p[1]); if (d > bd) { bd = d; best = p; } }
      this.mark = [best[0] * 0.72, best[1] * 0.72];
    }

    buildTimeline() {
      const a = this.anim;
      const segs = [];
      let t = 0;
      const push = (kind, dur, i) => { segs.push({ kind, t0: t, t1: t + dur, i }); t += dur; };
      a.actions_deg.forEach((alpha, i) => {
        let turnPush = 0, turnSq = 0;
        for (const tr of a.traces) {
          const st = tr[i];
          if (st.push_deg !== null && st.push_deg !== undefined) turnPush = Math.max(turnPush, Math.abs(st.push_deg - st.theta_deg));
          const from = (st.push_deg !== null && st.push_deg !== undefined) ? st.push_deg : st.theta_deg;
          turnSq = Math.max(turnSq, Math.abs(st.theta_after_deg - from));
        }
        push('gripper', T_TURN_GRIPPER, i);
        push('close', T_CLOSE, i);
        if (a.kind === 'push-grasp') {
          push('push', turnTime(turnPush), i);
          push('close2', T_SQUEEZE_CLOSE, i);
        }
        push('squeeze', turnTime(turnSq), i);
        push('hold', T_HOLD, i);
        push('open', T_OPEN, i);
      });
      push('end', T_END, a.actions_deg.length - 1);
      this.segs = segs;
      this.total = t;
    }

    layout(n) {
      const width = Math.min((this.root.clientWidth || 800) - 20, 1160);
      const maxCols = Math.max(1, Math.floor(width / 170));
      const cols = Math.max(1, Math.ceil(n / Math.max(1, Math.ceil(n / maxCols))));
      const rows = Math.max(1, Math.ceil(n / cols));
      this.cell = Math.min(240, Math.floor(width / cols));
      this.cols = cols;
      const cssW = this.cell * cols, cssH = rows * (this.cell + 34);
      const dpr = window.devicePixelRatio || 1;
      this.canvas.style.width = cssW + 'px';
      this.canvas.style.height = (n ? cssH : 120) + 'px';
      this.canvas.width = Math.round(cssW * dpr);
      this.canvas.height = Math.round((n ? cssH : 120) * dpr);
      this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      this.cssW = cssW; this.cssH = n ? cssH : 120;
    }

    drawNoPlan(reason) {
      const ctx = this.ctx;
      ctx.clearRect(0, 0, this.cssW, this.cssH);
      ctx.fillStyle = '#fff4ec'; ctx.strokeStyle = '#d55e00'; ctx.lineWidth = 1.5;
      ctx.fillRect(4, 4, this.cssW - 8, this.cssH - 8); ctx.strokeRect(4, 4, this.cssW - 8, this.cssH - 8);
      ctx.fillStyle = '#d55e00'; ctx.font = 'bold 16px sans-serif';
      ctx.fillText('No plan', 20, 34);
      ctx.fillStyle = COLOURS.ink; ctx.font = '13px sans-serif';
      wrapText(ctx, reason, 20, 58, this.cssW - 40, 17);
    }

    loop() {
      if (this.raf) return;
      const tick = (now) => {
        this.raf = null;
        if (!this.playing) return;
        if (this.last !== null) {
          const dt = Math.min(0.1, (now - this.last) / 1000) * parseFloat(this.speedSel.value);
          this.t = (this.t + dt) % this.total;
        }
        this.last = now;
        this.draw();
        this.raf = requestAnimationFrame(tick);
      };
      this.raf = requestAnimationFrame(tick);
    }

    // The state of trace j at time t: world rotation φ, gripper α, jaw offsets.
    stateAt(j, t) {
      const a = this.anim;
      const tr = a.traces[j];
      const seg = this.segs.find((s) => t >= s.t0 && t < s.t1) || this.segs[this.segs.length - 1];
      const u = Math.min(1, Math.max(0, (t - seg.t0) / (seg.t1 - seg.t0)));
      const i = seg.i;
      const st = tr[i];
      const far = 1.22 * this.rmax;
      const ease = (x) => x * x * (3 - 2 * x);
      const pg = a.kind === 'push-grasp';
      const first = pg ? st.push[0] : st.squeeze[0];
      const sqFirst = st.squeeze[0];
      const sqLast = st.squeeze[st.squeeze.length - 1];
      let alpha = st.alpha_deg, phi = st.phi_before_deg, plus = far, minus = far, theta = st.theta_deg, ghost = null, phase = seg.kind;
      switch (seg.kind) {
        case 'gripper': {
          const prev = i > 0 ? tr[i - 1].alpha_deg : null;
          if (prev !== null) {
            // Squeeze jaws are symmetric: turn the short way modulo 180°.
            let d = st.alpha_deg - prev;
            const per = pg ? 360 : 180;
            d = ((d % per) + per + per / 2) % per - per / 2;
            alpha = st.alpha_deg - d * (1 - ease(u));
          }
          break;
        }
        case 'close':
          plus = far + (first[1] - far) * ease(u);
          minus = pg ? far : far + (first[2] - far) * ease(u);
          ghost = st.phi_before_deg;
          break;
        case 'push': {
          const s = sampleAt(st.push, u);
          theta = s[0]; plus = s[1]; minus = far;
          phi = st.alpha_deg - theta; ghost = st.phi_before_deg;
          break;
        }
        case 'close2':
          theta = sqFirst[0]; phi = st.alpha_deg - theta;
          plus = sqFirst[1]; minus = far + (sqFirst[2] - far) * ease(u);
          ghost = st.phi_before_deg;
          break;
        case 'squeeze': {
          const s = sampleAt(st.squeeze, u);
          theta = s[0]; plus = s[1]; minus = s[2];
          phi = st.alpha_deg - theta; ghost = st.phi_before_deg;
          break;
        }
        case 'hold':
          theta = st.theta_after_deg; phi = st.phi_after_deg; plus = sqLast[1]; minus = sqLast[2]; ghost = st.phi_before_deg;
          break;
        case 'open':
          theta = st.theta_after_deg; phi = st.phi_after_deg;
          plus = sqLast[1] + (far - sqLast[1]) * ease(u); minus = sqLast[2] + (far - sqLast[2]) * ease(u);
          break;
        case 'end':
          theta = st.theta_after_deg; phi = st.phi_after_deg; plus = far; minus = far; phase = 'end';
          break;
      }
      return { alpha, phi, plus, minus, theta, ghost, phase, i, st };
    }

    draw() {
      const a = this.anim;
      const ctx = this.ctx;
      ctx.clearRect(0, 0, this.cssW, this.cssH);
      const t = this.t;
      const seg = this.segs.find((s) => t >= s.t0 && t < s.t1) || this.segs[this.segs.length - 1];
      this.scrub.value = String(Math.round(t / this.total * 1000));
      const n = a.actions_deg.length;
      const verb = a.kind === 'squeeze' ? 'squeeze' : 'push-grasp';
      const phaseText = { gripper: 'the gripper turns to', close: 'the jaws close at', push: 'the pushing jaw pushes at', close2: 'the jaws close at', squeeze: 'the part turns in the jaws at', hold: 'done at', open: 'the jaws open at', end: 'every part is oriented; the plan ends at' }[seg.kind];
      this.stageEl.textContent = seg.kind === 'end'
        ? 'after ' + n + ' action' + (n === 1 ? '' : 's') + ': θ = ' + fmt(a.final_deg) + '° in every part\'s frame'
        : verb + ' ' + (seg.i + 1) + ' of ' + n + ': ' + phaseText + ' α = ' + fmt(a.actions_deg[seg.i]) + '°';
      this.canvas.dataset.action = String(seg.i + 1);
      this.canvas.dataset.phase = seg.kind;
      a.traces.forEach((tr, j) => {
        const col = j % this.cols, row = Math.floor(j / this.cols);
        const x0 = col * this.cell, y0 = row * (this.cell + 34);
        this.drawCell(j, x0, y0, this.stateAt(j, t));
      });
    }

    drawCell(j, x0, y0, s) {
      const ctx = this.ctx;
      const size = this.cell;
      const top = 20;
      const cx = x0 + size / 2, cy = y0 + top + (size - top) / 2;
      const sc = ((size - top) / 2 - 12) / (1.22 * this.rmax);
      ctx.save();
      ctx.fillStyle = j % 2 ? '#fbfbfb' : '#ffffff';
      ctx.fillRect(x0 + 2, y0 + 2, size - 4, size + 28);
      ctx.strokeStyle = '#e2e2e2'; ctx.lineWidth = 1; ctx.strokeRect(x0 + 2.5, y0 + 2.5, size - 5, size + 27);
      ctx.beginPath();
      ctx.rect(x0 + 3, y0 + 3, size - 6, size - 3);
      ctx.clip();
      ctx.fillStyle = COLOURS.ink; ctx.font = 'bold 12px sans-serif'; ctx.textAlign = 'center';
      ctx.fillText('start φ₀ = ' + fmt(this.anim.starts_deg[j], 1) + '°', cx, y0 + 16);
      const W2S = (p, phiDeg) => {
        const f = phiDeg * Math.PI / 180, c = Math.cos(f), sn = Math.sin(f);
        return [cx + sc * (c * p[0] - sn * p[1]), cy - sc * (sn * p[0] + c * p[1])];
      };
      const path = (phiDeg) => {
        ctx.beginPath();
        for (const l of this.loops) {
          l.forEach((p, k) => { const q = W2S(p, phiDeg); if (k) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]); });
          ctx.closePath();
        }
      };
      if (s.ghost !== null && Math.abs(s.ghost - s.phi) > 0.3) {
        path(s.ghost);
        ctx.setLineDash([4, 3]); ctx.strokeStyle = COLOURS.ghost; ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
      }
      path(s.phi);
      ctx.fillStyle = COLOURS.fill; ctx.fill('evenodd');
      ctx.strokeStyle = COLOURS.line; ctx.lineWidth = 1.3; ctx.lineJoin = 'round'; ctx.stroke();
      // Registration mark and center of mass.
      const m = W2S(this.mark, s.phi);
      arrow(ctx, cx, cy, m[0], m[1], COLOURS.ink, 2);
      ctx.beginPath(); ctx.arc(cx, cy, 2.5, 0, 2 * Math.PI); ctx.fillStyle = COLOURS.ink; ctx.fill();
      // Jaws at world angle α: plates along t = (cos α, sin α) at s.plus on the +n side and s.minus on the −n side.
      const al = s.alpha * Math.PI / 180;
      const tx = Math.cos(al), ty = -Math.sin(al); // screen
      const nx = -Math.sin(al), ny = -Math.cos(al); // screen, n = (−sin α, cos α)
      const half = 1.25 * this.rmax * sc, thick = 7;
      const plate = (off, dirSign, colour) => {
        const b = [cx + nx * off * sc, cy + ny * off * sc];
        ctx.beginPath();
        ctx.moveTo(b[0] - tx * half, b[1] - ty * half);
        ctx.lineTo(b[0] + tx * half, b[1] + ty * half);
        ctx.lineTo(b[0] + tx * half + nx * thick * dirSign, b[1] + ty * half + ny * thick * dirSign);
        ctx.lineTo(b[0] - tx * half + nx * thick * dirSign, b[1] - ty * half + ny * thick * dirSign);
        ctx.closePath();
        ctx.fillStyle = colour; ctx.fill();
        ctx.strokeStyle = COLOURS.ink; ctx.lineWidth = 0.8; ctx.stroke();
      };
      const pg = this.anim.kind === 'push-grasp';
      plate(s.plus, 1, pg ? COLOURS.push : COLOURS.jaw);
      plate(-s.minus, -1, COLOURS.jaw);
      ctx.restore();
      // Numbers under the cell.
      ctx.fillStyle = COLOURS.muted; ctx.font = '11.5px sans-serif'; ctx.textAlign = 'center';
      const period = this.anim.kind === 'squeeze' ? 180 : 360;
      const th = wrapDeg(s.alpha - s.phi, period);
      ctx.fillText('φ = ' + fmt(wrapDeg(s.phi, 360), 1) + '°   θ = α − φ = ' + fmt(th, 1) + '°', cx, y0 + size + 8);
      const st = s.st;
      ctx.fillText('action ' + (s.i + 1) + ': θ ' + fmt(wrapDeg(st.theta_deg, period), 1) + '° → ' + fmt(wrapDeg(st.theta_after_deg, period), 1) + '°', cx, y0 + size + 23);
    }
  }

  function sampleAt(samples, u) {
    const n = samples.length - 1;
    if (n <= 0) return samples[0];
    const x = u * n, k = Math.min(n - 1, Math.floor(x)), f = x - k;
    const a = samples[k], b = samples[k + 1];
    return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
  }
  function arrow(ctx, x0, y0, x1, y1, colour, w) {
    const ang = Math.atan2(y1 - y0, x1 - x0), h = 7;
    ctx.strokeStyle = colour; ctx.fillStyle = colour; ctx.lineWidth = w;
    ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1 - Math.cos(ang) * h * 0.6, y1 - Math.sin(ang) * h * 0.6); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - h * Math.cos(ang - 0.45), y1 - h * Math.sin(ang - 0.45));
    ctx.lineTo(x1 - h * Math.cos(ang + 0.45), y1 - h * Math.sin(ang + 0.45));
    ctx.closePath(); ctx.fill();
  }
  function wrapText(ctx, text, x, y, maxW, lh) {
    const words = String(text).split(/\s+/);
    let line = '';
    for (const w of words) {
      const t = line ? line + ' ' + w : w;
      if (ctx.measureText(t).width > maxW && line) { ctx.fillText(line, x, y); y += lh; line = w; } else line = t;
    }
    if (line) ctx.fillText(line, x, y);
  }

  window.addEventListener('resize', () => {
    for (const an of state.anims) {
      if (an.anim) { an.layout(an.anim.starts_deg.length); an.draw(); }
    }
  });
  // For tests and the curious.
  window.graspfn = { state, analyse };
})();
