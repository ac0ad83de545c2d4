//! every solver's error estimate is honest: at targets 1e-4, 1e-6 and 1e-8, on easy and hard
//! cases, the true error of the returned solution (against a far-refined Nystrom solve with
//! the refined beta rule) is below the target and within a factor 10 of the estimate, both
//! ways. Exceptions, stated: where the estimate sits at the solver's rounding floor it is a
//! bound only (rounding noise cannot be predicted to a factor 10), and a true error below
//! the reference's own resolution cannot be measured.

use coated_contact::normal::{rounding_floor, solve_normal, solve_normal_galerkin, NormalSolution};
use coated_contact::slip::{solve_slip_galerkin_with, Approximation, SlipProblem, SlipSolution};
use coated_contact::tangential::{solve_tangential, solve_tangential_galerkin, TangentialSolution};
use coated_contact::transform::BetaRule;
use coated_contact::Accuracy;
use coated_contact::{CoatedHalfSpace, Result};

const TARGETS: [f64; 3] = [1e-4, 1e-6, 1e-8];

/// one returned solution: its estimate, its outputs, its resolution.
struct Returned {
    estimate: f64,
    values: Vec<f64>,
    nodes: usize,
}

/// checks one solver over `cases` and `TARGETS`; `solve(case, tol)` returns the solution at
/// target `tol`, `reference(case)` a far-refined one with its own error estimate.
fn check_honesty<C: std::fmt::Debug>(
    name: &str,
    cases: &[C],
    floor: impl Fn(&C) -> f64,
    solve: impl Fn(&C, f64) -> Result<Returned>,
    reference: impl Fn(&C) -> Result<Returned>,
) {
    let mut failures = Vec::new();
    let mut measured = 0;
    for case in cases {
        let r = reference(case).unwrap_or_else(|e| panic!("{name} {case:?}: reference: {e}"));
        let resolution = r.estimate.max(floor(case));
        for tol in TARGETS {
            let s = solve(case, tol).unwrap_or_else(|e| panic!("{name} {case:?} {tol:.0e}: {e}"));
            let (mut abs_err, mut true_err) = (0.0f64, 0.0f64);
            for (x, y) in s.values.iter().zip(&r.values) {
                abs_err = abs_err.max((x - y).abs());
                true_err = true_err.max((x - y).abs() / y.abs());
            }
            let est = s.estimate;
            let at_floor = est <= floor(case);
            let unmeasurable = true_err < resolution;
            let ratio = true_err / est;
            let verdict = if est > tol || true_err > tol {
                "ABOVE TARGET"
            } else if true_err > 10.0 * est {
                "UNDERSTATED"
            } else if ratio >= 0.1 {
                measured += 1;
                "honest"
            } else if at_floor {
                "floor (bound only)"
            } else if unmeasurable {
                "below reference resolution"
            } else {
                "OVERSTATED"
            };
            println!(
                "{name} {case:?} target {tol:.0e}: n {:>3}, estimate {est:.2e}, true error \
                 {true_err:.2e} (max abs {abs_err:.2e}), ratio {ratio:.2}: {verdict}",
                s.nodes
            );
            if verdict.chars().all(|c| !c.is_lowercase()) {
                failures.push(format!(
                    "{name} {case:?} target {tol:.0e}: estimate {est:.2e}, true error \
                     {true_err:.2e} (max abs {abs_err:.2e}): {verdict}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // the test must measure something: at least one case's estimates lie above the floor
    assert!(
        measured >= TARGETS.len(),
        "{name}: only {measured} estimates were measurable"
    );
}

fn normal_cases() -> Vec<(CoatedHalfSpace, f64)> {
    vec![
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 0.2),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 5.0),
        (CoatedHalfSpace::rigid_substrate(0.49).unwrap(), 7.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 1.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 20.0),
        (CoatedHalfSpace::new(100.0, 0.0, 0.3).unwrap(), 3.0),
    ]
}

fn normal_returned(s: NormalSolution) -> Returned {
    Returned {
        estimate: s.error_estimate,
        values: vec![s.c1, s.c2, s.c3],
        nodes: s.nodes,
    }
}

fn normal_reference(&(m, lam): &(CoatedHalfSpace, f64)) -> Result<Returned> {
    let o = Accuracy {
        tolerance: 1e-12,
        beta_rule: BetaRule::refined(),
        ..Accuracy::default()
    };
    solve_normal(m, lam, &o).map(normal_returned)
}

#[test]
fn normal_nystrom_estimate_is_the_true_error() {
    check_honesty(
        "normal Nystrom",
        &normal_cases(),
        |c| rounding_floor(c.1),
        |&(m, lam), tol| {
            let o = Accuracy {
                tolerance: tol,
                ..Accuracy::default()
            };
            solve_normal(m, lam, &o).map(normal_returned)
        },
        normal_reference,
    );
}

#[test]
fn normal_galerkin_estimate_is_the_true_error() {
    check_honesty(
        "normal Galerkin",
        &normal_cases(),
        |c| rounding_floor(c.1),
        |&(m, lam), tol| {
            let o = Accuracy {
                tolerance: tol,
                ..Accuracy::default()
            };
            solve_normal_galerkin(m, lam, &o).map(normal_returned)
        },
        normal_reference,
    );
}

fn tangential_cases() -> Vec<(CoatedHalfSpace, f64)> {
    vec![
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 0.2),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 5.0),
        (CoatedHalfSpace::rigid_substrate(0.45).unwrap(), 7.0),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 2.0),
        (CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(), 20.0),
        (CoatedHalfSpace::new(100.0, 0.0, 0.3).unwrap(), 0.5),
    ]
}

