// The reports' explorer driven with real input in Debian's Chromium (playwright-core pointed at
// /usr/bin/chromium), from the file system, with every request off file:// refused:
//   a run's report.html: its size, its time to interactive (printed); the default view is state.png's panels; a column
//   the default view lacks, picked with the search box, has the trace's values at two times under
//   the mouse; the events are drawn; a click on a panel seeks the video; playing the video moves
//   the cursor on every panel;
//   a batch's index.html: the overlay has one curve per run, each with its trace's values under
//   the mouse, the failing runs thick and red.
//     node report_explorer_test.cjs PLAYWRIGHT_CORE RUN_DIR BATCH_DIR SCREENSHOT_DIR
'use strict';

const fs = require('fs');
const path = require('path');
const {chromium} = require(process.argv[2]);

const [runDir, batchDir, shotDir] = process.argv.slice(3);

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
}

// trace.csv as {names, rows: [[numbers]]}; an empty cell is null
function readTrace(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map((c) => (c === '' ? null : Number(c))));
  return {names, rows, col: (name) => rows.map((r) => r[names.indexOf(name)])};
}

async function open(browser, file) {
  const context = await browser.newContext({viewport: {width: 1400, height: 1000}});
  const offline = [];
  await context.route((url) => url.protocol !== 'file:', (route) => {
    offline.push(route.request().url());
    return route.abort();
  });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.mexiReport && window.mexiReport.ready, null, {timeout: 10000});
  return {page, offline, errors};
}

// the page's coordinates of time t in a uPlot chart, at its vertical middle
async function pointAt(page, plotExpr, t) {
  return page.evaluate(([expr, time]) => {
    const u = eval(expr);  // eslint-disable-line no-eval
    const box = u.over.getBoundingClientRect();
    return {x: box.left + u.valToPos(time, 'x'), y: box.top + box.height / 2};
  }, [plotExpr, t]);
}

// the live legend of a chart: [label, value text] per series
async function legend(page, rootSelector) {
  return page.$$eval(`${rootSelector} .u-legend tr.u-series`, (rows) =>
    rows.map((r) => [r.querySelector('.u-label').textContent, r.querySelector('.u-value').textContent]));
}

// the share of dark pixels in one column of a chart's canvas, over the plotting area
async function darkShare(page, plotExpr, t) {
  return page.evaluate(([expr, time]) => {
    const u = eval(expr);  // eslint-disable-line no-eval
    const x = Math.round(u.valToPos(time, 'x', true));
    const {top, height} = u.bbox;
    const pixels = u.ctx.getImageData(x, top, 1, height).data;
    let dark = 0;
    // opaque and dark: a mark or a curve, not the faint grid
    for (let i = 0; i < pixels.length; i += 4) dark += pixels[i + 3] > 128 && pixels[i] < 200 && pixels[i + 1] < 200;
    return dark / height;
  }, [plotExpr, t]);
}

