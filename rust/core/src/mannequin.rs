//! The mannequin every export carries: a low-poly body of tapered six-sided tubes, one chain of
//! rings per body part, skinned to the canonical skeleton. The same body as the app's
//! `web/src/crowd/mannequin.ts` (a test compares the two vertex by vertex), so a GLB from the CLI
//! and one from the app look like the crowd.
//!
//! Positions in metres in the rest pose with Hips at the origin, Y up, facing +Z.

use crate::skeleton::Skeleton;
use crate::{Error, Result};
use glam::DVec3;

/// Joint influences per vertex (glTF's JOINTS_0 / WEIGHTS_0 hold four).
pub const INFLUENCES: usize = 4;
const SIDES: usize = 6;

/// What a vertex is dressed in: each zone gets its own material.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Zone {
    Skin = 0,
    Shirt = 1,
    Trousers = 2,
    Shoes = 3,
}

impl Zone {
    pub const ALL: [Zone; 4] = [Zone::Skin, Zone::Shirt, Zone::Trousers, Zone::Shoes];

    pub fn name(self) -> &'static str {
        match self {
            Zone::Skin => "skin",
            Zone::Shirt => "shirt",
            Zone::Trousers => "trousers",
            Zone::Shoes => "shoes",
        }
    }
}

/// The body: per-vertex arrays (one entry per vertex) and triangles (three vertex indices each,
/// counter-clockwise seen from outside).
#[derive(Debug, Clone, PartialEq)]
pub struct Mannequin {
    /// Metres, rest pose, Hips at the origin.
    pub positions: Vec<[f32; 3]>,
    /// Unit length.
    pub normals: Vec<[f32; 3]>,
    /// Joint indices into the canonical skeleton; unused slots are joint 0 with weight 0.
    pub joints: Vec<[u16; INFLUENCES]>,
    /// Largest first, summing to 1.
    pub weights: Vec<[f32; INFLUENCES]>,
    pub zones: Vec<Zone>,
    pub triangles: Vec<[u16; 3]>,
}

type Weights = Vec<(usize, f64)>;

struct Ring {
    at: DVec3,
    radius: f64,
    weights: Weights,
    /// The plane the ring lies in, by its normal, where two tubes meet at an angle (a mitre);
    /// None: square to its tube.
    mitre: Option<DVec3>,
}

struct Part {
    rings: Vec<Ring>,
    zone: Zone,
    /// The rings' first axis (square to the tube), where a joint's two tubes must share it.
    side: Option<DVec3>,
}

impl Part {
    fn axis(&self) -> DVec3 {
        (self.rings[self.rings.len() - 1].at - self.rings[0].at).normalize_or_zero()
    }
}

/// Closes the joint between tube `a`'s last ring and tube `b`'s first (the toe: the foot meets
/// the toes at an angle, and two rings square to their own tubes left a wedge open on top).
/// Both rings lie in the plane halfway between the tubes and share their first axis, the
/// tubes' common perpendicular; each ring is its circle slid along its own tube onto that
/// plane, so the two rings are one ellipse, vertex for vertex.
fn mitre(a: &mut Part, b: &mut Part) {
    let (da, db) = (a.axis(), b.axis());
    let side = da.cross(db);
    if side.length() < 1e-6 {
        return; // in line: square rings already meet
    }
    a.side = Some(side.normalize_or_zero());
    b.side = a.side;
    let plane = Some((da + db).normalize_or_zero());
    let last = a.rings.len() - 1;
    a.rings[last].mitre = plane;
    b.rings[0].mitre = plane;
}

// Canonical joint indices (docs/CONTRACTS.md).
const HIPS: usize = 0;
const LOWER_BACK: usize = 9;
const SPINE: usize = 10;
const SPINE1: usize = 11;
const NECK: usize = 12;
const NECK1: usize = 13;
const HEAD: usize = 14;
const LEFT_SHOULDER: usize = 15;
const LEFT_ARM: usize = 16;
const RIGHT_SHOULDER: usize = 19;
const RIGHT_ARM: usize = 20;
const LEGS: [[usize; 4]; 2] = [[1, 2, 3, 4], [5, 6, 7, 8]];
const ARMS: [[usize; 3]; 2] = [[16, 17, 18], [20, 21, 22]];

/// Rest position of every joint with the root at the origin (its offset is the motion's to give).
fn rest_positions(s: &Skeleton) -> Vec<DVec3> {
    let mut rest = vec![DVec3::ZERO; s.joints.len()];
    for j in 1..s.joints.len() {
        rest[j] = rest[s.parent(j).unwrap_or(0)] + s.offset(j);
    }
    rest
}

