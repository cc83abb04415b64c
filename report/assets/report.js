// shadecheck report viewer. Reads the JSON in #report-data (written by
// report/html_report.cpp) and the base64 blobs in #blob-N; draws one case at a time.
// Blob encodings ("encoding" in data.blobs[N]):
//   png    - a PNG file, used as a data: URI; jpeg - a JPEG file, the same way;
//   planes - a zlib stream (DecompressionStream "deflate") of planes in the listed
//            order: "half" planes are width x height IEEE half floats, delta-coded
//            along each row (d = h[x] - h[x-1] mod 2^16, from 0 at each row's start),
//            stored as all low bytes then all high bytes; "u8" planes are raw bytes.
//            A half plane with "predictor": "reference" holds, so coded, its difference
//            (mod 2^16) from the same plane of blob "base"; "terms" (a color plane) its
//            difference from the half of its terms' sum. "sum": of every decoded half,
//            mod 2^32.
'use strict';

(function () {
  const data = JSON.parse(document.getElementById('report-data').textContent);
  const classNames = ['interior', 'edge', 'coverage', 'background', 'seam'];
  const detectorNames = { missed: 'missed highlight', smeared: 'smeared highlight', faceting: 'faceted surface',
    'missed-pool': 'missed light pool', 'smeared-pool': 'smeared light pool', shadow: 'shadow', reflection: 'reflection' };
  const detectorLetters = { missed: 'M', smeared: 'S', faceting: 'F', 'missed-pool': 'P', 'smeared-pool': 'Q', shadow: 'D', reflection: 'R' };
  // The term a region's peaks and energies measure (compare/detector.h, Region).
  const termOf = (kind) => (kind.endsWith('pool') ? 'diffuse' : kind === 'shadow' || kind === 'reflection' ? 'color' : 'specular');
  const terms = [['color', ['R', 'G', 'B']], ['ambient', ['ambient.R', 'ambient.G', 'ambient.B']],
                 ['diffuse', ['diffuse.R', 'diffuse.G', 'diffuse.B']], ['specular', ['specular.R', 'specular.G', 'specular.B']]];
  const errors = [];
  window.addEventListener('error', (e) => errors.push(String(e.message)));
  window.addEventListener('unhandledrejection', (e) => errors.push(String(e.reason)));

  const $ = (selector, root) => (root || document).querySelector(selector);
  function element(tag, attributes, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes || {})) {
      if (k === 'class') e.className = v; else if (k === 'style') e.style.cssText = v; else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c);
    return e;
  }
  function svgElement(tag, attributes) {
    const e = document.createElementNS('http://www.w3.org/2000/svg', tag);
    for (const [k, v] of Object.entries(attributes || {})) e.setAttribute(k, v);
    return e;
  }
  function verdictBadge(verdict, text) {
    return element('span', { class: 'verdict ' + verdict }, text || verdict);
  }
  // JSON numbers, or "inf" / "-inf" / "nan" (report/json_schema.md), or null.
  function num(v) {
    if (v === null || v === undefined) return null;
    if (typeof v === 'number') return v;
    return v === 'inf' ? Infinity : v === '-inf' ? -Infinity : NaN;
  }
  function fmt(v) {
    v = num(v);
    if (v === null) return '\u2013';
    if (!Number.isFinite(v)) return String(v);
    const a = Math.abs(v);
    if (a === 0) return '0';
    if (a < 1e-3 || a >= 1e4) return v.toExponential(2);
    return v.toPrecision(a < 1 ? 3 : 4);
  }
  function baseName(path) { return path.split('/').pop(); }

  // --- blobs -------------------------------------------------------------------------
  const halfValues = (function () {
    const table = new Float32Array(65536);
    for (let h = 0; h < 65536; h++) {
      const sign = h & 0x8000 ? -1 : 1, exponent = (h >> 10) & 31, significand = h & 1023;
      table[h] = exponent === 0 ? sign * significand * 2 ** -24
        : exponent === 31 ? (significand ? NaN : sign * Infinity)
          : sign * (1024 + significand) * 2 ** (exponent - 25);
    }
    return table;
  })();
  function blobText(id) { return document.getElementById('blob-' + id).textContent; }
  function pictureUrl(id) { return 'data:image/' + data.blobs[id].encoding + ';base64,' + blobText(id); }
  async function inflate(text) {
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }
  // Half planes stay Uint16Array (half the memory of floats); halfValues[] reads them.
  async function decodePlanes(id) {
    const d = data.blobs[id], w = d.width, n = d.width * d.height;
    const base = d.base !== undefined ? await planesOf(d.base) : null;
    const raw = await inflate(blobText(id));
    const planes = {};
    let at = 0;
    for (const p of d.planes) {
      if (p.type === 'half') {
        const out = new Uint16Array(n);
        for (let row = 0; row < n; row += w) {
          let h = 0;
          for (let i = row; i < row + w; i++) {
            h = (h + raw[at + i] + (raw[at + n + i] << 8)) & 0xffff;
            out[i] = h;
          }
        }
        planes[p.name] = out;
        at += 2 * n;
      } else {
        planes[p.name] = raw.subarray(at, at + n);
        at += n;
      }
    }
    if (at !== raw.length) throw new Error('blob ' + id + ': ' + raw.length + ' bytes, expected ' + at);
    // The predictions, added back: the base blob's plane, then (the terms being final)
    // the terms' sum for a color plane, as html_report.cpp's termsSum makes it.
    for (const p of d.planes) {
      if (p.predictor !== 'reference') continue;
      const out = planes[p.name], from = base[p.name];
      for (let i = 0; i < n; i++) out[i] = (out[i] + from[i]) & 0xffff;
    }
    for (const p of d.planes) {
      if (p.predictor !== 'terms') continue;
      const c = p.name, out = planes[c], a = planes['ambient.' + c], df = planes['diffuse.' + c], s = planes['specular.' + c];
      for (let i = 0; i < n; i++) {
        const sum = Math.fround(Math.fround(halfValues[a[i]] + halfValues[df[i]]) + halfValues[s[i]]);
        out[i] = (out[i] + halfBitsOf(sum)) & 0xffff;
      }
    }
    let sum = 0;
    for (const p of d.planes) if (p.type === 'half') for (const h of planes[p.name]) sum = (sum + h) >>> 0;
    if (d.sum !== undefined && sum !== d.sum) throw new Error('blob ' + id + ' decodes wrongly (checksum ' + sum + ', expected ' + d.sum + ')');
    return planes;
  }
  // IEEE binary16 bits of a float32 value, rounded to nearest even, as html_detail::halfBits
  // (html_report.cpp): NaN the quiet 0x7e00, beyond 65520 infinity, subnormals by units of 2^-24.
  const f32 = new Float32Array(1), u32 = new Uint32Array(f32.buffer);
  function halfBitsOf(v) {
    if (Number.isNaN(v)) return 0x7e00;
    f32[0] = v;
    const bits = u32[0], sign = (bits >>> 16) & 0x8000, magnitude = bits & 0x7fffffff;
    if (magnitude >= 0x477ff000) return sign | 0x7c00;
    if (magnitude >= 0x38800000) {
      const rebiased = magnitude - (112 << 23);
      return sign | ((rebiased + 0x0fff + ((rebiased >>> 13) & 1)) >>> 13);
    }
    const units = Math.abs(v) * 16777216;
    let r = Math.round(units);
    if (r - units === 0.5 && r % 2 === 1) r -= 1;  // a tie: to even
    return sign | r;
  }
  const decoded = new Map();
  function planesOf(id) {
    if (!decoded.has(id)) decoded.set(id, decodePlanes(id));
    return decoded.get(id);
  }
  // 8-bit levels as image::writePng makes them: round(clamp(v, 0, 1) * 255), NaN as 0.
  function pictureOf(planes, w, h) {
    const image = new ImageData(w, h);
    const r = planes.R, g = planes.G, b = planes.B, px = image.data;
    const level = (v) => (v > 0 ? (v < 1 ? Math.round(v * 255) : 255) : 0);
    for (let i = 0; i < w * h; i++) {
      px[4 * i] = level(halfValues[r[i]]);
      px[4 * i + 1] = level(halfValues[g[i]]);
      px[4 * i + 2] = level(halfValues[b[i]]);
      px[4 * i + 3] = 255;
    }
    return image;
  }

  // --- page state --------------------------------------------------------------------
  const panels = ['#panel-a', '#panel-b', '#panel-heat', '#panel-effects'].map((id) => {
    const figure = $(id);
    return { figure, viewport: $('.viewport', figure), stage: $('.stage', figure), overlay: $('.overlay', figure),
             canvas: $('canvas', figure), img: $('img', figure), name: $('.frame-name', figure), role: $('.role', figure) };
  });
  const state = {
    index: -1, c: null, frames: null, w: 1, h: 1,
    test: null, reference: null, error: null, testPicture: null, referencePicture: null,
    swapped: false, flickerTimer: null, outlines: true, classes: false, selected: -1, hovered: -1, labelled: new Map(), cursor: null,
    view: { k: 1, fitK: 1, x0: 0, y0: 0 },
  };
  let shown = Promise.resolve();
  const noFramesText = $('#no-frames').textContent;

  // --- header, legend, navigation ----------------------------------------------------
  function buildHeader() {
    $('#title').textContent = data.title;
    const run = $('#run-verdict');
    run.textContent = data.verdict;
    run.className = 'verdict ' + data.verdict;
    const c = data.counts;
    const runNotes = $('#run-notes');
    runNotes.hidden = !(data.runNotes && data.runNotes.length);
    for (const n of data.runNotes || []) { const p = document.createElement('p'); p.textContent = n; runNotes.append(p); }
    $('#run-counts').textContent = data.cases.length + ' cases: ' + c.pass + ' pass, ' + c.warn + ' warn, ' + c.fail + ' fail' +
      (c.error ? ', ' + c.error + ' not run' : '');
    const p = data.palette, legend = $('#legend');
    legend.append(
      element('span', { class: 'key' }, element('span', { class: 'swatch', style: 'background: var(--test)' }), 'test (raster)'),
      element('span', { class: 'key' }, element('span', { class: 'swatch', style: 'background: var(--reference)' }), 'reference (trace)'));
    for (const kind of Object.keys(detectorNames)) {
      legend.append(element('span', { class: 'key' },
        element('span', { class: 'swatch ring', style: 'border-color: ' + p[kind] }),
        detectorLetters[kind] + ' ' + detectorNames[kind]));
    }
  }
  function buildNav() {
    const nav = $('#nav');
    for (const suite of data.suites) {
      const path = suite.name, dir = path.slice(0, path.length - baseName(path).length);
      const row = element('div', { class: 'suite-row' },
        element('span', { class: 'suite-name' }, element('span', { class: 'dir' }, dir), element('strong', {}, baseName(path))));
      for (const index of suite.cases) {
        const c = data.cases[index];
        const button = element('button', { type: 'button', class: 'case-button ' + c.verdict, 'data-case': index,
                                            title: c.verdict }, c.name);
        button.addEventListener('click', () => showCase(index));
        row.append(button);
      }
      nav.append(row);
    }
  }

  // --- one case ----------------------------------------------------------------------
  function showCase(index) {
    stopFlicker();
    const previousSuite = state.c ? state.c.suite : null;
    state.index = index;
    const c = state.c = data.cases[index];
    for (const b of document.querySelectorAll('.case-button')) b.classList.toggle('current', Number(b.dataset.case) === index);
    $('#case-title').textContent = baseName(c.suite) + ' \u00b7 ' + c.name;
    const verdict = $('#case-verdict');
    verdict.textContent = c.verdict;
    verdict.className = 'verdict ' + c.verdict;
    buildGates(c);
    buildStats(c);
    // The shader check's diagnosis (notes "diagnosis: ...") stands above the pictures,
    // one line each; the other notes stay with the statistics.
    const diagnosis = c.notes.filter((n) => n.startsWith('diagnosis'));
    const box = $('#case-diagnosis');
    box.hidden = diagnosis.length === 0;
    box.replaceChildren(...diagnosis.map((n) => { const p = document.createElement('p'); p.textContent = n; return p; }));
    $('#case-notes').textContent = c.notes.filter((n) => !n.startsWith('diagnosis')).join(' \u00b7 ') +
      (c.timings.length ? '  \u00b7  time: ' + c.timings.map(([s, ms]) => s + ' ' + fmt(ms) + ' ms').join(', ') : '');
    if (previousSuite !== c.suite) buildExtras(c.suite);
    const f = state.frames = c.frames;
    $('#no-frames').hidden = !!f;
    // A case not run (its scene could not be read) says why in place of its pictures.
    $('#no-frames').textContent = c.error ? 'Not run: ' + c.error : noFramesText;
    for (const id of ['#toolbar', '#panels', '#readout-box', '#regions-box']) $(id).hidden = !f;
    if (!f) { shown = Promise.resolve(); return shown; }
    state.w = f.width;
    state.h = f.height;
    state.selected = -1;
    state.hovered = -1;
    state.cursor = null;
    state.swapped = false;
    for (const p of panels) {
      p.viewport.style.aspectRatio = f.width + ' / ' + f.height;
      // As large as the window allows: the column's width, or the window's height less
      // the heading and toolbar above the pictures.
      p.viewport.style.maxWidth = 'calc((100vh - 200px) * ' + (f.width / f.height).toFixed(4) + ')';
      if (p.canvas) { p.canvas.width = f.width; p.canvas.height = f.height; }
    }
    state.heatUrl = null;
    panels[2].img.removeAttribute('src');
    panels[2].name.textContent = f.testName + ' vs ' + f.referenceName;
    showEffects(c, f);
    buildHeatLegend(f, f.heatmap);
    buildRegions(f);
    buildOverlays();
    fit();
    $('#readout').replaceChildren(element('tr', {}, element('td', { class: 'empty' }, 'move the cursor over a picture')));
    $('#readout-where').textContent = '';
    shown = Promise.all([planesOf(f.test), planesOf(f.reference), planesOf(f.error)]).then(([test, reference, error]) => {
      if (state.index !== index) return;
      state.test = test;
      state.reference = reference;
      state.error = error;
      state.testPicture = pictureOf(test, f.width, f.height);
      state.referencePicture = pictureOf(reference, f.width, f.height);
      state.heatUrl = f.heatmap.blob !== undefined ? pictureUrl(f.heatmap.blob) : heatPictureUrl(f, error);
      drawPanels();
      showClasses(state.classes);
    });
    return shown;
  }

  // The self-check reads the pictures back; willReadFrequently keeps them in memory.
  function context(canvas) { return canvas.getContext('2d', { willReadFrequently: true }); }
  function drawPanels() {
    const f = state.frames;
    const order = state.swapped ? [['reference', state.referencePicture, f.referenceName], ['test', state.testPicture, f.testName]]
                                : [['test', state.testPicture, f.testName], ['reference', state.referencePicture, f.referenceName]];
    order.forEach(([role, picture, name], i) => {
      const p = panels[i];
      if (picture) context(p.canvas).putImageData(picture, 0, 0);
      p.name.textContent = name + (role === 'reference' ? ' (reference)' : '');
      p.name.className = 'frame-name ' + role;
    });
  }

  function swap() {
    if (!state.frames) return;
    state.swapped = !state.swapped;
    drawPanels();
  }
  function stopFlicker() {
    if (state.flickerTimer !== null) clearInterval(state.flickerTimer);
    state.flickerTimer = null;
    $('#flicker').setAttribute('aria-pressed', 'false');
  }
  function toggleFlicker() {
    if (state.flickerTimer !== null) { stopFlicker(); return; }
    state.flickerTimer = setInterval(swap, 500);
    $('#flicker').setAttribute('aria-pressed', 'true');
  }
  // Narrow windows show two panels: A and the heat map, or A and B.
  function toggleSecondPanel() {
    const list = $('#panels').classList, heat = list.contains('show-heat');
    list.toggle('show-heat', !heat);
    list.toggle('show-b', heat);
  }
  function toggleOutlines() {
    state.outlines = !state.outlines;
    $('#outlines').setAttribute('aria-pressed', String(state.outlines));
    for (const p of panels) p.overlay.classList.toggle('no-outlines', !state.outlines);
  }

  // Where the scene calls for effects the rasterizer cannot render, the traced frame
  // with them in a fourth panel and one line from the effects comparison's figures.
  function showEffects(c, f) {
    const panel = panels[3], e = f.effects, line = $('#effects-line');
    panel.figure.hidden = line.hidden = !e;
    if (!e) { panel.img.removeAttribute('src'); return; }
    panel.img.src = pictureUrl(e.blob);
    panel.name.textContent = e.name;
    const comparison = c.comparisons.find((x) => x.name === 'effects');
    const overall = comparison.rows[0][1], regions = comparison.artifacts || {};
    const found = Object.keys(regions).filter((k) => regions[k].count)
      .map((k) => regions[k].count + ' ' + detectorNames[k] + (regions[k].count > 1 ? 's' : '') + ' (' + regions[k].pixels + ' px)');
    line.textContent = 'The raster leaves out what ' + e.name + ' shows (fourth picture): against ' + comparison.test +
      ' it changes the color by up to ' + fmt(overall.max) + ' (RMS ' + fmt(overall.rms) + ')' +
      (found.length ? ': ' + found.join(', ') : '') + '.';
  }

  // The heat map from the error plane, as report/heatmap.h draws it (heat_scale.h): the
  // color of t = (log10 e - log10 min) / (log10 max - log10 min), clamped to 0..1, is
  // data.palette.heat[round(1024 t)]; NaN magenta; no surface in either frame (class
  // background) with error 0 grey. The errors are the plane's halves, so a color can
  // be one of the 1025 steps off the C++ picture's (an invisible difference).
  function heatPictureUrl(f, error) {
    const p = data.palette, table = p.heat, steps = table.length - 1, n = f.width * f.height;
    const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
    const colors = table.map(rgb), nan = rgb(p.nonFinite), background = rgb(p.background);
    const lo = Math.log10(num(f.heatmap.minError)), span = Math.log10(num(f.heatmap.maxError)) - lo;
    const image = new ImageData(f.width, f.height);
    for (let i = 0; i < n; i++) {
      const e = halfValues[error.error[i]];
      let c;
      if (Number.isNaN(e)) c = nan;
      else if (e === 0 && error.class && classNames[error.class[i]] === 'background') c = background;
      else c = colors[Math.round(steps * Math.min(Math.max(e > 0 ? (Math.log10(e) - lo) / span : 0, 0), 1))];
      image.data.set([c[0], c[1], c[2], 255], 4 * i);
    }
    const canvas = document.createElement('canvas');
    canvas.width = f.width;
    canvas.height = f.height;
    context(canvas).putImageData(image, 0, 0);
    return canvas.toDataURL();
  }

  // --- the class view: each pixel's class (compare/pixel_classes.h) in the third panel -
  const classColors = { interior: [70, 110, 170], seam: [235, 205, 60], edge: [230, 120, 40],
    coverage: [210, 50, 80], background: [64, 64, 64] };
  const classMeaning = { interior: 'the same triangle (or surface) in both', seam: 'the same object, another triangle',
    edge: 'an object, coverage or depth boundary', coverage: 'covered in one frame only, or another object',
    background: 'no surface in either' };
  function classPictureUrl() {
    const e = state.error, w = state.w, h = state.h;
    if (!e || !e.class) return null;
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const image = new ImageData(w, h);
    for (let i = 0; i < w * h; i++) {
      const c = classColors[classNames[e.class[i]]] || [0, 0, 0];
      image.data.set([c[0], c[1], c[2], 255], 4 * i);
    }
    context(canvas).putImageData(image, 0, 0);
    return canvas.toDataURL();
  }
  function showClasses(on) {
    state.classes = on;
    $('#classes').setAttribute('aria-pressed', String(on));
    const f = state.frames;
    if (!f) return;
    const url = on ? classPictureUrl() : null;
    if (url || state.heatUrl) panels[2].img.src = url || state.heatUrl;
    panels[2].role.textContent = url ? 'pixel classes' : 'heat map';
    if (!url) { buildHeatLegend(f, f.heatmap); return; }
    const present = new Set(Array.from(state.error.class, (c) => classNames[c]));
    $('#heat-legend').replaceChildren(...Object.keys(classColors).filter((k) => present.has(k)).map((k) =>
      element('span', { class: 'key', title: classMeaning[k] },
        element('span', { class: 'swatch', style: 'background: rgb(' + classColors[k].join(',') + ')' }), k)));
  }

  // --- zoom and pan: one view shared by the three panels -----------------------------
  // k is screen pixels per frame pixel; (x0, y0) the frame point at the viewport's
  // top-left corner. The pictures are scaled by the browser with image-rendering:
  // pixelated, so each frame pixel is a sharp square.
  // Inside the viewport's border: where the stage is placed.
  function viewportSize() {
    const v = panels[0].viewport;
    return [Math.max(v.clientWidth, 1), Math.max(v.clientHeight, 1)];
  }
  function clampView() {
    const v = state.view, [vw, vh] = viewportSize();
    v.k = Math.min(Math.max(v.k, v.fitK), v.fitK * 256, 400);
    const spanX = vw / v.k, spanY = vh / v.k;
    v.x0 = spanX >= state.w ? (state.w - spanX) / 2 : Math.min(Math.max(v.x0, 0), state.w - spanX);
    v.y0 = spanY >= state.h ? (state.h - spanY) / 2 : Math.min(Math.max(v.y0, 0), state.h - spanY);
  }
  function applyView() {
    clampView();
    const v = state.view;
    for (const p of panels) {
      const s = p.stage.style;
      s.left = (-v.x0 * v.k) + 'px';
      s.top = (-v.y0 * v.k) + 'px';
      s.width = (state.w * v.k) + 'px';
      s.height = (state.h * v.k) + 'px';
    }
    placeLabels();
    const zoom = v.k / v.fitK;
    $('#zoom-level').textContent = v.k >= 4 ? Math.round(v.k) + ' px/pixel' : zoom.toFixed(zoom < 10 ? 1 : 0) + '\u00d7';
  }
  function fit() {
    const [vw, vh] = viewportSize(), v = state.view;
    v.fitK = Math.min(vw / state.w, vh / state.h);
    v.k = v.fitK;
    v.x0 = 0;
    v.y0 = 0;
    applyView();
  }
  function zoomAt(factor, sx, sy) {
    const v = state.view, [vw, vh] = viewportSize();
    if (sx === undefined) { sx = vw / 2; sy = vh / 2; }
    const fx = v.x0 + sx / v.k, fy = v.y0 + sy / v.k;
    v.k *= factor;
    clampView();
    v.x0 = fx - sx / v.k;
    v.y0 = fy - sy / v.k;
    applyView();
  }
  function zoomToBox(x0, y0, x1, y1) {
    const v = state.view, [vw, vh] = viewportSize();
    const margin = Math.max(4, 0.6 * Math.max(x1 - x0 + 1, y1 - y0 + 1));
    const bw = x1 - x0 + 1 + 2 * margin, bh = y1 - y0 + 1 + 2 * margin;
    v.k = Math.min(vw / bw, vh / bh);
    clampView();
    v.x0 = (x0 + x1 + 1) / 2 - vw / v.k / 2;
    v.y0 = (y0 + y1 + 1) / 2 - vh / v.k / 2;
    applyView();
  }
  function framePoint(panel, event) {
    const r = panel.viewport.getBoundingClientRect(), v = state.view;
    const sx = event.clientX - r.left - panel.viewport.clientLeft, sy = event.clientY - r.top - panel.viewport.clientTop;
    return [v.x0 + sx / v.k, v.y0 + sy / v.k, sx, sy];
  }
  function wireViewport(panel) {
    let drag = null;
    panel.viewport.addEventListener('mousedown', (e) => {
      if (e.button !== 0) return;
      drag = { x: e.clientX, y: e.clientY, x0: state.view.x0, y0: state.view.y0 };
      panel.viewport.classList.add('dragging');
      e.preventDefault();
    });
    window.addEventListener('mouseup', () => { drag = null; panel.viewport.classList.remove('dragging'); });
    panel.viewport.addEventListener('mousemove', (e) => {
      if (drag) {
        state.view.x0 = drag.x0 - (e.clientX - drag.x) / state.view.k;
        state.view.y0 = drag.y0 - (e.clientY - drag.y) / state.view.k;
        applyView();
      }
      const [fx, fy] = framePoint(panel, e);
      showPixel(Math.floor(fx), Math.floor(fy));
    });
    panel.viewport.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [, , sx, sy] = framePoint(panel, e);
      zoomAt(e.deltaY < 0 ? 1.25 : 0.8, sx, sy);
    }, { passive: false });
    panel.viewport.addEventListener('dblclick', (e) => {
      const [, , sx, sy] = framePoint(panel, e);
      zoomAt(3, sx, sy);
    });
  }

  // --- overlays: regions, cursor and selection on all three panels -----------------
  // Drawn by the page over the pictures, in frame units with strokes of constant screen
  // width, so they stay crisp at any zoom and the Outlines control hides them. Each
  // region is a ring just outside its box; its label is placed by placeLabels.
  function buildOverlays() {
    const f = state.frames, p = data.palette;
    panels.forEach((panel) => {
      const svg = panel.overlay;
      svg.replaceChildren();
      svg.setAttribute('viewBox', '0 0 ' + f.width + ' ' + f.height);
      svg.setAttribute('preserveAspectRatio', 'none');
      svg.classList.toggle('no-outlines', !state.outlines);
      f.regions.forEach((r, n) => {
        const [x0, y0, x1, y1] = r.box;
        const g = svgElement('g', { class: 'region', 'data-region': n });
        g.append(svgElement('rect', { x: x0 - 0.5, y: y0 - 0.5, width: x1 - x0 + 2, height: y1 - y0 + 2,
                                      stroke: p[r.kind], 'vector-effect': 'non-scaling-stroke' }));
        const label = svgElement('text', { fill: p[r.kind], visibility: 'hidden' });
        label.textContent = r.label;
        g.append(label);
        svg.append(g);
      });
      svg.append(svgElement('rect', { class: 'selected', 'vector-effect': 'non-scaling-stroke', visibility: 'hidden' }));
      svg.append(svgElement('line', { class: 'crosshair h', 'vector-effect': 'non-scaling-stroke', visibility: 'hidden' }));
      svg.append(svgElement('line', { class: 'crosshair v', 'vector-effect': 'non-scaling-stroke', visibility: 'hidden' }));
      svg.append(svgElement('rect', { class: 'pixel', width: 1, height: 1, 'vector-effect': 'non-scaling-stroke', visibility: 'hidden' }));
    });
  }
  // Labels for the largest regions only, each where it overlaps no other label and
  // stays in view: above the ring, else below, right of it, inside its corner; the
  // rest go unlabelled (the list names them, and hovering an entry shows its label).
  // Placed in screen pixels, so recomputed at every zoom and pan.
  const labelFont = 16, maxLabels = 6;
  function labelSpots(r, k) {
    const [x0, y0, x1, y1] = r.box, w = (0.62 * labelFont * r.label.length + 6) / k, h = (labelFont + 4) / k;
    return { w, h, spots: [[x0 - 0.5, y0 - 0.5 - h], [x0 - 0.5, y1 + 1.5], [x1 + 1.5, y0 - 0.5], [x0 + 1.5 / k, y0 + 1.5 / k]] };
  }
  function placeLabels() {
    const f = state.frames;
    if (!f) return;
    const v = state.view, [vw, vh] = viewportSize(), k = v.k;
    const order = f.regions.map((r, n) => n).sort((a, b) => f.regions[b].pixels - f.regions[a].pixels || a - b);
    const placed = [], at = new Map();
    for (const n of order) {
      if (placed.length >= maxLabels) break;
      const { w, h, spots } = labelSpots(f.regions[n], k);
      for (const [x, y] of spots) {
        const inView = x >= v.x0 && y >= v.y0 && x + w <= v.x0 + vw / k && y + h <= v.y0 + vh / k;
        const free = placed.every((q) => x + w <= q.x || q.x + q.w <= x || y + h <= q.y || q.y + q.h <= y);
        if (inView && free) { placed.push({ x, y, w, h }); at.set(n, [x, y, h]); break; }
      }
    }
    state.labelled = at;
    for (const panel of panels) {
      for (const g of panel.overlay.querySelectorAll('.region')) {
        const n = Number(g.dataset.region), t = $('text', g);
        let spot = at.get(n);
        if (!spot && n === state.hovered) {
          const { h, spots } = labelSpots(f.regions[n], k);
          spot = [spots[0][0], spots[0][1], h];
        }
        t.setAttribute('visibility', spot ? 'visible' : 'hidden');
        if (!spot) continue;
        t.setAttribute('font-size', labelFont / k);
        t.setAttribute('x', spot[0] + 3 / k);
        t.setAttribute('y', spot[1] + spot[2] - 5 / k);
      }
    }
  }
  function hoverRegion(n) {
    state.hovered = n;
    for (const panel of panels) {
      for (const g of panel.overlay.querySelectorAll('.region')) g.classList.toggle('hovered', Number(g.dataset.region) === n);
    }
    placeLabels();
  }

  function markPixel(x, y) {
    for (const panel of panels) {
      const h = $('.crosshair.h', panel.overlay), v = $('.crosshair.v', panel.overlay), px = $('.pixel', panel.overlay);
      for (const [e, attributes] of [[h, { x1: 0, x2: state.w, y1: y + 0.5, y2: y + 0.5 }],
                                     [v, { y1: 0, y2: state.h, x1: x + 0.5, x2: x + 0.5 }], [px, { x, y }]]) {
        for (const [k, value] of Object.entries(attributes)) e.setAttribute(k, value);
        e.setAttribute('visibility', 'visible');
      }
    }
  }
  function markSelected(region) {
    for (const panel of panels) {
      const s = $('.selected', panel.overlay);
      if (!region) { s.setAttribute('visibility', 'hidden'); continue; }
      const [x0, y0, x1, y1] = region.box, pad = 1.5;
      s.setAttribute('x', x0 - pad);
      s.setAttribute('y', y0 - pad);
      s.setAttribute('width', x1 - x0 + 1 + 2 * pad);
      s.setAttribute('height', y1 - y0 + 1 + 2 * pad);
      s.setAttribute('visibility', 'visible');
    }
  }

  // --- the values under the cursor ---------------------------------------------------
  function triple(planes, names, i) {
    return names.every((n) => planes[n]) ? names.map((n) => halfValues[planes[n][i]]) : null;
  }
  function valuesCell(values, chip) {
    const td = element('td', { class: 'values' });
    if (!values) { td.textContent = '\u2013'; return td; }
    if (chip) {
      const level = (v) => (v > 0 ? (v < 1 ? Math.round(v * 255) : 255) : 0);
      td.append(element('span', { class: 'chip', style: 'background: rgb(' + values.map(level).join(',') + ')' }));
    }
    td.append(values.map(fmt).join('  '));
    return td;
  }
  function showPixel(x, y) {
    const f = state.frames;
    if (!f || !state.test || x < 0 || y < 0 || x >= f.width || y >= f.height) return;
    state.cursor = [x, y];
    markPixel(x, y);
    const i = y * f.width + x, e = state.error;
    const pixelClass = e.class ? classNames[e.class[i]] : null;
    $('#readout-where').textContent = '(' + x + ', ' + y + ')' + (pixelClass ? ' \u00b7 ' + pixelClass : '') +
      ' \u00b7 error ' + fmt(halfValues[e.error[i]]);
    const rows = [element('tr', {}, element('th', {}, ''), element('th', { class: 'test' }, f.testName),
                          element('th', { class: 'reference' }, f.referenceName), element('th', {}, 'test \u2212 reference'))];
    for (const [term, names] of terms) {
      const t = triple(state.test, names, i), r = triple(state.reference, names, i);
      rows.push(element('tr', { 'data-term': term }, element('th', {}, term), valuesCell(t, term === 'color'),
                        valuesCell(r, term === 'color'), valuesCell(t && r ? t.map((v, c) => v - r[c]) : null, false)));
    }
    $('#readout').replaceChildren(...rows);
  }

  // --- regions, gates, statistics, heat legend ---------------------------------------
  function buildRegions(f) {
    const list = $('#regions');
    list.replaceChildren();
    if (!f.regions.length) {
      list.append(element('li', { class: 'empty' }, 'none found'));
      return;
    }
    f.regions.forEach((r, n) => {
      const term = termOf(r.kind);
      const adds = r.kind === 'smeared' || r.kind === 'smeared-pool' || r.kind === 'reflection';
      const energy = adds ? term + ' added ' + fmt(r.energyAdded) : term + ' lost ' + fmt(r.energyLost);
      const button = element('button', { type: 'button', 'data-region': n },
        element('span', { class: 'label', style: 'color: ' + data.palette[r.kind] }, r.label),
        // Specular figures say what a highlight region lost or gained; a facet is a
        // color step, told by its size.
        element('span', {}, detectorNames[r.kind] + ': ' + r.pixels + ' px' + (r.kind === 'faceting' ? ''
          : ', peak ' + term + ' ' + fmt(r.peakTest) + ' (test) vs ' + fmt(r.peakReference) + ', ' + energy)));
      button.addEventListener('click', () => selectRegion(n));
      button.addEventListener('mouseenter', () => hoverRegion(n));
      button.addEventListener('mouseleave', () => hoverRegion(-1));
      list.append(element('li', {}, button));
    });
  }
  function selectRegion(n) {
    const r = state.frames.regions[n];
    state.selected = n;
    for (const b of document.querySelectorAll('#regions button')) b.classList.toggle('selected', Number(b.dataset.region) === n);
    markSelected(r);
    zoomToBox(...r.box);
  }
  function buildGates(c) {
    const list = $('#gates');
    list.replaceChildren();
    if (!c.gates.length) list.append(element('li', { class: 'empty' }, 'no gates'));
    for (const g of c.gates) {
      list.append(element('li', {}, verdictBadge(g.verdict, g.verdict === 'pass' ? 'ok' : g.verdict),
                          element('span', { class: 'text' }, g.text)));
    }
  }
  function buildStats(c) {
    const box = $('#stats');
    box.replaceChildren();
    for (const comparison of c.comparisons) {
      const table = element('table', { class: 'stats-table' },
        element('caption', {}, comparison.name + ': ' + comparison.test + ' vs ' + comparison.reference));
      table.append(element('tr', {}, ...['class', 'pixels', 'max', 'at', 'rms', 'p99'].map((h) => element('th', {}, h))));
      for (const [name, s] of comparison.rows) {
        table.append(element('tr', {}, element('td', {}, name), element('td', {}, String(s.pixels)),
                             element('td', {}, fmt(s.max)), element('td', {}, s.maxAt ? s.maxAt.join(', ') : '\u2013'),
                             element('td', {}, fmt(s.rms)), element('td', {}, fmt(s.p99))));
      }
      const cell = element('div', {}, table);
      const a = comparison.artifacts;
      if (a) {
        cell.append(element('div', { class: 'artifact-line' },
          Object.keys(a).map((k) => detectorNames[k] + 's ' + a[k].count +
            (a[k].count ? ' (' + a[k].pixels + ' px)' : '')).join(' \u00b7 ')));
      }
      box.append(cell);
    }
  }
  // "1e-3" for a power of ten, as the heat map's own legend writes its ticks.
  function decade(v) {
    const d = Math.round(Math.log10(num(v)));
    return Math.abs(num(v) / 10 ** d - 1) < 1e-9 ? '1e' + d : fmt(v);
  }
  function buildHeatLegend(f, heat) {
    const legend = $('#heat-legend'), p = data.palette;
    const lo = Math.log10(num(heat.minError)), hi = Math.log10(num(heat.maxError));
    const bar = element('div', { class: 'heat-bar', style: 'background: linear-gradient(to right, ' + p.gradient.join(', ') + ')' });
    const ticks = element('div', { class: 'heat-ticks' });
    for (let d = Math.ceil(lo - 1e-9); d <= hi + 1e-9; d++) {
      const t = (d - lo) / (hi - lo);
      ticks.append(element('span', { style: 'left: ' + (100 * t) + '%' }, '1e' + d));
    }
    legend.replaceChildren(element('div', {}, f.comparison + ' error: max |test \u2212 reference| per pixel, linear, log scale'),
      bar, ticks,
      element('div', { class: 'heat-keys' },
        element('span', { class: 'key' }, element('span', { class: 'swatch', style: 'background: ' + p.gradient[0] }),
                '\u2264 ' + decade(heat.minError) + ' or 0'),
        element('span', { class: 'key' }, element('span', { class: 'swatch', style: 'background: ' + p.background }), 'no surface'),
        element('span', { class: 'key' }, element('span', { class: 'swatch', style: 'background: ' + p.nonFinite }), 'NaN or Inf')));
  }

  // --- per-suite extras: animations and figures --------------------------------------
  function buildExtras(suiteName) {
    const box = $('#suite-extras');
    box.replaceChildren();
    const suite = data.suites.find((s) => s.name === suiteName);
    for (const a of suite.animations) box.append(buildAnimation(a));
    for (const f of suite.figures) {
      const figure = element('section', { class: 'extra figure' }, element('h3', {}, f.title));
      const holder = element('div', {});
      holder.innerHTML = f.svg;  // our own SVG text (compare::svgPlot), with its text escaped
      figure.append(holder);
      box.append(figure);
    }
  }
  function buildAnimation(a) {
    const section = element('section', { class: 'extra animation' }, element('h3', {}, a.title), element('p', {}, a.caption));
    const columns = a.tracks.length >= 4 ? 2 : a.tracks.length;
    const tracks = element('div', { class: 'tracks', style: 'grid-template-columns: repeat(' + columns + ', minmax(0, 1fr))' });
    // Clicking a picture zooms every track to 2x, 4x, then back to 1x, about the point
    // clicked (kept inside the picture): the tracks show the same place.
    const zoom = { z: 1, cx: 0.5, cy: 0.5 };
    // Opened whole: the pictures are already cropped to where the highlights go.
    function openingZoom() {
      zoom.z = 1;
      zoom.cx = zoom.cy = 0.5;
    }
    openingZoom();
    const stacks = [], holders = [];
    a.tracks.forEach((name, t) => {
      const frames = element('div', { class: 'frames', style: 'aspect-ratio: ' + a.width + ' / ' + a.height });
      const images = a.frames.map((blobs, i) => {
        const img = element('img', { alt: name + ' frame ' + (i + 1), src: pictureUrl(blobs[t]) });
        img.style.visibility = i === 0 ? 'visible' : 'hidden';
        frames.append(img);
        return img;
      });
      frames.addEventListener('click', (e) => {
        const r = frames.getBoundingClientRect();
        const px = (e.clientX - r.left) / r.width, py = (e.clientY - r.top) / r.height;
        // The clicked point of the picture, in picture fractions.
        const fx = (px - 0.5) / zoom.z + zoom.cx, fy = (py - 0.5) / zoom.z + zoom.cy;
        zoom.z = zoom.z >= 4 ? 1 : zoom.z * 2;
        zoom.cx = fx;
        zoom.cy = fy;
        applyZoom();
      });
      holders.push(frames);
      stacks.push(images);
      tracks.append(element('figure', { class: 'track' }, element('figcaption', {}, name), frames));
    });
    function applyZoom() {
      const half = 0.5 / zoom.z;
      zoom.cx = Math.min(Math.max(zoom.cx, half), 1 - half);
      zoom.cy = Math.min(Math.max(zoom.cy, half), 1 - half);
      for (const images of stacks) {
        for (const img of images) {
          img.style.width = img.style.height = (100 * zoom.z) + '%';
          img.style.left = (-100 * (zoom.cx - half) * zoom.z) + '%';
          img.style.top = (-100 * (zoom.cy - half) * zoom.z) + '%';
        }
      }
      for (const h of holders) h.dataset.zoom = zoom.z.toFixed(2);
    }
    const play = element('button', { type: 'button', class: 'play' }, 'Play');
    const slider = element('input', { type: 'range', min: 0, max: Math.max(0, a.frames.length - 1), value: 0, step: 1,
                                      'aria-label': 'frame' });
    const label = element('span', { class: 'frame-label mono' });
    const caption = element('p', { class: 'frame-caption' });
    let index = 0, step = 1, timer = null;
    function show(i) {
      index = i;
      for (const images of stacks) images.forEach((img, j) => { img.style.visibility = j === i ? 'visible' : 'hidden'; });
      slider.value = String(i);
      label.textContent = 'frame ' + (i + 1) + ' / ' + a.frames.length;
      caption.textContent = a.captions[i] || '';
    }
    // Back and forth, so that the motion never jumps from the last frame to the first.
    function advance() {
      if (a.frames.length < 2) return;
      if (index + step < 0 || index + step >= a.frames.length) step = -step;
      show(index + step);
    }
    play.addEventListener('click', () => {
      if (timer) { clearInterval(timer); timer = null; play.textContent = 'Play'; return; }
      timer = setInterval(advance, 125);
      play.textContent = 'Pause';
    });
    slider.addEventListener('input', () => show(Number(slider.value)));
    section.append(tracks, element('div', { class: 'animation-controls' }, play, slider, label), caption);
    applyZoom();
    if (a.frames.length) show(0);
    section.resetZoom = () => { openingZoom(); applyZoom(); };
    return section;
  }

  // --- wiring ------------------------------------------------------------------------
  function wire() {
    $('#swap').addEventListener('click', swap);
    $('#flicker').addEventListener('click', toggleFlicker);
    $('#outlines').addEventListener('click', toggleOutlines);
    $('#classes').addEventListener('click', () => showClasses(!state.classes));
    $('#second-panel').addEventListener('click', toggleSecondPanel);
    $('#zoom-in').addEventListener('click', () => zoomAt(2));
    $('#zoom-out').addEventListener('click', () => zoomAt(0.5));
    $('#fit').addEventListener('click', fit);
    for (const p of panels) wireViewport(p);
    // The viewport changes size with the window and whenever the layout moves (a
    // scroll bar appearing as pictures below load): keep the zoom, relative to fit.
    const refit = () => {
      if (!state.frames) return;
      const v = state.view, ratio = v.k / v.fitK, [vw, vh] = viewportSize();
      const cx = v.x0 + vw / 2 / v.k, cy = v.y0 + vh / 2 / v.k;
      v.fitK = Math.min(vw / state.w, vh / state.h);
      v.k = ratio * v.fitK;
      v.x0 = cx - vw / 2 / v.k;
      v.y0 = cy - vh / 2 / v.k;
      applyView();
    };
    window.addEventListener('resize', refit);
    if (window.ResizeObserver) new ResizeObserver(refit).observe(panels[0].viewport);
    document.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || (e.target && e.target.tagName === 'INPUT')) return;
      const actions = { s: swap, f: toggleFlicker, o: toggleOutlines, c: () => showClasses(!state.classes), b: toggleSecondPanel, 0: fit,
                        '+': () => zoomAt(2), '=': () => zoomAt(2),
                        '-': () => zoomAt(0.5),
                        n: () => showCase((state.index + 1) % data.cases.length),
                        p: () => showCase((state.index + data.cases.length - 1) % data.cases.length) };
      const action = actions[e.key.toLowerCase()];
      if (action && state.frames) { action(); e.preventDefault(); }
    });
  }

  // --- self-check (URL ending in #selftest): used by the browser test ----------------
  // A turn of the event loop (not requestAnimationFrame: headless Chromium under a
  // virtual time budget stops producing frames), for what the page does asynchronously.
  function nextFrame() { return new Promise((resolve) => setTimeout(resolve, 0)); }
  function pixelsOf(canvas) { return context(canvas).getImageData(0, 0, canvas.width, canvas.height).data; }
  function samePixels(a, b) {
    if (a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
    return true;
  }
  async function selfTest() {
    const failures = [];
    let checks = 0;
    const check = (ok, what) => { checks++; if (!ok) failures.push(what); };
    try {
      check(document.querySelectorAll('.case-button').length === data.cases.length, 'one navigation button per case');
      check(state.index === data.firstCase && $('.case-button.current').dataset.case === String(data.firstCase),
            'the page opens on the case that teaches most');
      for (const id of ['#swap', '#flicker', '#outlines', '#fit', '#readout', '#regions', '#gates', '#stats', '#heat-legend']) {
        check(!!$(id), 'element ' + id + ' exists');
      }
      for (let index = 0; index < data.cases.length; index++) {
        $('#selftest-result').textContent = 'selftest: running, case ' + index;
        await showCase(index);
        await nextFrame();
        const c = data.cases[index], f = c.frames, where = ' (case ' + index + ')';
        check($('#gates').children.length === Math.max(1, c.gates.length), 'one line per gate' + where);
        check(document.querySelectorAll('#stats table').length === c.comparisons.length, 'a table per comparison' + where);
        if (c.error) {
          check(!$('#no-frames').hidden && $('#no-frames').textContent === 'Not run: ' + c.error, 'a case not run says why' + where);
        }
        if (!f) continue;
        check(!!f.effects === !panels[3].figure.hidden && (!f.effects || $('#effects-line').textContent.includes(f.effects.name)),
              'the frame with effects and its line shown where the scene calls for effects the raster leaves out' + where);
        const a = panels[0], b = panels[1], heat = panels[2].img;
        check(a.canvas.width === f.width && a.canvas.height === f.height, 'panel A is the frame size' + where);
        if (!heat.complete) await new Promise((resolve) => heat.addEventListener('load', resolve, { once: true }));
        check(heat.naturalWidth === f.width, 'heat map decoded at the frame size' + where);
        // The picture matches the data: the test's R at the middle pixel, as drawn.
        const mid = Math.floor(f.height / 2) * f.width + Math.floor(f.width / 2);
        const r = halfValues[state.test.R[mid]];
        check(pixelsOf(a.canvas)[4 * mid] === (r > 0 ? (r < 1 ? Math.round(r * 255) : 255) : 0), 'panel A shows the test frame' + where);
        // Swap: panel A must show what panel B showed, and back.
        const before = pixelsOf(a.canvas), otherBefore = pixelsOf(b.canvas), nameBefore = a.name.textContent;
        $('#swap').click();
        await nextFrame();
        check(samePixels(pixelsOf(a.canvas), otherBefore), 'swap puts the reference in panel A' + where);
        check(a.name.textContent !== nameBefore && a.name.classList.contains('reference'), 'swap relabels panel A' + where);
        check(index > 0 || !samePixels(before, otherBefore), 'the first case\'s frames differ, so swap changes the picture');
        $('#swap').click();
        await nextFrame();
        check(samePixels(pixelsOf(a.canvas), before), 'swapping back restores panel A' + where);
        // Classes: the third panel shows each pixel's class, with a legend of those present.
        $('#classes').click();
        await nextFrame();
        const heatUrl = state.heatUrl;
        check(heat.src !== heatUrl && panels[2].role.textContent === 'pixel classes', 'Classes shows the class picture' + where);
        check($('#heat-legend').textContent.includes(classNames[state.error.class[mid]]),
              'the class legend names the middle pixel\'s class' + where);
        $('#classes').click();
        await nextFrame();
        check(heat.src === heatUrl && panels[2].role.textContent === 'heat map', 'Classes toggles back' + where);
        if (!heat.complete) await new Promise((resolve) => heat.addEventListener('load', resolve, { once: true }));
        // Values under the cursor: the middle of panel A (fitted again first: pictures
        // loading further down may have changed the layout since the case was shown).
        fit();
        const box = a.viewport.getBoundingClientRect();
        a.viewport.dispatchEvent(new MouseEvent('mousemove', { bubbles: true, clientX: box.left + box.width / 2, clientY: box.top + box.height / 2 }));
        const at = /^\((\d+), (\d+)\)/.exec($('#readout-where').textContent);
        // Mouse events carry whole CSS pixels, and a CSS pixel is more than a frame
        // pixel when the picture is shrunk to fit: within 2 of the middle.
        check(at && Math.abs(at[1] - f.width / 2) <= 2 && Math.abs(at[2] - f.height / 2) <= 2,
              'the readout follows the cursor to the middle' + where + ': ' + $('#readout-where').textContent);
        check(document.querySelectorAll('#readout tr').length === 1 + terms.length, 'a readout row per term' + where);
        if (at) {
          // The test's color there, as the page decoded it.
          const i = Number(at[2]) * f.width + Number(at[1]);
          const expected = ['R', 'G', 'B'].map((n) => fmt(halfValues[state.test[n][i]])).join('  ');
          const shownText = $('#readout tr[data-term="color"] td.values').textContent;
          check(shownText === expected, 'the readout shows the test color ' + expected + where + ', not ' + shownText);
        }
        // Regions: outlined on all three panels, labels apart from each other, the
        // Outlines control hiding them; a click zooms to the first.
        for (const p of panels) check(p.overlay.querySelectorAll('.region').length === f.regions.length, 'every region outlined on ' + p.figure.id + where);
        const labels = [...a.overlay.querySelectorAll('.region text')].filter((t) => t.getAttribute('visibility') === 'visible')
          .map((t) => t.getBoundingClientRect());
        check(labels.length <= maxLabels && (labels.length > 0 || !f.regions.length), 'one to ' + maxLabels + ' labels' + where);
        check(labels.every((p, i) => labels.every((q, j) => i === j || p.right <= q.left || q.right <= p.left || p.bottom <= q.top || q.bottom <= p.top)),
              'no two labels overlap' + where);
        if (f.regions.length) {
          $('#outlines').click();
          check(panels.every((p) => getComputedStyle($('.region', p.overlay)).display === 'none'), 'Outlines hides every outline' + where);
          $('#outlines').click();
          check(panels.every((p) => getComputedStyle($('.region', p.overlay)).display !== 'none'), 'Outlines shows them again' + where);
        }
        if (f.regions.length) {
          $('#regions button').click();
          const v = state.view, [vw, vh] = viewportSize(), [x0, y0, x1, y1] = f.regions[0].box;
          const inView = v.x0 <= x0 && v.y0 <= y0 && v.x0 + vw / v.k >= x1 + 1 && v.y0 + vh / v.k >= y1 + 1;
          check(inView && (v.k > v.fitK || x1 - x0 + 1 > f.width / 3 || y1 - y0 + 1 > f.height / 3),
                'clicking a region zooms to it' + where);
          check($('.selected', a.overlay).getAttribute('visibility') === 'visible', 'the chosen region is marked' + where);
          fit();
        }
      }
      await showCase(data.firstCase);
      for (const section of document.querySelectorAll('.animation')) {
        const slider = $('input[type="range"]', section), frames = Number(slider.max) + 1;
        const visible = () => [...section.querySelectorAll('.frames')[0].querySelectorAll('img')]
          .findIndex((img) => img.style.visibility === 'visible');
        slider.value = String(frames - 1);
        slider.dispatchEvent(new Event('input'));
        check(visible() === frames - 1, 'the slider steps the animation');
        slider.value = '0';
        slider.dispatchEvent(new Event('input'));
        const holder = $('.frames', section), box = holder.getBoundingClientRect();
        holder.dispatchEvent(new MouseEvent('click', { bubbles: true, clientX: box.left + box.width / 4, clientY: box.top + box.height / 4 }));
        const zooms = () => [...section.querySelectorAll('.frames')].map((h) => h.dataset.zoom);
        const opened = zooms()[0];
        holder.dispatchEvent(new MouseEvent('click', { bubbles: true, clientX: box.left + box.width / 4, clientY: box.top + box.height / 4 }));
        check(zooms()[0] !== opened && zooms().every((z) => z === zooms()[0]), 'a click zooms every track of the animation');
        let clicks = 0;
        while (zooms()[0] !== '1.00' && clicks++ < 4) holder.dispatchEvent(new MouseEvent('click', { bubbles: true, clientX: box.left, clientY: box.top }));
        check(zooms()[0] === '1.00', 'clicking again comes back to the whole picture');
        section.resetZoom();
      }
      const figures = data.suites.find((s) => s.name === data.cases[data.firstCase].suite).figures.length;
      check(document.querySelectorAll('.figure svg').length === figures, 'every figure inlined');
    } catch (e) {
      failures.push('exception: ' + (e && e.stack ? e.stack : e));
    }
    // Leave the opening case showing a readout, at its first region or its middle, for
    // whoever looks at the page (or a screenshot of it) next.
    const first = data.cases[data.firstCase] && data.cases[data.firstCase].frames;
    if (first && state.test) {
      const r = first.regions[0];
      showPixel(r ? (r.box[0] + r.box[2]) >> 1 : first.width >> 1, r ? (r.box[1] + r.box[3]) >> 1 : first.height >> 1);
    }
    for (const e of errors) failures.push('error: ' + e);
    const out = $('#selftest-result');
    out.textContent = failures.length ? 'selftest: FAIL (' + failures.length + ' of ' + checks + ' checks): ' + failures.join('; ')
                                      : 'selftest: pass (' + checks + ' checks)';
    out.classList.toggle('failed', failures.length > 0);
    out.hidden = false;
    if (failures.length) console.error(out.textContent);
  }

  buildHeader();
  buildNav();
  wire();
  if (data.cases.length) showCase(data.firstCase);
  // Ready once the opening case is drawn: when, in ms since navigation (the browser test's load time).
  shown.then(() => {
    document.documentElement.dataset.readyMs = String(Math.round(performance.now()));
    document.documentElement.dataset.ready = 'true';
  });
  if (location.hash === '#selftest') shown.then(selfTest, selfTest);
})();
