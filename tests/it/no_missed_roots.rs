//! No root may be missed: the solver against brute-force scans.
//!
//! For many randomized cases (vehicle, occupant and rest position drawn from
//! wide ranges) the residual is scanned at 200,000 uniformly spaced times;
//! every sign change the scan sees must be matched by a solver root inside
//! that scan interval. Near-tangent cases put the rest position a hair
//! inside a local extremum of the predicted rest position, so that two roots
//! lie closer together than the scan (and the solver's own sampling) can
//! separate; the solver must still report both.

use ejreport::case::RestPosition;
use std::sync::Arc;

use ejreport::motion::{Generalized, PlanPath};
use ejreport::occupant::OccupantParams;
use ejreport::solve::{Corner, CornerModel, End, Residual, find_roots};

/// A small deterministic generator (SplitMix64), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

const SCAN: usize = 200_000;

struct Setup {
    model: CornerModel,
    revolutions: f64,
}

fn random_setup(rng: &mut Rng) -> Setup {
    let roll_distance = rng.range(10.0, 80.0);
    let revolutions = rng.range(0.3, 8.0);
    let drag = rng.range(0.2, 0.9);
    let vehicle = Generalized::new(
        roll_distance,
        revolutions * std::f64::consts::TAU,
        drag,
        9.81456,
    );
    let params = OccupantParams {
        portal_angle: rng.range(-3.2, 6.4),
        launch_radius: rng.range(0.7, 1.6),
        slide_friction: rng.range(0.2, 1.3),
    };
    let path = if rng.next() < 0.3 {
        PlanPath::new(rng.range(-1.0, 1.0), roll_distance)
    } else {
        PlanPath::new(0.0, roll_distance)
    };
    let corner = Corner {
        index: 0,
        drag_factor: drag,
        launch_radius: params.launch_radius,
        slide_friction: params.slide_friction,
        ends: [End::Only; 3],
    };
    Setup {
        model: CornerModel {
            corner,
            motion: Arc::new(vehicle),
            occupant: params,
            path,
            gravity: 9.81456,
        },
        revolutions,
    }
}

/// Solver roots as times.
fn solver_times(setup: &Setup, target: &RestPosition) -> Vec<f64> {
    let residual = Residual {
        model: &setup.model,
        target,
    };
    find_roots(&residual, setup.revolutions)
        .0
        .into_iter()
        .map(|root| residual.time(root.s))
        .collect()
}

/// Brute-force sign changes as time intervals.
fn scan_sign_changes(setup: &Setup, target: &RestPosition) -> Vec<(f64, f64)> {
    let residual = Residual {
        model: &setup.model,
        target,
    };
    let t_roll = setup.model.motion.duration();
    let mut out = Vec::new();
    let mut prev = (0.0, residual.at_time(0.0));
    for i in 1..=SCAN {
        let t = t_roll * i as f64 / SCAN as f64;
        let f = residual.at_time(t);
        if (f > 0.0) != (prev.1 > 0.0) || f == 0.0 {
            out.push((prev.0, t));
        }
        prev = (t, f);
    }
    out
}

#[test]
fn every_brute_force_sign_change_is_a_solver_root() {
    let mut rng = Rng(0x5EED_2007);
    let mut total_roots = 0;
    for case in 0..60 {
        let setup = random_setup(&mut rng);
        // A rest position in the range the residual actually spans.
        let residual_zero = RestPosition::Along(0.0);
        let probe = Residual {
            model: &setup.model,
            target: &residual_zero,
        };
        let samples: Vec<f64> = (0..=400)
            .map(|i| probe.at_time(setup.model.motion.duration() * i as f64 / 400.0))
            .collect();
        let lo = samples.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = samples.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let target = if rng.next() < 0.3 {
            RestPosition::Plan {
                x: rng.range(lo, hi),
                y: rng.range(-5.0, 5.0),
            }
        } else {
            RestPosition::Along(rng.range(lo, hi))
        };
        let roots = solver_times(&setup, &target);
        let changes = scan_sign_changes(&setup, &target);
        let step = setup.model.motion.duration() / SCAN as f64;
        for (a, b) in &changes {
            assert!(
                roots
                    .iter()
                    .any(|&t| t >= a - 1e-9 * step && t <= b + 1e-9 * step),
                "case {case}: sign change in [{a}, {b}] has no solver root; roots {roots:?}"
            );
        }
        // No spurious roots: each solver root is a zero of the residual.
        let residual = Residual {
            model: &setup.model,
            target: &target,
        };
        for &t in &roots {
            let slope_scale = (residual.at_time((t + step).min(setup.model.motion.duration()))
                - residual.at_time((t - step).max(0.0)))
            .abs();
            assert!(
                residual.at_time(t).abs() <= slope_scale + 1e-9,
                "case {case}: root {t} is not a zero"
            );
        }
        assert!(
            roots.len() >= changes.len(),
            "case {case}: {} roots for {} sign changes",
            roots.len(),
            changes.len()
        );
        total_roots += roots.len();
    }
    assert!(
        total_roots > 150,
        "the random cases exercise many roots ({total_roots})"
    );
}

#[test]
fn near_tangent_root_pairs_are_both_found() {
    let mut rng = Rng(0xBADC_0FFE);
    let mut pairs = 0;
    for case in 0..40 {
        let mut setup = random_setup(&mut rng);
        // A straight path: the near-tangent pair is built on x_rest itself.
        setup.model.path = PlanPath::new(0.0, 1.0);
        let zero = RestPosition::Along(0.0);
        let probe = Residual {
            model: &setup.model,
            target: &zero,
        };
        // Find interior local maxima of the predicted rest position on a fine grid, then refine one.
        let n = 20_000;
        let t_roll = setup.model.motion.duration();
        let values: Vec<f64> = (0..=n)
            .map(|i| probe.at_time(t_roll * i as f64 / n as f64))
            .collect();
        let Some(peak) = (1..n)
            .filter(|&i| values[i] > values[i - 1] && values[i] >= values[i + 1])
            .nth(case % 3)
        else {
            continue;
        };
        // Golden-section refinement of the maximum.
        let (mut a, mut b) = (
            t_roll * (peak - 1) as f64 / n as f64,
            t_roll * (peak + 1) as f64 / n as f64,
        );
        for _ in 0..200 {
            let m1 = a + (b - a) * 0.381_966;
            let m2 = a + (b - a) * 0.618_034;
            if probe.at_time(m1) < probe.at_time(m2) {
                a = m1
            } else {
                b = m2
            }
        }
        let t_peak = 0.5 * (a + b);
        let peak_value = probe.at_time(t_peak);
        // A target 1 µm below the peak: the two roots are a few microseconds apart.
        let target = RestPosition::Along(peak_value - 1e-6);
        let roots = solver_times(&setup, &target);
        let near: Vec<f64> = roots
            .iter()
            .copied()
            .filter(|t| (t - t_peak).abs() < 1e-3 * t_roll)
            .collect();
        assert_eq!(
            near.len(),
            2,
            "case {case}: near-tangent pair at t = {t_peak}: found {near:?} among {roots:?}"
        );
        assert!(near[0] < t_peak && near[1] > t_peak);
        pairs += 1;
    }
    assert!(
        pairs >= 25,
        "enough near-tangent cases were exercised ({pairs})"
    );
}
