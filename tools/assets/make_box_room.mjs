// Writes assets/box_room.glb: the accuracy tests' "spot light in a box room with a sphere occluder" as a
// glTF scene, for benchmarks that load files (tavs-profile sweep). A closed 6 x 4 x 6 room seen from
// inside (one primitive, inward faces), a UV sphere occluder, a spot light under the ceiling aimed down,
// a camera in a corner and a light fog. Deterministic output.
//   node tools/assets/make_box_room.mjs assets/box_room.glb
import { writeFileSync } from 'node:fs';

const out = process.argv[2] || 'assets/box_room.glb';
const meshes = [];

function addMesh(name, positions, normals, indices, color) {
  meshes.push({ name, positions, normals, indices, color });
}

// Room [-3,3] x [0,4] x [-3,3], inward: each face's triangles counter-clockwise seen from inside.
{
  const lo = [-3, 0, -3], hi = [3, 4, 3];
  const P = [], N = [], I = [];
  const face = (a, b, c, d, n) => {
    const base = P.length / 3;
    for (const v of [a, b, c, d]) { P.push(...v); N.push(...n); }
    I.push(base, base + 1, base + 2, base, base + 2, base + 3);
  };
  const [x0, y0, z0] = lo, [x1, y1, z1] = hi;
  face([x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1], [0, 1, 0]);    // floor, normal up
  face([x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0], [0, -1, 0]);   // ceiling
  face([x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0], [0, 0, 1]);    // -Z wall
  face([x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1], [0, 0, -1]);   // +Z wall
  face([x0, y0, z0], [x0, y0, z1], [x0, y1, z1], [x0, y1, z0], [1, 0, 0]);    // -X wall
  face([x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1], [-1, 0, 0]);   // +X wall
  addMesh('Room', P, N, I, [0.75, 0.75, 0.72, 1]);
}
// Sphere r = 0.5 at the origin (placed by its node), 32 rings x 48 segments.
{
  const P = [], N = [], I = [], rings = 32, segs = 48, r = 0.5;
  for (let i = 0; i <= rings; ++i) {
    const th = Math.PI * i / rings;
    for (let j = 0; j <= segs; ++j) {
      const ph = 2 * Math.PI * j / segs;
      const n = [Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph)];
      P.push(...n.map((v) => v * r)); N.push(...n);
    }
  }
  for (let i = 0; i < rings; ++i)
    for (let j = 0; j < segs; ++j) {
      const a = i * (segs + 1) + j, b = a + segs + 1;
      I.push(a, a + 1, b, a + 1, b + 1, b);
    }
  addMesh('Sphere', P, N, I, [0.6, 0.5, 0.4, 1]);
}

// Rotation taking local -Z to `dir` (unit), with local +Y as close to world +Y (or +Z) as possible.
function lookQuat(dir) {
  const z = dir.map((v) => -v);
  let up = Math.abs(z[1]) > 0.99 ? [0, 0, 1] : [0, 1, 0];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => { const l = Math.hypot(...a); return a.map((v) => v / l); };
  const x = norm(cross(up, z)), y = cross(z, x);
  const m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]];
  const t = m[0][0] + m[1][1] + m[2][2];
  let q;
  if (t > 0) { const s = Math.sqrt(t + 1) * 2; q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]; }
  else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) { const s = Math.sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2; q = [s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]; }
  else if (m[1][1] > m[2][2]) { const s = Math.sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2; q = [(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]; }
  else { const s = Math.sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2; q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s]; }
  return q.map((v) => Math.round(v * 1e7) / 1e7 + 0);
}
const normalize = (a) => { const l = Math.hypot(...a); return a.map((v) => v / l); };

