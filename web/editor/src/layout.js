// Positions for what the file does not place: ELK's layered layout, left to right
// along the signal flow, with each block's ports in their declared order on its
// sides (inputs west, outputs east). An expanded subsystem is laid out inside first,
// and its frame then takes the room its inside needs.
import ELK from 'elkjs/lib/elk.bundled.js';
import { NODE_WIDTH, nodeHeight, portsOf, endpoint, ownPorts, defineWires } from './graph.js';

const elk = new ELK();
const PORT_NODE = { width: 70, height: 26 };
const FRAME_PADDING = { top: 46, side: 24 };

const options = {
  'elk.algorithm': 'layered',
  'elk.direction': 'RIGHT',
  'elk.edgeRouting': 'ORTHOGONAL',
  'elk.layered.spacing.nodeNodeBetweenLayers': '70',
  'elk.spacing.nodeNode': '36',
};

function elkNode(id, size, ports) {
  return {
    id,
    width: size.width,
    height: size.height,
    layoutOptions: { 'elk.portConstraints': 'FIXED_ORDER' },
    ports: [
      ...ports.inputs.map((p) => ({ id: `${id}::in:${p.name}`, layoutOptions: { 'elk.port.side': 'WEST' } })),
      ...ports.outputs.map((p) => ({ id: `${id}::out:${p.name}`, layoutOptions: { 'elk.port.side': 'EAST' } })),
    ],
  };
}

// Lays out one level; fills `positions` (by node id) and returns the level's size.
async function layoutLevel({ blocks, wires, prefix, own, view, palette, expanded, positions }) {
  const children = [];
  const portsByName = {};
  for (const b of blocks) {
    const id = prefix + b.name;
    const ports = portsOf(b, view, palette);
    portsByName[b.name] = ports;
    let size = { width: NODE_WIDTH, height: nodeHeight(ports) };
    const def = b.kind === 'subsystem' && expanded[id] ? view.defines[b.type] : null;
    if (def) {
      const inner = await layoutLevel({
        blocks: def.blocks, wires: defineWires(def), prefix: id + '/', own: ownPorts(def), view, palette, expanded, positions,
      });
      size = { width: Math.max(NODE_WIDTH, inner.width + 2 * FRAME_PADDING.side), height: inner.height + FRAME_PADDING.top + FRAME_PADDING.side };
      positions[`${id}#size`] = size;
    }
    children.push(elkNode(id, size, ports));
  }
  if (own) {
    own.inputs.forEach((name) => children.push(elkNode(`${prefix}@in:${name}`, PORT_NODE, { inputs: [], outputs: [{ name }] })));
    own.outputs.forEach((name) => children.push(elkNode(`${prefix}@out:${name}`, PORT_NODE, { inputs: [{ name }], outputs: [] })));
  }
  const ids = new Set(children.map((c) => c.id));
  const edges = [];
  for (const w of wires) {
    const from = endpoint(w.from, true, portsByName, own);
    for (const target of w.to) {
      const to = endpoint(target, false, portsByName, own);
      const source = from.own ? `${prefix}@in:${from.node}` : prefix + from.node;
      const sink = to.own ? `${prefix}@out:${to.node}` : prefix + to.node;
      if (!ids.has(source) || !ids.has(sink)) continue;
      const sourcePort = `${source}::out:${from.port}`, sinkPort = `${sink}::in:${to.port}`;
      const known = (node, port) => children.find((c) => c.id === node).ports.some((p) => p.id === port);
      edges.push({
        id: `${source}->${sink}#${edges.length}`,
        sources: [known(source, sourcePort) ? sourcePort : source],
        targets: [known(sink, sinkPort) ? sinkPort : sink],
      });
    }
  }
  const result = await elk.layout({ id: prefix || '__top__', layoutOptions: options, children, edges });
  const offset = prefix ? { x: FRAME_PADDING.side, y: FRAME_PADDING.top } : { x: 0, y: 0 };
  for (const c of result.children) positions[c.id] = { x: c.x + offset.x, y: c.y + offset.y };
  return { width: result.width || 0, height: result.height || 0 };
}

// Positions by node id, from ELK, then the file's own x/y where it has them.
export async function layoutDiagram(state, view, palette, expanded, own) {
  const positions = {};
  await layoutLevel({ blocks: state.blocks, wires: state.wires, prefix: '', own: own || undefined, view, palette, expanded,
                      positions });
  for (const b of state.blocks)
    if (typeof b.x === 'number' && typeof b.y === 'number') positions[b.name] = { x: b.x, y: b.y };
  return positions;
}
