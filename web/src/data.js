// The run directory as the page reads it: fetched from `bimanip view` (/run/<file>), parsed, and
// turned into the timeline's lanes and each skill's automaton events. Every failure names the file.

export class RunError extends Error {}

async function fetchText(file) {
  let res;
  try {
    res = await fetch(`run/${file}`, { cache: 'no-store' });
  } catch (e) {
    throw new RunError(`cannot fetch ${file}: ${e.message}`);
  }
  if (!res.ok) throw new RunError(`the run directory has no ${file} (HTTP ${res.status})`);
  return res.text();
}

export async function fetchJson(file) {
  const text = await fetchText(file);
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new RunError(`${file} is not valid JSON: ${e.message}`);
  }
}

export async function fetchJsonLines(file) {
  const text = await fetchText(file);
  const out = [];
  text.split('\n').forEach((line, i) => {
    if (!line.trim()) return;
    try {
      out.push(JSON.parse(line));
    } catch (e) {
      // A run that crashed may leave its last line torn; any other bad line is an error.
      if (i < text.split('\n').length - 2) throw new RunError(`${file} line ${i + 1}: ${e.message}`);
    }
  });
  return out;
}

// A numeric CSV with a header: {names, columns: Float64Array per column, rows}. `text` columns
// are kept as strings.
export async function fetchCsv(file, textColumns = []) {
  const text = await fetchText(file);
  const lines = text.split('\n').filter((l) => l.length > 0);
  if (lines.length < 2) throw new RunError(`${file} has no data rows`);
  const names = lines[0].split(',');
  let rows = lines.length - 1;
  // A torn last line (a run cut off mid-write) is dropped.
  if (lines[rows].split(',').length !== names.length) rows -= 1;
  const columns = names.map((n) => (textColumns.includes(n) ? new Array(rows) : new Float64Array(rows)));
  for (let r = 0; r < rows; ++r) {
    const cells = lines[r + 1].split(',');
    if (cells.length !== names.length)
      throw new RunError(`${file} line ${r + 2}: ${cells.length} values, the header names ${names.length}`);
    for (let c = 0; c < names.length; ++c)
      columns[c][r] = textColumns.includes(names[c]) ? cells[c] : Number(cells[c]);
  }
  return { names, columns, rows, column: (n) => columns[names.indexOf(n)] };
}

// Index of the last entry of the sorted `times` at or before t (0 if none).
export function indexAt(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

export const PROCESSES = [
  { id: 'mp', label: 'MP' },
  { id: 'ecp1', label: 'ECP arm1' },
  { id: 'ecp2', label: 'ECP arm2' },
  { id: 'vsp', label: 'VSP' },
];

// Lanes of the timeline from events.jsonl: the MP's stages and phases, each ECP's skills (with
// their automaton events), the VSP's readings.
export function buildTimeline(events, tEnd) {
  const stages = [];
  const phases = [];
  const skills = [];
  const senses = [];
  const open = { ecp1: null, ecp2: null };
  for (const e of events) {
    if (e.process === 'mp' && e.event === 'stage') {
      if (stages.length) stages[stages.length - 1].t1 = e.t;
      stages.push({ name: e.stage, t0: e.t, t1: tEnd });
    } else if (e.process === 'mp' && e.event === 'phase') {
      if (phases.length) phases[phases.length - 1].t1 = e.t;
      phases.push({ stage: e.stage, name: e.phase, t0: e.t, t1: tEnd });
    } else if (e.process === 'mp' && (e.event === 'done' || e.event === 'failure')) {
      if (phases.length) phases[phases.length - 1].t1 = e.t;
      if (stages.length) stages[stages.length - 1].t1 = e.t;
    } else if (e.process in open && e.event === 'skill_start') {
      const s = {
        process: e.process, id: e.id, skill: e.skill, label: e.label || '', t0: e.t, t1: tEnd,
        status: 'running', automaton: e.automaton || null, trace: [],
      };
      skills.push(s);
      open[e.process] = s;
    } else if (e.process in open && e.event === 'skill_end') {
      const s = open[e.process];
      if (s && s.id === e.id) {
        s.t1 = e.t;
        s.status = e.status;
        s.guard = e.guard;
        s.failure = e.failure;
        open[e.process] = null;
      } else {
        // A skill refused before it ran (bad parameters) has an end and no start of its own.
        skills.push({ process: e.process, id: e.id, skill: e.skill, label: e.label || '', t0: e.t, t1: e.t,
          status: e.status, guard: e.guard, failure: e.failure, automaton: null, trace: [] });
      }
    } else if (e.process in open && ['enter', 'exit', 'edge', 'halt', 'outcome'].includes(e.event)) {
      if (open[e.process]) open[e.process].trace.push(e);
    } else if (e.process === 'vsp' && e.event === 'sense') {
      senses.push({ t: e.t, camera: e.camera, job: e.job, ok: e.ok, detail: e.detail });
    }
  }
  return { stages, phases, skills, senses };
}

// The modes of a skill: from its automaton as recorded at its start, else those its trace
// entered (an older events.jsonl), each with the path of the automaton it belongs to.
export function skillModes(skill) {
  const modes = [];
  const seen = new Set();
  const add = (path, name, kind) => {
    const key = `${path}:${name}`;
    if (seen.has(key)) return;
    seen.add(key);
    modes.push({ path, name, kind });
  };
  const walk = (a, path) => {
    for (const m of a.modes) {
      add(path, m.name, m.kind);
      // A region's path, as the executor names it: parent path / mode / region automaton.
      (m.regions || []).forEach((r) => walk(r, `${path}/${m.name}/${r.name}`));
    }
  };
  if (skill.automaton) walk(skill.automaton, skill.automaton.name);
  for (const e of skill.trace) {
    if (e.event === 'enter') add(e.path, e.mode, '');
    if (e.event === 'edge' && e.to) add(e.path, e.to, '');
  }
  return modes;
}

// The modes active at t (one per automaton path: nested regions run beside their parent mode).
export function activeModes(skill, t) {
  const active = new Map();
  for (const e of skill.trace) {
    if (e.t > t) break;
    if (e.event === 'enter') active.set(e.path, e.mode);
    else if (e.event === 'exit' && active.get(e.path) === e.mode) active.delete(e.path);
  }
  return active;
}

// The last edge fired at or before t (the first one if t is before them all).
export function lastEdge(skill, t) {
  const edges = skill.trace.filter((e) => e.event === 'edge');
  let last = null;
  for (const e of edges) if (e.t <= t) last = e;
  return last || null;
}
