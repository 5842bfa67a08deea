// Writes character.glb: a small procedural character made for skinview's
// tests (not a copy of anything): 12 joints, a tube body and limbs skinned
// with smooth two-joint blends, a head with two morph targets ("cheeks",
// "nose", POSITION and NORMAL deltas), three hair cards with an alpha-MASK,
// double-sided RGBA texture, and one 2 s animation that swings the limbs,
// nods the head and plays the morph weights (LINEAR).
//
// Run by make.sh (which also writes the compressed forms); needs
// @gltf-transform/core from npm. Deterministic: the same bytes every run.
//   node make_character.mjs OUT.glb
import { Document, NodeIO } from '@gltf-transform/core';
import { deflateSync } from 'node:zlib';

const out = process.argv[2];
if (!out) throw new Error('usage: node make_character.mjs OUT.glb');

const doc = new Document();
const buffer = doc.createBuffer();
const scene = doc.createScene('Scene');

// ---- skeleton (bind pose: translations only, Y up, metres) ----
const jointSpec = [
  // name, parent, global bind position
  ['hips', null, [0, 1.0, 0]],
  ['spine', 'hips', [0, 1.2, 0]],
  ['chest', 'spine', [0, 1.4, 0]],
  ['head', 'chest', [0, 1.62, 0]],
  ['upperArm.L', 'chest', [0.2, 1.48, 0]],
  ['foreArm.L', 'upperArm.L', [0.46, 1.48, 0]],
  ['upperArm.R', 'chest', [-0.2, 1.48, 0]],
  ['foreArm.R', 'upperArm.R', [-0.46, 1.48, 0]],
  ['thigh.L', 'hips', [0.1, 0.95, 0]],
  ['shin.L', 'thigh.L', [0.1, 0.52, 0]],
  ['thigh.R', 'hips', [-0.1, 0.95, 0]],
  ['shin.R', 'thigh.R', [-0.1, 0.52, 0]],
];
const jointIndex = new Map(jointSpec.map(([name], i) => [name, i]));
const global = jointSpec.map(([, , p]) => p);
const joints = jointSpec.map(([name, parent, p]) => {
  const base = parent === null ? [0, 0, 0] : global[jointIndex.get(parent)];
  return doc.createNode(name).setTranslation([p[0] - base[0], p[1] - base[1], p[2] - base[2]]);
});
jointSpec.forEach(([, parent], i) => {
  if (parent !== null) joints[jointIndex.get(parent)].addChild(joints[i]);
});
scene.addChild(joints[0]);
const ibm = new Float32Array(16 * joints.length);
global.forEach((p, i) => {
  ibm.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p[0], -p[1], -p[2], 1], 16 * i);
});
const skin = doc.createSkin('body')
  .setSkeleton(joints[0])
  .setInverseBindMatrices(doc.createAccessor('ibm').setType('MAT4').setArray(ibm).setBuffer(buffer));
joints.forEach((j) => skin.addJoint(j));

// ---- geometry helpers ----
class MeshBuilder {
  constructor() { this.pos = []; this.nrm = []; this.uv = []; this.jnt = []; this.wgt = []; this.idx = []; }
  vertex(p, n, uv, influences) {
    this.pos.push(...p); this.nrm.push(...n); this.uv.push(...uv);
    const list = [...influences.filter(([, w]) => w > 0), [0, 0], [0, 0], [0, 0]].slice(0, 4);
    this.jnt.push(...list.map(([j]) => j)); this.wgt.push(...list.map(([, w]) => w));
    return this.pos.length / 3 - 1;
  }
  primitive(material, targets = []) {
    const acc = (name, type, array) => doc.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
    const prim = doc.createPrimitive()
      .setAttribute('POSITION', acc('pos', 'VEC3', new Float32Array(this.pos)))
      .setAttribute('NORMAL', acc('nrm', 'VEC3', new Float32Array(this.nrm)))
      .setAttribute('TEXCOORD_0', acc('uv', 'VEC2', new Float32Array(this.uv)))
      .setAttribute('JOINTS_0', acc('jnt', 'VEC4', new Uint16Array(this.jnt)))
      .setAttribute('WEIGHTS_0', acc('wgt', 'VEC4', new Float32Array(this.wgt)))
      .setIndices(acc('idx', 'SCALAR', new Uint16Array(this.idx)))
      .setMaterial(material);
    for (const t of targets) {
      const target = doc.createPrimitiveTarget(t.name)
        .setAttribute('POSITION', acc(t.name + '-dp', 'VEC3', new Float32Array(t.dp)))
        .setAttribute('NORMAL', acc(t.name + '-dn', 'VEC3', new Float32Array(t.dn)));
      prim.addTarget(target);
    }
    return prim;
  }
}

