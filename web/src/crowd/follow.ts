//! Follow one character with an orbit camera: the camera keeps its offset from the character
//! and OrbitControls keep working around it.

import * as THREE from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Crowd } from './index';

export interface Follower {
  /** Character to follow, or -1 to stop. */
  follow(i: number): void;
  /** Call once per frame after crowd.update(). */
  update(): void;
  readonly following: number;
}

export function createFollower(
  crowd: Crowd,
  camera: THREE.Camera,
  controls: OrbitControls,
): Follower {
  let target = -1;
  const now = new THREE.Vector3();
  const step = new THREE.Vector3();
  return {
    get following() {
      return target;
    },
    follow(i) {
      target = i;
      if (i < 0) return;
      crowd.worldPosition(i, now);
      // Start close behind the character, then the user may orbit freely.
      const offset = camera.position.clone().sub(controls.target).setLength(6);
      controls.target.copy(now);
      camera.position.copy(now).add(offset);
    },
    update() {
      if (target < 0) return;
      crowd.worldPosition(target, now);
      camera.position.add(step.subVectors(now, controls.target));
      controls.target.copy(now);
    },
  };
}