fn tangential_returned(s: TangentialSolution) -> Returned {
    Returned {
        estimate: s.error_estimate,
        values: vec![s.compliance],
        nodes: s.nodes,
    }
}

fn tangential_reference(&(m, lam): &(CoatedHalfSpace, f64)) -> Result<Returned> {
    let o = Accuracy {
        tolerance: 1e-12,
        beta_rule: BetaRule::refined(),
        ..Accuracy::default()
    };
    solve_tangential(m, lam, &o).map(tangential_returned)
}

fn tangential_at(tol: f64) -> Accuracy {
    Accuracy {
        tolerance: tol,
        ..Accuracy::default()
    }
}

#[test]
fn tangential_nystrom_estimate_is_the_true_error() {
    check_honesty(
        "tangential Nystrom",
        &tangential_cases(),
        |c| coated_contact::tangential::rounding_floor(c.1),
        |&(m, lam), tol| solve_tangential(m, lam, &tangential_at(tol)).map(tangential_returned),
        tangential_reference,
    );
}

#[test]
fn tangential_galerkin_estimate_is_the_true_error() {
    check_honesty(
        "tangential Galerkin",
        &tangential_cases(),
        |c| coated_contact::tangential::rounding_floor(c.1),
        |&(m, lam), tol| {
            solve_tangential_galerkin(m, lam, &tangential_at(tol)).map(tangential_returned)
        },
        tangential_reference,
    );
}

/// slip cases: (materials, a/H, c/a, approximation); the slip problem is rebuilt for each
/// target with the normal solution at the solver's own tolerance rule.
type SlipCase = (CoatedHalfSpace, f64, f64, Approximation);

fn slip_cases() -> Vec<SlipCase> {
    let rigid = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let stiff = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    vec![
        (rigid, 1.0, 0.5, Approximation::Stiff),
        (rigid, 5.0, 0.05, Approximation::Soft),
        (rigid, 5.0, 0.9, Approximation::Stiff),
        (stiff, 2.0, 0.3, Approximation::Soft),
        (stiff, 5.0, 0.7, Approximation::Stiff),
    ]
}

fn slip_returned(s: SlipSolution) -> Returned {
    Returned {
        estimate: s.error_estimate,
        values: vec![
            s.px_over_f_pz,
            s.delta_mu1_a_over_px,
            s.center_symmetric_shear,
        ],
        nodes: s.nodes,
    }
}

fn slip_problem(&(m, lam, _, _): &SlipCase, tol: f64, rule: BetaRule) -> Result<SlipProblem> {
    SlipProblem::new(
        m,
        lam,
        &Accuracy {
            tolerance: tol,
            beta_rule: rule,
            ..Accuracy::default()
        },
    )
}

fn slip_reference(c: &SlipCase) -> Result<Returned> {
    // 1e-12, or twice the floor where that is higher (small stick circles)
    let tol = 1e-12f64.max(2.0 * coated_contact::slip::rounding_floor(c.1, c.2));
    slip_problem(c, tol, BetaRule::refined())?
        .solve(c.2, c.3)
        .map(slip_returned)
}

#[test]
fn slip_nystrom_estimate_is_the_true_error() {
    check_honesty(
        "slip Nystrom",
        &slip_cases(),
        |c| coated_contact::slip::rounding_floor(c.1, c.2),
        |c, tol| {
            slip_problem(c, tol, BetaRule::default())?
                .solve(c.2, c.3)
                .map(slip_returned)
        },
        slip_reference,
    );
}

#[test]
fn slip_galerkin_estimate_is_the_true_error() {
    check_honesty(
        "slip Galerkin",
        &slip_cases(),
        |c| coated_contact::slip::rounding_floor(c.1, c.2),
        |c, tol| {
            let p = slip_problem(c, tol, BetaRule::default())?;
            let o = Accuracy {
                tolerance: tol,
                ..Accuracy::default()
            };
            solve_slip_galerkin_with(&p, c.2, c.3, &o).map(slip_returned)
        },
        slip_reference,
    );
}