const smoothstep = (a, b, x) => { const t = Math.min(1, Math.max(0, (x - a) / (b - a))); return t * t * (3 - 2 * t); };
const round = (w) => Math.round(w * 1e4) / 1e4;  // exact complements below

// A tube along a polyline of joints: `path` = [[jointName, position], ...];
// rings blend between consecutive joints over `blend` metres around each inner
// joint. `axis` picks the tube's cross-section plane.
function tube(b, path, radius, rings, sides, blend) {
  const pts = path.map(([, p]) => p);
  const seg = []; let total = 0;
  for (let i = 0; i + 1 < pts.length; ++i) {
    const d = pts[i + 1].map((v, k) => v - pts[i][k]);
    const len = Math.hypot(...d); seg.push({ d, len, start: total }); total += len;
  }
  const first = b.pos.length / 3;
  for (let r = 0; r <= rings; ++r) {
    const s = (r / rings) * total;
    let i = seg.findIndex((g) => s <= g.start + g.len + 1e-9); if (i < 0) i = seg.length - 1;
    const g = seg[i]; const t = (s - g.start) / g.len;
    const c = pts[i].map((v, k) => v + g.d[k] * t);
    const dir = g.d.map((v) => v / g.len);
    // cross-section basis perpendicular to dir
    const up = Math.abs(dir[1]) > 0.9 ? [0, 0, 1] : [0, 1, 0];
    let u = [dir[1] * up[2] - dir[2] * up[1], dir[2] * up[0] - dir[0] * up[2], dir[0] * up[1] - dir[1] * up[0]];
    const ul = Math.hypot(...u); u = u.map((v) => v / ul);
    const v2 = [dir[1] * u[2] - dir[2] * u[1], dir[2] * u[0] - dir[0] * u[2], dir[0] * u[1] - dir[1] * u[0]];
    // influences: the segment's joint, blended with the next one near the joint between
    let infl;
    const own = jointIndex.get(path[i][0]);
    if (i + 1 < seg.length) {
      const w = round(smoothstep(g.len - blend, g.len + blend, s - g.start));
      infl = [[own, round(1 - w)], [jointIndex.get(path[i + 1][0]), w]];
    } else {
      infl = [[own, 1]];
    }
    if (i > 0) {
      const w = round(smoothstep(-blend, blend, s - g.start));
      if (w < 1) infl = [[jointIndex.get(path[i - 1][0]), round(1 - w)], [own, w]];
    }
    const rr = radius(r / rings);
    for (let k = 0; k <= sides; ++k) {
      const a = (k / sides) * 2 * Math.PI;
      const n = u.map((x, q) => x * Math.cos(a) + v2[q] * Math.sin(a));
      b.vertex(c.map((x, q) => x + n[q] * rr), n, [k / sides, r / rings], infl);
    }
  }
  for (let r = 0; r < rings; ++r) {
    for (let k = 0; k < sides; ++k) {
      const a = first + r * (sides + 1) + k, c = a + sides + 1;
      b.idx.push(a, c, a + 1, a + 1, c, c + 1);
    }
  }
}

const J = (name) => [name, global[jointIndex.get(name)]];
const body = new MeshBuilder();
tube(body, [J('hips'), J('spine'), J('chest'), ['chest', [0, 1.56, 0]]], (t) => 0.13 + 0.03 * Math.sin(Math.PI * t), 12, 16, 0.06);
for (const side of ['L', 'R']) {
  const sx = side === 'L' ? 1 : -1;
  tube(body, [J('upperArm.' + side), J('foreArm.' + side), ['foreArm.' + side, [0.72 * sx, 1.48, 0]]], (t) => 0.05 - 0.015 * t, 16, 10, 0.05);
  tube(body, [J('thigh.' + side), J('shin.' + side), ['shin.' + side, [0.1 * sx, 0.08, 0]]], (t) => 0.075 - 0.03 * t, 18, 12, 0.06);
}

