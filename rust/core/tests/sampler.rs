//! The sigma-multiplier sampler (each individual a known move from its origin, with its own
//! rule's membership falling as 1 - k / alpha) and the walk-run blend (acceptance measured
//! per b, every kept individual judged by the unchanged evaluation).

mod model_support;
#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::sampler::{Generator, Method, Params, SigmaFrom};

fn generate(p: Params) -> Generator {
    let s = support::cmu_sized(7);
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    g.run().unwrap();
    g
}

#[test]
fn sigma_moves_one_component_by_k_sigma() {
    let s = support::cmu_sized(7);
    for k in [0.0, 1.0, 2.5, 5.0] {
        let p = Params {
            method: Method::Sigma,
            sigma_k: k,
            sigma_from: SigmaFrom::Samples,
            sigma_components: vec![0, 3],
            target: 1_000_000,
            ..Default::default()
        };
        let g = generate(p);
        let set = g.set();
        assert_eq!(set.len(), s.m * 2 * 2);
        for i in 0..set.len() {
            let (j, c, sign) = (i / 4, [0, 3][(i / 2) % 2], if i % 2 == 0 { 1.0 } else { -1.0 });
            let x = set.row(i);
            for (d, &v) in x.iter().enumerate() {
                let a = s.scores[j * s.k + d];
                let want = if d == c { a + sign * k * s.sigma[c] } else { a };
                assert!((v - want).abs() < 1e-9, "individual {i} component {d}");
            }
            // The origin's own rule gives max(0, 1 - k / alpha); Y is at least that.
            let own = g.rules().fitness_all(x).unwrap()[j];
            assert!((own - (1.0f64 - k / 2.0).max(0.0)).abs() < 1e-9, "k {k}: mu_own {own}");
            assert!(set.y()[i] >= own - 1e-12);
            // Rebuilt on its origin's higher components, whatever Y's winner (even at Y = 0).
            assert_eq!(set.sample(i), Some(j), "k {k}: individual {i}");
        }
    }
    let mean = generate(Params { method: Method::Sigma, sigma_k: 3.0, ..Default::default() });
    assert_eq!(mean.set().len(), 40);
    let capped =
        generate(Params { method: Method::Sigma, sigma_k: 3.0, target: 7, ..Default::default() });
    assert_eq!(capped.set().len(), 7);
}

#[test]
fn sigma_refuses_bad_parameters() {
    let s = support::cmu_sized(7);
    for (p, word) in [
        (Params { method: Method::Sigma, sigma_k: 5.5, ..Default::default() }, "[0, 5]"),
        (
            Params { method: Method::Sigma, sigma_components: vec![20], ..Default::default() },
            "0..20",
        ),
        (Params { method: Method::Direct, blend: Some(1.5), ..Default::default() }, "[0, 1]"),
    ] {
        let e = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p)
            .err()
            .expect("refused")
            .to_string();
        assert!(e.contains(word), "{e}");
    }
}

#[test]
fn blend_keeps_only_natural_individuals_and_reports_acceptance() {
    let s = support::cmu_sized(7);
    let mut rates = vec![];
    for b in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let g = generate(Params {
            method: Method::Direct,
            blend: Some(b),
            target: 500,
            ..Default::default()
        });
        for i in 0..g.set().len() {
            assert!(g.rules().evaluate(g.set().row(i)).unwrap().y >= 0.01);
        }
        let r = g.report(0.0);
        println!(
            "blend b {b}: acceptance {:.4} ({} of {})",
            r.acceptance_rate, r.accepted, r.evaluations
        );
        rates.push(r.acceptance_rate);
        let runs = (0..g.set().len()).filter(|&i| s.is_run[g.set().sample(i).unwrap()]).count();
        // At the ends the winners are of the blend's own kind.
        if b == 0.0 {
            assert!(runs * 10 < g.set().len(), "b 0: {runs} runs");
        }
        if b == 1.0 {
            assert!(runs * 10 > 9 * g.set().len(), "b 1: {runs} runs");
        }
    }
    // The middle is the hardest place to be natural.
    assert!(rates[2] < rates[0] && rates[2] < rates[4], "{rates:?}");
    let ga = generate(Params {
        method: Method::Ga,
        blend: Some(0.25),
        target: 2000,
        ..Default::default()
    });
    assert_eq!(ga.set().len(), 2000);
}

