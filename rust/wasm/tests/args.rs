//! The facade's argument translation, natively on the committed model: batch evaluation
//! interleaves the core's results, bad arguments are refused naming the parameter.

use eigengait_core::fuzzy::Rules;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::Base;
use eigengait_wasm::args;

fn model() -> Option<Model> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../public/models/gait.egm");
    match std::fs::read(path) {
        Ok(bytes) => Some(Model::from_bytes(&bytes).expect("the committed model loads")),
        Err(_) => {
            println!("SKIPPED: public/models/gait.egm is absent");
            None
        }
    }
}

#[test]
fn evaluate_interleaves_y_and_winner() {
    let Some(model) = model() else { return };
    let rules = Rules::from_model(&model, 20, 2.0).unwrap();
    let mut xs: Vec<f64> =
        (0..5).flat_map(|j| model.sample_scores(j * 3)[..20].iter().map(|a| a * 1.01)).collect();
    xs.extend([1e6; 20]);
    let out = args::evaluate(&model, &xs, 2.0, 20).unwrap();
    assert_eq!(out.len(), 12);
    for (n, x) in xs.chunks(20).enumerate() {
        let e = rules.evaluate(x).unwrap();
        assert_eq!(out[2 * n], e.y);
        assert_eq!(out[2 * n + 1], e.sample.map_or(-1.0, |j| j as f64));
    }
    assert_eq!(&out[10..], &[0.0, -1.0]);
    let e = args::evaluate(&model, &xs[..39], 2.0, 20).unwrap_err().to_string();
    assert!(e.contains("multiple of dims"), "{e}");
    let mut bad = xs.clone();
    bad[45] = f64::NAN;
    let e = args::evaluate(&model, &bad, 2.0, 20).unwrap_err().to_string();
    assert!(e.contains("vector 2") && e.contains("NaN"), "{e}");
}

#[test]
fn mode_and_sample_are_checked() {
    let Some(model) = model() else { return };
    let m = model.sample_count() as i32;
    assert_eq!(args::base(&model, 3, "sample").unwrap(), Base::Sample(3));
    assert_eq!(args::base(&model, 3, "mean").unwrap(), Base::Mean);
    assert_eq!(args::base(&model, -1, "mean").unwrap(), Base::Mean);
    assert_eq!(args::base(&model, 3, "winner").unwrap(), Base::Sample(3));
    assert_eq!(args::base(&model, -1, "winner").unwrap(), Base::Mean);
    for (s, mode, word) in [
        (-1, "sample", "sample"),
        (m, "sample", "sample"),
        (m, "winner", "sample"),
        (-2, "winner", "sample"),
        (0, "median", "mode"),
    ] {
        let e = args::base(&model, s, mode).unwrap_err().to_string();
        assert!(e.contains(word), "{e}");
    }
}

#[test]
fn export_validates_the_options_and_writes_bvh_or_glb() {
    let Some(model) = model() else { return };
    let scores = &model.sample_scores(4)[..20];
    let who = Base::Sample(4);
    let (prepared, bvh) = args::export(&model, scores, who, "sample 4", r#"{"fps":30}"#).unwrap();
    let text = String::from_utf8(bvh).unwrap();
    assert!(text.starts_with("HIERARCHY"));
    assert!(text.contains(&format!("Frames: {}\n", prepared.frames)));
    assert!(
        text.contains("Frame Time: 0.0333333"),
        "{}",
        &text[text.find("Frames").unwrap()..][..40]
    );
    let (_, glb) =
        args::export(&model, scores, who, "sample 4", r#"{"format":"glb","cycles":2}"#).unwrap();
    assert_eq!(&glb[..4], b"glTF");
    for (json, names) in [
        (r#"{"fps":0}"#, "parameter fps"),
        (r#"{"fps":29.97}"#, "parameter fps"),
        (r#"{"cycles":101}"#, "parameter cycles"),
        (r#"{"format":"fbx"}"#, "parameter format"),
        (r#"{"format":"glb","units":"cm"}"#, "parameter units"),
        (r#"{"fsp":30}"#, "fsp"),
        ("not json", "export options"),
    ] {
        let e = args::export(&model, scores, who, "sample 4", json).unwrap_err().to_string();
        assert!(e.contains(names), "{json}: {e}");
    }
}
