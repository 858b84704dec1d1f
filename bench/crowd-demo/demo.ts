//! The crowd demo page (bench/crowd-demo/index.html): the crowd alone, on the synthetic stand-in or the
//! real model, with an orbit camera, click to pick and follow. URL: ?n=500&model=synthetic|real
//! &color=variety|y&dims=N&distinct=1 (one individual per character) &mode=baseline (one SkinnedMesh
//! per character, posed on the CPU). Also the page the crowd benchmark drives (window.crowdDemo).

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createBaselineCrowd } from './baseline';
import { createCrowd, type Crowd, type CrowdModel } from '../../web/src/crowd/index';
import { createFollower } from '../../web/src/crowd/follow';
import { syntheticModel } from '../../tests/web/helpers/synthetic-model';

async function loadModel(kind: string): Promise<{
  model: CrowdModel;
  individuals: (
    n: number,
    dims: number,
  ) => { scores: Float64Array; sample: Int32Array; y: Float64Array };
  maxDims: number;
}> {
  if (kind === 'real') {
    // Loaded only for model=real, so the synthetic page works without web/pkg being current.
    const wasm = await import('../../web/pkg/eigengait_wasm.js');
    await wasm.default({
      module_or_path: (await import('../../web/pkg/eigengait_wasm_bg.wasm?url')).default,
    });
    const bytes = new Uint8Array(await (await fetch('models/gait.egm')).arrayBuffer());
    const model = new wasm.GaitModel(bytes);
    return {
      model,
      maxDims: model.componentCount,
      individuals(n, dims) {
        const gen = new wasm.Generator(
          model,
          JSON.stringify({
            method: 'direct',
            target: n,
            seed: 1,
            alpha: 2,
            threshold: 0.3,
            dims,
            blend: null,
            sigma_k: 0,
            sigma_components: [],
            sigma_from: 'samples',
          }),
        );
        while (!gen.step(100000)) {
          /* the demo waits; the app runs this in a worker */
        }
        return { scores: gen.scores(), sample: gen.sample(), y: gen.y() };
      },
    };
  }
  const model = syntheticModel();
  return {
    model,
    maxDims: model.componentCount,
    individuals: (n, dims) => model.randomIndividuals(n, dims, 3),
  };
}

async function main(): Promise<void> {
  const q = new URLSearchParams(location.search);
  const n = Math.min(20000, Math.max(0, Number(q.get('n') ?? 500) | 0));
  const status = document.getElementById('status') as HTMLElement;
  const renderer = new THREE.WebGLRenderer({ antialias: q.get('aa') !== '0' });
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio));
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xb9c7d6);
  scene.fog = new THREE.Fog(0xb9c7d6, 80, 400);
  const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.1, 1000);
  const controls = new OrbitControls(camera, renderer.domElement);
  const { model, individuals, maxDims } = await loadModel(q.get('model') ?? 'synthetic');
  const dims = Math.min(maxDims, Math.max(1, Number(q.get('dims') ?? Math.min(20, maxDims)) | 0));
  const crowd: Crowd = createCrowd({ renderer, scene, model, seed: 1 });
  const ind = individuals(Math.max(1, q.get('distinct') === '1' ? n : Math.min(n, 2000)), dims);
  const baseline = q.get('mode') === 'baseline' ? createBaselineCrowd(scene, model, 1) : null;
  // The baseline keeps the instanced crowd's stage and layout but hides its mesh.
  for (const c of [crowd, baseline]) c?.setIndividuals(ind.scores, ind.sample, ind.y, dims);
  crowd.setCount(n);
  baseline?.setCount(n);
  crowd.mesh.visible = baseline === null;
  crowd.setColorMode(q.get('color') === 'y' ? 'y' : 'variety');
  const r = crowd.extent();
  camera.position.set(r * 0.9 + 6, r * 0.45 + 3, r * 0.9 + 6);
  controls.target.set(0, 0.8, 0);
  controls.update();
  const follower = createFollower(crowd, camera, controls);
  renderer.domElement.addEventListener('pointerdown', (e) => {
    const rect = renderer.domElement.getBoundingClientRect();
    const i = crowd.pick(
      ((e.clientX - rect.left) / rect.width) * 2 - 1,
      -((e.clientY - rect.top) / rect.height) * 2 + 1,
      camera,
    );
    crowd.highlight(i);
    follower.follow(q.has('follow') ? i : -1);
    status.textContent = i >= 0 ? `character ${i} (individual ${crowd.individualOf(i)})` : '';
  });
  const clock = new THREE.Clock();
  const frame = (dt: number) => {
    if (baseline) baseline.update(dt);
    else crowd.update(dt);
    follower.update();
    controls.update();
    renderer.render(scene, camera);
  };
  (window as unknown as { crowdDemo: unknown }).crowdDemo = {
    crowd,
    baseline,
    dims,
    renderer,
    scene,
    camera,
    frame,
    controls,
    follower,
  };
  if (q.get('manual') === '1') return; // the benchmark and screenshots step frames themselves
  renderer.setAnimationLoop(() => frame(clock.getDelta()));
}

main().catch((e) => {
  (document.getElementById('status') as HTMLElement).textContent = `Error: ${(e as Error).message}`;
  console.error(e);
});
