//! The GLB writer: a `SourceMotion` on the canonical skeleton as binary glTF 2.0 with the
//! mannequin (`mannequin.rs`) as a skinned mesh and the motion as one animation.
//!
//! What the file holds (glTF units: metres, seconds, Y up; the character faces +Z):
//! * nodes: one per joint, named as the joint, rest translation = the joint's offset, rest
//!   rotation the identity (world-aligned rest frames, as in BVH), under one node `Eigengait`;
//!   the mesh node `Mannequin` beside it at the scene root;
//! * a skin of the 23 joints (Hips first) with inverse bind matrices of the rest pose, Hips
//!   raised so that the mannequin's lowest vertex is on the floor;
//! * one mesh, one primitive per clothing zone (skin, shirt, trousers, shoes), each with its own
//!   material, sharing POSITION, NORMAL, JOINTS_0 (u16) and WEIGHTS_0;
//! * one animation: key f at time f * frame_time for every frame given (LINEAR), each joint's
//!   local rotation as a quaternion (signs kept continuous so that per-component importers such
//!   as Blender interpolate the short way) and the Hips translation (root position + offset).
//!   A looping clip should be given its closing frame too (see `export`), so that the clip's
//!   duration is frames x frame_time.

mod buffer;

use crate::mannequin::{Mannequin, Zone};
use crate::motion::SourceMotion;
use crate::skeleton::{Joint, Skeleton};
use crate::{Error, Result};
use buffer::{Builder, Layout};
use glam::{DQuat, DVec3, Mat4};
use gltf_json as json;
use json::accessor::Type;
use json::animation::{Channel, Interpolation, Property, Sampler, Target};
use json::buffer::Target as Binding;
use json::validation::Checked::Valid;
use json::Index;
use std::collections::BTreeMap;

/// Base colours (linear RGBA) of the zones: a neutral mannequin for any scene.
fn zone_colour(zone: Zone) -> [f32; 4] {
    match zone {
        Zone::Skin => [0.72, 0.52, 0.40, 1.0],
        Zone::Shirt => [0.16, 0.32, 0.55, 1.0],
        Zone::Trousers => [0.20, 0.20, 0.24, 1.0],
        Zone::Shoes => [0.06, 0.05, 0.05, 1.0],
    }
}

/// The canonical skeleton of a motion (its joints in metres), checked by the mannequin.
fn skeleton_of(motion: &SourceMotion) -> Skeleton {
    let joints = motion.joints.iter().map(|j| Joint {
        name: j.name.clone(),
        parent: j.parent.map_or(-1, |p| p as i32),
        offset: j.offset.to_array(),
        end_site: j.end_site.map(|e| e.to_array()),
    });
    Skeleton { joints: joints.collect() }
}

