//! One gait on its own little stage, for the solo and compare views: a single character walking
//! on the spot (crowd/inplace.ts) on a ground grid that scrolls under it at the gait's own
//! speed, like a treadmill, so a planted foot that does not slide stays on its grid line.
//! The character faces +X; distances in metres, the cycle position as a phase 0..1.

import type { Base } from '../generation';
import * as THREE from 'three';
import { DURATION_RANGE } from '../crowd/characters';
import { createCrowd, type Crowd, type CrowdModel } from '../crowd/index';

/** What a lane plays: one individual of the generated set, or a real sample (its own scores). */
export interface Gait {
  scores: Float64Array;
  /** Base sample whose higher components it keeps, or -1 (the mean's). */
  sample: number;
  y: number;
  dims: number;
}

export interface LaneModel extends CrowdModel {
  features(scores: Float64Array, sample: number, mode: Base): Float32Array;
}

/** Grid cell, metres: small enough to read a stride off, large enough to see at 1024 x 768. */
const CELL = 0.25;
const GRID_SIZE = 12;

export class Lane {
  readonly scene = new THREE.Scene();
  readonly crowd: Crowd;
  /** Cycle duration (seconds, as the crowd clamps it) and forward travel per cycle (metres). */
  duration = 1;
  forward = 0;
  private readonly grid = new THREE.Group();

  constructor(
    renderer: THREE.WebGLRenderer,
    private readonly model: LaneModel,
    seed: number,
  ) {
    this.scene.background = new THREE.Color(0xe9edf2);
    this.scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x6a6250, 1.5));
    const sun = new THREE.DirectionalLight(0xfff4e0, 1.8);
    sun.position.set(3, 6, 4);
    this.scene.add(sun);
    const floor = new THREE.Mesh(
      new THREE.PlaneGeometry(GRID_SIZE, GRID_SIZE),
      new THREE.MeshStandardMaterial({ color: 0xc9ccc4, roughness: 1 }),
    );
    floor.rotation.x = -Math.PI / 2;
    floor.position.y = -0.002;
    this.scene.add(floor);
    const fine = new THREE.GridHelper(GRID_SIZE, GRID_SIZE / CELL, 0x9aa093, 0x9aa093);
    const metres = new THREE.GridHelper(GRID_SIZE, GRID_SIZE, 0x3f4640, 0x3f4640);
    metres.position.y = 0.001;
    this.grid.add(fine, metres);
    this.scene.add(this.grid);
    this.crowd = createCrowd({
      renderer,
      scene: this.scene,
      model,
      seed,
      stage: false,
      inPlace: true,
    });
  }

  show(g: Gait): void {
    this.crowd.setIndividuals(
      Float64Array.from(g.scores),
      Int32Array.of(g.sample),
      Float64Array.of(g.y),
      g.dims,
    );
    this.crowd.setCount(1);
    const f = this.model.features(Float64Array.from(g.scores), g.sample, 'winner');
    const n = f.length;
    // The same clamp the crowd applies, so phase and pose agree.
    this.duration = Math.min(DURATION_RANGE[1], Math.max(DURATION_RANGE[0], f[n - 2]));
    this.forward = Number.isFinite(f[n - 3]) ? f[n - 3] : 0;
  }

  /** Poses the character at `cycles` cycles from its heel strike (any real number). */
  setCycles(cycles: number): void {
    const phase = cycles - Math.floor(cycles);
    this.crowd.setTime(phase * this.duration);
    // The ground moves back under the walker by the gait's own travel; the pattern repeats each metre.
    const travel = this.forward * cycles;
    this.grid.position.x = -(travel - Math.floor(travel));
  }

  dispose(): void {
    this.crowd.dispose();
  }
}
