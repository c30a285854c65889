// `bimanip view` in a real browser (CTest label `browser`): a short `bimanip run` (one face turn,
// --moves U: the cube carried to the turning site and back) writes a run directory; the command
// serves it and headless Chromium (Debian's, driven by playwright-core) opens the page. Checked against the run's own files, read here
// independently of the page: the cell's bodies and qpos width, the cube posed where the
// simulator's truth.csv has it, the 3D view drawn, the timeline's skills (one bar per
// skill start in events.jsonl), a turn's automaton (every mode it entered, every edge it fired),
// a plotted force against wrench.csv; a screenshot; no console error. Then an older run
// directory (no qpos.csv, cell.xml, ...) is named on the page and on the terminal, a missing one
// on the terminal, a port in use on the terminal, and SIGTERM stops the server cleanly.
//   node view_page_test.mjs --bimanip BIN --web WEB_SOURCE_DIR --work DIR
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

const arg = (name) => {
  const i = process.argv.indexOf(`--${name}`);
  if (i < 0 || !process.argv[i + 1]) throw new Error(`usage: --bimanip BIN --web DIR --work DIR (no --${name})`);
  return process.argv[i + 1];
};
const bimanip = arg('bimanip');
const work = arg('work');
// playwright-core from the page's own npm packages (web/package-lock.json), never a download.
const { chromium } = createRequire(path.resolve(arg('web'), 'package.json'))('playwright-core');
const t0 = Date.now();
const log = (s) => console.log(`[${((Date.now() - t0) / 1000).toFixed(1)} s] ${s}`);

fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const runDir = path.join(work, 'run');

// --- the run directory, as `bimanip run` writes it
const run = spawnSync(bimanip, ['run', '--moves', 'U', '--out', runDir, '--max-sim-time', '300'],
  { encoding: 'utf8', timeout: 120000 });
log(`bimanip run --moves U: exit ${run.status}`);
assert.equal(run.status, 0, `bimanip run failed:\n${run.stdout}\n${run.stderr}`);
const read = (f) => fs.readFileSync(path.join(runDir, f), 'utf8');
const events = read('events.jsonl').trim().split('\n').map((l) => JSON.parse(l));
const summary = JSON.parse(read('summary.json'));
const csv = (f) => {
  const [head, ...rows] = read(f).trim().split('\n');
  return { names: head.split(','), rows: rows.map((r) => r.split(',')) };
};
const wrench = csv('wrench.csv');
const qposHeader = read('qpos.csv').split('\n')[0].split(',');
const bodiesInXml = (read('cell.xml').match(/<body[\s>]/g) || []).length + 1; // + the world
const skillStarts = events.filter((e) => e.event === 'skill_start');
const turnStarts = skillStarts.filter((e) => e.skill === 'turn');
assert.ok(turnStarts.length >= 1, 'the run started no turn skill');
assert.equal(summary.turns_done, 1, 'one face turn (U) done');
const images = read('images.jsonl').trim().split('\n').map((l) => JSON.parse(l));
assert.ok(images.length >= 2, `images.jsonl indexes ${images.length} images`);
for (const im of images) assert.ok(fs.existsSync(path.join(runDir, im.file)), `${im.file} exists`);

// --- the server
const servers = []; // killed at the end whatever happened, so that no server outlives the test
function serve(dir) {
  const child = spawn(bimanip, ['view', dir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  servers.push(child);
  let out = '';
  let err = '';
  child.stderr.on('data', (d) => (err += d));
  const url = new Promise((resolve, reject) => {
    child.stdout.on('data', (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m && Number(m[1]) > 0) resolve(m[0]);
    });
    child.on('exit', (code) => reject(new Error(`bimanip view exited (${code}) before serving:\n${out}\n${err}`)));
    setTimeout(() => reject(new Error('bimanip view printed no address in 10 s')), 10000);
  });
  const stopped = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal, out: () => out })));
  return { child, url, stopped, stderr: () => err };
}