async function runReport(browser) {
  const trace = readTrace(path.join(runDir, 'trace.csv'));
  const summary = JSON.parse(fs.readFileSync(path.join(runDir, 'summary.json'), 'utf8'));
  const file = path.join(runDir, 'report.html');
  const bytes = fs.statSync(file).size;
  // the page's own files (uPlot, the script, the styles) are about 60 kB; the rest grows with the run
  const per40s = ((bytes - 60e3) / trace.rows.length) * 1000;
  check(per40s <= 3e6, `report.html ${(bytes / 1e6).toFixed(2)} MB for ${trace.rows.length} ticks, ` +
        `${(per40s / 1e6).toFixed(2)} MB for a 40 s run (at most 3 MB)`);

  // time to interactive, from the navigation to the panels drawn: the best of three loads in a
  // browser that has opened the page before (the first also starts the renderer and compiles the
  // scripts; a machine busy with other tests slows any one load)
  const loads = [];
  for (let i = 0; i < 4; ++i) {
    const opened = await open(browser, file);
    loads.push(await opened.page.evaluate(() => [window.mexiReport.interactive_ms, window.mexiReport.setup_ms]));
    await opened.page.context().close();
  }
  const [ms, setupMs] = loads.slice(1).sort((a, b) => a[0] - b[0])[0];
  // a figure, not a verdict: speed is measured here and judged in docs/report.md, not by a timed test
  console.log(`measured: interactive after ${ms.toFixed(0)} ms (${setupMs.toFixed(0)} ms of it the explorer's ` +
              `setup; loads: ${loads.map((l) => l[0].toFixed(0)).join(', ')} ms)`);
  const {page, offline, errors} = await open(browser, file);

  const titles = await page.$$eval('#explorer .panel .title', (els) => els.map((e) => e.textContent));
  check(titles.join('|') === 'face percept strength|weights|FollowFace|communication drive|joy|other emotions|neck (rad)',
      `the default view is state.png's seven panels: ${titles.join(', ')}`);

  // a column the default view does not show, picked with the search box and a click
  const column = 'servo.eye_left_pan.position';
  const shown = await page.$$eval('#explorer .panel', (ps) => ps.map((p) => p.dataset.columns).join(' '));
  check(!shown.split(' ').includes(column), `${column} is not in the default view`);
  await page.click('#new-panel');
  await page.click('#explorer .picker .search');
  await page.keyboard.type('eye_left pan.pos');
  const visible = await page.$$eval('#explorer .picker li:not([hidden])', (lis) => lis.map((l) => l.dataset.column));
  check(visible.length === 1 && visible[0] === column, `the search 'eye_left pan.pos' leaves ${visible.join(', ')}`);
  await page.click(`#explorer .picker li[data-column="${column}"]`);
  const panelSelector = `#explorer .panel[data-columns="${column}"]`;
  check(await page.$(panelSelector) !== null, `a panel with ${column} alone`);
  const plotExpr = `window.mexiReport.explorer.panels.find((p) => p.spec.columns.join(' ') === '${column}').plot`;

  // its values under the mouse at two ticks where the eye stands differently
  const values = trace.col(column);
  const times = trace.col('t');
  const k1 = Math.round(trace.rows.length * 0.3);
  let k2 = trace.rows.findIndex((r, k) => k > k1 + 25 && values[k] !== values[k1]);
  if (k2 < 0) k2 = trace.rows.length - 1;
  await page.$eval(panelSelector, (e) => e.scrollIntoView({block: 'center'}));
  for (const k of [k1, k2]) {
    const p = await pointAt(page, plotExpr, times[k]);
    await page.mouse.move(p.x, p.y);
    const rows = await legend(page, panelSelector);
    check(Number(rows[0][1]) === times[k] && Number(rows[1][1]) === values[k],
        `hover at t = ${times[k]}: the panel shows t ${rows[0][1]}, ${rows[1][0]} ${rows[1][1]}; ` +
        `trace.csv has ${values[k]}`);
  }
  check(values[k1] !== values[k2], `the two values differ (${values[k1]}, ${values[k2]})`);

  // the expectations' events as marks on the time axis
  const events = summary.expectations.filter((e) => typeof e.t === 'number');
  const marks = await page.evaluate(() => window.mexiReport.explorer.events.map((e) => e.name));
  check(events.length > 0 && marks.join() === events.map((e) => e.name).join(),
      `the events marked: ${marks.join(', ')}`);
  const firstPlot = 'window.mexiReport.explorer.panels[0].plot';
  const end = times[times.length - 1];
  const inside = events.find((e) => e.t > 0.1 * end && e.t < 0.9 * end) || events[0];
  const onMark = await darkShare(page, firstPlot, inside.t);
  const beside = await darkShare(page, firstPlot, inside.t + 0.1 * end * (inside.t < end / 2 ? 1 : -1));
  check(onMark > 0.3 && beside < onMark / 2, `a dashed line at ${inside.name} (t = ${inside.t}): ` +
        `${(onMark * 100).toFixed(0)}% of its pixels dark, ${(beside * 100).toFixed(0)}% beside it`);

  // a click on a panel seeks the video to the tick under the mouse
  const kSeek = Math.round(trace.rows.length * 0.4);
  await page.evaluate(() => window.scrollTo(0, 0));
  const p = await pointAt(page, firstPlot, times[kSeek]);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction((t) => {
    const v = document.getElementById('video');
    return !v.seeking && Math.abs(v.currentTime - t) < 0.02;
  }, times[kSeek], {timeout: 5000}).catch(() => {});
  const seeked = await page.evaluate(() => document.getElementById('video').currentTime);
  check(Math.abs(seeked - times[kSeek]) < 0.02, `a click at t = ${times[kSeek]} seeks the video to ${seeked}`);
  const heads = await page.$$eval('#explorer .playhead', (hs) => hs.map((h) => Number(h.dataset.t)));
  check(heads.length === 8 && heads.every((t) => Math.abs(t - seeked) < 1e-9),
      `the cursor of all ${heads.length} panels at the video's time`);

  // playing the video moves the cursor on every panel
  const before = await page.$$eval('#explorer .playhead', (hs) => hs.map((h) => parseFloat(h.style.left)));
  await page.click('#play');
  await page.waitForTimeout(1500);
  const playing = await page.evaluate(() => {
    const v = document.getElementById('video');
    const hs = [...document.querySelectorAll('#explorer .playhead')];
    return {t: v.currentTime, paused: v.paused, heads: hs.map((h) => Number(h.dataset.t)),
      left: hs.map((h) => parseFloat(h.style.left))};
  });
  check(!playing.paused && playing.t > seeked + 0.5, `the video plays: ${seeked.toFixed(2)} s -> ${playing.t.toFixed(2)} s`);
  check(playing.left.every((x, i) => x > before[i]) && playing.heads.every((t) => Math.abs(t - playing.t) < 0.25),
      `every panel's cursor moved with it: ${before[0].toFixed(0)} px -> ${playing.left[0].toFixed(0)} px, ` +
      `at ${playing.heads[0].toFixed(2)} s`);
  await page.click('#play');

  await page.mouse.move(5, 5);
  await page.screenshot({path: path.join(shotDir, 'report_explorer.png'), fullPage: false});
  check(offline.length === 0, `nothing asked of the network (${offline.join(', ') || 'none'})`);
  check(errors.length === 0, `no script errors (${errors.join('; ') || 'none'})`);
  await page.context().close();
}

