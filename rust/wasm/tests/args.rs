//! The facade's argument translation, natively on the committed model: batch evaluation
//! interleaves the core's results, bad arguments are refused naming the parameter, numbers
//! from JavaScript are whole and in range before they are converted (issue 9), and a seeded
//! random search over every entry point's numeric arguments finds no panic and no wrap.

use eigengait_core::fuzzy::Rules;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::sampler::Params;
use eigengait_core::{basis, Error};
use eigengait_wasm::args;
use rand::{Rng, SeedableRng};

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
    let out = args::evaluate(&model, &xs, 2.0, 20.0).unwrap();
    assert_eq!(out.len(), 12);
    for (n, x) in xs.chunks(20).enumerate() {
        let e = rules.evaluate(x).unwrap();
        assert_eq!(out[2 * n], e.y);
        assert_eq!(out[2 * n + 1], e.sample.map_or(-1.0, |j| j as f64));
    }
    assert_eq!(&out[10..], &[0.0, -1.0]);
    let e = args::evaluate(&model, &xs[..39], 2.0, 20.0).unwrap_err().to_string();
    assert!(e.contains("multiple of dims"), "{e}");
    let mut bad = xs.clone();
    bad[45] = f64::NAN;
    let e = args::evaluate(&model, &bad, 2.0, 20.0).unwrap_err().to_string();
    assert!(e.contains("vector 2") && e.contains("NaN"), "{e}");
}

#[test]
fn mode_and_sample_are_checked() {
    let Some(model) = model() else { return };
    let m = model.sample_count() as f64;
    assert_eq!(args::base(&model, 3.0, "sample").unwrap(), Base::Sample(3));
    assert_eq!(args::base(&model, 3.0, "mean").unwrap(), Base::Mean);
    assert_eq!(args::base(&model, -1.0, "mean").unwrap(), Base::Mean);
    assert_eq!(args::base(&model, 3.0, "winner").unwrap(), Base::Sample(3));
    assert_eq!(args::base(&model, -1.0, "winner").unwrap(), Base::Mean);
    for (s, mode, word) in [
        (-1.0, "sample", "sample"),
        (m, "sample", "sample"),
        (m, "winner", "sample"),
        (-2.0, "winner", "sample"),
        (0.0, "median", "mode"),
    ] {
        let e = args::base(&model, s, mode).unwrap_err().to_string();
        assert!(e.contains(word), "{e}");
    }
}

const WRAP: f64 = 4_294_967_296.0; // 2^32

#[test]
fn numbers_from_javascript_do_not_wrap_modulo_2_to_the_32() {
    let Some(model) = model() else { return };
    let k = model.component_count();
    // Issue 9: features(z, 2**32 + 5) was sample 5, evaluate(.., 2**32 + 20) ran as dims 20,
    // poseBasis(2**32) was poseBasis(0).
    let m = model.sample_count();
    let e = args::base(&model, WRAP + 5.0, "sample").unwrap_err().to_string();
    assert!(
        e.contains(&format!("sample: must be a whole number in -1..{m} (got 4294967301)")),
        "{e}"
    );
    let e = args::evaluate(&model, &[0.0; 20], 2.0, WRAP + 20.0).unwrap_err().to_string();
    assert!(
        e.contains(&format!("dims: must be a whole number in 1..={k} (got 4294967316)")),
        "{e}"
    );
    let e = args::basis_dims(&model, WRAP).unwrap_err().to_string();
    assert!(e.contains(&format!("dims: must be a whole number in 0..={k}")), "{e}");
    for bad in [2.5, -1.0, f64::NAN, f64::INFINITY, 1e300] {
        let e = args::basis_dims(&model, bad).unwrap_err().to_string();
        assert!(e.starts_with("parameter dims: must be a whole number"), "{e}");
        assert!(e.len() < 100, "{e}");
    }
    assert!(args::step_evaluations(0.0).is_err() && args::step_evaluations(WRAP).is_err());
    assert_eq!(args::step_evaluations(WRAP - 1.0).unwrap(), u32::MAX as usize);
    let e = args::whole("cycles", 1001.0, 1..=reconstruct::MAX_CYCLES).unwrap_err().to_string();
    assert!(e.contains("cycles: must be a whole number in 1..=1000 (got 1001)"), "{e}");
}

