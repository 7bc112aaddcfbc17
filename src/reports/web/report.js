// The report pages' explorer (docs/report.md). A run's page: any trace column in panels that
// share the time axis (zoom and pan, values on hover), the expectations' events as marks, and one
// time for the video and the panels. A batch's page: one signal of every run on one axis.
// The data is the page's own (the JSON of <script id="mexi-data">, written by
// src/reports/html_report.cc), so the page works from file:// and from a copied folder with no
// server and no network.
'use strict';

(() => {
  const scriptStart = performance.now();
  // red is the time cursor's and a failing run's
  const PALETTE = ['#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#17becf', '#8c564b', '#e377c2', '#7f7f7f',
    '#bcbd22'];
  const RUN_COLOURS = ['#4e79a7', '#59a14f', '#76b7b2', '#edc948', '#b07aa1', '#9c755f', '#bab0ac', '#f28e2b'];
  const FAIL_COLOUR = '#d00000';

  // the panels of state.png (Figure6Panels in src/run/run_summary.cc): the explorer's default view
  const DEFAULT_PANELS = [
    {title: 'face percept strength', columns: ['percept.face.strength'], range: [0, 1]},
    {title: 'weights', columns: ['behavior.FollowFace.weight', 'behavior.LookAround.weight'], range: [0, 1]},
    {title: 'FollowFace', columns: ['behavior.FollowFace.gain', 'behavior.FollowFace.influence'], range: [0, 1]},
    {title: 'communication drive', columns: ['drive.communication'], range: [-1, 1]},
    {title: 'joy', columns: ['emotion.joy', 'behavior.Smile.gain'], range: [0, 1]},
    {title: 'other emotions', columns: ['emotion.sadness', 'emotion.anger', 'emotion.disgust'], range: [0, 1]},
    {title: 'neck (rad)', columns: ['servo.neck_pan.position', 'servo.neck_tilt.position']},
  ];
  // the signals the batch's overlay starts with, the first one every run has
  const OVERLAY_DEFAULTS = ['behavior.FollowFace.weight', 'servo.neck_pan.position', 'percept.face.strength'];

  const el = (tag, attrs = {}, ...children) => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k === 'class') e.className = v;
      else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v);
    }
    e.append(...children);
    return e;
  };

  // the value exactly as the trace has it (the shortest text that reads back to the same number)
  const exact = (u, v) => (v == null ? '–' : String(v));
  // a float32 value (the batch's page) to the digits it holds
  const single = (u, v) => (v == null ? '–' : String(Number(v.toPrecision(7))));

  // one column of the page's data: little-endian float32 or float64 in base64, or one value
  function decodeColumn(column, rows) {
    if (column.type === 'const') return new Float64Array(rows).fill(column.value === null ? NaN : column.value);
    const text = atob(column.data);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return column.type === 'f32' ? new Float32Array(bytes.buffer) : new Float64Array(bytes.buffer);
  }

  // a run's trace, each column decoded when first asked for
  class Trace {
    constructor(encoded) {
      this.rows = encoded.rows;
      this.stride = encoded.stride;
      this.encoded = new Map(encoded.columns.map((c) => [c.name, c]));
      this.names = encoded.columns.map((c) => c.name).filter((n) => n !== 't');
      this.cache = new Map();
    }
    has(name) { return this.encoded.has(name); }
    // the column as uPlot takes it: an array with null for an empty cell
    values(name) {
      if (!this.cache.has(name)) {
        const raw = decodeColumn(this.encoded.get(name), this.rows);
        this.cache.set(name, Array.from(raw, (v) => (Number.isNaN(v) ? null : v)));
      }
      return this.cache.get(name);
    }
    time() { return this.values('t'); }
  }

  // the list of columns with its search box; a click on a name picks it
  class Picker {
    constructor(root, names, onPick) {
      this.search = el('input', {type: 'search', class: 'search', placeholder: `search ${names.length} signals`,
        'aria-label': 'search the signals'});
      this.count = el('span', {class: 'count'});
      this.items = names.map((name) => el('li', {'data-column': name, title: name, onclick: () => onPick(name)}, name));
      this.list = el('ul', {class: 'columns'}, ...this.items);
      this.search.addEventListener('input', () => this.filter());
      this.search.addEventListener('keydown', (e) => {
        const first = this.items.find((li) => !li.hidden);
        if (e.key === 'Enter' && first) onPick(first.dataset.column);
      });
      root.append(this.search, this.count, this.list);
      this.filter();
    }
    // every word of the search in the name, in any order
    filter() {
      const words = this.search.value.toLowerCase().split(/\s+/).filter(Boolean);
      let shown = 0;
      for (const li of this.items) {
        li.hidden = !words.every((w) => li.dataset.column.toLowerCase().includes(w));
        shown += !li.hidden;
      }
      this.count.textContent = `${shown} shown`;
    }
    mark(chosen) {
      for (const li of this.items) li.classList.toggle('chosen', chosen.has(li.dataset.column));
    }
  }

  // the events of the expectations as dashed lines; their names along the top of the first panel
  function drawMarks(u, events, labelled) {
    const {ctx} = u;
    const {left, top, width, height} = u.bbox;
    const px = uPlot.pxRatio;
    const rows = [];
    ctx.save();
    ctx.font = `${11 * px}px system-ui, sans-serif`;
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    for (const e of events) {
      const x = Math.round(u.valToPos(e.t, 'x', true));
      if (x < left || x > left + width) continue;
      const figure = /^t\d+$/.test(e.name);
      ctx.strokeStyle = figure ? '#333' : '#999';
      ctx.lineWidth = (figure ? 1.5 : 1) * px;
      ctx.setLineDash([4 * px, 3 * px]);
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
      ctx.stroke();
      if (!labelled) continue;
      // the first row where the name does not overlap the one before it
      const w = ctx.measureText(e.name).width + 6 * px;
      let row = rows.findIndex((end) => end < x);
      if (row < 0) row = rows.length;
      rows[row] = x + w;
      ctx.fillStyle = figure ? '#000' : '#666';
      ctx.fillText(e.name, x + 3 * px, top + (2 + 12 * row) * px);
    }
    ctx.restore();
  }

  // one time for the video and every panel: the video's when there is one, else the last click
  class Clock {
    constructor(video) {
      this.video = video;
      this.t = null;
      this.listeners = [];
      if (!video) return;
      const update = () => this.set(video.currentTime);
      for (const type of ['timeupdate', 'seeked', 'loadedmetadata']) video.addEventListener(type, update);
      // while it plays: every presented frame (or every animation frame where there is no such callback)
      const follow = (now, frame) => {
        this.set(frame ? frame.mediaTime : video.currentTime);
        if (!video.paused) this.schedule(follow);
      };
      video.addEventListener('play', () => this.schedule(follow));
    }
    schedule(callback) {
      if (this.video.requestVideoFrameCallback) this.video.requestVideoFrameCallback(callback);
      else requestAnimationFrame(() => callback(0, null));
    }
    set(t) {
      this.t = t;
      for (const listener of this.listeners) listener(t);
    }
    seek(t) {
      if (this.video) this.video.currentTime = t;
      else this.set(t);
    }
  }

  // the panels with their uPlot charts, sharing the x scale, the hover cursor and the clock
  class Explorer {
    constructor(root, run, video) {
      this.run = run;
      this.trace = new Trace(run.trace);
      this.events = (run.events || []).filter((e) => typeof e.t === 'number');
      this.clock = new Clock(video);
      this.panels = [];
      this.active = null;
      this.xRange = null;
      this.syncing = false;
      this.syncKey = 'mexi-explorer';
      const side = el('aside', {class: 'picker'});
      this.panelBox = el('div', {class: 'panels'});
      const toolbar = el('div', {class: 'toolbar'},
          ...(video ? [el('button', {id: 'play', type: 'button', onclick: () => this.togglePlay()}, 'play')] : []),
          el('button', {id: 'new-panel', type: 'button', onclick: () => this.newPanel()}, 'new panel'),
          el('button', {id: 'default-view', type: 'button', onclick: () => this.defaultView()}, 'default view'),
          el('button', {id: 'whole-run', type: 'button', onclick: () => this.zoom(null)}, 'whole run'),
          el('span', {class: 'hint'},
              'pick a signal on the left into the marked panel · drag: zoom · double-click: whole run · ' +
              'click: set the time' + (video ? ' (seeks the video)' : '')));
      const main = root.querySelector('.main');
      main.prepend(toolbar);
      main.append(this.panelBox);
      root.prepend(side);
      this.picker = new Picker(side, this.trace.names, (name) => this.toggle(name));
      if (video) {
        this.playButton = toolbar.querySelector('#play');
        video.addEventListener('play', () => { this.playButton.textContent = 'pause'; });
        video.addEventListener('pause', () => { this.playButton.textContent = 'play'; });
      }
      this.clock.listeners.push(() => this.movePlayheads());
      window.addEventListener('resize', () => this.resize());
      this.defaultView();
    }

    defaultView() {
      for (const p of [...this.panels]) this.removePanel(p);
      for (const spec of DEFAULT_PANELS) {
        const columns = spec.columns.filter((c) => this.trace.has(c));
        if (columns.length) this.addPanel({...spec, columns});
      }
      if (!this.panels.length) this.addPanel({title: '', columns: []});
      this.setActive(this.panels[this.panels.length - 1]);
    }

    addPanel(spec) {
      const panel = {spec: {...spec, columns: [...spec.columns]}, plot: null};
      panel.title = el('span', {class: 'title'});
      panel.close = el('button', {type: 'button', class: 'close', title: 'remove the panel',
        onclick: (e) => { e.stopPropagation(); this.removePanel(panel); }}, '×');
      panel.chart = el('div', {class: 'chart'});
      panel.root = el('div', {class: 'panel', onmousedown: () => this.setActive(panel)},
          el('div', {class: 'panel-head'}, panel.title, panel.close), panel.chart);
      this.panelBox.append(panel.root);
      this.panels.push(panel);
      this.build(panel);
      this.setActive(panel);
      return panel;
    }

    // an empty panel at the end, in sight, marked for the next pick
    newPanel() {
      const panel = this.addPanel({title: '', columns: []});
      panel.root.scrollIntoView({block: 'nearest'});
      return panel;
    }

    removePanel(panel) {
      if (panel.plot) panel.plot.destroy();
      panel.root.remove();
      this.panels = this.panels.filter((p) => p !== panel);
      if (this.active === panel) this.setActive(this.panels[this.panels.length - 1] || null);
      this.markChosen();
    }

    setActive(panel) {
      this.active = panel;
      for (const p of this.panels) p.root.classList.toggle('active', p === panel);
    }

    // a picked column goes into the marked panel, or out of it when it is there already
    toggle(name) {
      const panel = this.active || this.newPanel();
      const columns = panel.spec.columns;
      const i = columns.indexOf(name);
      if (i >= 0) columns.splice(i, 1);
      else columns.push(name);
      // a changed panel is the user's: named by its signals, its axis fitted to them
      panel.spec.title = '';
      panel.spec.range = null;
      this.build(panel);
    }

    markChosen() {
      this.picker.mark(new Set(this.panels.flatMap((p) => p.spec.columns)));
    }

    // the charts' width, measured once (a layout each time is what would make the page slow to open)
    width() {
      if (!this.plotWidth) this.plotWidth = Math.max(300, this.panelBox.clientWidth - 14);
      return this.plotWidth;
    }

    build(panel) {
      if (panel.plot) panel.plot.destroy();
      const {spec} = panel;
      panel.title.textContent = spec.title || spec.columns.join(', ') || 'empty: pick a signal on the left';
      panel.root.dataset.columns = spec.columns.join(' ');
      const series = [{label: 't (s)', value: exact}];
      const data = [this.trace.time()];
      spec.columns.forEach((name, i) => {
        series.push({label: name, stroke: PALETTE[i % PALETTE.length], width: 1.5, value: exact, points: {show: false}});
        data.push(this.trace.values(name));
      });
      const x = this.xRange ? {time: false, min: this.xRange[0], max: this.xRange[1]} : {time: false};
      const y = spec.range ? {range: spec.range} : {};
      const first = () => this.panels[0] === panel;
      panel.plot = new uPlot({
        width: this.width(),
        height: 150,
        series,
        scales: {x, y},
        axes: [{size: 32}, {size: 56}],
        cursor: {sync: {key: this.syncKey}, drag: {x: true, y: false}, points: {size: 5}},
        legend: {live: true},
        hooks: {
          draw: [(u) => drawMarks(u, this.events, first())],
          setScale: [(u, key) => key === 'x' && this.onZoom(u)],
        },
      }, data, panel.chart);
      if (this.xRange) panel.plot.setScale('x', {min: this.xRange[0], max: this.xRange[1]});
      this.addPlayhead(panel);
      this.markChosen();
    }

    // a click (not a drag) sets the time at the tick under the cursor
    addPlayhead(panel) {
      const u = panel.plot;
      panel.playhead = el('div', {class: 'playhead'});
      u.over.append(panel.playhead);
      let down = null;
      u.over.addEventListener('mousedown', (e) => { down = e.clientX; });
      u.over.addEventListener('click', (e) => {
        if (down === null || Math.abs(e.clientX - down) > 3) return;
        const idx = u.posToIdx(e.offsetX);
        const t = idx == null ? u.posToVal(e.offsetX, 'x') : u.data[0][idx];
        this.clock.seek(t);
      });
      this.movePlayhead(panel);
    }

    movePlayhead(panel) {
      const t = this.clock.t;
      const u = panel.plot;
      const x = t === null ? NaN : u.valToPos(t, 'x');
      const shown = Number.isFinite(x) && x >= 0 && x <= u.bbox.width / uPlot.pxRatio;
      panel.playhead.style.display = shown ? 'block' : 'none';
      panel.playhead.style.left = `${shown ? x : 0}px`;
      panel.playhead.dataset.t = t === null ? '' : String(t);
    }

    movePlayheads() {
      for (const p of this.panels) this.movePlayhead(p);
    }

    // one plot's zoom is every plot's
    onZoom(u) {
      if (this.syncing) return;
      const {min, max} = u.scales.x;
      this.xRange = [min, max];
      this.syncing = true;
      for (const p of this.panels) if (p.plot !== u) p.plot.setScale('x', {min, max});
      this.syncing = false;
      this.movePlayheads();
    }

    zoom(range) {
      const t = this.trace.time();
      const [min, max] = range || [t[0], t[t.length - 1]];
      if (this.panels.length) this.panels[0].plot.setScale('x', {min, max});
    }

    togglePlay() {
      const {video} = this.clock;
      if (video.paused) video.play();
      else video.pause();
    }

    resize() {
      this.plotWidth = 0;
      for (const p of this.panels) p.plot.setSize({width: this.width(), height: 150});
      this.movePlayheads();
    }
  }

  // the batch's overlay: one signal of every run, the failing runs drawn thick and red on top
  class Overlay {
    constructor(root, runs) {
      this.runs = runs.map((r) => ({...r, traceData: new Trace(r.trace)}));
      // the passing runs first, so that the failing ones are drawn over them
      this.runs = [...this.runs.filter((r) => r.ok), ...this.runs.filter((r) => !r.ok)];
      const names = [...new Set(this.runs.flatMap((r) => r.traceData.names))].sort();
      this.column = OVERLAY_DEFAULTS.find((c) => this.runs.every((r) => r.traceData.has(c))) || names[0];
      const side = el('aside', {class: 'picker'});
      this.title = el('h3', {class: 'signal'});
      this.chart = el('div', {class: 'chart'});
      root.querySelector('.main').append(this.title, this.chart);
      root.prepend(side);
      this.picker = new Picker(side, names, (name) => this.show(name));
      window.addEventListener('resize', () => this.plot.setSize({width: this.width(), height: 320}));
      this.show(this.column);
    }

    width() { return Math.max(300, this.chart.clientWidth - 2); }

    show(column) {
      this.column = column;
      this.title.textContent = column;
      this.picker.mark(new Set([column]));
      if (this.plot) this.plot.destroy();
      const tables = this.runs.map((r) => [r.traceData.time(),
        r.traceData.has(column) ? r.traceData.values(column) : r.traceData.time().map(() => null)]);
      const series = [{label: 't (s)', value: exact}];
      let colour = 0;
      for (const r of this.runs) {
        const stroke = r.ok ? RUN_COLOURS[colour++ % RUN_COLOURS.length] : FAIL_COLOUR;
        series.push({label: `${r.label}${r.ok ? '' : ` (${r.result})`}`, stroke, width: r.ok ? 1.25 : 3,
          value: single, points: {show: false}});
      }
      this.plot = new uPlot({
        width: this.width(),
        height: 320,
        series,
        scales: {x: {time: false}},
        axes: [{size: 32}, {size: 56}],
        cursor: {drag: {x: true, y: false}, points: {size: 5}},
        legend: {live: true},
      }, uPlot.join(tables), this.chart);
      this.plot.root.querySelectorAll('.u-legend .u-series').forEach((row, i) => {
        if (i > 0) row.classList.add(this.runs[i - 1].ok ? 'ok' : 'fail');
      });
    }
  }

  function start() {
    const data = JSON.parse(document.getElementById('mexi-data').textContent);
    const report = {ready: false};
    window.mexiReport = report;
    const explorer = document.getElementById('explorer');
    if (explorer && data.runs.length === 1 && data.runs[0].trace) {
      report.explorer = new Explorer(explorer, data.runs[0], document.getElementById('video'));
    }
    const overlay = document.getElementById('overlay');
    const traced = data.runs.filter((r) => r.trace);
    if (overlay && traced.length) report.overlay = new Overlay(overlay, traced);
    // since the navigation began, and of that the explorer's own setup
    report.interactive_ms = performance.now();
    report.setup_ms = report.interactive_ms - scriptStart;
    report.ready = true;
    document.documentElement.dataset.ready = 'true';
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
