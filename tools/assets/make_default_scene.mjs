#!/usr/bin/env node
// Builds tavs' bundled default scene, assets/default_scene.glb (glTF 2.0 binary), after the test
// scene of Lin et al. 2013, "Adaptive sampling approach for volumetric shadows in dynamic scenes":
// a closed box room lit by one spot light, the Stanford bunny, and a moving occluder (a tilted
// torus on an animated orbit) in a light homogeneous fog.
//
// Usage: node tools/assets/make_default_scene.mjs <bunny package dir or its index.js> <out.glb>
//
// The bunny comes from the npm package `bunny` (exports {positions, cells}), installed outside
// the repository; see tools/assets/README.md. Plain Node, no other dependencies. The output is
// deterministic: the same input gives the same bytes on every run.
//
// Conventions: metres, +Y up, right-handed, glTF's counter-clockwise front faces.

import { createRequire } from 'node:module';
import { existsSync, statSync, writeFileSync } from 'node:fs';
import { resolve, join } from 'node:path';

// ------------------------------------------------------------------------------------------------
// Scene parameters
// ------------------------------------------------------------------------------------------------
const ROOM_MIN = [-4.0, 0.0, -4.0];
const ROOM_MAX = [4.0, 5.0, 4.0];

const BUNNY_HEIGHT = 1.6;            // metres
const BUNNY_CENTER_XZ = [0.0, 0.0];  // footprint centre on the floor

const LIGHT_POS = [-2.5, 4.6, -2.0];
const LIGHT_TARGET = [0.0, 0.8, 0.0];  // mid-height of the bunny
const LIGHT_COLOR = [1.0, 0.9, 0.78];  // warm white
const LIGHT_INTENSITY = 70.0;          // candela: E = 70 / 4.8^2 ~ 3 lux at 4.8 m (the bunny is 5 m away)
const LIGHT_INNER = 0.35;              // radians
const LIGHT_OUTER = 0.55;

const CAMERA_POS = [2.4, 1.9, 3.8];       // inside the room, near the +Z wall
const CAMERA_TARGET = [-0.6, 1.75, -0.6];  // between the bunny and the light shaft
const CAMERA = { yfov: 0.9, znear: 0.05, zfar: 50.0, aspectRatio: 1.0 };

// Occluder: a torus (outer diameter 0.8 m) whose hole axis is tilted from +Y, so that spinning
// about Y opens and closes the hole as seen from the light.
const TORUS_R = 0.27;          // major radius (centre of the tube)
const TORUS_r = 0.13;          // tube radius: outer diameter 2 * (0.27 + 0.13) = 0.8 m
const TORUS_SEG_MAJOR = 48;
const TORUS_SEG_MINOR = 24;
const TORUS_TILT = 0.7;        // radians, hole axis tilted about X (baked into the mesh)

// Orbit: a loop of radius 1.2 m at height 2.8 m, centred on the point where the spot's axis
// crosses that height. The outer cone is ~1.4 m in radius there, but the light is only ~1.8 m
// away on the near side of the loop: at 1.2 m the torus centre stays inside the outer cone for the
// whole loop (at 1.5 m only about half of it), so its shadow always sweeps the floor and bunny.
const ORBIT_RADIUS = 1.2;
const ORBIT_HEIGHT = 2.8;
const ORBIT_KEYS = 12;         // distinct keys; a 13th closes the loop (equal to the first)
const ORBIT_DURATION = 4.0;    // seconds
const SPIN_TURNS = 2;          // turns about Y per loop. The closing key is written equal to the
                               // first; with an even number of turns that is also the continuous
                               // value (q(4*pi) = q(0), while q(2*pi) = -q(0)), so every key step
                               // (60 degrees) has a positive quaternion dot and the loop is clean
                               // even for a slerp that does not take the shortest path

const MEDIUM = { sigma_a: 0.01, sigma_s: 0.06, g: 0.3 };  // per metre

// ------------------------------------------------------------------------------------------------
// Small vector helpers
// ------------------------------------------------------------------------------------------------
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scl = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const len = (a) => Math.sqrt(dot(a, a));
const norm = (a) => scl(a, 1 / len(a));