// The head: a UV sphere on the head joint, its lowest rings blended into the chest.
const head = new MeshBuilder();
const hc = [0, 1.74, 0], hr = 0.11, stacks = 14, slices = 20;
const cheeks = { name: 'cheeks', dp: [], dn: [] }, nose = { name: 'nose', dp: [], dn: [] };
for (let i = 0; i <= stacks; ++i) {
  const phi = (i / stacks) * Math.PI;  // 0 at the top
  for (let k = 0; k <= slices; ++k) {
    const th = (k / slices) * 2 * Math.PI;
    const n = [Math.sin(phi) * Math.sin(th), Math.cos(phi), Math.sin(phi) * Math.cos(th)];  // +Z is the face
    const p = hc.map((c, q) => c + n[q] * hr);
    const wChest = round(smoothstep(0.75 * Math.PI, Math.PI, phi) * 0.5);
    head.vertex(p, n, [k / slices, i / stacks], wChest > 0 ? [[jointIndex.get('head'), round(1 - wChest)], [jointIndex.get('chest'), wChest]] : [[jointIndex.get('head'), 1]]);
    // cheeks: puff out the lower sides of the face; nose: pull the face centre forward
    const side = Math.exp(-(((phi - 0.62 * Math.PI) / 0.12) ** 2)) * Math.exp(-(((Math.abs(Math.sin(th)) - 0.75) / 0.2) ** 2)) * (n[2] > 0 ? 1 : 0);
    const centre = Math.exp(-(((phi - 0.5 * Math.PI) / 0.1) ** 2)) * Math.exp(-(((th > Math.PI ? th - 2 * Math.PI : th) / 0.15) ** 2));
    cheeks.dp.push(...n.map((x) => x * 0.03 * side)); cheeks.dn.push(0, -0.2 * side, 0);
    nose.dp.push(0, 0, 0.05 * centre); nose.dn.push(0, 0.3 * centre, 0);
  }
}
for (let i = 0; i < stacks; ++i) {
  for (let k = 0; k < slices; ++k) {
    const a = i * (slices + 1) + k, c = a + slices + 1;
    head.idx.push(a, c, a + 1, a + 1, c, c + 1);
  }
}

// Hair cards: three quads over the back of the head, rigid on the head joint.
const hair = new MeshBuilder();
for (let q = 0; q < 3; ++q) {
  const x = (q - 1) * 0.07, z = -0.06 - 0.02 * Math.abs(q - 1);
  const top = [x, 1.87, z - 0.02], bottom = [x * 1.3, 1.6, z - 0.07];
  const n = [0, 0.3 / Math.hypot(0.3, 1), -1 / Math.hypot(0.3, 1)];
  const base = hair.pos.length / 3;
  for (const [p, v] of [[top, 0], [bottom, 1]]) {
    for (const dx of [-0.045, 0.045]) hair.vertex([p[0] + dx, p[1], p[2]], n, [dx < 0 ? 0 : 1, v], [[jointIndex.get('head'), 1]]);
  }
  hair.idx.push(base, base + 2, base + 1, base + 1, base + 2, base + 3);
}

// ---- materials ----
// A 64x64 RGBA PNG: dark strands whose alpha is 0 between them (MASK cuts there).
function pngRgba(w, h, pixel) {
  const raw = Buffer.alloc((w * 4 + 1) * h);
  for (let y = 0; y < h; ++y) {
    raw[y * (w * 4 + 1)] = 0;
    for (let x = 0; x < w; ++x) raw.set(pixel(x, y), y * (w * 4 + 1) + 1 + x * 4);
  }
  const crcTable = Array.from({ length: 256 }, (_, n) => { let c = n; for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1; return c >>> 0; });
  const crc = (bytes) => { let c = 0xffffffff; for (const b of bytes) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8); return (c ^ 0xffffffff) >>> 0; };
  const chunk = (type, data) => {
    const len = Buffer.alloc(4); len.writeUInt32BE(data.length);
    const td = Buffer.concat([Buffer.from(type, 'ascii'), data]);
    const c = Buffer.alloc(4); c.writeUInt32BE(crc(td));
    return Buffer.concat([len, td, c]);
  };
  const ihdr = Buffer.alloc(13); ihdr.writeUInt32BE(w, 0); ihdr.writeUInt32BE(h, 4); ihdr.set([8, 6, 0, 0, 0], 8);
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', ihdr),
    chunk('IDAT', deflateSync(raw, { level: 9 })), chunk('IEND', Buffer.alloc(0))]);
}
const hairImage = pngRgba(64, 64, (x, y) => {
  const strand = Math.abs(((x + 0.15 * y) % 8) - 4) < 2.2 && y < 60 - (x % 16);
  return strand ? [70 + (y >> 1), 45 + (y >> 2), 25, 255] : [90, 60, 30, 0];
});
const skinMaterial = doc.createMaterial('skin').setBaseColorFactor([0.8, 0.55, 0.42, 1]).setRoughnessFactor(0.8);
const clothMaterial = doc.createMaterial('cloth').setBaseColorFactor([0.2, 0.32, 0.6, 1]).setRoughnessFactor(0.9);
const hairMaterial = doc.createMaterial('hair')
  .setBaseColorTexture(doc.createTexture('hair').setImage(new Uint8Array(hairImage)).setMimeType('image/png'))
  .setAlphaMode('MASK').setAlphaCutoff(0.5).setDoubleSided(true);