#[test]
fn finite_inputs_that_overflow_are_refused() {
    let Some(model) = model() else { return };
    // Issue 9: features([1e308], ...) returned non-finite values.
    for big in [1e308, -1e300, 1e40] {
        let e = reconstruct::features(&model, &[big], Base::Mean).unwrap_err().to_string();
        assert!(e.contains("scores: feature") && e.contains("overflows"), "{e}");
    }
    let x = reconstruct::features(&model, &[1e6], Base::Mean).unwrap();
    let e = reconstruct::motion(&model, &x, 1).unwrap_err().to_string();
    assert!(e.contains("the cycle's duration is"), "{e}");
}

#[test]
fn params_must_be_a_json_object() {
    // Issue 9: `new Generator(model, '[]')` ran with the defaults.
    for (json, kind) in
        [("[]", "an array"), ("[1000]", "an array"), ("null", "null"), ("7", "a number")]
    {
        let e = Params::from_json(json).unwrap_err().to_string();
        assert!(e.contains("must be a JSON object") && e.contains(kind), "{json}: {e}");
    }
    assert_eq!(Params::from_json("{}").unwrap().target, Params::default().target);
    // serde quotes what it refuses: a megabyte string must not make a megabyte message.
    let huge = format!(r#"{{"method": "{}\u001b[2J"}}"#, "x".repeat(1 << 20));
    let e = Params::from_json(&huge).unwrap_err().to_string();
    assert!(e.len() < 400 && !e.chars().any(char::is_control), "{} bytes", e.len());
    for json in [r#"{"target": 4294967301.5}"#, r#"{"target": -1}"#, r#"{"dims": 1e400}"#] {
        assert!(Params::from_json(json).is_err(), "{json}");
    }
}

/// A number a JavaScript caller could pass: small whole numbers, their neighbours past 2^32,
/// fractions, negatives, huge and non-finite values.
fn js_number(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
    match rng.gen_range(0..7) {
        0 => rng.gen_range(-2..120) as f64,
        1 => WRAP + rng.gen_range(-2..30) as f64,
        2 => rng.gen_range(-5.0..100.0),
        3 => -(rng.gen_range(1..1_000_000) as f64),
        4 => 10f64.powi(rng.gen_range(10..309)),
        5 => [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0][rng.gen_range(0..4)],
        _ => 2f64.powi(rng.gen_range(31..64)),
    }
}

#[test]
fn random_arguments_are_either_in_range_or_refused_by_name() {
    let Some(model) = model() else { return };
    let (m, k) = (model.sample_count(), model.component_count());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let whole_in = |v: f64, lo: f64, hi: f64| v.fract() == 0.0 && v >= lo && v <= hi;
    let named = |e: Error, name: &str| {
        let text = e.to_string();
        assert!(text.contains(name) && text.len() < 200, "{text}");
    };
    for _ in 0..400 {
        let v = js_number(&mut rng);
        match args::basis_dims(&model, v) {
            Ok(d) => {
                assert!(whole_in(v, 0.0, k as f64) && d as f64 == v, "{v} -> {d}");
                if d % 17 == 0 {
                    assert!(basis::scalar_basis(&model, d).is_ok());
                }
            }
            Err(e) => named(e, "dims"),
        }
        let mode = ["sample", "mean", "winner"][rng.gen_range(0..3)];
        match args::base(&model, v, mode) {
            Ok(Base::Sample(j)) => assert!(whole_in(v, 0.0, m as f64 - 1.0) && j as f64 == v),
            Ok(Base::Mean) => assert!(mode != "sample" && whole_in(v, -1.0, m as f64 - 1.0)),
            Err(e) => named(e, "sample"),
        }
        let dims = rng.gen_range(1..=20);
        let scores: Vec<f64> = (0..dims).map(|_| js_number(&mut rng)).collect();
        match args::evaluate(&model, &scores, 2.0, dims as f64) {
            Ok(out) => assert!(out.len() == 2 && out.iter().all(|v| v.is_finite())),
            Err(e) => named(e, "scores"),
        }
        if let Err(e) = args::evaluate(&model, &scores, 2.0, v) {
            named(e, if whole_in(v, 1.0, k as f64) { "scores" } else { "dims" });
        }
        match reconstruct::features(&model, &scores, Base::Mean) {
            Ok(x) => assert!(x.iter().all(|v| v.is_finite())),
            Err(e) => named(e, "scores"),
        }
        if let Err(e) = args::step_evaluations(v) {
            assert!(!whole_in(v, 1.0, u32::MAX as f64));
            named(e, "maxEvaluations");
        }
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