// Quaternion (x, y, z, w) of a rotation matrix given by its columns.
function quatFromBasis(x, y, z) {
  const m00 = x[0], m10 = x[1], m20 = x[2];
  const m01 = y[0], m11 = y[1], m21 = y[2];
  const m02 = z[0], m12 = z[1], m22 = z[2];
  const tr = m00 + m11 + m22;
  let q;
  if (tr > 0) {
    const s = Math.sqrt(tr + 1.0) * 2;
    q = [(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s];
  } else if (m00 > m11 && m00 > m22) {
    const s = Math.sqrt(1.0 + m00 - m11 - m22) * 2;
    q = [0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s];
  } else if (m11 > m22) {
    const s = Math.sqrt(1.0 + m11 - m00 - m22) * 2;
    q = [(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s];
  } else {
    const s = Math.sqrt(1.0 + m22 - m00 - m11) * 2;
    q = [(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s];
  }
  if (q[3] < 0) q = q.map((c) => -c);
  const l = Math.hypot(...q);
  return q.map((c) => c / l);
}

// Rotation whose local -Z points from `eye` to `target`, local +Y as close to world +Y as possible
// (glTF cameras and spot lights both point down their local -Z).
function lookRotation(eye, target) {
  const f = norm(sub(target, eye));
  const z = scl(f, -1);
  const x = norm(cross([0, 1, 0], z));
  const y = cross(z, x);
  return quatFromBasis(x, y, z);
}

function rotateByQuat(q, v) {
  const [x, y, z, w] = q;
  const u = [x, y, z];
  const t = scl(cross(u, v), 2);
  return add(add(v, scl(t, w)), cross(u, t));
}

// Round to 6 decimals for the JSON (keeps the file readable; the value is what the file says).
const r6 = (v) => Math.round(v * 1e6) / 1e6 + 0;  // "+ 0" turns -0 into 0
const r6v = (a) => a.map(r6);

// ------------------------------------------------------------------------------------------------
// Geometry
// ------------------------------------------------------------------------------------------------

// Area-weighted vertex normals (sum of unnormalised face normals).
function vertexNormals(pos, idx) {
  const n = new Float64Array(pos.length);
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const e1 = [pos[b] - pos[a], pos[b + 1] - pos[a + 1], pos[b + 2] - pos[a + 2]];
    const e2 = [pos[c] - pos[a], pos[c + 1] - pos[a + 1], pos[c + 2] - pos[a + 2]];
    const fn = cross(e1, e2);
    for (const v of [a, b, c]) { n[v] += fn[0]; n[v + 1] += fn[1]; n[v + 2] += fn[2]; }
  }
  const out = new Array(pos.length);
  for (let v = 0; v < pos.length; v += 3) {
    const l = Math.hypot(n[v], n[v + 1], n[v + 2]);
    if (!(l > 0)) throw new Error(`vertex ${v / 3} has no area-weighted normal`);
    out[v] = n[v] / l; out[v + 1] = n[v + 1] / l; out[v + 2] = n[v + 2] / l;
  }
  return out;
}

function signedVolume6(pos, idx) {
  let v = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    v += dot([pos[a], pos[a + 1], pos[a + 2]],
      cross([pos[b], pos[b + 1], pos[b + 2]], [pos[c], pos[c + 1], pos[c + 2]]));
  }
  return v;
}

// Edge-use counts: a closed 2-manifold has every undirected edge used exactly twice, once in each
// direction.
function manifoldReport(idx) {
  const directed = new Map();
  for (let t = 0; t < idx.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = idx[t + k], b = idx[t + (k + 1) % 3];
      const key = `${a},${b}`;
      directed.set(key, (directed.get(key) || 0) + 1);
    }
  }
  let boundary = 0, bad = 0;
  for (const [key, count] of directed) {
    const [a, b] = key.split(',');
    const back = directed.get(`${b},${a}`) || 0;
    if (count !== 1) bad++;
    if (back === 0) boundary++;
  }
  return { closed: boundary === 0 && bad === 0, boundary, bad };
}

