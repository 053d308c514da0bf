// The subsystem types in the editor's state and the level the canvas shows: the
// diagram's top, or the inside of a type, reached by a path of instances
// (root > ctrl > position). A type is kept under the name the file gives it (its
// key, which the server finds it by) and carries its current name, which a rename
// changes; `isNew` marks one the file does not define yet.
import { blockOf } from './editing.js';

// The state's types from the server's view of the file: the wires inside include
// those into the type's own outports (an <outport from=...> is drawn as a wire).
export function definesOf(view) {
  const out = {};
  for (const [key, d] of Object.entries(view.defines)) {
    out[key] = {
      key, name: d.name, doc: d.doc || '', file: d.file,
      parameters: d.parameters.map(({ name, value, unit, doc }) => ({ name, value, unit, doc })),
      blocks: d.blocks,
      wires: [...d.wires.map(({ from, to }) => ({ from, to })),
              ...d.outports.filter((p) => p.from).map((p) => ({ from: p.from, to: [p.name] }))],
      inports: d.inports.map(({ name, unit, doc }) => ({ name, unit, doc })),
      outports: d.outports.map(({ name, unit, doc }) => ({ name, unit, doc })),
    };
  }
  return out;
}

// The types by their current names.
export function typesByName(state) {
  return Object.fromEntries(Object.values(state.defines).map((d) => [d.name, d]));
}

export const levelOf = (state, key) => (key ? state.defines[key] : state);

export function updateLevel(state, key, change) {
  if (!key) return change(state);
  return { ...state, defines: { ...state.defines, [key]: change(state.defines[key]) } };
}

// The level a path of instance names leads to: {key ("" at the top), trail:
// [{name, type, key}]}; the walk stops where the path no longer leads anywhere.
export function resolvePath(state, path) {
  const types = typesByName(state);
  let level = state, key = '';
  const trail = [];
  for (const name of path) {
    const b = level.blocks.find((x) => x.name === name && x.kind === 'subsystem');
    const def = b && types[b.type];
    if (!def) break;
    trail.push({ name, type: def.name, key: def.key });
    level = def;
    key = def.key;
  }
  return { key, trail };
}

// The type's own ports, as graph.js's endpoint() takes them.
export function ownPortsOf(level) {
  return level.inports ? { inputs: level.inports.map((p) => p.name), outputs: level.outports.map((p) => p.name) } : null;
}

// How many instances of type `name` the flattened diagram has (nested ones counted
// through every instance of the type that holds them).
export function countInstances(state, name) {
  const types = typesByName(state);
  const count = (level, depth) => {
    if (depth > 50) return 0;  // a type inside itself: the loader reports it
    let n = 0;
    for (const b of level.blocks) {
      if (b.kind !== 'subsystem') continue;
      if (b.type === name) n += 1;
      else if (types[b.type]) n += count(types[b.type], depth + 1);
    }
    return n;
  };
  return count(state, 0);
}

// Every level: [key, level] with "" for the top.
const allLevels = (state) => [['', state], ...Object.entries(state.defines)];

// Renames type `key`, and every instance of it at every level.
export function renameType(state, key, name) {
  const old = state.defines[key].name;
  let next = { ...state, defines: { ...state.defines, [key]: { ...state.defines[key], name } } };
  for (const [k] of allLevels(next))
    next = updateLevel(next, k, (level) => ({
      ...level,
      blocks: level.blocks.map((b) => (b.kind === 'subsystem' && b.type === old ? { ...b, type: name } : b)),
    }));
  return next;
}

const renameEnd = (spec, from, to) => (spec === from ? to : spec);

