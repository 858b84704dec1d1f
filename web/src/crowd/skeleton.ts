//! The canonical skeleton as the crowd sees it: parsed from `GaitModel.skeletonJson()`, with
//! rest positions accumulated from the offsets (metres, Y up, the character's own frame).

/** One joint as `skeletonJson()` gives it (docs/CONTRACTS.md). Offsets in metres. */
export interface JointJson {
  name: string;
  parent: number;
  offset: [number, number, number];
  end_site: [number, number, number] | null;
}

export interface Skeleton {
  names: string[];
  /** parents[j] < j for every j > 0; -1 for the root. */
  parents: Int32Array;
  /** Offset of each joint from its parent, 3 floats per joint, metres. */
  offsets: Float32Array;
  /** End-site offset from its joint, or null. */
  endSites: ([number, number, number] | null)[];
  /** Rest (bind) position of each joint, 3 floats per joint, metres, root at the origin. */
  rest: Float32Array;
}

/** The 23 joints of docs/CONTRACTS.md, by name, for code that needs a particular bone. */
export const JOINT = {
  Hips: 0,
  LeftUpLeg: 1,
  LeftLeg: 2,
  LeftFoot: 3,
  LeftToeBase: 4,
  RightUpLeg: 5,
  RightLeg: 6,
  RightFoot: 7,
  RightToeBase: 8,
  LowerBack: 9,
  Spine: 10,
  Spine1: 11,
  Neck: 12,
  Neck1: 13,
  Head: 14,
  LeftShoulder: 15,
  LeftArm: 16,
  LeftForeArm: 17,
  LeftHand: 18,
  RightShoulder: 19,
  RightArm: 20,
  RightForeArm: 21,
  RightHand: 22,
} as const;

export const JOINT_COUNT = 23;

function isVec3(v: unknown): v is [number, number, number] {
  return (
    Array.isArray(v) &&
    v.length === 3 &&
    v.every((x) => typeof x === 'number' && Number.isFinite(x))
  );
}

/** Parses and checks `skeletonJson()`; throws an Error naming the joint and field at fault. */
export function parseSkeleton(json: string): Skeleton {
  let doc: { joints?: unknown };
  try {
    doc = JSON.parse(json);
  } catch (e) {
    throw new Error(`crowd: skeletonJson is not JSON: ${(e as Error).message}`);
  }
  const joints = doc.joints;
  if (!Array.isArray(joints) || joints.length !== JOINT_COUNT) {
    throw new Error(
      `crowd: skeletonJson must list ${JOINT_COUNT} joints, got ${Array.isArray(joints) ? joints.length : typeof joints}`,
    );
  }
  const n = joints.length;
  const parents = new Int32Array(n);
  const offsets = new Float32Array(n * 3);
  const rest = new Float32Array(n * 3);
  const names: string[] = [];
  const endSites: ([number, number, number] | null)[] = [];
  joints.forEach((raw: JointJson, j: number) => {
    if (typeof raw?.name !== 'string') throw new Error(`crowd: skeleton joint ${j} has no name`);
    const p = raw.parent;
    if (!Number.isInteger(p) || (j === 0 ? p !== -1 : p < 0 || p >= j)) {
      throw new Error(
        `crowd: skeleton joint ${j} (${raw.name}) has parent ${p}; parents must come first`,
      );
    }
    if (!isVec3(raw.offset))
      throw new Error(`crowd: skeleton joint ${j} (${raw.name}) offset is not 3 numbers`);
    if (raw.end_site !== null && !isVec3(raw.end_site)) {
      throw new Error(
        `crowd: skeleton joint ${j} (${raw.name}) end_site is neither null nor 3 numbers`,
      );
    }
    names.push(raw.name);
    parents[j] = p;
    endSites.push(raw.end_site);
    for (let c = 0; c < 3; c++) {
      offsets[j * 3 + c] = raw.offset[c];
      // The root's offset is not added: the feature vector gives its height above the floor.
      rest[j * 3 + c] = j === 0 ? 0 : rest[p * 3 + c] + raw.offset[c];
    }
  });
  return { names, parents, offsets, endSites, rest };
}
