// A made-up curated-set member for unit tests (not a real motion: only the fields vary).
import { DEFAULTS } from '../../../web/src/params';
import type { Member } from '../../../web/src/sets';

export function member(i: number, over: Partial<Member> = {}): Member {
  return {
    id: `m${i}`,
    scores: [i * 0.5, 0 - i + 0, 0.25],
    sample: i,
    y: 0.1 * (i + 1),
    speed: 1 + i * 0.4,
    gait: i % 2 === 0 ? 'walk' : 'run',
    source: { file: `07_0${i + 1}.bvh`, subject: '07', gait: 'walk' },
    params: { ...DEFAULTS, seed: 100 + i, comps: [...DEFAULTS.comps] },
    quality: { foot_skating_m: 0.01 * i },
    ...over,
  };
}