// The room: six inward-facing quads (one primitive each, so each has its own colour). Each wall
// is one quad; tavs shades per pixel, so no subdivision is needed.
function buildRoom() {
  const [x0, y0, z0] = ROOM_MIN, [x1, y1, z1] = ROOM_MAX;
  const P = (x, y, z) => [x, y, z];
  // Corners listed counter-clockwise as seen from inside the room (i.e. from the normal's side).
  const walls = [
    { name: 'Floor', n: [0, 1, 0], c: [P(x0, y0, z0), P(x0, y0, z1), P(x1, y0, z1), P(x1, y0, z0)], mat: 'Floor' },
    { name: 'Ceiling', n: [0, -1, 0], c: [P(x0, y1, z0), P(x1, y1, z0), P(x1, y1, z1), P(x0, y1, z1)], mat: 'Wall' },
    { name: 'WallNegX', n: [1, 0, 0], c: [P(x0, y0, z0), P(x0, y1, z0), P(x0, y1, z1), P(x0, y0, z1)], mat: 'Wall' },
    { name: 'WallPosX', n: [-1, 0, 0], c: [P(x1, y0, z0), P(x1, y0, z1), P(x1, y1, z1), P(x1, y1, z0)], mat: 'Wall' },
    { name: 'WallNegZ', n: [0, 0, 1], c: [P(x0, y0, z0), P(x1, y0, z0), P(x1, y1, z0), P(x0, y1, z0)], mat: 'WallTinted' },
    { name: 'WallPosZ', n: [0, 0, -1], c: [P(x0, y0, z1), P(x0, y1, z1), P(x1, y1, z1), P(x1, y0, z1)], mat: 'Wall' },
  ];
  return walls.map((w) => {
    const pos = w.c.flat();
    const idx = [0, 1, 2, 0, 2, 3];
    // Check the winding gives the intended (inward) normal.
    for (let t = 0; t < idx.length; t += 3) {
      const [a, b, c] = [w.c[idx[t]], w.c[idx[t + 1]], w.c[idx[t + 2]]];
      const fn = norm(cross(sub(b, a), sub(c, a)));
      if (dot(fn, w.n) < 0.999) throw new Error(`room wall ${w.name}: winding does not face inward`);
    }
    const nrm = [].concat(w.n, w.n, w.n, w.n);
    return { name: w.name, pos, nrm, idx, mat: w.mat };
  });
}

function loadBunny(arg) {
  let p = resolve(arg);
  if (existsSync(p) && statSync(p).isDirectory()) {
    p = existsSync(join(p, 'node_modules', 'bunny')) ? join(p, 'node_modules', 'bunny', 'index.js') : join(p, 'index.js');
  }
  const require = createRequire(import.meta.url);
  const b = require(p);
  if (!Array.isArray(b.positions) || !Array.isArray(b.cells)) {
    throw new Error(`${p}: does not export {positions, cells}`);
  }
  return { path: p, positions: b.positions, cells: b.cells };
}

