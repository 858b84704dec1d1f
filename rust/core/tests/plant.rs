//! Retargeting with the feet kept (`cycles::plant`) on the real trials: every toe lands on its
//! target, and a planted foot's standing point holds still on the model's skeleton.

use eigengait_core::cycles::plant::{onto, Planted};
use eigengait_core::cycles::FRAMES;
use eigengait_core::features::playback;
use eigengait_core::model::build::collect;
use eigengait_core::skeleton::{Skeleton, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};

mod model_support;
use model_support::data;

#[test]
fn toes_land_on_their_targets_and_planted_feet_stand_still() {
    let Some(dir) = data() else { return };
    let (_, cycles, _) = collect(dir, false).unwrap();
    let skeletons: Vec<Skeleton> = cycles.iter().map(|c| c.skeleton.clone()).collect();
    let model = Skeleton::mean(&skeletons).unwrap();
    let planted = Planted::mean(&cycles.iter().map(|c| c.feet.planted()).collect::<Vec<_>>());
    let (mut worst_miss, mut worst_slip, mut steps) = (0.0f64, 0.0f64, 0usize);
    let mut over = Vec::new();
    for c in &cycles {
        let (cycle, miss) = onto(&c.cycle, &c.feet, (&c.skeleton, &model), planted);
        worst_miss = worst_miss.max(miss);
        // Played twice, so the step into the next loop is seen too.
        let played = playback(&cycle, &model, 2);
        let world: Vec<_> = played.frames.iter().map(|p| model.world(p).0).collect();
        for f in 0..FRAMES {
            for (side, [ankle, toe]) in
                [[LEFT_ANKLE, LEFT_TOE], [RIGHT_ANKLE, RIGHT_TOE]].into_iter().enumerate()
            {
                if c.feet.contact[side][f] && c.feet.contact[side][f + 1] {
                    let step = |j: usize| (world[f + 1][j] - world[f][j]).with_y(0.0).length();
                    let d = step(ankle).min(step(toe));
                    if d > 5e-3 {
                        over.push(format!(
                            "{} side {side} frame {f}: {:.1} mm",
                            c.sample.source,
                            1e3 * d
                        ));
                    }
                    worst_slip = worst_slip.max(d);
                    steps += 1;
                }
            }
        }
    }
    eprintln!(
        "{} cycles: worst toe miss {:.2} mm; over {steps} contact steps the standing point moved at most {:.2} mm a step; over 5 mm: {}",
        cycles.len(),
        1e3 * worst_miss,
        1e3 * worst_slip,
        over.join("; ")
    );
    assert!(worst_miss < 1e-3, "a toe missed its target by {worst_miss} m");
    // The standing point is held still on the capture's feet; on the model's feet (another
    // length between ankle and toe) it can move a little where the heel lifts. Measured at this
    // commit: 1 of 6,157 contact steps over 5 mm, 32_01 (6.8 mm); before the wrapped cycles'
    // feet continued across the period's end, 3, the others 08_07's (10.0 and 18.2 mm).
    assert!(over.len() <= 1 && worst_slip < 0.01, "{over:?}");
}
