//! The GLB export read back by the gltf crate's validating reader: the mannequin skinned to the
//! 23 joints, one animation with a key per frame plus the closing key, rotations as written.

use eigengait_core::export::{encode, prepare_features, ExportOptions, Format, Units};
use eigengait_core::mannequin::{Mannequin, INFLUENCES};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{features, Base};
use gltf::animation::util::ReadOutputs;

mod model_support;

fn model() -> Model {
    model_support::committed().1
}

fn glb_options(fps: u32, cycles: u32) -> ExportOptions {
    ExportOptions { fps, cycles, format: Format::Glb, ..ExportOptions::default() }
}

#[test]
fn the_mannequin_is_skinned_to_real_bones_with_weights_summing_to_one() {
    let body = Mannequin::build(model().skeleton()).unwrap();
    assert!(body.triangles.len() > 200 && body.triangles.len() < 1500);
    for (j, w) in body.joints.iter().zip(&body.weights) {
        assert!((w.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        for k in 0..INFLUENCES {
            assert!(w[k] >= 0.0 && (j[k] as usize) < 23);
        }
    }
    for t in body.triangles.iter().flatten() {
        assert!((*t as usize) < body.positions.len());
    }
    let mut wrong = model().skeleton().clone();
    wrong.joints.pop();
    assert!(Mannequin::build(&wrong).unwrap_err().to_string().contains("canonical 23-joint"));
}

#[test]
fn a_glb_holds_a_skinned_mannequin_and_one_animation_at_the_chosen_fps() {
    let m = model();
    let x = features(&m, &[], Base::Sample(3)).unwrap();
    for (fps, cycles) in [(30, 1), (24, 2), (120, 1)] {
        let prepared = prepare_features(&m, &x, "sample 3", &glb_options(fps, cycles)).unwrap();
        let bytes = encode(&prepared).unwrap();
        let gltf = gltf::Gltf::from_slice(&bytes).unwrap();
        let (doc, blob) = (&gltf.document, gltf.blob.as_deref().expect("a BIN chunk"));
        let skin = doc.skins().next().expect("a skin");
        let names: Vec<String> =
            skin.joints().map(|n| n.name().unwrap_or("").to_string()).collect();
        let canonical: Vec<&str> = m.skeleton().joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, canonical);
        let mesh_node = doc.nodes().find(|n| n.skin().is_some()).expect("a skinned node");
        assert_eq!(mesh_node.mesh().unwrap().primitives().count(), 4);
        assert_eq!(doc.animations().count(), 1);
        let animation = doc.animations().next().unwrap();
        assert_eq!(animation.channels().count(), 24);

        // Keys at f / fps for every frame plus the closing one.
        let frames = prepared.frames;
        let mut checked = 0;
        for channel in animation.channels() {
            let reader = channel.reader(|_| Some(blob));
            let times: Vec<f32> = reader.read_inputs().unwrap().collect();
            assert_eq!(times.len(), frames + 1);
            assert!((times[frames] as f64 - frames as f64 / fps as f64).abs() < 1e-5);
            let node = channel.target().node().index();
            let j = skin.joints().position(|n| n.index() == node).unwrap();
            if let ReadOutputs::Rotations(r) = reader.read_outputs().unwrap() {
                for (f, q) in r.into_f32().enumerate().take(frames) {
                    let want = prepared.motion.frames[f].rotations[j];
                    let got = glam::DQuat::from_array(q.map(|v| v as f64));
                    assert!(got.dot(want).abs() > 1.0 - 1e-6, "joint {j} frame {f}");
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 23 * frames);
    }
}

#[test]
fn a_glb_in_centimetres_is_refused_naming_the_option() {
    let m = model();
    let x = features(&m, &[], Base::Sample(0)).unwrap();
    let options = ExportOptions { units: Units::Cm, ..glb_options(30, 1) };
    let e = prepare_features(&m, &x, "sample 0", &options).unwrap_err().to_string();
    assert!(e.contains("parameter units") && e.contains("metres"), "{e}");
}

#[test]
fn every_option_reaches_the_glb_and_an_in_place_straight_loop_closes_on_its_first_frame() {
    let m = model();
    let x = features(&m, &[], Base::Sample(10)).unwrap();
    let options = ExportOptions {
        in_place: true,
        straight: true,
        foot_lock: true,
        tpose: true,
        ..glb_options(60, 2)
    };
    let prepared = prepare_features(&m, &x, "sample 10", &options).unwrap();
    let gltf = gltf::Gltf::from_slice(&encode(&prepared).unwrap()).unwrap();
    let blob = gltf.blob.as_deref().unwrap();
    let animation = gltf.document.animations().next().unwrap();
    let hips = animation.channels().find(|c| {
        c.target().node().name() == Some("Hips")
            && c.target().property() == gltf::animation::Property::Translation
    });
    let reader = hips.unwrap().reader(|_| Some(blob));
    let ReadOutputs::Translations(t) = reader.read_outputs().unwrap() else { panic!() };
    let t: Vec<[f32; 3]> = t.collect();
    assert_eq!(t.len(), prepared.frames + 1);
    // Key 0 is the rest pose; the loop starts at key 1, and in place on a straight path the
    // closing key is that first loop frame again.
    let (first, last) = (t[1], t[prepared.frames]);
    for k in 0..3 {
        assert!((first[k] - last[k]).abs() < 1e-5, "axis {k}: {first:?} vs {last:?}");
    }
    for channel in animation.channels() {
        let reader = channel.reader(|_| Some(blob));
        if let ReadOutputs::Rotations(r) = reader.read_outputs().unwrap() {
            let q: Vec<[f32; 4]> = r.into_f32().collect();
            assert!((q[0][3].abs() - 1.0).abs() < 1e-6, "key 0 is the rest pose");
            let dot: f32 = (0..4).map(|k| q[1][k] * q[prepared.frames][k]).sum();
            assert!(dot.abs() > 1.0 - 1e-5);
        }
    }
}