// The bunny, welded (exactly equal positions merged), degenerate/duplicate triangles dropped,
// oriented outward, scaled to BUNNY_HEIGHT and stood on the floor. Positions are baked into world
// space so its node carries no transform.
function buildBunny(src) {
  const remap = new Map();
  const uniq = [];
  const vmap = src.positions.map((p) => {
    if (p.length !== 3 || !p.every(Number.isFinite)) throw new Error('bunny: bad position');
    const key = `${p[0]},${p[1]},${p[2]}`;
    let i = remap.get(key);
    if (i === undefined) { i = uniq.length; uniq.push(p); remap.set(key, i); }
    return i;
  });
  const seen = new Set();
  const tris = [];
  let dropped = 0;
  for (const c of src.cells) {
    if (c.length !== 3) throw new Error('bunny: non-triangle cell');
    const t = c.map((i) => vmap[i]);
    if (t[0] === t[1] || t[1] === t[2] || t[0] === t[2]) { dropped++; continue; }
    const key = [...t].sort((a, b) => a - b).join(',');
    if (seen.has(key)) { dropped++; continue; }
    seen.add(key);
    tris.push(...t);
  }
  // Drop vertices no triangle uses, keeping first-use order stable (by original index).
  const used = new Int32Array(uniq.length).fill(-1);
  let nv = 0;
  const usedFlag = new Uint8Array(uniq.length);
  for (const v of tris) usedFlag[v] = 1;
  for (let v = 0; v < uniq.length; v++) if (usedFlag[v]) used[v] = nv++;
  const idx = tris.map((v) => used[v]);
  const raw = [];
  for (let v = 0; v < uniq.length; v++) if (usedFlag[v]) raw.push(uniq[v]);

  const mn = [Infinity, Infinity, Infinity], mx = [-Infinity, -Infinity, -Infinity];
  for (const p of raw) for (let k = 0; k < 3; k++) { mn[k] = Math.min(mn[k], p[k]); mx[k] = Math.max(mx[k], p[k]); }
  const s = BUNNY_HEIGHT / (mx[1] - mn[1]);
  const cx = (mn[0] + mx[0]) / 2, cz = (mn[2] + mx[2]) / 2;
  const pos = [];
  for (const p of raw) {
    pos.push((p[0] - cx) * s + BUNNY_CENTER_XZ[0], (p[1] - mn[1]) * s, (p[2] - cz) * s + BUNNY_CENTER_XZ[1]);
  }
  if (signedVolume6(pos, idx) < 0) {
    for (let t = 0; t < idx.length; t += 3) [idx[t + 1], idx[t + 2]] = [idx[t + 2], idx[t + 1]];
  }
  const nrm = vertexNormals(pos, idx);
  return {
    pos, nrm, idx,
    stats: { srcVerts: src.positions.length, srcTris: src.cells.length, merged: src.positions.length - uniq.length, dropped, manifold: manifoldReport(idx), scale: s },
  };
}

// A closed torus (seams shared, so it is a closed 2-manifold) with analytic normals, its hole axis
// tilted by TORUS_TILT about X.
function buildTorus() {
  const M = TORUS_SEG_MAJOR, N = TORUS_SEG_MINOR;
  const ct = Math.cos(TORUS_TILT), st = Math.sin(TORUS_TILT);
  const tilt = (v) => [v[0], v[1] * ct - v[2] * st, v[1] * st + v[2] * ct];  // rotate about X
  const pos = [], nrm = [], idx = [];
  for (let i = 0; i < M; i++) {
    const u = (2 * Math.PI * i) / M;
    const cu = Math.cos(u), su = Math.sin(u);
    for (let j = 0; j < N; j++) {
      const v = (2 * Math.PI * j) / N;
      const cv = Math.cos(v), sv = Math.sin(v);
      // Ring in the XZ plane (hole axis +Y) before the tilt.
      const n = [cu * cv, sv, su * cv];
      const p = [(TORUS_R + TORUS_r * cv) * cu, TORUS_r * sv, (TORUS_R + TORUS_r * cv) * su];
      pos.push(...tilt(p));
      nrm.push(...tilt(n));
    }
  }
  const id = (i, j) => (i % M) * N + (j % N);
  for (let i = 0; i < M; i++) {
    for (let j = 0; j < N; j++) {
      const a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      idx.push(a, d, c, a, c, b);
    }
  }
  if (signedVolume6(pos, idx) < 0) throw new Error('torus winding is inward');
  return { pos, nrm, idx, stats: { manifold: manifoldReport(idx) } };
}

// ------------------------------------------------------------------------------------------------
// glTF writer
// ------------------------------------------------------------------------------------------------
const ARRAY_BUFFER = 34962, ELEMENT_ARRAY_BUFFER = 34963;
const FLOAT = 5126, UNSIGNED_SHORT = 5123, UNSIGNED_INT = 5125;

class GltfBuilder {
  constructor() {
    this.chunks = [];
    this.byteLength = 0;
    this.bufferViews = [];
    this.accessors = [];
  }