const bodyMesh = doc.createMesh('body').addPrimitive(body.primitive(clothMaterial));
const headMesh = doc.createMesh('head').addPrimitive(head.primitive(skinMaterial, [cheeks, nose]))
  .setWeights([0, 0]).setExtras({ targetNames: ['cheeks', 'nose'] });
const hairMesh = doc.createMesh('hair').addPrimitive(hair.primitive(hairMaterial));
for (const [name, mesh] of [['body-mesh', bodyMesh], ['head-mesh', headMesh], ['hair-mesh', hairMesh]]) {
  scene.addChild(doc.createNode(name).setMesh(mesh).setSkin(skin));
}
const headNode = scene.listChildren().find((n) => n.getName() === 'head-mesh');

// ---- animation: 2 s, 9 keys, LINEAR ----
const times = Array.from({ length: 9 }, (_, i) => i * 0.25);
const quatX = (deg) => { const a = (deg * Math.PI) / 360; return [Math.sin(a), 0, 0, Math.cos(a)]; };
const quatY = (deg) => { const a = (deg * Math.PI) / 360; return [0, Math.sin(a), 0, Math.cos(a)]; };
const quatZ = (deg) => { const a = (deg * Math.PI) / 360; return [0, 0, Math.sin(a), Math.cos(a)]; };
const anim = doc.createAnimation('walk');
const input = doc.createAccessor('times').setType('SCALAR').setArray(new Float32Array(times)).setBuffer(buffer);
function channel(node, path, values, type) {
  const sampler = doc.createAnimationSampler().setInput(input).setInterpolation('LINEAR')
    .setOutput(doc.createAccessor(node.getName() + '-' + path).setType(type).setArray(new Float32Array(values.flat())).setBuffer(buffer));
  anim.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
}
const phase = (t) => Math.sin((t / 2) * 2 * Math.PI);
const byName = (n) => joints[jointIndex.get(n)];
channel(byName('upperArm.L'), 'rotation', times.map((t) => quatZ(-60 + 8 * phase(t))), 'VEC4');
channel(byName('upperArm.R'), 'rotation', times.map((t) => quatZ(60 - 8 * phase(t))), 'VEC4');
channel(byName('foreArm.L'), 'rotation', times.map((t) => quatY(-25 - 20 * phase(t))), 'VEC4');
channel(byName('foreArm.R'), 'rotation', times.map((t) => quatY(25 - 20 * phase(t))), 'VEC4');
channel(byName('thigh.L'), 'rotation', times.map((t) => quatX(25 * phase(t))), 'VEC4');
channel(byName('thigh.R'), 'rotation', times.map((t) => quatX(-25 * phase(t))), 'VEC4');
channel(byName('shin.L'), 'rotation', times.map((t) => quatX(20 + 20 * phase(t))), 'VEC4');
channel(byName('shin.R'), 'rotation', times.map((t) => quatX(20 - 20 * phase(t))), 'VEC4');
channel(byName('spine'), 'rotation', times.map((t) => quatY(10 * phase(t))), 'VEC4');
channel(byName('head'), 'rotation', times.map((t) => quatX(12 * Math.sin((t / 2) * 4 * Math.PI))), 'VEC4');
channel(byName('hips'), 'translation', times.map((t) => [0, 1.0 + 0.03 * Math.abs(phase(t)), 0]), 'VEC3');
channel(headNode, 'weights', times.map((t) => [0.5 - 0.5 * Math.cos((t / 2) * 2 * Math.PI), Math.abs(phase(t))]), 'SCALAR');

await new NodeIO().write(out, doc);
