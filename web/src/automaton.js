// The selected skill's hybrid automaton: its modes (the active ones at the cursor highlighted)
// and every edge that fired, with its guard and the values it read (the last one at the cursor
// highlighted).
import { activeModes, lastEdge, skillModes } from './data.js';

const esc = (s) => String(s ?? '').replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

export class AutomatonPanel {
  constructor(container, { onSeek }) {
    this.container = container;
    this.onSeek = onSeek;
    this.skill = null;
  }

  show(skill) {
    this.skill = skill;
    const c = this.container;
    if (!skill) {
      c.textContent = 'Click a skill on the timeline.';
      return;
    }
    const modes = skillModes(skill);
    const edges = skill.trace.filter((e) => e.event === 'edge');
    const byPath = new Map();
    for (const m of modes) {
      if (!byPath.has(m.path)) byPath.set(m.path, []);
      byPath.get(m.path).push(m);
    }
    c.innerHTML = `
      <div class="skill-head"><b>${esc(skill.skill)}</b> ${esc(skill.label)}
        <span class="muted">${esc(skill.process)} · ${skill.t0.toFixed(2)}–${skill.t1.toFixed(2)} s ·
        <span class="status status-${esc(skill.status)}">${esc(skill.status)}</span></span>
        ${skill.failure ? `<div class="failure">${esc(skill.failure)}</div>` : ''}
        ${skill.automaton ? '' : '<div class="muted">modes as entered (this run recorded no automaton)</div>'}
      </div>
      ${[...byPath].map(([path, ms]) => `
        <div class="automaton"><div class="path">${esc(path)}</div>
          <div class="modes">${ms.map((m) => `<span class="mode kind-${esc(m.kind)}" data-path="${esc(path)}" data-mode="${esc(m.name)}">${esc(m.name)}</span>`).join('')}</div>
        </div>`).join('')}
      ${skill.automaton ? `<details class="outline"><summary>all edges of ${esc(skill.automaton.name)}</summary><ul>${
        skill.automaton.edges.map((e) => `<li class="${edges.some((f) => f.edge === e.edge && f.mode === e.from) ? 'taken' : ''}">${esc(e.from)} → ${esc(e.to)} <b>${esc(e.edge)}</b> <code>${esc(e.guard)}</code></li>`).join('')}</ul></details>` : ''}
      <table class="edges"><thead><tr><th>t [s]</th><th>automaton</th><th>edge</th><th>guard</th><th>values read</th></tr></thead>
      <tbody>${edges.map((e, i) => `<tr data-edge="${i}">
        <td>${e.t.toFixed(3)}</td><td>${esc(e.path)}</td>
        <td>${esc(e.mode)} → ${esc(e.to)}<br><b>${esc(e.edge)}</b></td>
        <td><code>${esc(e.guard)}</code></td>
        <td>${Object.entries(e.values || {}).map(([k, v]) => `${esc(k)} = ${esc(v)}`).join('<br>')}</td></tr>`).join('')}
      </tbody></table>`;
    this.rows = [...c.querySelectorAll('tr[data-edge]')];
    this.edges = edges;
    this.rows.forEach((r, i) => r.addEventListener('click', () => this.onSeek(edges[i].t)));
    this.setTime(this.t ?? skill.t0);
  }

  setTime(t) {
    this.t = t;
    const skill = this.skill;
    if (!skill) return;
    const inside = t >= skill.t0 && t <= skill.t1;
    const active = inside ? activeModes(skill, t) : new Map();
    for (const el of this.container.querySelectorAll('.mode'))
      el.classList.toggle('active', active.get(el.dataset.path) === el.dataset.mode);
    const last = inside ? lastEdge(skill, t) : null;
    this.rows.forEach((r, i) => r.classList.toggle('fired', this.edges[i] === last));
  }
}
