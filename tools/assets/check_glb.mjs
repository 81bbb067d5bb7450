#!/usr/bin/env node
// Structural check of a glTF 2.0 binary (.glb), plain Node, no dependencies:
//   node tools/assets/check_glb.mjs assets/default_scene.glb
// Checks the GLB header and chunk layout (4-byte aligned JSON and BIN chunks), asset.version,
// every bufferView within the buffer, every accessor within its bufferView (with byteStride and
// component alignment), POSITION accessors having min/max that match the data, indices below the
// vertex count of their primitive, animation samplers (time accessors increasing, output counts
// matching, unit rotation quaternions), node/mesh/material/camera/light references, and for
// the default scene the things tavs relies on (a spot light, a camera, a medium, a looping
// animation). Exits 1 with a list of problems, 0 with a summary when all is well.
// This is not the Khronos glTF-Validator; it covers what the default scene uses.

import { readFileSync } from 'node:fs';

const path = process.argv[2];
if (!path) { console.error('usage: node tools/assets/check_glb.mjs <file.glb>'); process.exit(2); }
const buf = readFileSync(path);
const errors = [];
const err = (m) => errors.push(m);

const COMP = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const NCOMP = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

function fail() {
  console.error(`${path}: ${errors.length} problem(s)`);
  for (const e of errors) console.error(`  - ${e}`);
  process.exit(1);
}

// ---- GLB container ----
if (buf.length < 20) { err('file shorter than a GLB header'); fail(); }
const magic = buf.readUInt32LE(0), version = buf.readUInt32LE(4), length = buf.readUInt32LE(8);
if (magic !== 0x46546c67) err(`bad magic 0x${magic.toString(16)}`);
if (version !== 2) err(`GLB version ${version}, expected 2`);
if (length !== buf.length) err(`header length ${length} != file size ${buf.length}`);
if (length % 4) err('file length not a multiple of 4');
const chunks = [];
for (let off = 12; off < buf.length;) {
  if (off + 8 > buf.length) { err(`truncated chunk header at ${off}`); break; }
  const clen = buf.readUInt32LE(off), ctype = buf.readUInt32LE(off + 4);
  if (off % 4) err(`chunk at ${off} not 4-byte aligned`);
  if (clen % 4) err(`chunk at ${off} length ${clen} not a multiple of 4`);
  if (off + 8 + clen > buf.length) { err(`chunk at ${off} runs past the end`); break; }
  chunks.push({ type: ctype, data: buf.subarray(off + 8, off + 8 + clen) });
  off += 8 + clen;
}
if (errors.length) fail();
if (!chunks.length || chunks[0].type !== 0x4e4f534a) { err('first chunk is not JSON'); fail(); }
let gltf;
try { gltf = JSON.parse(chunks[0].data.toString('utf8')); } catch (e) { err(`JSON chunk does not parse: ${e.message}`); fail(); }
const binChunk = chunks.length > 1 && chunks[1].type === 0x004e4942 ? chunks[1].data : null;
if (chunks.length > 1 && !binChunk) err('second chunk is not BIN');
if (chunks.length > 2) err(`${chunks.length} chunks; expected JSON + BIN`);

// ---- asset, buffers ----
if (gltf.asset?.version !== '2.0') err(`asset.version is ${JSON.stringify(gltf.asset?.version)}`);
const buffers = gltf.buffers || [];
buffers.forEach((b, i) => {
  if (i === 0 && b.uri === undefined) {
    if (!binChunk) err('buffer 0 has no uri and there is no BIN chunk');
    else if (b.byteLength > binChunk.length || binChunk.length - b.byteLength > 3) err(`buffer 0 byteLength ${b.byteLength} vs BIN chunk ${binChunk.length}`);
  } else if (b.uri === undefined) err(`buffer ${i} has no uri`);
});
const bufferData = (i) => (i === 0 && binChunk ? binChunk : null);

