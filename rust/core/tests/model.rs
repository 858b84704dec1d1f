//! The model file: round trip, determinism, size, and a clear error for every kind of damage.

use eigengait_core::dataset::Label;
use eigengait_core::model::{build, checksum, Model};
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
    assert!(model_error(b"").contains("EGM2"));
    assert!(model_error(b"GLB2xxxxxxxx").contains("EGM2"));
    let mut old = bytes.clone();
    old[..4].copy_from_slice(b"EGM1");
    assert!(model_error(&old).contains("earlier build"), "{}", model_error(&old));
    // Damage with the checksum made to match again, to reach the checks behind it.
    let mut long = body(&bytes);
    long[4..8].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(model_error(&seal(long)).contains("runs past the end"));
    let short = body(&bytes);
    assert!(model_error(&seal(short[..short.len() - 4].to_vec())).contains("bytes, expected"));
    let mut nan = body(&bytes);
    let at = nan.len() - 4;
    nan[at..].copy_from_slice(&f32::NAN.to_le_bytes());
    assert!(model_error(&seal(nan)).contains("not finite"));
    let swap = |from: &str, to: &str| model_error(&swapped(&bytes, from, to));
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

/// The file without its checksum.
fn body(bytes: &[u8]) -> Vec<u8> {
    bytes[..bytes.len() - 4].to_vec()
}

/// A body with its checksum appended: a file that only the plausibility checks can refuse.
fn seal(mut body: Vec<u8>) -> Vec<u8> {
    let sum = checksum(&body);
    body.extend(sum.to_le_bytes());
    body
}

/// The file with `from` replaced by `to` once in its header, resealed.
fn swapped(bytes: &[u8], from: &str, to: &str) -> Vec<u8> {
    let h = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]) as usize;
    let text = String::from_utf8(bytes[8..8 + h].to_vec()).unwrap();
    assert!(text.contains(from), "{from}");
    let t = text.replacen(from, to, 1);
    let mut b = bytes[..4].to_vec();
    b.extend((t.len() as u32).to_le_bytes());
    b.extend(t.as_bytes());
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    b.extend(&body(bytes)[(8 + h).div_ceil(4) * 4..]);
    seal(b)
}

/// The file with f32 array value `i` (counted from the arrays' start) set to `v`, resealed.
fn with_value(bytes: &[u8], i: usize, v: f32) -> Vec<u8> {
    let h = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]) as usize;
    let mut b = body(bytes);
    let at = (8 + h).div_ceil(4) * 4 + 4 * i;
    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
    seal(b)
}

#[test]
fn every_single_bit_flip_is_caught_by_the_checksum() {
    // Issue 9: 98 of 100 random bit flips used to load silently. CRC-32 catches every single
    // flipped bit; this tries every bit of the first 32 bytes (magic, header length, the
    // header's start) and 500 spread evenly over the rest, each checked over the whole file.
    let (bytes, _) = committed();
    let mut flipped = bytes.clone();
    let mut tried = 0;
    let spread = (256..bytes.len() * 8).step_by(bytes.len() * 8 / 500);
    for bit in (0..256).chain(spread) {
        flipped[bit / 8] ^= 1 << (bit % 8);
        let e = model_error(&flipped);
        assert!(
            e.contains("checksum") || e.contains("EGM") || e.contains("header length"),
            "bit {bit}: {e}"
        );
        flipped[bit / 8] ^= 1 << (bit % 8);
        tried += 1;
    }
    assert!(tried > 700, "{tried}");
    println!("{tried} single-bit flips, each refused");
}

#[test]
fn implausible_values_are_refused_even_with_a_valid_checksum() {
    let (bytes, model) = committed();
    let (m, k, d) = (model.sample_count(), model.component_count(), model.feature_len());
    let source = &model.samples()[0].source;
    let cases = [
        (swapped(&bytes, "\"format\":\"EGM2\"", "\"format\":\"EGM9\""), "format `EGM9`"),
        (
            swapped(&bytes, "\"root_position\":1.0", "\"root_position\":-1e308"),
            "weights.root_position",
        ),
        (
            swapped(&bytes, &format!("\"source\":\"{source}\""), "\"source\":\"\""),
            "sample 0: source",
        ),
        (
            swapped(&bytes, &format!("\"source\":\"{source}\""), "\"source\":\"a\\u001b[31mb\""),
            "sample 0: source `a\\u{1b}[31mb`",
        ),
        (with_value(&bytes, d + k * d + k, 1e-45), "sigma[0] = 1.4013e-45 must be in"),
        (with_value(&bytes, d + k * d + k + 3, 3e38), "sigma[3] = 3"),
        (with_value(&bytes, d + k * d + 5, -1.0), "eigenvalue 5 = -1 is negative"),
        (
            with_value(&bytes, d + k * d + 5, 2.0 * model.eigenvalues()[5] as f32),
            "is not sigma[5]^2",
        ),
        (with_value(&bytes, d + k * d + 2 * k + 7, 1e6), "the scores on component 7 spread"),
    ];
    for (file, says) in cases {
        let e = model_error(&file);
        assert!(e.contains(says), "`{e}` does not say `{says}`");
    }
    assert_eq!(m, model.scores().len() / k);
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
        // Unsealed, the checksum must refuse it; resealed, the structure and value checks run.
        // Either loads or says why; a panic fails the test.
        if b != bytes {
            assert!(Model::from_bytes(&b).is_err(), "a changed file loaded");
        }
        if b.len() >= 12 {
            let _ = Model::from_bytes(&seal(body(&b)));
        }
    }
}