  view(bytes, target) {
    const pad = (4 - (this.byteLength % 4)) % 4;
    if (pad) { this.chunks.push(Buffer.alloc(pad)); this.byteLength += pad; }
    const bv = { buffer: 0, byteOffset: this.byteLength, byteLength: bytes.byteLength };
    if (target !== undefined) bv.target = target;
    this.chunks.push(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength));
    this.byteLength += bytes.byteLength;
    this.bufferViews.push(bv);
    return this.bufferViews.length - 1;
  }

  // Float accessor; min/max computed from the float32 values actually stored.
  floats(values, type, target, withBounds) {
    const ncomp = { SCALAR: 1, VEC3: 3, VEC4: 4 }[type];
    const f = Float32Array.from(values);
    const acc = { bufferView: this.view(f, target), componentType: FLOAT, count: f.length / ncomp, type };
    if (withBounds) {
      const mn = new Array(ncomp).fill(Infinity), mx = new Array(ncomp).fill(-Infinity);
      for (let i = 0; i < f.length; i++) {
        const k = i % ncomp;
        if (f[i] < mn[k]) mn[k] = f[i];
        if (f[i] > mx[k]) mx[k] = f[i];
      }
      acc.min = mn.map((v) => v + 0);
      acc.max = mx.map((v) => v + 0);
    }
    this.accessors.push(acc);
    return this.accessors.length - 1;
  }

  indices(idx, vertexCount) {
    const wide = vertexCount > 65535;
    const a = wide ? Uint32Array.from(idx) : Uint16Array.from(idx);
    for (const i of idx) if (!(i >= 0 && i < vertexCount)) throw new Error('index out of range');
    const acc = { bufferView: this.view(a, ELEMENT_ARRAY_BUFFER), componentType: wide ? UNSIGNED_INT : UNSIGNED_SHORT, count: a.length, type: 'SCALAR' };
    this.accessors.push(acc);
    return this.accessors.length - 1;
  }

  primitive(geom, material) {
    const vc = geom.pos.length / 3;
    const prim = {
      attributes: {
        POSITION: this.floats(geom.pos, 'VEC3', ARRAY_BUFFER, true),
        NORMAL: this.floats(geom.nrm, 'VEC3', ARRAY_BUFFER, false),
      },
      indices: this.indices(geom.idx, vc),
      material,
      mode: 4,
    };
    return prim;
  }

  bin() {
    const total = this.byteLength;
    const pad = (4 - (total % 4)) % 4;
    return Buffer.concat([...this.chunks, Buffer.alloc(pad)]);
  }
}

function writeGlb(json, bin) {
  const jsonBuf = Buffer.from(JSON.stringify(json), 'utf8');
  const jsonPad = (4 - (jsonBuf.length % 4)) % 4;
  const jsonChunk = Buffer.concat([jsonBuf, Buffer.alloc(jsonPad, 0x20)]);  // pad with spaces
  const binPad = (4 - (bin.length % 4)) % 4;
  const binChunk = Buffer.concat([bin, Buffer.alloc(binPad, 0)]);
  const total = 12 + 8 + jsonChunk.length + 8 + binChunk.length;
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);  // 'glTF'
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(total, 8);
  const jh = Buffer.alloc(8);
  jh.writeUInt32LE(jsonChunk.length, 0);
  jh.writeUInt32LE(0x4e4f534a, 4);  // 'JSON'
  const bh = Buffer.alloc(8);
  bh.writeUInt32LE(binChunk.length, 0);
  bh.writeUInt32LE(0x004e4942, 4);  // 'BIN\0'
  return Buffer.concat([header, jh, jsonChunk, bh, binChunk]);
}

