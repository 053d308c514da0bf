// From the editor's state (the top level as it will be saved) and the server's view
// of the file (subsystem types, ports) to the nodes and edges React Flow draws.
// Node ids: a top-level block or subsystem by its name; inside an expanded
// subsystem S, "S/child", and its own ports "S/@in:u" and "S/@out:y".

export const NODE_WIDTH = 170;
const PORT_PITCH = 20;
const HEADER = 34;

export function nodeHeight(ports) {
  const n = Math.max(ports.inputs.length, ports.outputs.length, 1);
  return HEADER + n * PORT_PITCH;
}

export function handleTop(index) {
  return HEADER + index * PORT_PITCH + PORT_PITCH / 2;
}

const none = { inputs: [], outputs: [] };

// The ports of a block ({name, unit} lists): a block's from the server (or the
// palette for a new one), a subsystem's from its <define>.
export function portsOf(block, view, palette) {
  if (block.kind === 'subsystem') {
    const def = view.defines[block.type];
    if (!def) return none;
    return {
      inputs: def.inports.map((p) => ({ name: p.name, unit: p.unit })),
      outputs: def.outports.map((p) => ({ name: p.name, unit: p.unit })),
    };
  }
  if (block.ports) return block.ports;
  const type = palette.find((t) => t.type === block.type);
  return (type && type.ports) || none;
}

// "a.p" -> {node: "a", port: "p"}; "a" -> a's only port of that direction. Inside a
// define, a bare name may be one of its own ports (`own`: {inputs, outputs}).
export function endpoint(spec, isSource, portsByName, own) {
  const dot = spec.indexOf('.');
  if (dot >= 0) return { node: spec.slice(0, dot), port: spec.slice(dot + 1) };
  if (own) {
    if (isSource && own.inputs.includes(spec)) return { own: true, node: spec, port: spec };
    if (!isSource && own.outputs.includes(spec)) return { own: true, node: spec, port: spec };
  }
  const ports = portsByName[spec];
  if (!ports) return { node: spec, port: '' };
  const list = isSource ? ports.outputs : ports.inputs;
  return { node: spec, port: list.length === 1 ? list[0].name : '' };
}

function edgeId(from, to) {
  return `${from}->${to}`;
}

// One level (the top, or a define's inside) as nodes and edges. `prefix` is "" at the
// top, "S/" inside S; `own` the define's port names inside one.
export function levelGraph({ blocks, wires, prefix, own, view, palette, errors, positions, expanded, parentId }) {
  const portsByName = {};
  for (const b of blocks) portsByName[b.name] = portsOf(b, view, palette);
  const nodes = [];
  for (const b of blocks) {
    const id = prefix + b.name;
    const ports = portsByName[b.name];
    const position = positions[id] || { x: 0, y: 0 };
    const isOpen = b.kind === 'subsystem' && expanded[id];
    nodes.push({
      id,
      type: 'block',
      position,
      parentId,
      extent: parentId ? 'parent' : undefined,
      draggable: !parentId,
      deletable: !parentId,
      data: { block: b, ports, error: errors[id], path: id, open: !!isOpen, editable: !parentId },
      style: isOpen ? positions[`${id}#size`] : undefined,
    });
  }
  if (own) {
    own.inputs.forEach((name) =>
      nodes.push(portNode(`${prefix}@in:${name}`, name, 'inport', positions, parentId)));
    own.outputs.forEach((name) =>
      nodes.push(portNode(`${prefix}@out:${name}`, name, 'outport', positions, parentId)));
  }
  const edges = [];
  for (const w of wires) {
    const from = endpoint(w.from, true, portsByName, own);
    for (const target of w.to) {
      const to = endpoint(target, false, portsByName, own);
      edges.push({
        id: prefix + edgeId(w.from, target),
        source: from.own ? `${prefix}@in:${from.node}` : prefix + from.node,
        sourceHandle: from.own ? 'out:' + from.port : 'out:' + from.port,
        target: to.own ? `${prefix}@out:${to.node}` : prefix + to.node,
        targetHandle: 'in:' + to.port,
        deletable: !parentId,
        data: { from: w.from, to: target, editable: !parentId },
      });
    }
  }
  return { nodes, edges };
}

function portNode(id, name, kind, positions, parentId) {
  return {
    id,
    type: 'port',
    position: positions[id] || { x: 0, y: 0 },
    parentId,
    extent: parentId ? 'parent' : undefined,
    draggable: false,
    deletable: false,
    data: { name, kind, path: id },
  };
}

// A define's wires, with each <outport name="y" from="..."/> as a wire to y.
export function defineWires(def) {
  return [...def.wires, ...def.outports.filter((p) => p.from).map((p) => ({ from: p.from, to: [p.name] }))];
}

// The define's own port names, for endpoint().
export function ownPorts(def) {
  return { inputs: def.inports.map((p) => p.name), outputs: def.outports.map((p) => p.name) };
}

// The whole picture: the level shown (the top, or a type's inside with its own
// ports, `own`) and the inside of every expanded subsystem (to any depth), children
// after their parents as React Flow wants them.
export function buildGraph(state, view, palette, errors, positions, expanded, own) {
  const top = levelGraph({ blocks: state.blocks, wires: state.wires, prefix: '', own: own || undefined, view, palette,
                           errors, positions, expanded });
  const nodes = [...top.nodes], edges = [...top.edges];
  const open = (node) => {
    if (!node.data.open) return;
    const def = view.defines[node.data.block.type];
    if (!def) return;
    const inner = levelGraph({
      blocks: def.blocks, wires: defineWires(def), prefix: node.id + '/', own: ownPorts(def), view, palette,
      errors, positions, expanded, parentId: node.id,
    });
    nodes.push(...inner.nodes);
    edges.push(...inner.edges);
    inner.nodes.forEach(open);
  };
  top.nodes.forEach(open);
  return { nodes, edges };
}