const flags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const context = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(work, 'chromium-')), {
  executablePath: '/usr/bin/chromium', headless: true, args: flags, viewport: { width: 1400, height: 1500 },
});
const consoleErrors = [];
const openPage = async (url) => {
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`${url}: ${m.text()}`); });
  page.on('pageerror', (e) => consoleErrors.push(`${url}: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.bimanipView && (window.bimanipView.ready || window.bimanipView.error),
    null, { timeout: 40000 });
  return page;
};

try {
  const server = serve(runDir);
  const url = await server.url;
  log(`serving at ${url}`);
  const page = await openPage(url);
  const view = await page.evaluate(() => ({ ...window.bimanipView }));
  assert.equal(view.error, null, `the page shows an error: ${view.error}`);
  log(`page ready: ${view.bodies} bodies, ${view.meshes} meshes, nq ${view.nq}, ${view.skills} skills`);

  // The scene: the run's own model, every joint of qpos.csv, the cube's 81 visual geoms and more.
  assert.equal(view.bodies, bodiesInXml, 'MuJoCo bodies = <body> elements of cell.xml + world');
  assert.equal(view.nq, qposHeader.length - 1, 'qpos width = qpos.csv columns but t_s');
  assert.ok(view.meshes > 81 + 20, `meshes drawn: ${view.meshes}`);

  // Posed from qpos.csv by MuJoCo's wasm build: the cube where the simulator's truth.csv has it,
  // at its farthest from where it started (carried, when the run carries it).
  const truth = csv('truth.csv');
  const tc = (n) => truth.names.indexOf(n);
  const away = (r) => Math.hypot(...['x_m', 'y_m', 'z_m'].map((k) => r[tc(k)] - truth.rows[0][tc(k)]));
  const mid = truth.rows.reduce((a, r) => (away(r) > away(a) ? r : a));
  await page.evaluate((t) => window.bimanipView.seek(t), Number(mid[tc('t_s')]));
  const frameT = await page.evaluate(() => window.bimanipView.frame().t);
  const cubeAt = await page.evaluate(() => window.bimanipView.bodyPosition('cube'));
  // truth.csv samples at 10 Hz, the frames at 25 Hz: the page's cube lies between the two truth
  // rows around the frame (to 1 mm).
  const after = truth.rows.findIndex((r) => Number(r[tc('t_s')]) >= frameT);
  const around = [truth.rows[Math.max(0, after - 1)], truth.rows[after]];
  ['x_m', 'y_m', 'z_m'].forEach((k, i) => {
    const v = around.map((r) => Number(r[tc(k)]));
    assert.ok(cubeAt[i] > Math.min(...v) - 0.001 && cubeAt[i] < Math.max(...v) + 0.001,
      `cube ${k} at t = ${frameT}: page ${cubeAt[i]}, truth.csv ${v.join(' .. ')}`);
  });
  // The 3D view is drawn: the arms' orange covers part of the canvas.
  const orange = await page.evaluate(() => {
    const src = document.querySelector('#scene canvas');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] > 150 && px[i + 1] > 60 && px[i + 1] < 170 && px[i + 2] < 90) ++n;
    return n / (px.length / 4);
  });
  assert.ok(orange > 0.02, `the arms' orange covers ${(100 * orange).toFixed(1)}% of the 3D view`);
  log(`scene: cube at (${cubeAt.map((v) => v.toFixed(4)).join(', ')}) m as in truth.csv; arms cover ${(100 * orange).toFixed(1)}%`);

  // The timeline: one bar per skill the ECPs started, as many turn bars as turn starts.
  assert.equal(await page.locator('#timeline .bar.skill').count(), skillStarts.length);
  assert.equal(await page.locator('#timeline .bar.skill[data-skill="turn"]').count(), turnStarts.length);
  assert.ok(await page.locator('#timeline .lane[data-process="ecp2"] .bar.skill').count() > 0);
  assert.ok(await page.locator('#timeline .bar.phase').count() > 3);

  // A turn's automaton: clicked as a user would; its modes, every mode it entered, every edge.
  const turn = turnStarts[0];
  // Its trace: the process's events between its start and its end, in the file's order (the next
  // skill may start at the same time stamp).
  const from = events.indexOf(turn);
  const to = events.findIndex((e) => e.event === 'skill_end' && e.process === turn.process && e.id === turn.id);
  const end = events[to];
  const trace = events.slice(from + 1, to).filter((e) => e.process === turn.process);
  const bar = page.locator(`#timeline .lane[data-process="${turn.process}"] .bar.skill[data-skill="turn"]`).first();
  await bar.scrollIntoViewIfNeeded();
  await bar.click();
  const shownModes = new Set(await page.locator('#automaton .mode').allTextContents());
  for (const m of turn.automaton.modes) assert.ok(shownModes.has(m.name), `mode ${m.name} shown`);
  for (const e of trace.filter((x) => x.event === 'enter')) assert.ok(shownModes.has(e.mode), `entered mode ${e.mode} shown`);
  const fired = trace.filter((e) => e.event === 'edge');
  assert.equal(await page.locator('#automaton tr[data-edge]').count(), fired.length);
  assert.ok(await page.locator('#automaton .mode.active').count() >= 1, 'a mode is active at the skill start');
  // At the last edge's time that edge is the one highlighted, with its guard text.
  const lastFired = fired[fired.length - 1];
  await page.evaluate((t) => window.bimanipView.seek(t), lastFired.t);
  const firedRow = await page.locator('#automaton tr.fired').textContent();
  assert.ok(firedRow.includes(lastFired.edge) && firedRow.includes(lastFired.guard), `fired edge row: ${firedRow}`);
  log(`turn automaton: ${shownModes.size} modes, ${fired.length} edges fired`);

  // A plotted force: in the middle of the turn, the legend's time and value are wrench.csv's row.
  const tMid = (turn.t + end.t) / 2;
  await page.evaluate((t) => window.bimanipView.seek(t), tMid);
  const arm = turn.process === 'ecp1' ? 'arm1' : 'arm2';
  const legend = await page.evaluate((label) => {
    const rows = [...document.querySelectorAll('.plot[data-kind="f"] .u-legend tr')];
    const value = (l) => rows.find((r) => r.querySelector('.u-label')?.textContent === l)?.querySelector('.u-value')?.textContent;
    return { t: value('t [s]'), f: value(label) };
  }, `${arm} fz`);
  const tCol = wrench.names.indexOf('t_s');
  const fCol = wrench.names.indexOf(`${arm}_applied_fz`);
  const row = wrench.rows.find((r) => Math.abs(Number(r[tCol]) - Number(legend.t)) < 5e-4);
  assert.ok(row, `wrench.csv has a row at the legend's t = ${legend.t}`);
  assert.ok(Math.abs(Number(legend.t) - tMid) < 1.0, `legend t ${legend.t} near the cursor ${tMid}`);
  assert.equal(Number(legend.f).toFixed(2), Number(row[fCol]).toFixed(2), `${arm} fz at t = ${legend.t}`);
  log(`plot: ${arm} fz = ${legend.f} N at t = ${legend.t} s (wrench.csv: ${row[fCol]})`);

  // The cameras: at the end of the run an image of each camera is shown.
  await page.evaluate(() => window.bimanipView.seek(window.bimanipView.tEnd));
  const shown = await page.locator('#images figure.camera img:not([hidden])').count();
  assert.equal(shown, new Set(images.map((i) => i.camera)).size);

  // Back to the turn, for the screenshot.
  await page.evaluate((t) => window.bimanipView.seek(t), tMid);
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(work, 'view.png'), fullPage: true });
  log(`screenshot: ${path.join(work, 'view.png')}`);

  // SIGTERM stops the server cleanly.
  server.child.kill('SIGTERM');
  const stop = await server.stopped;
  assert.equal(stop.code, 0, `bimanip view after SIGTERM: ${stop.code} ${stop.signal}`);
  assert.match(stop.out(), /stopped \(SIGTERM\)/);
  log('SIGTERM: stopped');

  // An older run directory: named on the terminal and on the page.
  const old = path.join(work, 'old-run');
  fs.mkdirSync(old);
  for (const f of ['summary.json', 'events.jsonl', 'wrench.csv']) fs.copyFileSync(path.join(runDir, f), path.join(old, f));
  const oldServer = serve(old);
  const oldPage = await openPage(await oldServer.url);
  const message = await oldPage.locator('#error').textContent();
  for (const f of ['qpos.csv', 'cell.xml', 'cube.csv', 'images.jsonl'])
    assert.ok(message.includes(f) && oldServer.stderr().includes(f), `${f} named on the page and the terminal`);
  await oldPage.screenshot({ path: path.join(work, 'view-old-run.png') });
  oldServer.child.kill('SIGINT');
  assert.equal((await oldServer.stopped).code, 0);
  log('an older run directory: its missing files named on the page and the terminal');

  // A missing directory: an error on the terminal, exit 1.
  const missing = spawnSync(bimanip, ['view', path.join(work, 'no-such-run'), '--port', '0'], { encoding: 'utf8', timeout: 10000 });
  assert.equal(missing.status, 1);
  assert.match(missing.stderr, /no-such-run' does not exist/);

  // A port in use is an error naming it, not a second server sharing it.
  const first = serve(runDir);
  const port = /:(\d+)\//.exec(await first.url)[1];
  const busy = spawnSync(bimanip, ['view', runDir, '--port', port], { encoding: 'utf8', timeout: 10000 });
  assert.equal(busy.status, 1, `a second server on port ${port}: exit ${busy.status}`);
  assert.match(busy.stderr, new RegExp(`cannot listen on 127\\.0\\.0\\.1:${port}`));

  assert.deepEqual(consoleErrors, [], 'console errors');
  log('all checks passed');
} finally {
  for (const s of servers) if (s.exitCode === null && s.signalCode === null) s.kill('SIGKILL');
  await context.close();
}
