// The procedural mannequin: skin weights, bone indices, size and orientation of its faces.
import { describe, expect, it } from 'vitest';
import { buildMannequin, INFLUENCES } from '../../web/src/crowd/mannequin';
import { parseSkeleton, JOINT_COUNT } from '../../web/src/crowd/skeleton';
import { syntheticModel } from './helpers/synthetic-model';

const skeleton = parseSkeleton(syntheticModel().skeletonJson());
const body = buildMannequin(skeleton);
const vertices = body.positions.length / 3;

describe('mannequin', () => {
  it('has skin weights that sum to 1 on real bones', () => {
    for (let v = 0; v < vertices; v++) {
      let sum = 0;
      for (let k = 0; k < INFLUENCES; k++) {
        const w = body.skinWeight[v * INFLUENCES + k];
        expect(w).toBeGreaterThanOrEqual(0);
        if (w > 0) expect(body.skinIndex[v * INFLUENCES + k]).toBeLessThan(JOINT_COUNT);
        sum += w;
      }
      expect(Math.abs(sum - 1)).toBeLessThan(1e-5);
    }
  });

  it('moves every bone that carries flesh, and is low-poly', () => {
    const used = new Set<number>();
    body.skinWeight.forEach((w, k) => {
      if (w > 0) used.add(body.skinIndex[k]);
    });
    // Joints with zero-length bones (Neck, the shoulders, LowerBack) may carry little; limbs must.
    for (const name of [
      'LeftUpLeg',
      'LeftLeg',
      'LeftFoot',
      'RightLeg',
      'LeftArm',
      'LeftForeArm',
      'RightHand',
      'Head',
      'Spine1',
    ]) {
      expect(used.has(skeleton.names.indexOf(name)), name).toBe(true);
    }
    const triangles = body.index.length / 3;
    expect(triangles).toBeGreaterThan(200);
    expect(triangles).toBeLessThan(1500);
    for (const i of body.index) expect(i).toBeLessThan(vertices);
  });

  it('stands like a person: feet near the floor, head on top, about 1.7 m tall', () => {
    let low = Infinity,
      high = -Infinity;
    for (let v = 0; v < vertices; v++) {
      low = Math.min(low, body.positions[v * 3 + 1]);
      high = Math.max(high, body.positions[v * 3 + 1]);
    }
    expect(high - low).toBeGreaterThan(1.5);
    expect(high - low).toBeLessThan(2.0);
  });

  it('has faces that point outwards (winding agrees with the normals)', () => {
    let agree = 0;
    const p = body.positions,
      n = body.normals;
    for (let t = 0; t < body.index.length; t += 3) {
      const [a, b, c] = [body.index[t], body.index[t + 1], body.index[t + 2]];
      const e1 = [0, 1, 2].map((k) => p[b * 3 + k] - p[a * 3 + k]);
      const e2 = [0, 1, 2].map((k) => p[c * 3 + k] - p[a * 3 + k]);
      const face = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
      ];
      const dot = [0, 1, 2].reduce(
        (s, k) => s + face[k] * (n[a * 3 + k] + n[b * 3 + k] + n[c * 3 + k]),
        0,
      );
      if (dot > 0) agree++;
    }
    expect(agree).toBe(body.index.length / 3);
  });
  it('closes the toe joint: the foot and the toes meet in one ring, not two rings at an angle', () => {
    for (const side of ['Left', 'Right']) {
      const foot = skeleton.names.indexOf(`${side}Foot`),
        toe = skeleton.names.indexOf(`${side}ToeBase`);
      // The vertices shared half-and-half by the foot and the toe: the foot's last ring and end
      // cap, the toes' first ring and start cap, SIDES vertices each.
      const joint = new Set<string>();
      let count = 0;
      for (let v = 0; v < vertices; v++) {
        const w = new Map<number, number>();
        for (let k = 0; k < INFLUENCES; k++)
          if (body.skinWeight[v * INFLUENCES + k] > 0)
            w.set(body.skinIndex[v * INFLUENCES + k], body.skinWeight[v * INFLUENCES + k]);
        if (w.size !== 2 || Math.abs((w.get(foot) ?? 0) - 0.5) > 1e-6) continue;
        if (Math.abs((w.get(toe) ?? 0) - 0.5) > 1e-6) continue;
        count++;
        joint.add([0, 1, 2].map((c) => body.positions[v * 3 + c].toFixed(5)).join(','));
      }
      expect(count, side).toBe(24);
      // Four rings of 6 on 6 places: the two tubes' rings are the same ellipse.
      expect(joint.size, side).toBe(6);
    }
  });
});

describe('skeleton parsing', () => {
  it('accumulates rest positions from the offsets', () => {
    const j = skeleton.names.indexOf('LeftFoot');
    let y = 0;
    for (let c = j; c > 0; c = skeleton.parents[c]) y += skeleton.offsets[c * 3 + 1];
    expect(skeleton.rest[j * 3 + 1]).toBeCloseTo(y, 6);
  });

  it('refuses bad skeletons with a message naming the joint', () => {
    expect(() => parseSkeleton('{')).toThrow(/not JSON/);
    expect(() => parseSkeleton('{"joints":[]}')).toThrow(/23 joints/);
    const doc = JSON.parse(syntheticModel().skeletonJson());
    doc.joints[5].parent = 9;
    expect(() => parseSkeleton(JSON.stringify(doc))).toThrow(/joint 5 \(RightUpLeg\) has parent 9/);
    doc.joints[5].parent = 0;
    doc.joints[7].offset = [0, 'x', 0];
    expect(() => parseSkeleton(JSON.stringify(doc))).toThrow(/joint 7 .*offset/);
  });
});