// ------------------------------------------------------------------------------------------------
// Main
// ------------------------------------------------------------------------------------------------
function main() {
  const [bunnyArg, outArg] = process.argv.slice(2);
  if (!bunnyArg || !outArg) {
    console.error('usage: node tools/assets/make_default_scene.mjs <bunny package dir or index.js> <out.glb>');
    process.exit(2);
  }
  const src = loadBunny(bunnyArg);
  const room = buildRoom();
  const bunny = buildBunny(src);
  const torus = buildTorus();

  const g = new GltfBuilder();

  const materials = [
    { name: 'Floor', pbrMetallicRoughness: { baseColorFactor: [0.62, 0.62, 0.6, 1.0], metallicFactor: 0.0, roughnessFactor: 0.9 } },
    { name: 'Wall', pbrMetallicRoughness: { baseColorFactor: [0.82, 0.8, 0.75, 1.0], metallicFactor: 0.0, roughnessFactor: 0.9 } },
    { name: 'WallTinted', pbrMetallicRoughness: { baseColorFactor: [0.62, 0.7, 0.8, 1.0], metallicFactor: 0.0, roughnessFactor: 0.9 } },
    { name: 'Bunny', pbrMetallicRoughness: { baseColorFactor: [0.8, 0.76, 0.7, 1.0], metallicFactor: 0.0, roughnessFactor: 0.7 } },
    { name: 'Occluder', pbrMetallicRoughness: { baseColorFactor: [0.35, 0.3, 0.28, 1.0], metallicFactor: 0.0, roughnessFactor: 0.6 } },
  ];
  const matIndex = Object.fromEntries(materials.map((m, i) => [m.name, i]));

  const meshes = [
    { name: 'Room', primitives: room.map((w) => g.primitive(w, matIndex[w.mat])) },
    { name: 'Bunny', primitives: [g.primitive(bunny, matIndex.Bunny)] },
    { name: 'Occluder', primitives: [g.primitive(torus, matIndex.Occluder)] },
  ];

  // Orbit centre: where the spot's axis crosses ORBIT_HEIGHT.
  const axis = norm(sub(LIGHT_TARGET, LIGHT_POS));
  const tAxis = (ORBIT_HEIGHT - LIGHT_POS[1]) / axis[1];
  const orbitCenter = add(LIGHT_POS, scl(axis, tAxis));

  const times = [], trans = [], rots = [];
  for (let k = 0; k <= ORBIT_KEYS; k++) {
    const kk = k % ORBIT_KEYS;  // the closing key repeats the first exactly
    times.push((ORBIT_DURATION * k) / ORBIT_KEYS);
    const a = (2 * Math.PI * kk) / ORBIT_KEYS;
    trans.push(...r6v([orbitCenter[0] + ORBIT_RADIUS * Math.cos(a), ORBIT_HEIGHT, orbitCenter[2] + ORBIT_RADIUS * Math.sin(a)]));
    const half = (SPIN_TURNS * 2 * Math.PI * kk) / ORBIT_KEYS / 2;
    rots.push(...r6v([0, Math.sin(half), 0, Math.cos(half)]));
  }
  const tIn = g.floats(times, 'SCALAR', undefined, true);
  const tOut = g.floats(trans, 'VEC3', undefined, false);
  const rOut = g.floats(rots, 'VEC4', undefined, false);

  const lightRot = lookRotation(LIGHT_POS, LIGHT_TARGET);
  const camRot = lookRotation(CAMERA_POS, CAMERA_TARGET);

  const nodes = [
    { name: 'Room', mesh: 0 },
    { name: 'Bunny', mesh: 1 },
    { name: 'Occluder', mesh: 2, translation: trans.slice(0, 3), rotation: rots.slice(0, 4) },
    { name: 'SpotLight', translation: r6v(LIGHT_POS), rotation: r6v(lightRot), extensions: { KHR_lights_punctual: { light: 0 } } },
    { name: 'Camera', camera: 0, translation: r6v(CAMERA_POS), rotation: r6v(camRot) },
  ];

  const json = {
    asset: { version: '2.0', generator: 'tavs make_default_scene', copyright: 'Stanford bunny: Stanford 3D Scanning Repository (see tools/assets/README.md)' },
    extensionsUsed: ['KHR_lights_punctual'],
    extensions: {
      KHR_lights_punctual: {
        lights: [{ name: 'Spot', type: 'spot', color: LIGHT_COLOR, intensity: LIGHT_INTENSITY, spot: { innerConeAngle: LIGHT_INNER, outerConeAngle: LIGHT_OUTER } }],
      },
    },
    scene: 0,
    scenes: [{ name: 'DefaultScene', nodes: [0, 1, 2, 3, 4], extras: { tavs: { medium: MEDIUM } } }],
    nodes,
    meshes,
    materials,
    cameras: [{ name: 'Camera', type: 'perspective', perspective: { ...CAMERA } }],
    animations: [{
      name: 'Orbit',
      channels: [
        { sampler: 0, target: { node: 2, path: 'translation' } },
        { sampler: 1, target: { node: 2, path: 'rotation' } },
      ],
      samplers: [
        { input: tIn, output: tOut, interpolation: 'LINEAR' },
        { input: tIn, output: rOut, interpolation: 'LINEAR' },
      ],
    }],
    accessors: g.accessors,
    bufferViews: g.bufferViews,
    buffers: [{ byteLength: 0 }],
  };
  const bin = g.bin();
  json.buffers[0].byteLength = bin.length;
  const glb = writeGlb(json, bin);
  writeFileSync(outArg, glb);

  // ---- report ----
  const tri = (geo) => geo.idx.length / 3;
  const roomTris = room.reduce((s, w) => s + tri(w), 0);
  console.log(`bunny source: ${src.path}`);
  console.log(`  ${bunny.stats.srcVerts} vertices, ${bunny.stats.srcTris} triangles; ${bunny.stats.merged} duplicate positions merged, ${bunny.stats.dropped} degenerate/duplicate triangles dropped; scale ${bunny.stats.scale.toFixed(6)}`);
  console.log(`  closed 2-manifold: ${bunny.stats.manifold.closed} (boundary edges ${bunny.stats.manifold.boundary}, bad edges ${bunny.stats.manifold.bad})`);
  console.log(`triangles: Room ${roomTris} (6 walls), Bunny ${tri(bunny)} (${bunny.pos.length / 3} vertices), Occluder ${tri(torus)} (${torus.pos.length / 3} vertices, closed ${torus.stats.manifold.closed}); total ${roomTris + tri(bunny) + tri(torus)}`);
  console.log(`light: pos ${LIGHT_POS}, rotation [${r6v(lightRot)}], axis [${r6v(axis)}], ${LIGHT_INTENSITY} cd, cone ${LIGHT_INNER}/${LIGHT_OUTER} rad`);
  console.log(`camera: pos ${CAMERA_POS}, rotation [${r6v(camRot)}], yfov ${CAMERA.yfov}`);
  console.log(`orbit: centre [${r6v(orbitCenter)}], radius ${ORBIT_RADIUS}, ${ORBIT_KEYS} keys + closing key over ${ORBIT_DURATION} s, ${SPIN_TURNS} turns about Y`);
  // How much of the orbit the torus centre spends inside the spot's outer cone.
  let inCone = 0;
  const samples = 360;
  for (let i = 0; i < samples; i++) {
    const a = (2 * Math.PI * i) / samples;
    const p = [orbitCenter[0] + ORBIT_RADIUS * Math.cos(a), ORBIT_HEIGHT, orbitCenter[2] + ORBIT_RADIUS * Math.sin(a)];
    if (dot(norm(sub(p, LIGHT_POS)), axis) > Math.cos(LIGHT_OUTER)) inCone++;
  }
  console.log(`  occluder centre inside the outer cone ${(100 * inCone / samples).toFixed(0)}% of the loop`);
  // Where key points land in the camera's view (NDC, aspect 1).
  const camFwd = rotateByQuat(camRot, [0, 0, -1]), camUp = rotateByQuat(camRot, [0, 1, 0]), camRight = rotateByQuat(camRot, [1, 0, 0]);
  const th = Math.tan(CAMERA.yfov / 2);
  const ndc = (p) => { const d = sub(p, CAMERA_POS); const z = dot(d, camFwd); return [dot(d, camRight) / z / th, dot(d, camUp) / z / th].map((v) => v.toFixed(2)); };
  const floorHit = add(LIGHT_POS, scl(axis, -LIGHT_POS[1] / axis[1]));
  console.log(`  in view (ndc x,y): light ${ndc(LIGHT_POS)}, bunny top ${ndc([0, BUNNY_HEIGHT, 0])}, bunny foot ${ndc([0, 0, 0])}, beam on floor ${ndc(floorHit)}, orbit centre ${ndc(orbitCenter)}`);
  console.log(`  floor illuminance on the axis: ${(LIGHT_INTENSITY * (-axis[1]) / dot(sub(floorHit, LIGHT_POS), sub(floorHit, LIGHT_POS))).toFixed(2)} lux at ${len(sub(floorHit, LIGHT_POS)).toFixed(2)} m; directly below the light ${(LIGHT_INTENSITY / LIGHT_POS[1] ** 2).toFixed(2)} lux (if lit)`);
  console.log(`wrote ${outArg}: ${glb.length} bytes (JSON ${Buffer.byteLength(JSON.stringify(json))} bytes, BIN ${bin.length} bytes)`);
}

main();
