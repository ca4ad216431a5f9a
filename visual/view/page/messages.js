// The viewer's WebSocket messages (visual/view/view_messages.h, docs/viewer.md): the
// scene as JSON text, then its geometry and the poses as little-endian binary.

export const GEOMETRY_MESSAGE = 1;
export const POSE_MESSAGE = 2;
const POSE_HEADER_BYTES = 64;

export function messageKind(buffer) {
  return buffer.byteLength >= 4 ? new DataView(buffer).getUint32(0, true) : 0;
}

// Every drawn body's positions, normals and indices (in the description's order of
// bodies and sizes), then the floor grid's line vertices.
export function decodeGeometry(buffer, description) {
  const view = new DataView(buffer);
  let offset = 8;
  const floats = (count) => {
    const out = new Float32Array(count);
    for (let i = 0; i < count; ++i, offset += 4) out[i] = view.getFloat32(offset, true);
    return out;
  };
  const bodies = description.bodies.map((b) => {
    if (!b.rendered) return null;
    const positions = floats(3 * b.vertices);
    const normals = floats(3 * b.vertices);
    const indices = new Uint32Array(3 * b.triangles);
    for (let i = 0; i < indices.length; ++i, offset += 4) indices[i] = view.getUint32(offset, true);
    return { positions, normals, indices };
  });
  const grid = floats(3 * description.grid.vertices);
  if (offset !== buffer.byteLength) throw new Error(`geometry message of ${buffer.byteLength} bytes, expected ${offset}`);
  return { bodies, grid };
}

export function decodePose(buffer) {
  const view = new DataView(buffer);
  const bodies = view.getUint32(4, true), probes = view.getUint32(8, true);
  const joints = view.getUint32(12, true), contacts = view.getUint32(16, true);
  const expected = POSE_HEADER_BYTES + 8 * joints + 48 * bodies + 12 * probes + 32 * contacts;
  if (buffer.byteLength !== expected) throw new Error(`pose message of ${buffer.byteLength} bytes, expected ${expected}`);
  const pose = {
    t: view.getFloat64(24, true),
    realTimeFactor: view.getFloat64(32, true),
    states: view.getFloat64(40, true),
    session: view.getFloat64(48, true),
    publishedMs: view.getFloat64(56, true),
    q: [], bodies: [], probes: [], contacts: [],
  };
  let offset = POSE_HEADER_BYTES;
  const f32 = () => { const x = view.getFloat32(offset, true); offset += 4; return x; };
  for (let j = 0; j < joints; ++j, offset += 8) pose.q.push(view.getFloat64(offset, true));
  for (let b = 0; b < bodies; ++b) {
    const m = []; // column-major 3x4
    for (let k = 0; k < 12; ++k) m.push(f32());
    pose.bodies.push(m);
  }
  for (let p = 0; p < probes; ++p) pose.probes.push([f32(), f32(), f32()]);
  for (let c = 0; c < contacts; ++c)
    pose.contacts.push({ pair: f32(), point: [f32(), f32(), f32()], normal: [f32(), f32(), f32()], distance: f32() });
  return pose;
}