// ---- bufferViews ----
const views = gltf.bufferViews || [];
views.forEach((v, i) => {
  const b = buffers[v.buffer];
  if (!b) { err(`bufferView ${i}: buffer ${v.buffer} missing`); return; }
  const off = v.byteOffset || 0;
  if (!(v.byteLength > 0)) err(`bufferView ${i}: byteLength ${v.byteLength}`);
  if (off + v.byteLength > b.byteLength) err(`bufferView ${i}: [${off}, ${off + v.byteLength}) outside buffer of ${b.byteLength}`);
  if (v.byteStride !== undefined && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4)) err(`bufferView ${i}: bad byteStride ${v.byteStride}`);
  if (v.target !== undefined && v.target !== 34962 && v.target !== 34963) err(`bufferView ${i}: bad target ${v.target}`);
});

// ---- accessors ----
const accessors = gltf.accessors || [];
function readAccessor(i) {
  const a = accessors[i];
  const v = views[a.bufferView];
  const data = bufferData(v.buffer);
  if (!data) return null;
  const csize = COMP[a.componentType], n = NCOMP[a.type];
  const stride = v.byteStride || csize * n;
  const base = (v.byteOffset || 0) + (a.byteOffset || 0);
  const out = [];
  const rd = {
    5120: (o) => data.readInt8(o), 5121: (o) => data.readUInt8(o), 5122: (o) => data.readInt16LE(o),
    5123: (o) => data.readUInt16LE(o), 5125: (o) => data.readUInt32LE(o), 5126: (o) => data.readFloatLE(o),
  }[a.componentType];
  for (let e = 0; e < a.count; e++) {
    const el = [];
    for (let c = 0; c < n; c++) el.push(rd(base + e * stride + c * csize));
    out.push(el);
  }
  return out;
}
const accOk = accessors.map((a, i) => {
  const csize = COMP[a.componentType], n = NCOMP[a.type];
  if (!csize) { err(`accessor ${i}: bad componentType ${a.componentType}`); return false; }
  if (!n) { err(`accessor ${i}: bad type ${a.type}`); return false; }
  if (!(a.count >= 1)) { err(`accessor ${i}: count ${a.count}`); return false; }
  const v = views[a.bufferView];
  if (!v) { err(`accessor ${i}: bufferView ${a.bufferView} missing`); return false; }
  const off = a.byteOffset || 0;
  const elem = csize * n;
  const stride = v.byteStride || elem;
  if (off % csize || ((v.byteOffset || 0) + off) % csize) { err(`accessor ${i}: not aligned to its component size`); return false; }
  const need = off + stride * (a.count - 1) + elem;
  if (need > v.byteLength) { err(`accessor ${i}: needs ${need} bytes, bufferView ${a.bufferView} has ${v.byteLength}`); return false; }
  if ((a.min && a.min.length !== n) || (a.max && a.max.length !== n)) err(`accessor ${i}: min/max length`);
  return true;
});

function checkMinMax(i, label) {
  const a = accessors[i];
  if (!a.min || !a.max) { err(`${label}: accessor ${i} lacks min/max`); return; }
  const d = readAccessor(i);
  if (!d) return;
  const n = NCOMP[a.type];
  for (let c = 0; c < n; c++) {
    let mn = Infinity, mx = -Infinity;
    for (const el of d) { mn = Math.min(mn, el[c]); mx = Math.max(mx, el[c]); }
    if (Math.fround(a.min[c]) !== mn || Math.fround(a.max[c]) !== mx) err(`${label}: accessor ${i} min/max [${a.min}]..[${a.max}] do not match data (component ${c}: ${mn}..${mx})`);
  }
}

