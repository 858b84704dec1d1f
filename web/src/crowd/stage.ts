//! The ground and the lights: a large plane that takes shadows, a sky/ground fill light and
//! a sun whose shadow camera is sized to the plaza (metres).

import * as THREE from 'three';

export interface Stage {
  /** Resizes the ground and the sun's shadow camera to cover a plaza of this radius (metres). */
  fit(extent: number): void;
  dispose(): void;
}

export function createStage(scene: THREE.Scene, renderer: THREE.WebGLRenderer): Stage {
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  const group = new THREE.Group();
  group.name = 'crowd-stage';
  const groundMaterial = new THREE.MeshStandardMaterial({ color: 0x8a8f86, roughness: 0.95 });
  const ground = new THREE.Mesh(new THREE.CircleGeometry(1, 96), groundMaterial);
  ground.name = 'ground';
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  group.add(ground);
  // Rings every 5 m so the eye can judge speed and distance.
  const rings = new THREE.LineSegments(
    ringsGeometry(20, 5),
    new THREE.LineBasicMaterial({ color: 0x6f746b }),
  );
  rings.position.y = 0.002;
  group.add(rings);
  group.add(new THREE.HemisphereLight(0xdfe8ff, 0x5a5040, 1.2));
  const sun = new THREE.DirectionalLight(0xfff4e0, 2.2);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  sun.shadow.bias = -0.0005;
  sun.shadow.normalBias = 0.02;
  group.add(sun, sun.target);
  scene.add(group);
  const stage: Stage = {
    fit(extent: number) {
      const r = Math.max(10, extent + 5);
      ground.scale.setScalar(r * 3);
      rings.geometry.dispose();
      rings.geometry = ringsGeometry(r, 5);
      sun.position.set(r * 0.5, r * 1.2, r * 0.8);
      const cam = sun.shadow.camera;
      cam.left = -r;
      cam.right = r;
      cam.top = r;
      cam.bottom = -r;
      cam.near = 0.1;
      cam.far = r * 4;
      cam.updateProjectionMatrix();
    },
    dispose() {
      scene.remove(group);
      ground.geometry.dispose();
      groundMaterial.dispose();
      rings.geometry.dispose();
      (rings.material as THREE.Material).dispose();
      sun.dispose();
    },
  };
  stage.fit(20);
  return stage;
}

function ringsGeometry(maxRadius: number, step: number): THREE.BufferGeometry {
  const points: number[] = [];
  const segments = 128;
  for (let r = step; r <= maxRadius; r += step) {
    for (let k = 0; k < segments; k++) {
      const a = (2 * Math.PI * k) / segments,
        b = (2 * Math.PI * (k + 1)) / segments;
      points.push(r * Math.sin(a), 0, r * Math.cos(a), r * Math.sin(b), 0, r * Math.cos(b));
    }
  }
  return new THREE.BufferGeometry().setAttribute(
    'position',
    new THREE.Float32BufferAttribute(points, 3),
  );
}
