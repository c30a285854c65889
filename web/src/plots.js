// The wrist forces and torques of both arms against sim time (wrench.csv's applied wrench: in
// each tool frame, bias and payload removed, what the guards read), the MP's phases shaded
// behind them (the paper's Fig. 6), the cursor at the page's time; a click seeks there.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { stageColour } from './timeline.js';

const COMPONENT_COLOURS = { x: '#d62828', y: '#2a9d8f', z: '#264653' };

function seriesFor(wrench, kind) {
  const series = [{ label: 't [s]', value: (u, v) => (v == null ? '—' : v.toFixed(3)) }];
  const data = [wrench.column('t_s')];
  for (const arm of ['arm1', 'arm2'])
    for (const c of ['x', 'y', 'z']) {
      const name = `${arm}_applied_${kind}${c}`;
      const col = wrench.column(name);
      if (!col) continue;
      series.push({
        label: `${arm} ${kind}${c}`, stroke: COMPONENT_COLOURS[c], width: 1.2,
        dash: arm === 'arm2' ? [5, 3] : undefined,
        value: (u, v) => (v == null ? '—' : v.toFixed(kind === 'f' ? 2 : 3)),
      });
      data.push(col);
    }
  return { series, data };
}

export class WrenchPlots {
  constructor(container, wrench, phases, { onSeek }) {
    container.innerHTML = '';
    this.plots = [];
    this.times = wrench.column('t_s');
    const shade = (u) => {
      const { ctx } = u;
      const { top, height } = u.bbox;
      ctx.save();
      for (const p of phases) {
        const x0 = u.valToPos(p.t0, 'x', true);
        const x1 = u.valToPos(p.t1, 'x', true);
        ctx.globalAlpha = 0.35;
        ctx.fillStyle = stageColour(p.stage);
        ctx.fillRect(x0, top, Math.max(1, x1 - x0), height);
      }
      ctx.restore();
    };
    for (const [kind, title, unit] of [['f', 'force', 'N'], ['t', 'torque', 'N m']]) {
      const { series, data } = seriesFor(wrench, kind);
      const el = document.createElement('div');
      el.className = 'plot';
      el.dataset.kind = kind;
      container.appendChild(el);
      const u = new uPlot({
        title: `${title} [${unit}] — arm1 solid, arm2 dashed`,
        width: Math.max(400, container.clientWidth - 10), height: 200,
        scales: { x: { time: false } },
        series,
        axes: [{ label: 't [s]' }, { label: unit }],
        cursor: { drag: { x: true, y: false }, sync: { key: 'wrench' } },
        hooks: { drawClear: [shade] },
      }, data, el);
      u.over.addEventListener('click', () => {
        if (u.cursor.left >= 0) onSeek(u.posToVal(u.cursor.left, 'x'));
      });
      this.plots.push(u);
    }
    new ResizeObserver(() => {
      for (const u of this.plots) u.setSize({ width: Math.max(400, container.clientWidth - 10), height: 200 });
    }).observe(container);
  }

  setTime(t) {
    for (const u of this.plots) {
      const left = u.valToPos(t, 'x');
      if (Number.isFinite(left)) u.setCursor({ left, top: u.cursor.top >= 0 ? u.cursor.top : 10 });
    }
  }
}
