//! A Fourier model's export samples its continuous cycle at the export's own frames
//! (`features::decode_frames`) rather than interpolating the 64 stored frames.

use eigengait_core::export::{self, frames_per_cycle, ExportOptions, Prepared};
use eigengait_core::features;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use glam::DVec3;

const FOURIER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../public/models/gait-fourier.egm");

fn fourier_model() -> Model {
    let bytes = std::fs::read(FOURIER).expect("the committed model public/models/gait-fourier.egm");
    Model::from_bytes(&bytes).expect("the committed Fourier model loads")
}

/// World positions (metres) of every frame, the closing frame (next cycle's first) last.
fn world(p: &Prepared) -> Vec<Vec<DVec3>> {
    let mut m = p.motion.clone();
    m.frames.push(p.closing.clone());
    (0..m.frames.len()).map(|f| m.world_positions(f)).collect()
}

fn step(a: &[DVec3], b: &[DVec3]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p.distance(*q)).fold(0.0, f64::max)
}

#[test]
fn a_fourier_export_is_its_series_sampled_at_the_export_frames_and_loops_without_a_seam() {
    let model = fourier_model();
    let mut worst_vs_interpolated = 0.0f64;
    for j in 0..model.sample_count() {
        let x = reconstruct::features(&model, &[], Base::Sample(j)).unwrap();
        for fps in [24, 30, 60] {
            let options = ExportOptions { fps, ..Default::default() };
            let p = export::prepare_features(&model, &x, "sample", &options).unwrap();
            let cycle = features::decode(&x).unwrap();
            let n = frames_per_cycle(cycle.duration, fps);
            assert_eq!(p.frames, n, "sample {j} at {fps} fps");
            let exact = features::decode_frames(&x, n).unwrap();
            for (f, (got, want)) in p.motion.frames.iter().zip(&exact.frames).enumerate() {
                assert!(
                    got.root_position.distance(want.root_position) < 1e-9,
                    "sample {j} frame {f}"
                );
                for (q, r) in got.rotations.iter().zip(&want.rotations) {
                    assert!(q.angle_between(*r) < 1e-6, "sample {j} frame {f} at {fps} fps");
                }
            }
            // The same motion as the interpolated 64 frames, only sampled exactly.
            let interpolated =
                export::prepare(&cycle, model.skeleton(), "sample", &options).unwrap();
            let (a, b) = (world(&p), world(&interpolated));
            for f in 0..n {
                worst_vs_interpolated = worst_vs_interpolated.max(step(&a[f], &b[f]));
            }
            // Across the seam the step is no larger than the largest ordinary step.
            let ordinary = (0..n - 1).map(|f| step(&a[f], &a[f + 1])).fold(0.0, f64::max);
            let seam = step(&a[n - 1], &a[n]);
            assert!(
                seam <= ordinary * 1.05,
                "sample {j} at {fps} fps: seam {seam} m, ordinary {ordinary} m"
            );
        }
    }
    println!(
        "worst joint between exact and interpolated Fourier export: {:.2} mm",
        worst_vs_interpolated * 1e3
    );
    assert!(worst_vs_interpolated < 0.02, "{worst_vs_interpolated} m");
}
