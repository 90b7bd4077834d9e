#!/usr/bin/env node
// Loads a skinned GLB with three.js's GLTFLoader, as a web viewer would, and poses it: at rest
// every skinned vertex must sit where the file put it (the inverse bind matrices match the joint
// nodes), and after turning one joint by 60 degrees its vertices move while those it does not
// influence stay. With --posed-like, FILE is a posed export: as loaded, before anything is
// turned, its vertices must sit where the baked export of the same pose has them.
// three.js reads only the first set of 4 influences (JOINTS_0/WEIGHTS_0) and renormalizes them,
// so a file with 8 sits off by what the second set carries: --tolerance R allows R times the
// model's size (default 1e-4).
// Prints a JSON summary; exits 1 when a check fails, 2 when a file won't load.
// Usage: node pose_with_three.mjs FILE.glb [--posed-like BAKED.glb] [--tolerance R]
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const file = process.argv[2];
let posedLike = null;
let tolerance = 1e-4;
let usage = !file;
for (let i = 3; i < process.argv.length; i += 2) {
  if (process.argv[i] === '--posed-like' && process.argv[i + 1]) posedLike = process.argv[i + 1];
  else if (process.argv[i] === '--tolerance' && Number(process.argv[i + 1]) > 0) {
    tolerance = Number(process.argv[i + 1]);
  } else usage = true;
}
if (usage) {
  console.error('usage: node pose_with_three.mjs FILE.glb [--posed-like BAKED.glb] [--tolerance R]');
  process.exit(2);
}

async function load(path) {
  try {
    const bytes = await readFile(path);
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    // Node has no image decoder for three.js; textures become blank ones (the Khronos validator
    // checks the images), everything else loads as in a browser.
    const loader = new GLTFLoader().register(() => ({
      name: 'posable_blank_textures',
      loadTexture: () => Promise.resolve(new THREE.Texture()),
    }));
    return await new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
  } catch (e) {
    console.error(`${path}: three.js could not load it (${e.message ?? e})`);
    process.exit(2);
  }
}

const gltf = await load(file);

const meshes = [];
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) meshes.push(o); });
gltf.scene.updateMatrixWorld(true);
const size = new THREE.Box3().setFromObject(gltf.scene).getSize(new THREE.Vector3()).length();

// Skinned positions of every vertex, in world space.
function skinned(mesh) {
  const out = [];
  const v = new THREE.Vector3();
  const count = mesh.geometry.attributes.position.count;
  for (let i = 0; i < count; ++i) {
    mesh.getVertexPosition(i, v);
    out.push(v.clone().applyMatrix4(mesh.matrixWorld));
  }
  return out;
}

const failures = [];
let restError = 0;
// Where each vertex should be as loaded: its bind position, or the baked file's posed one.
const expected = [];
if (posedLike) {
  const baked = await load(posedLike);
  baked.scene.updateMatrixWorld(true);
  baked.scene.traverse((o) => { if (o.isMesh) expected.push(o); });
  if (expected.length !== meshes.length) {
    failures.push(`${posedLike} has ${expected.length} meshes, ${file} ${meshes.length}`);
  }
}
meshes.forEach((mesh, m) => {
  const target = posedLike ? expected[m] : mesh;
  if (!target) return;
  const bind = target.geometry.attributes.position;
  const rest = skinned(mesh);
  for (let i = 0; i < rest.length; ++i) {
    const p = new THREE.Vector3().fromBufferAttribute(bind, i).applyMatrix4(target.matrixWorld);
    restError = Math.max(restError, p.distanceTo(rest[i]));
  }
});
if (!(restError <= tolerance * size)) {
  failures.push(`${posedLike ? 'the pose' : 'rest pose'} is off by ${restError}`);
}

// Turn the first joint that has a parent, about an axis across its bone.
const skeleton = meshes.length ? meshes[0].skeleton : null;
const bone = skeleton ? skeleton.bones.find((b) => b.parent && b.parent.isBone) : null;
let moved = 0;
let strayed = 0;
if (bone) {
  const before = meshes.map(skinned);
  bone.quaternion.multiply(new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 3));
  gltf.scene.updateMatrixWorld(true);
  const subtree = new Set();
  bone.traverse((b) => { if (b.isBone) subtree.add(skeleton.bones.indexOf(b)); });
  meshes.forEach((mesh, m) => {
    const after = skinned(mesh);
    const joints = mesh.geometry.attributes.skinIndex;
    const weights = mesh.geometry.attributes.skinWeight;
    for (let i = 0; i < after.length; ++i) {
      let influence = 0;
      for (let k = 0; k < 4; ++k) {
        if (subtree.has(joints.getComponent(i, k))) influence += weights.getComponent(i, k);
      }
      const d = after[i].distanceTo(before[m][i]);
      if (d > 1e-6 * size) ++moved;
      if (influence === 0 && d > 1e-5 * size) ++strayed;
    }
  });
  if (moved === 0) failures.push('turning a joint moved no vertex');
  if (strayed > 0) failures.push(`${strayed} vertices the joint does not influence moved`);
} else {
  failures.push('no skinned mesh with a child joint');
}

console.log(JSON.stringify({
  file, skinned_meshes: meshes.length, bones: skeleton ? skeleton.bones.length : 0,
  rest_error: restError, size, moved, strayed, failures,
}));
process.exit(failures.length ? 1 : 0);
