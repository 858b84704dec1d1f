//! Reconstruction: the paper's formula, the cost of dropping components, BVH output in metres.

use eigengait_core::bvh;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{
    error_from_mean, features, motion, sample_from_mean, to_source, Base,
};

mod model_support;

fn model() -> Model {
    model_support::committed().1
}

fn max_diff(a: &[f32], b: &[f32]) -> f32 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max)
}

#[test]
fn a_sample_own_first_scores_with_its_higher_components_give_the_sample() {
    let m = model();
    let j = 7;
    let full = features(&m, &[], Base::Sample(j)).unwrap();
    for n in [1, 20, m.component_count()] {
        let x = features(&m, &m.sample_scores(j)[..n], Base::Sample(j)).unwrap();
        assert!(max_diff(&x, &full) < 1e-5, "n = {n}");
    }
    // All components from the mean is the same sample; none is the mean.
    assert!(max_diff(&sample_from_mean(&m, j, m.component_count()).unwrap(), &full) < 1e-5);
    assert!(max_diff(&features(&m, &[], Base::Mean).unwrap(), m.mean()) == 0.0);
    // Moving score 0 by s moves the vector by s * c_0, whatever the other components.
    let mut shifted = m.sample_scores(j)[..20].to_vec();
    shifted[0] += 1.5;
    let moved = features(&m, &shifted, Base::Sample(j)).unwrap();
    let want: Vec<f32> = full.iter().zip(m.component(0)).map(|(x, c)| x + 1.5 * c).collect();
    assert!(max_diff(&moved, &want) < 1e-4);
}

#[test]
fn dropping_higher_components_hurts_the_reconstruction() {
    let m = model();
    let k = m.component_count();
    let errors: Vec<(usize, f64, f64)> = [5, 10, 20, 40, k]
        .iter()
        .map(|&n| {
            let (mean, worst) = error_from_mean(&m, n).unwrap();
            eprintln!("K = {n}: mean {:.2} cm, worst {:.2} cm", 100.0 * mean, 100.0 * worst);
            (n, mean, worst)
        })
        .collect();
    assert!(errors.windows(2).all(|w| w[1].1 < w[0].1), "mean error falls as components are added");
    assert!(errors[0].1 > 0.01, "5 components leave over a centimetre on average");
    assert!(errors[4].2 < 0.001, "all components rebuild every sample within a millimetre");
}

#[test]
fn bad_arguments_are_refused_with_their_range() {
    let m = model();
    let (n, k) = (m.sample_count(), m.component_count());
    let too_many = vec![0.0; k + 1];
    assert!(features(&m, &too_many, Base::Sample(0))
        .unwrap_err()
        .to_string()
        .contains(&format!("at most {k}")));
    assert!(features(&m, &[f64::NAN], Base::Sample(0))
        .unwrap_err()
        .to_string()
        .contains("not finite"));
    assert!(features(&m, &[], Base::Sample(n))
        .unwrap_err()
        .to_string()
        .contains(&format!("0..{n}")));
    // "Sample mode without a sample" cannot be written any more; an individual without a
    // winner is rebuilt from the mean.
    assert_eq!(Base::winner(None), Base::Mean);
    assert_eq!(Base::winner(Some(3)), Base::Sample(3));
    assert!(sample_from_mean(&m, 0, k + 1).unwrap_err().to_string().contains("components"));
    assert!(motion(&m, m.mean(), 0).unwrap_err().to_string().contains("cycles"));
}

#[test]
fn a_reconstruction_writes_as_bvh_in_metres_and_reads_back_to_the_same_pose() {
    let m = model();
    let x = sample_from_mean(&m, 3, 20).unwrap();
    let played = motion(&m, &x, 2).unwrap();
    let text = bvh::write(&to_source(&played, "test"));
    let back = bvh::parse(&text, "test.bvh").unwrap().to_source_motion(0).unwrap();
    assert_eq!(back.frames.len(), 128);
    for f in [0, 63, 64, 127] {
        let want = to_source(&played, "test").world_positions(f);
        let got = back.world_positions(f);
        let err = want.iter().zip(&got).map(|(a, b)| (*a - *b).length()).fold(0.0, f64::max);
        assert!(err < 1e-4, "frame {f}: {err} m");
        // Hips about a metre up: the file is in metres.
        assert!((0.7..1.2).contains(&got[0].y), "hips at {} m", got[0].y);
    }
}