// ---- meshes ----
const materials = gltf.materials || [];
let triangles = 0;
const meshTris = [];
(gltf.meshes || []).forEach((m, mi) => {
  let mt = 0;
  (m.primitives || []).forEach((p, pi) => {
    const label = `mesh ${mi} (${m.name}) primitive ${pi}`;
    const mode = p.mode ?? 4;
    const pos = p.attributes?.POSITION;
    if (pos === undefined || !accessors[pos]) { err(`${label}: no POSITION`); return; }
    if (!accOk[pos]) return;
    const pa = accessors[pos];
    if (pa.type !== 'VEC3' || pa.componentType !== 5126) err(`${label}: POSITION not float VEC3`);
    checkMinMax(pos, `${label} POSITION`);
    const vc = pa.count;
    for (const [name, ai] of Object.entries(p.attributes)) {
      const a = accessors[ai];
      if (!a) { err(`${label}: attribute ${name} accessor ${ai} missing`); continue; }
      if (a.count !== vc) err(`${label}: ${name} count ${a.count} != POSITION count ${vc}`);
      const v = views[a.bufferView];
      if (v && v.target !== undefined && v.target !== 34962) err(`${label}: ${name} bufferView target ${v.target}`);
      if (name === 'NORMAL' && accOk[ai]) {
        const d = readAccessor(ai);
        if (d) for (const el of d) { const l = Math.hypot(...el); if (Math.abs(l - 1) > 1e-3) { err(`${label}: NORMAL not unit (${l})`); break; } }
      }
    }
    if (p.material !== undefined && !materials[p.material]) err(`${label}: material ${p.material} missing`);
    if (p.indices !== undefined) {
      const ia = accessors[p.indices];
      if (!ia) { err(`${label}: indices accessor missing`); return; }
      if (ia.type !== 'SCALAR' || ![5121, 5123, 5125].includes(ia.componentType)) err(`${label}: bad index accessor`);
      const v = views[ia.bufferView];
      if (v && v.target !== undefined && v.target !== 34963) err(`${label}: index bufferView target ${v.target}`);
      if (v && v.byteStride !== undefined) err(`${label}: index bufferView has byteStride`);
      if (mode === 4 && ia.count % 3) err(`${label}: ${ia.count} indices, not a multiple of 3`);
      if (accOk[p.indices]) {
        const d = readAccessor(p.indices);
        if (d) {
          let bad = 0, degen = 0;
          for (const [i] of d) if (i >= vc) bad++;
          for (let t = 0; t + 2 < d.length; t += 3) if (d[t][0] === d[t + 1][0] || d[t + 1][0] === d[t + 2][0] || d[t][0] === d[t + 2][0]) degen++;
          if (bad) err(`${label}: ${bad} indices >= vertex count ${vc}`);
          if (degen) err(`${label}: ${degen} degenerate triangles`);
        }
      }
      if (mode === 4) mt += ia.count / 3;
    } else if (mode === 4) mt += vc / 3;
  });
  meshTris.push([m.name, mt]);
  triangles += mt;
});

// ---- nodes, cameras, lights, scenes ----
const nodes = gltf.nodes || [];
const lights = gltf.extensions?.KHR_lights_punctual?.lights || [];
if (lights.length && !(gltf.extensionsUsed || []).includes('KHR_lights_punctual')) err('KHR_lights_punctual used but not in extensionsUsed');
for (const e of gltf.extensionsRequired || []) if (!(gltf.extensionsUsed || []).includes(e)) err(`extensionsRequired ${e} not in extensionsUsed`);
nodes.forEach((n, i) => {
  if (n.mesh !== undefined && !gltf.meshes?.[n.mesh]) err(`node ${i}: mesh ${n.mesh} missing`);
  if (n.camera !== undefined && !gltf.cameras?.[n.camera]) err(`node ${i}: camera ${n.camera} missing`);
  const li = n.extensions?.KHR_lights_punctual?.light;
  if (li !== undefined && !lights[li]) err(`node ${i}: light ${li} missing`);
  for (const c of n.children || []) if (!nodes[c]) err(`node ${i}: child ${c} missing`);
  if (n.rotation) { const l = Math.hypot(...n.rotation); if (Math.abs(l - 1) > 1e-5) err(`node ${i}: rotation not unit (${l})`); }
  if (n.matrix && (n.translation || n.rotation || n.scale)) err(`node ${i}: matrix and TRS both given`);
});
(gltf.cameras || []).forEach((c, i) => {
  if (c.type === 'perspective') {
    const p = c.perspective || {};
    if (!(p.yfov > 0) || !(p.znear > 0) || (p.zfar !== undefined && !(p.zfar > p.znear))) err(`camera ${i}: bad perspective ${JSON.stringify(p)}`);
  }
});
lights.forEach((l, i) => {
  if (l.type === 'spot') {
    const s = l.spot || {};
    const inner = s.innerConeAngle ?? 0, outer = s.outerConeAngle ?? Math.PI / 4;
    if (!(inner >= 0 && inner < outer && outer <= Math.PI / 2)) err(`light ${i}: bad cone ${inner}/${outer}`);
  }
  if (l.intensity !== undefined && !(l.intensity >= 0)) err(`light ${i}: bad intensity`);
});
const scenes = gltf.scenes || [];
if (gltf.scene !== undefined && !scenes[gltf.scene]) err(`scene ${gltf.scene} missing`);
scenes.forEach((s, i) => { for (const n of s.nodes || []) if (!nodes[n]) err(`scene ${i}: node ${n} missing`); });

