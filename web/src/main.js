// The replay page of `bimanip view`: reads the run directory the command serves, then keeps the
// 3D cell, the timeline, the skill's automaton, the plots and the camera images at one sim time,
// which play, the scrubber, a click on the timeline, a plot or an image move.
import './style.css';
import { AutomatonPanel } from './automaton.js';
import { RunError, buildTimeline, fetchCsv, fetchJson, fetchJsonLines } from './data.js';
import { ImagePanel } from './images.js';
import { WrenchPlots } from './plots.js';
import { CellScene } from './scene.js';
import { Timeline } from './timeline.js';

const $ = (id) => document.getElementById(id);
// What the page shows, for a user's console and for the browser test.
const view = { ready: false, error: null };
window.bimanipView = view;

function showError(message) {
  const el = $('error');
  el.hidden = false;
  const line = document.createElement('div');
  line.textContent = message;
  el.appendChild(line);
  view.error = view.error ? `${view.error}\n${message}` : message;
}
window.addEventListener('error', (e) => showError(`page error: ${e.message}`));
window.addEventListener('unhandledrejection', (e) => showError(`page error: ${e.reason?.message || e.reason}`));

// Milliseconds each step of loading took (a long run's files are tens of MB).
const timings = {};
const since = (t) => Math.round(performance.now() - t);

async function main() {
  let t0 = performance.now();
  const status = await fetch('api/run', { cache: 'no-store' }).then((r) => r.json());
  $('run-title').textContent = status.dir;
  if (status.error) {
    $('main').hidden = true;
    $('transport').hidden = true;
    showError(status.error);
    return;
  }
  const [summary, events, wrench, xml, qpos, cube, images] = await Promise.all([
    fetchJson('summary.json'),
    fetchJsonLines('events.jsonl'),
    fetchCsv('wrench.csv'),
    fetch('run/cell.xml').then((r) => r.text()),
    fetchCsv('qpos.csv'),
    fetchCsv('cube.csv', ['turning_face', 'facelets']),
    fetchJsonLines('images.jsonl'),
  ]);
  timings.files = since(t0);
  const qt = qpos.column('t_s');
  const tEnd = Math.max(qt[qt.length - 1], events.length ? events[events.length - 1].t : 0);
  $('run-title').textContent = `${status.dir} — seed ${summary.seed}, ${summary.turns_done ?? 0} turns, ` +
    `${summary.success ? 'solved' : `not solved${summary.failure ? ` (${summary.failure.stage}: ${summary.failure.guard})` : ''}`}`;

  const model = buildTimeline(events, tEnd);
  let t = 0;
  let playing = false;
  const parts = [];
  const seek = (to) => {
    t = Math.min(Math.max(Number(to) || 0, 0), tEnd);
    $('scrub').value = String(t / tEnd);
    $('clock').textContent = `t = ${t.toFixed(2)} s`;
    for (const p of parts) p.setTime(t);
  };
  const automaton = new AutomatonPanel($('automaton'), { onSeek: seek });
  const timeline = new Timeline($('timeline'), model, tEnd, {
    onSeek: seek,
    onSelect: (s) => {
      automaton.show(s);
      view.selected = s;
    },
  });
  timings.timeline = since(t0) - timings.files;
  t0 = performance.now();
  const scene = await CellScene.create($('scene'), xml, qpos, cube);
  timings.scene = since(t0);
  t0 = performance.now();
  const plots = new WrenchPlots($('plots'), wrench, model.phases, { onSeek: seek });
  timings.plots = since(t0);
  const cameras = new ImagePanel($('images'), $('thumbs'), images, { onSeek: seek });
  parts.push(scene, timeline, automaton, plots, cameras, {
    setTime: () => {
      const f = scene.frame;
      $('scene-info').textContent = f ? `frame ${f.row + 1}/${qt.length} at ${f.t.toFixed(2)} s` +
        `${f.turning && f.turning !== '-' ? ` · turning ${f.turning}` : ''}` : '';
    },
  });

  let last = null;
  const tick = (now) => {
    if (!playing) return;
    if (last !== null) seek(t + ((now - last) / 1000) * Number($('speed').value));
    last = now;
    if (t >= tEnd) playing = false;
    $('play').textContent = playing ? '❚❚' : '▶';
    if (playing) requestAnimationFrame(tick);
  };
  const toggle = () => {
    playing = !playing;
    last = null;
    if (playing && t >= tEnd) seek(0);
    $('play').textContent = playing ? '❚❚' : '▶';
    if (playing) requestAnimationFrame(tick);
  };
  $('play').onclick = toggle;
  $('scrub').oninput = (e) => seek(Number(e.target.value) * tEnd);
  document.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target.tagName !== 'INPUT' && e.target.tagName !== 'SELECT') {
      e.preventDefault();
      toggle();
    }
  });
  seek(0);

  Object.assign(view, {
    ready: true,
    timings,
    tEnd,
    seek,
    bodies: scene.bodyCount,
    meshes: scene.meshes.length,
    nq: scene.model.nq,
    skills: model.skills.length,
    select: (i) => timeline.select(model.skills[i]),
    time: () => t,
    frame: () => scene.frame,
    bodyPosition: (name) => scene.bodyPosition(name),
  });
}

main().catch((e) => {
  showError(e instanceof RunError ? e.message : `the page failed: ${e.message || e}`);
});
