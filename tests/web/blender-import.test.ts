// The GLB export imported by Blender's own glTF importer, headless, as an animator would (scene
// at the file's fps first): one armature of the 23 joints, a skinned mesh, one action whose
// keys land on whole frames, and joints where three.js's GLTFLoader puts them. Skips, saying
// so, where Blender is not installed (CI machines; `apt-get install -y blender python3-numpy`).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { AnimationMixer, Vector3 } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { defined } from './helpers/defined';
import { load, ready, skipNote } from './wasm-native';

const SCRIPT = new URL('../blender/import_glb.py', import.meta.url).pathname;

function hasBlender(): boolean {
  try {
    execFileSync('blender', ['--version'], { stdio: 'ignore', timeout: 30000 });
    return true;
  } catch {
    return false;
  }
}
const blender = hasBlender();
if (!blender) console.log('SKIPPED blender-import: Blender is not installed');
skipNote('blender-import');

const FPS = 24;
const FRAMES_CHECKED = [0, 7, 30];

describe.skipIf(!blender || !ready)("Blender's glTF importer", async () => {
  const { model } = await load();

  it('makes one armature of 23 bones, a skinned mesh and one action at the chosen fps', async () => {
    const out = model.export(
      new Float64Array([]),
      5,
      'sample',
      'sample 5',
      JSON.stringify({ format: 'glb', fps: FPS, cycles: 2 }),
    );
    const bytes: Uint8Array = out.bytes();
    const frames: number = out.frames;
    out.free();
    const file = join(mkdtempSync(join(tmpdir(), 'eg-blender-')), 'sample5.glb');
    writeFileSync(file, bytes);
    const log = execFileSync(
      'blender',
      [
        '-b',
        '--factory-startup',
        '--python',
        SCRIPT,
        '--',
        file,
        String(FPS),
        FRAMES_CHECKED.join(','),
      ],
      { encoding: 'utf8', timeout: 120000 },
    );
    const line = log.split('\n').find((l) => l.startsWith('EIGENGAIT-JSON '));
    expect(line, log.slice(-2000)).toBeDefined();
    const report = JSON.parse(defined(line, 'the report line').slice('EIGENGAIT-JSON '.length));
    const names = JSON.parse(model.skeletonJson()).joints.map((j: { name: string }) => j.name);
    expect(report.armatures).toHaveLength(1);
    expect(report.armatures[0].bones).toEqual(names);
    expect(report.skinned_meshes).toHaveLength(1);
    expect(report.skinned_meshes[0].vertex_groups).toBe(23);
    expect(report.skinned_meshes[0].materials).toHaveLength(4);
    expect(report.actions).toHaveLength(1);
    // Keys 0..frames (the last closes the loop), each on a whole frame at the scene's rate.
    expect(report.actions[0].frame_range).toEqual([0, frames]);
    expect(report.actions[0].keys).toBe(frames + 1);
    expect(report.actions[0].keys_on_whole_frames).toBe(true);

    // Blender poses the joints where three.js does.
    const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    const gltf: GLTF = await new Promise((resolve, reject) =>
      new GLTFLoader().parse(data as ArrayBuffer, '', resolve, reject),
    );
    const mixer = new AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]).play();
    let worst = 0;
    for (const f of FRAMES_CHECKED) {
      mixer.setTime(f / FPS);
      gltf.scene.updateMatrixWorld(true);
      for (const [name, at] of Object.entries(report.positions[String(f)])) {
        const p = defined(gltf.scene.getObjectByName(name), name).getWorldPosition(new Vector3());
        worst = Math.max(worst, p.distanceTo(new Vector3(...(at as [number, number, number]))));
      }
    }
    console.log(`blender vs three.js joint positions: worst ${worst} m`);
    expect(worst).toBeLessThan(1e-3); // metres
  });
});
