// Load a GLB in three.js (GLTFLoader, as a browser viewer does), play its animation with an
// AnimationMixer and print, at each requested animation fraction, what three.js would draw:
// per node its morph influences, its scale relative to the ear's root node (which may carry the
// KHR_mesh_quantization grid) and the morphed position of vertex 0 in scene (world) coordinates.
// Usage: node play_gltf.mjs FILE FRACTION [FRACTION ...]      (fractions of the clip, 0 .. 1)
import { readFile } from "node:fs/promises";
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const [file, ...fractions] = process.argv.slice(2);
const bytes = await readFile(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
const mixer = new THREE.AnimationMixer(gltf.scene);
for (const clip of gltf.animations) mixer.clipAction(clip).play();
const duration = Math.max(...gltf.animations.map((clip) => clip.duration));
const root = gltf.scene.children[0];
const meshes = [];
gltf.scene.traverse((object) => { if (object.isMesh) meshes.push(object); });

const frames = [];
for (const fraction of fractions.map(Number)) {
  // LoopRepeat wraps at the end of the clip: stay just inside it
  mixer.setTime(Math.min(fraction, 1 - 1e-6) * duration);
  gltf.scene.updateMatrixWorld(true);
  const nodes = {};
  for (const mesh of meshes) {
    const node = mesh.userData.name ? mesh : mesh.parent;
    const name = node.userData.name ?? node.name;
    const scale = new THREE.Vector3();
    const rootScale = new THREE.Vector3();
    mesh.matrixWorld.decompose(new THREE.Vector3(), new THREE.Quaternion(), scale);
    root.matrixWorld.decompose(new THREE.Vector3(), new THREE.Quaternion(), rootScale);
    const position = new THREE.Vector3();
    mesh.getVertexPosition(0, position);  // applies the morph targets with the current influences
    mesh.localToWorld(position);
    nodes[name] = { influences: Array.from(mesh.morphTargetInfluences ?? []), scale: scale.x / rootScale.x,
                    vertex0: [position.x, position.y, position.z] };
  }
  frames.push({ fraction, nodes });
}
process.stdout.write(JSON.stringify({ duration, animations: gltf.animations.length, meshes: meshes.length, frames }) + "\n");