// Renames (to a non-empty name) or removes (to "") an inport or outport (`side`:
// "inports" or "outports") of type `key`: the wires inside and at every instance,
// and the logs of instance outputs, follow.
export function changePort(state, key, side, oldName, newName) {
  const def = state.defines[key];
  const isIn = side === 'inports';
  const ports = newName ? def[side].map((p) => (p.name === oldName ? { ...p, name: newName } : p))
                        : def[side].filter((p) => p.name !== oldName);
  const fix = (wires, from, to) => wires
    .map((w) => {
      if (isIn) return { from: w.from, to: w.to.map((t) => renameEnd(t, from, to)).filter(Boolean) };
      return { from: renameEnd(w.from, from, to), to: w.to };
    })
    .filter((w) => w.from && w.to.length > 0);
  let next = updateLevel(state, key, (level) => ({
    ...level, [side]: ports,
    wires: isIn ? fixSource(level.wires, oldName, newName) : fixTargets(level.wires, oldName, newName),
  }));
  for (const [k, level] of allLevels(next))
    for (const b of level.blocks.filter((x) => x.kind === 'subsystem' && x.type === def.name)) {
      const from = `${b.name}.${oldName}`, to = newName ? `${b.name}.${newName}` : '';
      next = updateLevel(next, k, (l) => ({ ...l, wires: fix(l.wires, from, to) }));
      if (!k && !isIn)
        next = { ...next, logs: next.logs.map((g) => (g.signal === from ? { ...g, signal: to } : g)).filter((g) => g.signal) };
    }
  return next;
}

// Inside a type, its inport `name` is a wire source by its bare name...
function fixSource(wires, name, to) {
  return wires.map((w) => (w.from === name ? { ...w, from: to } : w)).filter((w) => w.from);
}
// ...and its outport a wire target.
function fixTargets(wires, name, to) {
  return wires.map((w) => ({ ...w, to: w.to.map((t) => (t === name ? to : t)).filter(Boolean) }))
    .filter((w) => w.to.length > 0);
}

// A type name no type and no block type has yet: Subsystem1, Subsystem2...
export function uniqueTypeName(state, palette, stem = 'Subsystem') {
  const taken = new Set([...Object.values(state.defines).map((d) => d.name), ...Object.keys(state.defines),
                         ...palette.map((t) => t.type)]);
  for (let n = 1; ; ++n) if (!taken.has(stem + n)) return stem + n;
}

export function addType(state, def) {
  return { ...state, defines: { ...state.defines, [def.key]: def } };
}

export function emptyType(name, file) {
  return { key: name, name, doc: '', file, isNew: true, parameters: [], blocks: [], wires: [], inports: [], outports: [] };
}

// What the server's edits take for a type (tools/serve/edit_session.h).
export function defineEdits(d) {
  const outs = new Set(d.outports.map((p) => p.name));
  const from = {};
  const wires = [];
  for (const w of d.wires) {
    const inner = w.to.filter((t) => !outs.has(t));
    for (const t of w.to) if (outs.has(t)) from[t] = w.from;
    if (inner.length) wires.push({ from: w.from, to: inner });
  }
  return {
    name: d.key, ...(d.name !== d.key ? { rename: d.name } : {}), doc: d.doc,
    parameters: d.parameters.map(({ name, value, unit, doc }) => ({ name, value, unit: unit || '', doc: doc || '' })),
    blocks: d.blocks.map(({ name, type, kind, params, x, y }) => ({ name, type, kind, params, x, y })),
    wires,
    inports: d.inports.map(({ name, unit, doc }) => ({ name, unit: unit || '', doc: doc || '' })),
    outports: d.outports.map(({ name, unit, doc }) => ({ name, unit: unit || '', doc: doc || '', ...(from[name] ? { from: from[name] } : {}) })),
  };
}

// After a save the file names each type by its current name.
export function rekeyed(state) {
  const defines = {};
  for (const d of Object.values(state.defines)) defines[d.name] = { ...d, key: d.name, isNew: false };
  return { ...state, defines };
}

// The outputs of the top level a <log> can name: "block.port" for every output of
// every block and instance.
export function signalsOf(state, portsOf) {
  const out = [];
  for (const b of state.blocks) for (const p of portsOf(b).outputs) out.push(`${b.name}.${p.name}`);
  return out;
}

export { blockOf };
