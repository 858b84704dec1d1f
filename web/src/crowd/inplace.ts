//! Characters that walk on the spot: the solo and compare views show one gait large, so its
//! root stays at the origin facing +X (the plaza's radius and turn set to zero), its cycle
//! starts at t = 0 and its height is the skeleton's own. The gait's within-cycle root motion
//! (sway, bounce, forward surge) is kept; the steady forward travel is what is taken out.

import type { CharacterSet } from './characters';

export function holdInPlace(characters: CharacterSet): void {
  const p = characters.params;
  p.radius.fill(0);
  p.theta0.fill(0);
  p.phase0.fill(0);
  p.scale.fill(1);
  characters.layout.omega = 0;
  characters.layout.radius.fill(0);
  characters.layout.theta0.fill(0);
  characters.layout.extent = 0;
}