#[test]
fn an_unreachable_threshold_gives_up_with_a_message_instead_of_running_for_ever() {
    let s = support::cmu_sized(7);
    // Halfway between walks and runs, no draw comes within 1% of a rule's width of a sample.
    let p = Params {
        method: Method::Ga,
        target: 40,
        threshold: 0.99,
        blend: Some(0.5),
        max_evaluations: Some(200_000),
        ..Default::default()
    };
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    let e = g.run().unwrap_err().to_string();
    assert!(
        e.contains("gave up")
            && e.contains("threshold 0.99")
            && e.contains("max_evaluations 200000"),
        "{e}"
    );
    assert!(
        g.evaluations() >= 200_000 && g.evaluations() < 200_000 + (1 << 16) + 1024,
        "{}",
        g.evaluations()
    );
    // The default threshold finishes well inside the same budget.
    let p = Params {
        method: Method::Ga,
        target: 40,
        max_evaluations: Some(200_000),
        ..Default::default()
    };
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    g.run().unwrap();
    assert_eq!(g.set().len(), 40);
}

#[test]
fn from_model_runs_on_the_model_scores_sigma_and_labels() {
    let model = model_support::committed().1;
    let (m, k) = (model.sample_count(), model.component_count());
    // A blend, so that the walk/run labels matter as much as the scores and sigma.
    let p = Params {
        method: Method::Direct,
        blend: Some(0.3),
        target: 300,
        seed: 5,
        ..Default::default()
    };
    let mut a = Generator::from_model(&model, p.clone()).unwrap();
    let mut b = Generator::new(model.scores(), m, k, model.sigma(), &model.is_run(), p).unwrap();
    a.run().unwrap();
    b.run().unwrap();
    assert_eq!(a.set().len(), 300);
    assert_eq!(
        (a.set().scores(), a.set().y(), a.set().samples().collect::<Vec<_>>()),
        (b.set().scores(), b.set().y(), b.set().samples().collect::<Vec<_>>())
    );
    let runs = a.set().samples().filter(|s| model.is_run()[s.unwrap()]).count();
    assert!(runs > 0 && runs < 300, "a blend of 0.3 keeps walks and runs ({runs} runs)");
    let e = Generator::from_model(&model, Params { dims: k + 1, ..Default::default() })
        .err()
        .expect("refused")
        .to_string();
    assert!(e.contains("dims"), "{e}");
}

#[test]
fn a_threshold_near_1_is_reached_by_narrowing_the_reach_to_the_acceptance_box() {
    for t in [0.9, 0.99, 0.999] {
        let g = generate(Params {
            method: Method::Ga,
            target: 200,
            threshold: t,
            ..Default::default()
        });
        assert_eq!(g.set().len(), 200, "threshold {t}");
        assert!(g.set().y().iter().all(|&y| y >= t), "threshold {t}");
        assert!(g.evaluations() < 2000, "threshold {t}: {} evaluations", g.evaluations());
    }
}

#[test]
fn walk_and_run_use_the_grouped_start_of_the_plain_ga() {
    let s = support::cmu_sized(7);
    let mean_y = |g: &Generator| g.set().y().iter().sum::<f64>() / g.set().len() as f64;
    for population in [128, 1024] {
        let plain =
            generate(Params { method: Method::Ga, target: 500, population, ..Default::default() });
        for (b, run) in [(0.0, false), (1.0, true)] {
            let g = generate(Params {
                method: Method::Ga,
                target: 500,
                population,
                blend: Some(b),
                ..Default::default()
            });
            let (yp, yb) = (mean_y(&plain), mean_y(&g));
            assert!((yp - yb).abs() < 0.1, "N {population} b {b}: Y mean {yb} against {yp}");
            let own = g.set().samples().filter(|j| s.is_run[j.unwrap()] == run).count();
            // Generation 0 is of its kind; bred children may cross into the other kind's rules.
            assert!(
                own * 4 >= g.set().len() * 3,
                "b {b}: {own} of {} winners of its kind",
                g.set().len()
            );
        }
    }
}