/// The body plan: which joints drive which tube, with radii in metres.
fn body_plan(s: &Skeleton) -> Vec<Part> {
    let rest = rest_positions(s);
    let p = |j: usize| rest[j];
    let parent = |j: usize| s.parent(j).unwrap_or(0);
    // End sites can be zero length (LeftHand's sits on LeftFingerBase): then continue the bone.
    let end = |j: usize| {
        let e = s.joints[j].end_site.map(DVec3::from_array).unwrap_or(DVec3::ZERO);
        if e.length() > 0.03 {
            p(j) + e
        } else {
            p(j) + (p(j) - p(parent(j))).normalize_or_zero() * 0.08
        }
    };
    let ring = |at: DVec3, radius: f64, weights: &[(usize, f64)]| Ring {
        at,
        radius,
        weights: weights.to_vec(),
        mitre: None,
    };
    // A limb bone from joint j to `to`: half-and-half weights at both ends close the elbow.
    let bone = |j: usize, to: DVec3, r0: f64, r1: f64, zone: Zone, child: Option<usize>| Part {
        zone,
        side: None,
        rings: vec![
            ring(p(j), r0, &[(j, 0.5), (parent(j), 0.5)]),
            ring(p(j).lerp(to, 0.5), (r0 + r1) / 2.0, &[(j, 1.0)]),
            match child {
                None => ring(to, r1, &[(j, 1.0)]),
                Some(c) => ring(to, r1, &[(j, 0.5), (c, 0.5)]),
            },
        ],
    };
    let mut parts = Vec::new();
    for [up, knee, ankle, toe] in LEGS {
        parts.push(bone(up, p(knee), 0.085, 0.06, Zone::Trousers, Some(knee)));
        parts.push(bone(knee, p(ankle), 0.058, 0.045, Zone::Trousers, Some(ankle)));
        let mut foot = bone(ankle, p(toe), 0.05, 0.045, Zone::Shoes, Some(toe));
        let mut toes = bone(toe, end(toe), 0.045, 0.035, Zone::Shoes, None);
        mitre(&mut foot, &mut toes);
        parts.push(foot);
        parts.push(toes);
    }
    for [arm, fore, hand] in ARMS {
        parts.push(bone(arm, p(fore), 0.055, 0.045, Zone::Shirt, Some(fore)));
        parts.push(bone(fore, p(hand), 0.042, 0.032, Zone::Skin, Some(hand)));
        parts.push(bone(hand, end(hand), 0.035, 0.025, Zone::Skin, None));
    }
    // Pelvis across the hip joints, then belly, chest and shoulders up the spine.
    let (left_hip, right_hip) = (p(LEGS[0][0]), p(LEGS[1][0]));
    parts.push(Part {
        zone: Zone::Trousers,
        side: None,
        rings: vec![
            ring(left_hip, 0.1, &[(HIPS, 1.0)]),
            ring(left_hip.lerp(right_hip, 0.5), 0.13, &[(HIPS, 1.0)]),
            ring(right_hip, 0.1, &[(HIPS, 1.0)]),
        ],
    });
    let neck_base = p(NECK1);
    parts.push(Part {
        zone: Zone::Shirt,
        side: None,
        rings: vec![
            ring(p(LOWER_BACK), 0.125, &[(HIPS, 0.5), (LOWER_BACK, 0.5)]),
            ring(p(SPINE), 0.13, &[(LOWER_BACK, 0.5), (SPINE, 0.5)]),
            ring(p(SPINE1), 0.14, &[(SPINE, 0.5), (SPINE1, 0.5)]),
            ring(p(SPINE1).lerp(neck_base, 0.6), 0.155, &[(SPINE1, 1.0)]),
            ring(neck_base, 0.08, &[(SPINE1, 0.5), (NECK, 0.5)]),
        ],
    });
    parts.push(Part {
        zone: Zone::Shirt,
        side: None,
        rings: vec![
            ring(p(LEFT_ARM), 0.06, &[(LEFT_SHOULDER, 0.5), (LEFT_ARM, 0.5)]),
            ring(p(LEFT_ARM).lerp(p(RIGHT_ARM), 0.5), 0.08, &[(SPINE1, 1.0)]),
            ring(p(RIGHT_ARM), 0.06, &[(RIGHT_SHOULDER, 0.5), (RIGHT_ARM, 0.5)]),
        ],
    });
    parts.push(bone(NECK1, p(HEAD), 0.05, 0.05, Zone::Skin, Some(HEAD)));
    let head_length = (end(HEAD).y - p(HEAD).y).max(0.18);
    let h = |t: f64| p(HEAD) + DVec3::new(0.0, head_length * t, 0.02);
    parts.push(Part {
        zone: Zone::Skin,
        side: None,
        rings: [(0.0, 0.06), (0.35, 0.1), (0.8, 0.095), (1.0, 0.05)]
            .iter()
            .map(|&(t, r)| ring(h(t), r, &[(HEAD, 1.0)]))
            .collect(),
    });
    parts
}

