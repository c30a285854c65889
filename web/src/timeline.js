// The timeline: one lane per process (the MP's stages and phases, each ECP's skills, the VSP's
// readings) on a common sim-time axis, a cursor at the page's time; clicking a bar seeks there,
// and clicking a skill selects it.
import { PROCESSES } from './data.js';

export const STAGE_COLOURS = {
  localize: '#8ecae6', identify: '#a8dadc', solve: '#ffe8a3', plan: '#ffd6a5',
  execute: '#caffbf', look: '#bdb2ff',
};
const SKILL_COLOURS = {
  move: '#9db4c0', reach: '#4ea8de', grasp: '#52b788', turn: '#f4a261', release: '#b5838d',
  localize: '#8ecae6', transfer: '#e9c46a',
};
// Stages the table does not name (the plan's "first grasp", "turn 3/20 R", ...) by kind.
// (agents/plan_execution.cpp's stage_of).
const STAGE_PREFIXES = [['first grasp', '#d8f3dc'], ['turn', '#ffc078'], ['re-grasp', '#fde2e4'],
  ['final release', '#e9d8fd']];
export const stageColour = (name) =>
  STAGE_COLOURS[name] || (STAGE_PREFIXES.find(([p]) => name.startsWith(p)) || [0, '#e4e7eb'])[1];

export class Timeline {
  constructor(container, model, tEnd, { onSeek, onSelect }) {
    this.model = model;
    this.tEnd = Math.max(tEnd, 1e-3);
    this.onSeek = onSeek;
    this.onSelect = onSelect;
    this.zoom = 1;
    container.innerHTML = '';
    const tools = document.createElement('div');
    tools.className = 'timeline-tools';
    for (const [label, f] of [['−', 0.5], ['+', 2], ['fit', 0]]) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.title = label === 'fit' ? 'whole run' : 'zoom';
      b.onclick = () => this.setZoom(f === 0 ? 1 : this.zoom * f);
      tools.appendChild(b);
    }
    container.appendChild(tools);
    this.scroller = document.createElement('div');
    this.scroller.className = 'timeline-scroll';
    container.appendChild(this.scroller);
    this.inner = document.createElement('div');
    this.inner.className = 'timeline-inner';
    this.scroller.appendChild(this.inner);
    this.lanes = {};
    const rows = [['stages', 'MP stages'], ...PROCESSES.map((p) => [p.id, p.label])];
    for (const [id, label] of rows) {
      const lane = document.createElement('div');
      lane.className = 'lane';
      lane.dataset.process = id;
      const name = document.createElement('span');
      name.className = 'lane-label';
      name.textContent = label;
      lane.appendChild(name);
      this.inner.appendChild(lane);
      this.lanes[id] = lane;
    }
    this.cursor = document.createElement('div');
    this.cursor.className = 'timeline-cursor';
    this.inner.appendChild(this.cursor);
    this.bars = [];
    for (const s of model.stages) this.bar('stages', s.t0, s.t1, s.name, stageColour(s.name), 'stage', s);
    for (const p of model.phases)
      this.bar('mp', p.t0, p.t1, `${p.stage}: ${p.name}`, stageColour(p.stage), 'phase', p);
    model.skills.forEach((s, i) => {
      const el = this.bar(s.process, s.t0, s.t1, s.label ? `${s.skill} — ${s.label}` : s.skill,
        SKILL_COLOURS[s.skill] || '#cccccc', 'skill', s);
      el.dataset.index = i;
      el.dataset.skill = s.skill;
      if (s.status !== 'succeeded') el.classList.add(`status-${s.status}`);
    });
    for (const r of model.senses)
      this.bar('vsp', r.t, r.t, `${r.job}: ${r.camera} ${r.ok ? 'ok' : 'failed'}`, r.ok ? '#6c757d' : '#d62828', 'sense', r);
    this.inner.addEventListener('click', (ev) => {
      if (ev.target.closest('.bar')) return;
      const rect = this.inner.getBoundingClientRect();
      this.onSeek(((ev.clientX - rect.left - this.labelWidth) / this.width) * this.tEnd);
    });
    this.setZoom(1);
  }

  get labelWidth() {
    return 90;
  }

  bar(lane, t0, t1, title, colour, kind, item) {
    const el = document.createElement('div');
    el.className = `bar ${kind}`;
    el.style.background = colour;
    el.title = `${title}\n${t0.toFixed(2)}–${t1.toFixed(2)} s`;
    el.textContent = kind === 'sense' ? '' : title;
    el.addEventListener('click', (ev) => {
      ev.stopPropagation();
      if (kind === 'skill') this.select(item);
      this.onSeek(kind === 'skill' ? item.t0 + 1e-6 : t0);
    });
    this.lanes[lane].appendChild(el);
    this.bars.push({ el, t0, t1, kind, item });
    return el;
  }

  select(skill) {
    for (const b of this.bars) b.el.classList.toggle('selected', b.item === skill);
    this.onSelect(skill);
  }

  setZoom(z) {
    this.zoom = Math.min(Math.max(z, 1), 256);
    const visible = this.scroller.clientWidth || 900;
    this.width = (visible - this.labelWidth - 8) * this.zoom;
    this.inner.style.width = `${this.width + this.labelWidth}px`;
    const x = (t) => this.labelWidth + (t / this.tEnd) * this.width;
    for (const b of this.bars) {
      b.el.style.left = `${x(b.t0)}px`;
      b.el.style.width = `${Math.max(b.kind === 'sense' ? 3 : 2, x(b.t1) - x(b.t0))}px`;
    }
    this.setTime(this.t || 0);
  }

  setTime(t) {
    this.t = t;
    const left = this.labelWidth + (t / this.tEnd) * this.width;
    this.cursor.style.left = `${left}px`;
    // Keep the cursor in view while playing, zoomed in.
    const s = this.scroller;
    if (left < s.scrollLeft + this.labelWidth || left > s.scrollLeft + s.clientWidth - 20)
      s.scrollLeft = Math.max(0, left - s.clientWidth / 3);
  }
}