// Binary buffer: per mesh POSITION, NORMAL (float32 vec3), indices (uint32).
const chunks = [], bufferViews = [], accessors = [];
let offset = 0;
function pushView(array, target) {
  const bytes = Buffer.from(array.buffer);
  bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: bytes.length, target });
  chunks.push(bytes);
  offset += bytes.length;
  const pad = (4 - (offset % 4)) % 4;
  if (pad) { chunks.push(Buffer.alloc(pad)); offset += pad; }
  return bufferViews.length - 1;
}
const gltfMeshes = [], materials = [];
for (const m of meshes) {
  const pos = new Float32Array(m.positions), nrm = new Float32Array(m.normals), idx = new Uint32Array(m.indices);
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < pos.length; i += 3) for (let c = 0; c < 3; ++c) { min[c] = Math.min(min[c], pos[i + c]); max[c] = Math.max(max[c], pos[i + c]); }
  const pv = pushView(pos, 34962), nv = pushView(nrm, 34962), iv = pushView(idx, 34963);
  accessors.push({ bufferView: pv, componentType: 5126, count: pos.length / 3, type: 'VEC3', min, max });
  accessors.push({ bufferView: nv, componentType: 5126, count: nrm.length / 3, type: 'VEC3' });
  accessors.push({ bufferView: iv, componentType: 5125, count: idx.length, type: 'SCALAR' });
  materials.push({ name: m.name, pbrMetallicRoughness: { baseColorFactor: m.color, metallicFactor: 0, roughnessFactor: 1 } });
  const a = accessors.length - 3;
  gltfMeshes.push({ name: m.name, primitives: [{ attributes: { POSITION: a, NORMAL: a + 1 }, indices: a + 2, material: materials.length - 1 }] });
}
const lightPos = [0.3, 3.9, -0.2], lightDir = normalize([-0.05, -1, 0.02]);
const camPos = [2.4, 1.6, 2.7], camDir = normalize([-2.6, -0.2, -3.1]);
const json = {
  asset: { version: '2.0', generator: 'tavs make_box_room' },
  extensionsUsed: ['KHR_lights_punctual'],
  extensions: { KHR_lights_punctual: { lights: [{ type: 'spot', color: [1, 0.95, 0.85], intensity: 20, spot: { innerConeAngle: 0.4, outerConeAngle: 0.6 } }] } },
  scene: 0,
  scenes: [{ nodes: [0, 1, 2, 3], extras: { tavs: { medium: { sigma_a: 0.02, sigma_s: 0.08, g: 0.2 } } } }],
  nodes: [
    { name: 'Room', mesh: 0 },
    { name: 'Sphere', mesh: 1, translation: [-0.2, 2.2, 0.0] },
    { name: 'SpotLight', translation: lightPos, rotation: lookQuat(lightDir), extensions: { KHR_lights_punctual: { light: 0 } } },
    { name: 'Camera', translation: camPos, rotation: lookQuat(camDir), camera: 0 },
  ],
  cameras: [{ type: 'perspective', perspective: { yfov: 1.1, znear: 0.05, zfar: 30, aspectRatio: 1 } }],
  meshes: gltfMeshes, materials, accessors, bufferViews,
  buffers: [{ byteLength: offset }],
};
let jsonBytes = Buffer.from(JSON.stringify(json));
const jpad = (4 - (jsonBytes.length % 4)) % 4;
jsonBytes = Buffer.concat([jsonBytes, Buffer.alloc(jpad, 0x20)]);
const bin = Buffer.concat(chunks);
const header = Buffer.alloc(12), jh = Buffer.alloc(8), bh = Buffer.alloc(8);
const total = 12 + 8 + jsonBytes.length + 8 + bin.length;
header.writeUInt32LE(0x46546c67, 0); header.writeUInt32LE(2, 4); header.writeUInt32LE(total, 8);
jh.writeUInt32LE(jsonBytes.length, 0); jh.writeUInt32LE(0x4e4f534a, 4);
bh.writeUInt32LE(bin.length, 0); bh.writeUInt32LE(0x004e4942, 4);
writeFileSync(out, Buffer.concat([header, jh, jsonBytes, bh, bin]));
console.log(`wrote ${out}: ${meshes.map((m) => `${m.name} ${m.indices.length / 3} triangles`).join(', ')}, ${total} bytes`);