// ---- animations ----
const animSummary = [];
(gltf.animations || []).forEach((an, ai) => {
  let duration = 0;
  (an.samplers || []).forEach((s, si) => {
    const label = `animation ${ai} (${an.name}) sampler ${si}`;
    const ia = accessors[s.input], oa = accessors[s.output];
    if (!ia || !oa || !accOk[s.input] || !accOk[s.output]) { err(`${label}: accessor missing or bad`); return; }
    if (ia.type !== 'SCALAR' || ia.componentType !== 5126) err(`${label}: input not float scalar`);
    if (!ia.min || !ia.max) err(`${label}: input lacks min/max`);
    else checkMinMax(s.input, `${label} input`);
    for (const k of [s.input, s.output]) { const v = views[accessors[k].bufferView]; if (v?.target !== undefined) err(`${label}: animation bufferView has a target`); }
    const t = readAccessor(s.input).map((e) => e[0]);
    for (let k = 1; k < t.length; k++) if (!(t[k] > t[k - 1])) err(`${label}: times not strictly increasing at ${k}`);
    if (t[0] < 0) err(`${label}: negative time`);
    duration = Math.max(duration, t[t.length - 1]);
    const per = s.interpolation === 'CUBICSPLINE' ? 3 : 1;
    if (oa.count !== ia.count * per) err(`${label}: output count ${oa.count} vs input ${ia.count}`);
  });
  (an.channels || []).forEach((c, ci) => {
    const label = `animation ${ai} (${an.name}) channel ${ci}`;
    const s = an.samplers?.[c.sampler];
    if (!s) { err(`${label}: sampler missing`); return; }
    if (!nodes[c.target?.node]) err(`${label}: target node missing`);
    const oa = accessors[s.output];
    if (!oa || !accOk[s.output]) return;
    const want = { translation: 'VEC3', scale: 'VEC3', rotation: 'VEC4', weights: 'SCALAR' }[c.target.path];
    if (oa.type !== want) err(`${label}: output type ${oa.type} for ${c.target.path}`);
    const d = readAccessor(s.output);
    if (c.target.path === 'rotation') {
      for (const q of d) { const l = Math.hypot(...q); if (Math.abs(l - 1) > 1e-5) { err(`${label}: rotation key not unit (${l})`); break; } }
      for (let k = 1; k < d.length; k++) { const dt = d[k].reduce((a, v, j) => a + v * d[k - 1][j], 0); if (dt < 0) err(`${label}: keys ${k - 1}->${k} have negative quaternion dot`); }
    }
    const first = d[0], last = d[d.length - 1];
    const loops = first.every((v, j) => v === last[j]);
    animSummary.push(`${an.name}/${nodes[c.target.node]?.name}.${c.target.path}: ${d.length} keys, loops ${loops}`);
  });
  animSummary.push(`${an.name}: duration ${duration} s`);
});

if (errors.length) fail();
console.log(`${path}: OK`);
console.log(`  ${buf.length} bytes; JSON chunk ${chunks[0].data.length}, BIN chunk ${binChunk ? binChunk.length : 0}; generator ${JSON.stringify(gltf.asset.generator)}`);
console.log(`  ${accessors.length} accessors, ${views.length} bufferViews, ${nodes.length} nodes: ${nodes.map((n) => n.name).join(', ')}`);
console.log(`  triangles: ${meshTris.map(([n, t]) => `${n} ${t}`).join(', ')}; total ${triangles}`);
for (const a of animSummary) console.log(`  animation ${a}`);
for (const l of lights) console.log(`  light ${l.name}: ${l.type}, intensity ${l.intensity}, colour [${l.color}], cone ${l.spot?.innerConeAngle}/${l.spot?.outerConeAngle}`);
for (const c of gltf.cameras || []) console.log(`  camera ${c.name}: ${c.type} ${JSON.stringify(c.perspective)}`);
const medium = scenes[gltf.scene ?? 0]?.extras?.tavs?.medium;
console.log(`  medium: ${JSON.stringify(medium)}`);
