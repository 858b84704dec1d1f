//! The 3D view around the crowd: renderer, default camera, orbit controls, resizing, the
//! animation loop, click-to-pick (a click, not an orbit drag) and following one character.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createCrowd, type Crowd, type CrowdModel } from './crowd/index';
import { createFollower } from './crowd/follow';
import { openWhenLinked } from './shadergate';

export type { Crowd };

export interface View3D {
  renderer: THREE.WebGLRenderer;
  camera: THREE.PerspectiveCamera;
  crowd: Crowd;
  frames: () => number;
  /** Follows character i with the camera, or stops following (null). */
  follow(i: number | null): void;
  /** Pixel position (relative to the canvas) of character i's chest, for tests and labels. */
  screenOf(i: number): [number, number] | null;
  /** Makes the default camera frame a crowd of this many characters. */
  frameCrowd(count: number): void;
  /** Pixels at the scene's left covered by an overlay (the control panel): the default camera
   *  centres its picture on the rest, so the crowd stands in the part that can be seen. */
  setInset(px: number): void;
  /** Hands the clock and, when `draw` returns true, the picture to another view (views/). */
  setDriver(d: Driver | null): void;
}

export interface Driver {
  /** Animation seconds for `dt` real seconds (playback speed, pauses and frame steps). */
  advance(dt: number): number;
  /** Draws the frame instead of the crowd (solo and compare); false lets the crowd draw. */
  draw(): boolean;
}

/** Longest the view waits for its shaders before drawing anyway, ms. */
const COMPILE_WAIT_MS = 3000;

export function createView(
  stage: HTMLElement,
  model: CrowdModel,
  onPick: (i: number | null) => void,
): View3D {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  renderer.domElement.className = 'scene';
  stage.prepend(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xcfd8e3);
  scene.fog = new THREE.Fog(0xcfd8e3, 60, 160);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 400);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = true;
  controls.maxPolarAngle = Math.PI * 0.49;
  controls.target.set(0, 0.9, 0);
  const crowd = createCrowd({ renderer, scene, model });

  let inset = 0;
  const resize = () => {
    const w = stage.clientWidth || 640,
      h = stage.clientHeight || 480;
    renderer.setSize(w, h, false);
    // The picture is the left w pixels of one (w + inset) wide, so its centre sits inset / 2 to
    // the right (aspect is the full picture's; see PerspectiveCamera.setViewOffset).
    const left = Math.min(inset, w / 2);
    camera.aspect = (w + left) / h;
    if (left > 0) camera.setViewOffset(w + left, h, 0, 0, w, h);
    else camera.clearViewOffset();
    camera.updateProjectionMatrix();
  };
  new ResizeObserver(resize).observe(stage);
  resize();

  const follower = createFollower(crowd, camera, controls);
  let driver: Driver | null = null;
  let frames = 0;
  let last = performance.now();
  // The scene's and the pose passes' programs compile and link before the first draw (in the
  // GPU process, where the browser can: shadergate.ts), and that first draw is the crowd's
  // stand-in (crowd/index.ts), so the frame that first shows a crowd links nothing.
  let compiled = false;
  const draw = () => {
    const now = performance.now();
    // Long pauses (a hidden tab) should not make everyone jump ahead.
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    if (!driver) crowd.update(dt);
    const step = driver ? driver.advance(dt) : 0;
    if (!driver?.draw()) {
      if (driver) crowd.setTime(crowd.time + step);
      follower.update();
      controls.update();
      renderer.render(scene, camera);
    }
    frames++;
  };
  openWhenLinked(
    renderer,
    () => {
      renderer.compile(scene, camera);
      crowd.compilePasses();
      // Sent to the GPU process now, so the links run there while this thread builds the views.
      renderer.getContext().flush();
    },
    () => {
      compiled = true;
      // The first frame goes out as soon as the page's thread is free rather than at the next
      // animation frame, which the page's own first paint holds back (some 200 ms under
      // software rendering): while the worker is still generating, it waits out the links still
      // running (all of them where the browser cannot link in parallel), links the shadow's
      // program (compiled only when first drawn) and sets up the targets.
      setTimeout(() => {
        if (frames === 0) draw();
      }, 0);
    },
    COMPILE_WAIT_MS,
  );
  const tick = () => {
    if (compiled) draw();
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);

  // A click picks; a drag (orbiting) does not.
  let down: [number, number] | null = null;
  renderer.domElement.addEventListener('pointerdown', (e) => {
    down = [e.clientX, e.clientY];
  });
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 5) return;
    const r = renderer.domElement.getBoundingClientRect();
    const hit = crowd.pick(
      ((e.clientX - r.left) / r.width) * 2 - 1,
      -((e.clientY - r.top) / r.height) * 2 + 1,
      camera,
    );
    onPick(hit < 0 ? null : hit);
  });

  return {
    renderer,
    camera,
    crowd,
    frames: () => frames,
    setDriver(d) {
      driver = d;
    },
    setInset(px) {
      if (px === inset) return;
      inset = Math.max(0, px);
      resize();
    },
    follow(i) {
      follower.follow(i ?? -1);
    },
    screenOf(i) {
      if (i < 0 || i >= crowd.stats().characters) return null;
      const v = crowd
        .worldPosition(i, new THREE.Vector3())
        .add(new THREE.Vector3(0, 0.25, 0))
        .project(camera);
      if (v.z > 1 || Math.abs(v.x) > 0.95 || Math.abs(v.y) > 0.95) return null;
      const r = renderer.domElement.getBoundingClientRect();
      return [((v.x + 1) / 2) * r.width, ((1 - v.y) / 2) * r.height];
    },
    frameCrowd(count) {
      // Close enough that people read as people: the plaza itself can be much larger (fast,
      // broken gaits spread it to 100 m and more), and the user can orbit and zoom out.
      // Past 500 characters the plaza widens; the camera backs off with the square root of the count.
      const d = Math.min(
        35 * Math.max(1, Math.sqrt(count / 500)),
        Math.max(8, Math.sqrt(count) * 1.6),
      );
      camera.position.set(d * 0.55, d * 0.5 + 1, d * 0.8);
      controls.target.set(0, 0.9, 0);
      controls.update();
    },
  };
}