/// Writes `motion` (metres, canonical 23-joint skeleton, at least one frame) as GLB bytes.
/// `name` names the animation (and so Blender's action).
///
/// # Errors
/// `Error::Data` for a motion without frames or not on the canonical skeleton, `Error::Param`
/// for a frame time that is not > 0.
pub fn write(motion: &SourceMotion, name: &str) -> Result<Vec<u8>> {
    if motion.frames.is_empty() {
        return Err(Error::Data("a GLB needs at least one frame".into()));
    }
    if !(motion.frame_time.is_finite() && motion.frame_time > 0.0) {
        return Err(Error::param(
            "frame_time",
            format!("must be > 0 s (got {})", motion.frame_time),
        ));
    }
    let skeleton = skeleton_of(motion);
    let body = Mannequin::build(&skeleton)?;
    let mut b = Builder::new(concat!("eigengait ", env!("CARGO_PKG_VERSION")));

    // Bind pose: the rest pose standing on the floor.
    let floor = body.positions.iter().map(|p| p[1]).fold(f32::INFINITY, f32::min);
    let lift = DVec3::new(0.0, -floor as f64, 0.0);
    let mut bind = vec![lift + motion.joints[0].offset; motion.joints.len()];
    for (j, joint) in motion.joints.iter().enumerate().skip(1) {
        bind[j] = bind[joint.parent.unwrap_or(0)] + joint.offset;
    }

    let joints = joint_nodes(&mut b, motion, &bind);
    let inverse_bind: Vec<[f32; 16]> =
        bind.iter().map(|p| Mat4::from_translation(-p.as_vec3()).to_cols_array()).collect();
    let ibm = b.accessor(&inverse_bind, layout(Type::Mat4, None));
    let skin = b.root.push(json::Skin {
        inverse_bind_matrices: Some(ibm),
        joints: joints.clone(),
        skeleton: Some(joints[0]),
        name: Some("Eigengait".into()),
        extensions: None,
        extras: Default::default(),
    });
    let mesh = mesh(&mut b, &body, lift.as_vec3().to_array());
    let mesh_node = b.root.push(json::Node {
        name: Some("Mannequin".into()),
        mesh: Some(mesh),
        skin: Some(skin),
        ..Default::default()
    });
    // The skinned mesh node stays a scene root: parent transforms would not move it (glTF 2.0
    // ignores them for skinned meshes, and the Khronos validator warns).
    let top = b.root.push(json::Node {
        name: Some("Eigengait".into()),
        children: Some(vec![joints[0]]),
        ..Default::default()
    });
    let scene = b.root.push(json::Scene {
        name: Some("Eigengait".into()),
        nodes: vec![top, mesh_node],
        extensions: None,
        extras: Default::default(),
    });
    b.root.scene = Some(scene);
    animation(&mut b, motion, &joints, name)?;
    b.finish()
}

fn layout(kind: Type, target: Option<Binding>) -> Layout {
    Layout { kind, target, bounds: false }
}

/// One node per joint, children linked, rest translation = offset (Hips: its bind position).
fn joint_nodes(b: &mut Builder, motion: &SourceMotion, bind: &[DVec3]) -> Vec<Index<json::Node>> {
    let first = b.root.nodes.len() as u32;
    for (j, joint) in motion.joints.iter().enumerate() {
        let children: Vec<Index<json::Node>> = (0..motion.joints.len())
            .filter(|&c| motion.joints[c].parent == Some(j))
            .map(|c| Index::new(first + c as u32))
            .collect();
        let at = if joint.parent.is_none() { bind[j] } else { joint.offset };
        b.root.push(json::Node {
            name: Some(joint.name.clone()),
            translation: Some(at.as_vec3().to_array()),
            children: (!children.is_empty()).then_some(children),
            ..Default::default()
        });
    }
    (0..motion.joints.len()).map(|j| Index::new(first + j as u32)).collect()
}

/// The mannequin, raised by `lift`, as one primitive per zone over shared vertex arrays.
fn mesh(b: &mut Builder, body: &Mannequin, lift: [f32; 3]) -> Index<json::Mesh> {
    let positions: Vec<[f32; 3]> =
        body.positions.iter().map(|p| [p[0] + lift[0], p[1] + lift[1], p[2] + lift[2]]).collect();
    let vertex = Some(Binding::ArrayBuffer);
    let position =
        b.accessor(&positions, Layout { kind: Type::Vec3, target: vertex, bounds: true });
    let normal = b.accessor(&body.normals, layout(Type::Vec3, vertex));
    let joints = b.accessor(&body.joints, layout(Type::Vec4, vertex));
    let weights = b.accessor(&body.weights, layout(Type::Vec4, vertex));
    let mut primitives = Vec::new();
    for zone in Zone::ALL {
        let triangles: Vec<[u16; 3]> =
            body.triangles.iter().filter(|t| body.zones[t[0] as usize] == zone).copied().collect();
        if triangles.is_empty() {
            continue;
        }
        let indices: Vec<[u16; 1]> = triangles.iter().flatten().map(|&i| [i]).collect();
        let indices = b.accessor(&indices, layout(Type::Scalar, Some(Binding::ElementArrayBuffer)));
        let material = b.root.push(json::Material {
            name: Some(zone.name().into()),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor(zone_colour(zone)),
                metallic_factor: json::material::StrengthFactor(0.0),
                roughness_factor: json::material::StrengthFactor(0.75),
                ..Default::default()
            },
            ..Default::default()
        });
        let attributes = BTreeMap::from([
            (Valid(json::mesh::Semantic::Positions), position),
            (Valid(json::mesh::Semantic::Normals), normal),
            (Valid(json::mesh::Semantic::Joints(0)), joints),
            (Valid(json::mesh::Semantic::Weights(0)), weights),
        ]);
        primitives.push(json::mesh::Primitive {
            attributes,
            indices: Some(indices),
            material: Some(material),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
            extensions: None,
            extras: Default::default(),
        });
    }
    b.root.push(json::Mesh {
        name: Some("Mannequin".into()),
        primitives,
        weights: None,
        extensions: None,
        extras: Default::default(),
    })
}

