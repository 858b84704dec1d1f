//! The solo and compare screens: one or two lanes (lane.ts) drawn on the page's own renderer in
//! viewports. Solo: the perspective view large on the left (the walker fills about two thirds
//! of its height), orthographic side and front views stacked on the right. Compare: two columns
//! with the same perspective camera over the same side view, both walkers at the same point
//! of their cycles. Labels are HTML over the canvas, so they stay sharp and large.

import * as THREE from 'three';
import { Lane, type Gait, type LaneModel } from './lane';

export interface Shown {
  gait: Gait;
  /** One line over the lane: what it is ("the picked individual, Y = 0.62"). */
  title: string;
}

interface Viewport {
  lane: number;
  camera: THREE.Camera;
  /** Left, top, width, height as fractions of the canvas. */
  box: [number, number, number, number];
  label: string;
}

/** Share of the width the solo perspective view takes; the orthographic views share the rest. */
const SOLO_SPLIT = 0.62;
/** Orthographic half-height, metres: a 1.8 m walker with room for a high foot. */
const ORTHO_HALF = 1.1;

function ortho(position: THREE.Vector3): THREE.OrthographicCamera {
  const c = new THREE.OrthographicCamera(-1, 1, ORTHO_HALF, -ORTHO_HALF, 0.1, 50);
  c.position.copy(position);
  c.lookAt(0, 0.9, 0);
  return c;
}

function perspective(): THREE.PerspectiveCamera {
  // A narrow lens from 4.0 m: little foreshortening of the near foot; the walker fills over
  // half the view's height with headroom for the title (from 4.3 m a shorter generated walker
  // measured 0.49 of it, head to lowest foot).
  const c = new THREE.PerspectiveCamera(30, 1, 0.1, 60);
  c.position.set(2.8, 1.5, 2.8);
  c.lookAt(0, 0.98, 0);
  return c;
}

export class Screen {
  private lanes: Lane[] = [];
  private viewports: Viewport[] = [];
  private readonly labels: HTMLElement;
  private cycles = 0;
  private titles: string[] = [];
  private placed = '';
  private readonly size = new THREE.Vector2();

