// The report page's script (src/cli/report_page/report.html): decodes the
// data html_report.cpp embedded, builds the three.js scene and the summary.
// The URL fragment selects what shows: #view=KEY&paths=all|none|0,2
// &light=AZ,EL&exag=N&shot=1 (shot: the 3D view alone, for screenshots).
// The status line (#status) says "rendered N triangles ..." or "error: ...".
(function () {
  'use strict';
  const statusEl = document.getElementById('status');
  const setStatus = (text) => { statusEl.textContent = text; };
  window.addEventListener('error', (e) => setStatus('error: ' + e.message));
  const started = performance.now();
  const data = JSON.parse(document.getElementById('basso-data').textContent);

  function bytesOf(id) {
    const text = atob(document.getElementById(id).textContent.trim());
    const out = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
    return out;
  }
  function uint16sOf(id) {
    const b = bytesOf(id);
    const out = new Uint16Array(b.length / 2);
    for (let i = 0; i < out.length; ++i) out[i] = b[2 * i] | (b[2 * i + 1] << 8);
    return out;
  }
  // Quantised values as Float32 (NaN for 65535, no surface).
  function valuesOf(q) {
    const raw = uint16sOf(q.data);
    const out = new Float32Array(raw.length);
    for (let i = 0; i < raw.length; ++i) out[i] = raw[i] === 65535 ? NaN : q.lo + raw[i] * q.step;
    return out;
  }

  function readHash() {
    const out = {};
    for (const part of location.hash.replace(/^#/, '').split('&')) {
      const [k, v] = part.split('=');
      if (k) out[decodeURIComponent(k)] = v === undefined ? '' : decodeURIComponent(v);
    }
    return out;
  }
  const hash = readHash();
  if (hash.shot) document.body.classList.add('shot');

  // ---- renderer, camera, lights
  const viewer = document.getElementById('viewer');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0x30343c);
  viewer.insertBefore(renderer.domElement, viewer.firstChild);
  const scene = new THREE.Scene();
  const world = new THREE.Group(); // machine coordinates, Z scaled by the exaggeration
  scene.add(world);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.1, 1e5);
  camera.up.set(0, 0, 1);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404048, 0.45));
  const sun = new THREE.DirectionalLight(0xffffff, 0.85);
  scene.add(sun);
  scene.add(sun.target);

  let triangles = 0;
  function render() { renderer.render(scene, camera); }
  controls.addEventListener('change', render);

  // ---- surfaces
  const first = data.surfaces[0];
  const surfaces = {};
  function colourOf(v, left, gouge, tol) {
    // white on target, blue where material is left, red where it gouged
    if (!(Math.abs(v) > tol)) return [0.93, 0.93, 0.93];
    const t = Math.min(1, v > 0 ? v / left : -v / gouge);
    const full = v > 0 ? [0.12, 0.32, 0.92] : [0.88, 0.1, 0.1];
    return [0.93 + (full[0] - 0.93) * t, 0.93 + (full[1] - 0.93) * t, 0.93 + (full[2] - 0.93) * t];
  }
  // The value below which `share` of the magnitudes (over tol) lie; at least 2 tol.
  function quantile(values, sign, share, tol) {
    const list = [];
    for (const v of values) if (sign * v > tol) list.push(sign * v);
    if (!list.length) return 2 * tol || 0.01;
    list.sort((a, b) => a - b);
    return Math.max(2 * tol, list[Math.floor((list.length - 1) * share)]);
  }
  function buildSurface(s) {
    const n = s.rows * s.cols;
    const z = valuesOf(s.heights);
    const pos = new Float32Array(n * 3);
    let zlo = Infinity, zhi = -Infinity;
    for (let i = 0; i < s.rows; ++i)
      for (let j = 0; j < s.cols; ++j) {
        const k = i * s.cols + j;
        pos[3 * k] = s.x0 + j * s.dx;
        pos[3 * k + 1] = s.y0 - i * s.dx;
        pos[3 * k + 2] = isNaN(z[k]) ? 0 : z[k];
        if (!isNaN(z[k])) { zlo = Math.min(zlo, z[k]); zhi = Math.max(zhi, z[k]); }
      }
    const index = [];
    for (let i = 0; i + 1 < s.rows; ++i)
      for (let j = 0; j + 1 < s.cols; ++j) {
        const a = i * s.cols + j, b = a + 1, c = a + s.cols, d = c + 1;
        if (isNaN(z[a]) || isNaN(z[b]) || isNaN(z[c]) || isNaN(z[d])) continue;
        index.push(a, c, b, b, c, d);
      }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(index), 1));
    geometry.computeVertexNormals();
    const material = new THREE.MeshStandardMaterial({
      color: 0xd8c6a2, roughness: 0.75, metalness: 0.0, side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
    const group = new THREE.Group();
    const out = { group, triangles: index.length / 3, zlo, zhi, legend: null };
    if (s.deviation) {
      const dev = valuesOf(s.deviation);
      const tol = data.tolerance_mm;
      const left = s.deviation.full_left_mm > 0 ? s.deviation.full_left_mm : quantile(dev, 1, 0.98, tol);
      const gouge = s.deviation.full_gouge_mm > 0 ? s.deviation.full_gouge_mm : quantile(dev, -1, 0.98, tol);
      const colours = new Float32Array(n * 3);
      for (let k = 0; k < n; ++k) colours.set(colourOf(dev[k], left, gouge, tol), 3 * k);
      geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
      material.vertexColors = THREE.VertexColors;
      material.color.set(0xffffff);
      out.legend = { left, gouge, tol };
    }
    group.add(new THREE.Mesh(geometry, material));
    if (s.base_z < zlo) {
      const sides = sidesOf(s, pos, z);
      group.add(new THREE.Mesh(sides, new THREE.MeshStandardMaterial({
        color: 0xb9a884, roughness: 0.9, side: THREE.DoubleSide })));
      out.triangles += sides.index.count / 3;
    }
    return out;
  }
  // The block's four sides, from the surface's border down to base_z.
  function sidesOf(s, pos, z) {
    const border = [];
    for (let j = 0; j < s.cols; ++j) border.push(j);
    for (let i = 1; i < s.rows; ++i) border.push(i * s.cols + s.cols - 1);
    for (let j = s.cols - 2; j >= 0; --j) border.push((s.rows - 1) * s.cols + j);
    for (let i = s.rows - 2; i >= 0; --i) border.push(i * s.cols);
    const p = new Float32Array(border.length * 6);
    border.forEach((k, m) => {
      p.set([pos[3 * k], pos[3 * k + 1], isNaN(z[k]) ? s.base_z : z[k]], 6 * m);
      p.set([pos[3 * k], pos[3 * k + 1], s.base_z], 6 * m + 3);
    });
    const index = [];
    for (let m = 0; m + 1 < border.length; ++m)
      index.push(2 * m, 2 * m + 1, 2 * m + 2, 2 * m + 2, 2 * m + 1, 2 * m + 3);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setIndex(new THREE.BufferAttribute(new Uint32Array(index), 1));
    g.computeVertexNormals();
    return g;
  }

  // ---- toolpaths
  const palette = [0x2f6fdf, 0x1f9e5a, 0xd28a00, 0x8a3fc6, 0x0f9bb0, 0x6b7a00];
  const pathGroups = [];
  function linesOf(id, box, colour) {
    const q = uint16sOf(id);
    const n = q.length / 3;
    const pos = new Float32Array(n * 3);
    const index = [];
    for (let k = 0; k < n; ++k) {
      for (let a = 0; a < 3; ++a)
        pos[3 * k + a] = box.lo[a] + q[3 * k + a] * (box.hi[a] - box.lo[a]) / 65534;
      if (k > 0 && q[3 * k] !== 65535 && q[3 * k - 3] !== 65535) index.push(k - 1, k);
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setIndex(new THREE.BufferAttribute(new Uint32Array(index), 1));
    return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: colour }));
  }
  const pathsBox = document.getElementById('paths');
  const wanted = hash.paths === undefined ? 'none' : hash.paths;
  let pathPoints = 0;
  data.paths.operations.forEach((op, k) => {
    const group = new THREE.Group();
    group.add(linesOf(op.feed, data.paths, palette[k % palette.length]));
    group.add(linesOf(op.rapid, data.paths, 0xe02020));
    group.visible = wanted === 'all' || wanted.split(',').includes(String(k));
    world.add(group);
    pathGroups.push(group);
    pathPoints += op.points;
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = group.visible;
    box.addEventListener('change', () => { group.visible = box.checked; render(); });
    const swatch = '#' + palette[k % palette.length].toString(16).padStart(6, '0');
    label.append(box, ' ', op.label, ' ');
    const dot = document.createElement('span');
    dot.textContent = '\u25a0';
    dot.style.color = swatch;
    label.append(dot);
    pathsBox.append(label);
  });
  if (!data.paths.operations.length) pathsBox.textContent = 'none';
  else {
    const note = document.createElement('div');
    note.style.cssText = 'color:#5c6573;font-size:12px';
    note.textContent = 'rapids in red; paths within ' + data.paths.tolerance_mm.toPrecision(2) + ' mm';
    pathsBox.append(note);
  }

  // ---- view switching
  let current = null;
  function legendHtml(l) {
    return '<b>deviation from the relief (mm)</b>' +
      '<div>material left (blue)</div><canvas id="lg-left" width="220" height="10"></canvas>' +
      '<div class="scale"><span>' + l.tol + '</span><span>&ge; ' + l.left.toPrecision(3) + '</span></div>' +
      '<div>gouge (red)</div><canvas id="lg-gouge" width="220" height="10"></canvas>' +
      '<div class="scale"><span>' + l.tol + '</span><span>&ge; ' + l.gouge.toPrecision(3) + '</span></div>' +
      '<div>white: within ' + l.tol + ' mm</div>';
  }
  function drawBar(id, sign, l) {
    const c = document.getElementById(id).getContext('2d');
    for (let x = 0; x < 220; ++x) {
      const rgb = colourOf(sign * (l.tol + (x / 219) * ((sign > 0 ? l.left : l.gouge) - l.tol)) * 1.0000001,
                           l.left, l.gouge, l.tol * 0.999);
      c.fillStyle = 'rgb(' + rgb.map((v) => Math.round(v * 255)).join(',') + ')';
      c.fillRect(x, 0, 1, 10);
    }
  }
  function show(key) {
    const s = data.surfaces.find((x) => x.key === key) || first;
    if (!surfaces[s.key]) { surfaces[s.key] = buildSurface(s); world.add(surfaces[s.key].group); }
    for (const k in surfaces) surfaces[k].group.visible = k === s.key;
    current = surfaces[s.key];
    triangles = current.triangles;
    const legend = document.getElementById('legend');
    legend.style.display = current.legend ? 'block' : 'none';
    if (current.legend) {
      legend.innerHTML = legendHtml(current.legend);
      drawBar('lg-left', 1, current.legend);
      drawBar('lg-gouge', -1, current.legend);
    }
    for (const input of document.querySelectorAll('#views input')) input.checked = input.value === s.key;
    render();
    setStatus('rendered ' + triangles + ' triangles, view ' + s.key + ', ' + pathPoints +
              ' path points, ' + Math.round(performance.now() - started) + ' ms');
  }
  const views = document.getElementById('views');
  for (const s of data.surfaces) {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'radio'; input.name = 'view'; input.value = s.key;
    input.addEventListener('change', () => show(s.key));
    label.append(input, ' ', s.label);
    views.append(label);
  }

  // ---- camera, light, exaggeration
  const cx = first.x0 + 0.5 * (first.cols - 1) * first.dx;
  const cy = first.y0 - 0.5 * (first.rows - 1) * first.dx;
  const extent = Math.max(first.cols, first.rows) * first.dx;
  function resetCamera() {
    // from the south, 55 degrees up: the relief fills the view
    const d = 1.1 * extent / (2 * Math.tan(camera.fov * Math.PI / 360));
    const el = 55 * Math.PI / 180;
    camera.position.set(cx, cy - d * Math.cos(el), d * Math.sin(el));
    controls.target.set(cx, cy, 0);
    camera.near = extent / 1000; camera.far = extent * 100;
    camera.updateProjectionMatrix();
    controls.update();
  }
  const az = document.getElementById('light-az'), el = document.getElementById('light-el');
  const lightHash = (hash.light || '').split(',').map(Number);
  az.value = isFinite(lightHash[0]) && hash.light ? lightHash[0] : 315;
  el.value = isFinite(lightHash[1]) && hash.light ? lightHash[1] : 40;
  function placeLight() {
    const a = az.value * Math.PI / 180, e = el.value * Math.PI / 180;
    sun.target.position.set(cx, cy, 0);
    sun.position.set(cx + extent * Math.cos(e) * Math.sin(a), cy + extent * Math.cos(e) * Math.cos(a),
                     extent * Math.sin(e));
    render();
  }
  az.addEventListener('input', placeLight);
  el.addEventListener('input', placeLight);
  const exag = document.getElementById('exag');
  exag.value = hash.exag ? Number(hash.exag) : 1;
  function setExaggeration() {
    world.scale.z = Number(exag.value);
    document.getElementById('exag-value').textContent = Number(exag.value) + 'x';
    render();
  }
  exag.addEventListener('input', setExaggeration);
  document.getElementById('reset').addEventListener('click', () => { resetCamera(); render(); });

  function resize() {
    const w = viewer.clientWidth, h = viewer.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    render();
  }
  window.addEventListener('resize', resize);
  window.addEventListener('hashchange', () => show(readHash().view));

  // ---- summary from the report
  document.getElementById('title').textContent = data.title;
  document.getElementById('subtitle').textContent = data.kind === 'job' ? 'basso run' :
    data.kind === 'simulation' ? 'basso simulate' : 'basso view';
  if (window.bassoSummary) window.bassoSummary(data, document.getElementById('summary'));

  resize();
  resetCamera();
  placeLight();
  setExaggeration();
  show(hash.view);
})();
