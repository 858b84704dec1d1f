//! The model file: round trip, determinism, size, and a clear error for every kind of damage.

use eigengait_core::dataset::Label;
use eigengait_core::model::{build, Model};
use eigengait_core::Error;

mod model_support;
use model_support::{committed, data};

fn model_error(bytes: &[u8]) -> String {
    match Model::from_bytes(bytes) {
        Err(Error::Model(m)) => m,
        other => panic!("expected a model error, got {other:?}"),
    }
}

#[test]
fn committed_model_round_trips_byte_for_byte_and_fits_in_3_mb() {
    let (bytes, model) = committed();
    assert!(bytes.len() <= 3 * 1024 * 1024, "{} bytes", bytes.len());
    assert!(model.to_bytes() == bytes, "to_bytes(from_bytes(file)) differs from the file");
    let (m, k) = (model.sample_count(), model.component_count());
    assert_eq!(k, m - 1);
    assert_eq!(model.scores().len(), m * k);
    assert_eq!(model.sigma().len(), k);
    assert_eq!(model.feature_len(), 4611);
    assert!(model.samples().iter().any(|s| s.label == Label::Run));
    assert!(model.samples().iter().any(|s| s.label == Label::Walk));
    assert!(
        model.sigma().windows(2).all(|s| s[0] >= s[1] * 0.999),
        "sigma follows the eigenvalue order"
    );
    let json = serde_json::to_value(model.summary()).unwrap();
    assert_eq!(json["scores"].as_array().unwrap().len(), m);
    assert_eq!(json["samples"][0]["label"].as_str().map(|l| l == "walk" || l == "run"), Some(true));
    let ratio: f64 = json["explained_variance_ratio"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .sum();
    assert!((ratio - 1.0).abs() < 1e-6);
}

#[test]
fn building_twice_gives_the_same_bytes_as_the_committed_model() {
    let Some(dir) = data() else { return };
    let a = build::build(dir, false).unwrap().model.to_bytes();
    let b = build::build(dir, false).unwrap().model.to_bytes();
    assert!(a == b, "two builds differ");
    assert!(a == committed().0, "the committed model is stale: run `eigengait model build`");
}

#[test]
fn damaged_files_are_refused_with_a_model_error() {
    let (bytes, _) = committed();
    assert!(model_error(b"").contains("EGM1"));
    assert!(model_error(b"GLB2xxxxxxxx").contains("EGM1"));
    let mut long = bytes.clone();
    long[4..8].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(model_error(&long).contains("runs past the end"));
    assert!(model_error(&bytes[..bytes.len() - 4]).contains("bytes, expected"));
    let mut nan = bytes.clone();
    let at = nan.len() - 4;
    nan[at..].copy_from_slice(&f32::NAN.to_le_bytes());
    assert!(model_error(&nan).contains("not finite"));
    let h = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]) as usize;
    let text = String::from_utf8(bytes[8..8 + h].to_vec()).unwrap();
    let swap = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        let t = text.replacen(from, to, 1);
        let mut b = b"EGM1".to_vec();
        b.extend((t.len() as u32).to_le_bytes());
        b.extend(t.as_bytes());
        while !b.len().is_multiple_of(4) {
            b.push(0);
        }
        b.extend(&bytes[(8 + h).div_ceil(4) * 4..]);
        model_error(&b)
    };
    assert!(swap("\"frames_per_cycle\":64", "\"frames_per_cycle\":32").contains("layout"));
    assert!(swap("\"name\":\"LeftLeg\"", "\"name\":\"LeftKnee\"").contains("canonical"));
    assert!(swap("\"label\":\"walk\"", "\"label\":\"hop\"").contains("header JSON"));
    assert!(swap("{\"format\"", "[{\"format\"").contains("header JSON"));
    assert!(swap("\"name\":\"sigma\",\"shape\":[", "\"name\":\"sigma\",\"shape\":[],\"was\":[")
        .contains("components"));
    let m = committed().1.sample_count();
    let rows = |n: usize| format!("\"name\":\"scores\",\"shape\":[{n}");
    assert!(swap(&rows(m), &rows(m + 1)).contains("arrays"));
}

#[test]
fn no_mutation_of_the_file_makes_loading_panic() {
    use rand::{Rng, SeedableRng};
    let (bytes, _) = committed();
    let h = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]) as usize;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for _ in 0..300 {
        let mut b = bytes.clone();
        match rng.gen_range(0..3) {
            // Flip bytes in the header, where the structure is.
            0 => (0..rng.gen_range(1..4)).for_each(|_| {
                let i = rng.gen_range(0..8 + h);
                b[i] = rng.gen();
            }),
            1 => b.truncate(rng.gen_range(0..bytes.len())),
            _ => {
                let i = rng.gen_range(8 + h..b.len());
                b[i] = rng.gen();
            }
        }
        // Either loads or says why; a panic fails the test.
        let _ = Model::from_bytes(&b);
    }
}