  /** `insets()`: CSS pixels kept clear at the bottom for the playback bar and the folded panel. */
  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    private readonly model: LaneModel,
    stage: HTMLElement,
    private readonly seed: number,
    private readonly bottomInset: () => number,
  ) {
    this.labels = document.createElement('div');
    this.labels.id = 'screen-labels';
    this.labels.hidden = true;
    stage.appendChild(this.labels);
  }

  /** Shows one gait (solo) or two (compare: the reference first, on the left). */
  show(shown: Shown[]): void {
    while (this.lanes.length < shown.length)
      this.lanes.push(new Lane(this.renderer, this.model, this.seed));
    shown.forEach((s, i) => {
      this.lanes[i].show(s.gait);
    });
    this.titles = shown.map((s) => s.title);
    this.viewports = shown.length === 1 ? soloLayout() : compareLayout(shown.length);
    this.labels.hidden = false;
    const { size, inset, key } = this.layout();
    this.writeLabels(size, inset, key);
  }

  hide(): void {
    this.labels.hidden = true;
    this.viewports = [];
  }

  get count(): number {
    return this.viewports.length === 0 ? 0 : this.titles.length;
  }

  /** Cycle position of the first (reference) lane, 0..1. */
  get phase(): number {
    return this.cycles - Math.floor(this.cycles);
  }
  set phase(p: number) {
    this.cycles = Math.floor(this.cycles) + p;
  }

  /** Advances by `dt` animation seconds at the last lane's tempo (the generated gait's) and by frame steps. */
  advance(dt: number, frames: number, framesPerCycle: number): void {
    const lead = this.lanes[this.titles.length - 1];
    if (!lead) return;
    this.cycles += dt / lead.duration + frames / framesPerCycle;
  }

  /** The canvas size and the inset under the views (read once a frame: the inset reads the
   *  page's layout), and a key that changes when either does. */
  private layout(): { size: THREE.Vector2; inset: number; key: string } {
    const size = this.renderer.getSize(this.size);
    const inset = this.bottomInset();
    return { size, inset, key: `${size.x}x${size.y}/${inset}` };
  }

  /** A viewport's box in CSS pixels of the canvas (x, y from the top, width, height). */
  private pixels(
    box: [number, number, number, number],
    size: THREE.Vector2,
    inset: number,
  ): [number, number, number, number] {
    const h = Math.max(1, size.y - inset);
    return [
      Math.round(box[0] * size.x),
      Math.round(box[1] * h),
      Math.round(box[2] * size.x),
      Math.round(box[3] * h),
    ];
  }

  render(): void {
    const { size, inset, key } = this.layout();
    if (key !== this.placed) this.writeLabels(size, inset, key);
    // The canvas outside the viewports (under the bar) in the scene's colour.
    this.renderer.setClearColor(0xe9edf2);
    this.renderer.clear();
    // Every lane at the same point of its cycle: in step, whatever their tempos.
    for (let i = 0; i < this.titles.length; i++) this.lanes[i].setCycles(this.cycles);
    this.renderer.setScissorTest(true);
    for (const v of this.viewports) {
      const [x, top, width, height] = this.pixels(v.box, size, inset);
      const y = size.y - top - height;
      aspect(v.camera, width / Math.max(1, height));
      this.renderer.setViewport(x, y, width, height);
      this.renderer.setScissor(x, y, width, height);
      this.renderer.render(this.lanes[v.lane].scene, v.camera);
    }
    this.renderer.setScissorTest(false);
    this.renderer.setViewport(0, 0, size.x, size.y);
  }

  /** Where lane i's walker's head and feet are on the canvas (CSS pixels), for tests. */
  extentOf(i: number): { top: number; bottom: number; height: number } | null {
    const v = this.viewports.find(
      (p) => p.lane === i && p.camera instanceof THREE.PerspectiveCamera,
    );
    if (!v) return null;
    const bones = this.lanes[i].crowd.readBones(0);
    const size = this.renderer.getSize(new THREE.Vector2());
    const [, vTop, , vHeight] = this.pixels(v.box, size, this.bottomInset());
    let top = Infinity,
      bottom = -Infinity;
    const p = new THREE.Vector3();
    for (let j = 0; j < bones.length / 8; j++) {
      p.set(bones[j * 8 + 4], bones[j * 8 + 5], bones[j * 8 + 6]).project(v.camera);
      const y = vTop + ((1 - p.y) / 2) * vHeight;
      top = Math.min(top, y);
      bottom = Math.max(bottom, y);
    }
    return { top, bottom, height: size.y };
  }

  /** Titles over the top of each column, view names inside each view. */
  private writeLabels(size: THREE.Vector2, inset: number, placed: string): void {
    this.labels.replaceChildren();
    const put = (text: string, left: number, top: number, width: number, cls: string) => {
      const d = document.createElement('div');
      d.className = cls;
      d.textContent = text;
      Object.assign(d.style, { left: `${left}px`, top: `${top}px`, width: `${width}px` });
      this.labels.appendChild(d);
      return d;
    };
    const columns = this.titles.length;
    // Over the top of each column; the cameras leave the walkers headroom for two lines.
    const width = columns === 1 ? SOLO_SPLIT * size.x : size.x / columns;
    this.titles.forEach((t, i) => {
      put(t, i * width, 0, width, 'lane-title');
    });
    for (const v of this.viewports) {
      if (!v.label) continue;
      const [x, y, w] = this.pixels(v.box, size, inset);
      put(v.label, x, y, w, 'view-label');
    }
    this.placed = placed;
  }
}

function aspect(camera: THREE.Camera, a: number): void {
  if (camera instanceof THREE.PerspectiveCamera) {
    camera.aspect = a;
  } else if (camera instanceof THREE.OrthographicCamera) {
    camera.left = -ORTHO_HALF * a;
    camera.right = ORTHO_HALF * a;
  }
  (camera as THREE.PerspectiveCamera).updateProjectionMatrix();
}

/** The walker faces +X: the side camera looks along -Z (walking to the right), the front one along -X. */
function sideCamera(): THREE.OrthographicCamera {
  return ortho(new THREE.Vector3(0, 1.5, 10));
}

function soloLayout(): Viewport[] {
  return [
    { lane: 0, camera: perspective(), box: [0, 0, SOLO_SPLIT, 1], label: '' },
    {
      lane: 0,
      camera: sideCamera(),
      box: [SOLO_SPLIT, 0, 1 - SOLO_SPLIT, 0.5],
      label: 'side (orthographic)',
    },
    {
      lane: 0,
      camera: ortho(new THREE.Vector3(10, 1.5, 0)),
      box: [SOLO_SPLIT, 0.5, 1 - SOLO_SPLIT, 0.5],
      label: 'front (orthographic)',
    },
  ];
}

function compareLayout(n: number): Viewport[] {
  const out: Viewport[] = [];
  for (let i = 0; i < n; i++) {
    const l = i / n,
      w = 1 / n;
    out.push({ lane: i, camera: perspective(), box: [l, 0, w, 0.7], label: '' });
    out.push({
      lane: i,
      camera: sideCamera(),
      box: [l, 0.7, w, 0.3],
      label: 'side (orthographic)',
    });
  }
  return out;
}
