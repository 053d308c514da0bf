// "Group into subsystem" (Simulink's Create Subsystem from Selection): the selected
// blocks of a level become a new subsystem type and one instance of it in their
// place. A wire into the selection becomes an inport of the type (one per source),
// a wire out of it an outport (one per source); wires within stay inside. The
// level's parameters the blocks use become parameters of the type, passed by the
// instance, so the type reads the same values; a logged signal of a grouped block is
// logged through a new outport under its old column name. The model computes the
// same numbers: only the blocks' names in the flattened model change.
import { blockOf, uniqueName } from './editing.js';
import { addType, emptyType, levelOf, uniqueTypeName, updateLevel } from './levels.js';

const identifiers = (text) => (String(text).match(/[A-Za-z_][A-Za-z0-9_]*/g) || []);

function addWire(wires, from, to) {
  const w = wires.find((x) => x.from === from);
  if (w) w.to.push(to);
  else wires.push({ from, to: [to] });
}

// A port name from a wire end: "plant.x" -> "plant_x", unique among `taken`.
function portName(spec, taken) {
  const stem = spec.replace(/[^A-Za-z0-9_]/g, '_').replace(/^([0-9])/, '_$1');
  let name = stem;
  for (let n = 2; taken.has(name); ++n) name = `${stem}${n}`;
  taken.add(name);
  return name;
}

// {state, instance} or {error}. `file` is the diagram's path (where the new type goes).
export function groupIntoSubsystem(state, key, names, palette, file) {
  const level = levelOf(state, key);
  const chosen = new Set(names.filter((n) => level.blocks.some((b) => b.name === n)));
  if (chosen.size === 0) return { error: 'select the blocks to group first' };
  const typeName = uniqueTypeName(state, palette);
  const instance = uniqueName(level, 'subsystem');
  const inside = (spec) => chosen.has(blockOf(spec));
  const taken = new Set([...chosen]);  // a port is not named as a block inside
  const inports = [], outports = [], inner = [], outer = [];
  const inportOf = new Map(), outportOf = new Map();
  const outportFor = (from) => {
    if (!outportOf.has(from)) {
      const p = portName(`${from}_out`, taken);
      outportOf.set(from, p);
      outports.push({ name: p, unit: '', doc: '' });
      addWire(inner, from, p);
    }
    return outportOf.get(from);
  };
  for (const w of level.wires)
    for (const t of w.to) {
      const fromIn = inside(w.from), toIn = inside(t);
      if (fromIn && toIn) addWire(inner, w.from, t);
      else if (!fromIn && !toIn) addWire(outer, w.from, t);
      else if (toIn) {
        if (!inportOf.has(w.from)) {
          const p = portName(w.from, taken);
          inportOf.set(w.from, p);
          inports.push({ name: p, unit: '', doc: '' });
          addWire(outer, w.from, `${instance}.${p}`);
        }
        addWire(inner, inportOf.get(w.from), t);
      } else {
        addWire(outer, `${instance}.${outportFor(w.from)}`, t);
      }
    }
  let logs = state.logs;
  if (!key)
    logs = state.logs.map((l) => (inside(l.signal)
      ? { ...l, signal: `${instance}.${outportFor(l.signal)}`, as: l.as || l.signal } : l));
  const moved = level.blocks.filter((b) => chosen.has(b.name));
  const used = new Set(moved.flatMap((b) => Object.values(b.params || {}).flatMap(identifiers)));
  const parameters = (level.parameters || []).filter((p) => used.has(p.name))
    .map(({ name, value, unit, doc }) => ({ name, value, unit: unit || '', doc: doc || '' }));
  const type = {
    ...emptyType(typeName, file), inports, outports, parameters,
    blocks: moved.map(({ x, y, ...b }) => b), wires: inner,
  };
  const placed = moved.filter((b) => typeof b.x === 'number');
  const at = (axis) => (placed.length ? Math.round(placed.reduce((s, b) => s + b[axis], 0) / placed.length) : undefined);
  const block = { name: instance, type: typeName, kind: 'subsystem',
                  params: Object.fromEntries(parameters.map((p) => [p.name, p.name])), x: at('x'), y: at('y') };
  let next = addType({ ...state, logs }, type);
  next = updateLevel(next, key, (l) => ({ ...l, blocks: [...l.blocks.filter((b) => !chosen.has(b.name)), block], wires: outer }));
  return { state: next, instance, type: typeName };
}