/// Sums weights of the same joint, keeps the INFLUENCES largest (ties in first-seen order) and
/// renormalises them to 1.
fn merge_weights(w: &[(usize, f64)]) -> ([u16; INFLUENCES], [f32; INFLUENCES]) {
    let mut sum: Weights = Vec::new();
    for &(j, x) in w {
        match sum.iter_mut().find(|(k, _)| *k == j) {
            Some(entry) => entry.1 += x,
            None => sum.push((j, x)),
        }
    }
    sum.sort_by(|a, b| b.1.total_cmp(&a.1));
    sum.truncate(INFLUENCES);
    let total: f64 = sum.iter().map(|(_, x)| x).sum();
    let (mut joints, mut weights) = ([0u16; INFLUENCES], [0f32; INFLUENCES]);
    for (k, &(j, x)) in sum.iter().enumerate() {
        joints[k] = j as u16;
        weights[k] = (x / total) as f32;
    }
    (joints, weights)
}

impl Mannequin {
    /// Builds the body for a canonical skeleton (the 23 joints of docs/CONTRACTS.md).
    ///
    /// # Errors
    /// `Error::Data` naming the joints when `s` is not the canonical skeleton.
    pub fn build(s: &Skeleton) -> Result<Mannequin> {
        let names: Vec<&str> = s.joints.iter().map(|j| j.name.as_str()).collect();
        let canonical: Vec<&str> = crate::skeleton::JOINTS.iter().map(|(n, _)| *n).collect();
        if names != canonical {
            return Err(Error::Data(format!(
                "the mannequin needs the canonical {}-joint skeleton (got {} joints: {})",
                canonical.len(),
                names.len(),
                names.join(", ")
            )));
        }
        let mut body = Mannequin {
            positions: Vec::new(),
            normals: Vec::new(),
            joints: Vec::new(),
            weights: Vec::new(),
            zones: Vec::new(),
            triangles: Vec::new(),
        };
        for part in body_plan(s) {
            body.add_part(&part);
        }
        Ok(body)
    }

    fn vertex(&mut self, at: DVec3, normal: DVec3, weights: &[(usize, f64)], zone: Zone) -> u16 {
        self.positions.push(at.as_vec3().to_array());
        self.normals.push(normal.as_vec3().to_array());
        let (joints, weights) = merge_weights(weights);
        self.joints.push(joints);
        self.weights.push(weights);
        self.zones.push(zone);
        (self.positions.len() - 1) as u16
    }

    /// One ring of SIDES vertices around `ring.at`, on the circle in the plane of (e1, e2) or
    /// slid along the tube's `axis` onto the ring's mitre plane; `normal` None gives each vertex
    /// its radial direction (the tube's side), Some a flat cap's.
    fn ring(
        &mut self,
        ring: &Ring,
        (e, axis): ((DVec3, DVec3), DVec3),
        normal: Option<DVec3>,
        zone: Zone,
    ) -> u16 {
        let first = self.positions.len() as u16;
        for k in 0..SIDES {
            let a = 2.0 * std::f64::consts::PI * k as f64 / SIDES as f64;
            let dir = e.0 * a.cos() + e.1 * a.sin();
            let mut at = ring.at + dir * ring.radius;
            if let Some(m) = ring.mitre {
                at += axis * (-ring.radius * dir.dot(m) / axis.dot(m));
            }
            self.vertex(at, normal.unwrap_or(dir), &ring.weights, zone);
        }
        first
    }

    fn add_part(&mut self, part: &Part) {
        let (first, last) = (&part.rings[0], &part.rings[part.rings.len() - 1]);
        let axis = part.axis();
        let reference = if axis.y.abs() > 0.9 { DVec3::X } else { DVec3::Y };
        let e1 = part.side.unwrap_or_else(|| axis.cross(reference).normalize_or_zero());
        let e = ((e1, axis.cross(e1)), axis);
        let starts: Vec<u16> =
            part.rings.iter().map(|r| self.ring(r, e, None, part.zone)).collect();
        let n = SIDES as u16;
        for pair in starts.windows(2) {
            for k in 0..n {
                let (a, b) = (pair[0] + k, pair[0] + (k + 1) % n);
                let (c, d) = (pair[1] + k, pair[1] + (k + 1) % n);
                self.triangles.push([a, b, d]);
                self.triangles.push([a, d, c]);
            }
        }
        // Flat caps close the tube ends (fans; their own vertices so the normals are flat).
        for (ring, normal, flip) in
            [(first, -first.mitre.unwrap_or(axis), true), (last, last.mitre.unwrap_or(axis), false)]
        {
            let base = self.ring(ring, e, Some(normal), part.zone);
            for k in 1..n - 1 {
                self.triangles.push(if flip {
                    [base, base + k + 1, base + k]
                } else {
                    [base, base + k, base + k + 1]
                });
            }
        }
    }
}