/// Animation values are written on a grid of 2^-24 (6e-8: radians-scale for quaternion
/// components, metres for the root), as the BVH writer rounds to 1e-6: the platforms' sin, cos
/// and acos may differ in the last bit (glibc natively, Rust's libm in WebAssembly), and a float
/// keeps that difference visible in a component near zero; on the grid both write the same bytes.
const GRID: f64 = (1u32 << 24) as f64;

fn on_grid<const N: usize>(v: [f64; N]) -> [f32; N] {
    v.map(|x| ((x * GRID).round() / GRID) as f32)
}

/// Quaternions [x, y, z, w] with each key's sign chosen nearest the previous key's.
fn continuous(rotations: impl Iterator<Item = DQuat>) -> Vec<[f32; 4]> {
    let mut previous = DQuat::IDENTITY;
    rotations
        .map(|q| {
            let q = if q.dot(previous) < 0.0 { -q } else { q };
            previous = q;
            on_grid(q.normalize().to_array())
        })
        .collect()
}

fn animation(
    b: &mut Builder,
    motion: &SourceMotion,
    joints: &[Index<json::Node>],
    name: &str,
) -> Result<()> {
    let times: Vec<[f32; 1]> =
        (0..motion.frames.len()).map(|f| [(f as f64 * motion.frame_time) as f32]).collect();
    let input = b.accessor(&times, Layout { kind: Type::Scalar, target: None, bounds: true });
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let mut channel = |output, node, path| {
        channels.push(Channel {
            sampler: Index::new(samplers.len() as u32),
            target: Target {
                node,
                path: Valid(path),
                extensions: None,
                extras: Default::default(),
            },
            extensions: None,
            extras: Default::default(),
        });
        samplers.push(Sampler {
            input,
            interpolation: Valid(Interpolation::Linear),
            output,
            extensions: None,
            extras: Default::default(),
        });
    };
    let root_offset = motion.joints[0].offset;
    let translation: Vec<[f32; 3]> =
        motion.frames.iter().map(|f| on_grid((f.root_position + root_offset).to_array())).collect();
    let output = b.accessor(&translation, layout(Type::Vec3, None));
    channel(output, joints[0], Property::Translation);
    for (j, &node) in joints.iter().enumerate() {
        let rotations = continuous(motion.frames.iter().map(|f| f.rotations[j]));
        let output = b.accessor(&rotations, layout(Type::Vec4, None));
        channel(output, node, Property::Rotation);
    }
    let fps = 1.0 / motion.frame_time;
    let extras = serde_json::json!({
        "keys": motion.frames.len(),
        "frame_time_s": motion.frame_time,
        "fps": (fps * 1e6).round() / 1e6,
    });
    b.root.push(json::Animation {
        name: Some(name.to_string()),
        channels,
        samplers,
        extensions: None,
        extras: Some(
            serde_json::value::to_raw_value(&extras)
                .map_err(|e| Error::Data(format!("glTF extras: {e}")))?,
        ),
    });
    Ok(())
}