async function batchIndex(browser) {
  const {page, offline, errors} = await open(browser, path.join(batchDir, 'index.html'));
  const runs = fs.readdirSync(batchDir).filter((d) => fs.existsSync(path.join(batchDir, d, 'trace.csv'))).sort();
  const traces = new Map(runs.map((d) => [d, readTrace(path.join(batchDir, d, 'trace.csv'))]));

  // one signal of every run, picked with the search box and Enter
  const column = 'servo.neck_pan.position';
  await page.click('#overlay .picker .search');
  await page.keyboard.type('neck_pan.position');
  await page.keyboard.press('Enter');
  const title = await page.textContent('#overlay .signal');
  check(title === column, `the overlay shows ${title}`);

  const series = await page.evaluate(() => {
    const u = window.mexiReport.overlay.plot;
    return u.series.slice(1).map((s, i) => ({label: s.label, width: s.width, show: s.show,
      points: u.data[i + 1].filter((v) => v != null).length}));
  });
  const labels = series.map((s) => s.label.split(' (')[0]).sort();
  const expected = runs.map((d) => d.replace(/_s(\d+)$/, ' s$1')).sort();
  check(labels.join() === expected.join(), `one curve per run: ${series.map((s) => s.label).join(', ')}`);
  for (const s of series) {
    const rows = traces.get(s.label.split(' (')[0].replace(/ s(\d+)$/, '_s$1')).rows.length;
    check(s.show && s.points === rows, `${s.label}: ${s.points} points drawn of ${rows} ticks`);
  }
  const failing = series.filter((s) => s.label.includes('(FAIL)'));
  check(failing.length > 0 && failing.every((s) => s.width === 3) &&
        series.filter((s) => !s.label.includes('(')).every((s) => s.width < 2),
  `the failing runs stand out: ${failing.map((s) => `${s.label} ${s.width} px`).join(', ')}`);
  const red = await page.evaluate(() => {
    const u = window.mexiReport.overlay.plot;
    const {data} = u.ctx.getImageData(0, 0, u.ctx.canvas.width, u.ctx.canvas.height);
    let n = 0;
    for (let i = 0; i < data.length; i += 4) n += data[i] > 180 && data[i + 1] < 60 && data[i + 2] < 60;
    return n;
  });
  check(red > 100, `the failing runs are drawn red (${red} red pixels)`);

  // every run's value under the mouse, at a tick all runs have (float32 in the batch's page)
  const k = Math.min(...[...traces.values()].map((t) => t.rows.length)) - 10;
  const t = traces.get(runs[0]).col('t')[k];
  const p = await pointAt(page, 'window.mexiReport.overlay.plot', t);
  await page.mouse.move(p.x, p.y);
  const rows = await legend(page, '#overlay');
  check(Number(rows[0][1]) === t, `hover at t = ${t}: ${rows[0][1]}`);
  for (const [label, text] of rows.slice(1)) {
    const want = traces.get(label.split(' (')[0].replace(/ s(\d+)$/, '_s$1')).col(column)[k];
    check(Math.abs(Number(text) - want) <= 1e-6 * Math.max(1, Math.abs(want)),
        `${label}: ${text}, trace.csv ${want} (float32 in a batch's page)`);
  }
  await page.screenshot({path: path.join(shotDir, 'batch_overlay.png'), fullPage: false,
    clip: await page.$eval('.overlay-section', (s) => {
      const r = s.getBoundingClientRect();
      return {x: 0, y: r.top + window.scrollY, width: 1400, height: r.height + 10};
    })});
  check(offline.length === 0, `nothing asked of the network (${offline.join(', ') || 'none'})`);
  check(errors.length === 0, `no script errors (${errors.join('; ') || 'none'})`);
  await page.context().close();
}

(async () => {
  const browser = await chromium.launch({executablePath: '/usr/bin/chromium', args: ['--no-sandbox']});
  try {
    await runReport(browser);
    await batchIndex(browser);
  } finally {
    await browser.close();
  }
  console.log(failures ? `${failures} check(s) failed` : 'every check held');
  process.exit(failures ? 1 : 0);
})().catch((e) => {
  console.error(`FAIL: ${e.stack || e}`);
  process.exit(1);
});
