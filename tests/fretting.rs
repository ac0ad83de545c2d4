//! fretting (issue 14): the Mindlin-Deresiewicz superposition of the slip solver's loading
//! curve against the closed form for homogeneous pairs, the loop's closure and memory, the
//! energy per cycle two ways and its limits, the stiffness at reversal, and every error
//! estimate against far-refined curves. Loads over $fP_z$, relative displacements
//! $2\Delta\mu_1a/(fP_z)$, energies over $f^2P_z^2/(\mu_1a)$.

use coated_contact::fretting::LoadingCurve;
use coated_contact::limits::mindlin_deresiewicz as md;
use coated_contact::slip::Approximation;
use coated_contact::transform::BetaRule;
use coated_contact::{Accuracy, CoatedHalfSpace, Solver};

const APPROXIMATIONS: [Approximation; 2] = [Approximation::Stiff, Approximation::Soft];

/// the paper's three coatings at a/H = 5 (Tables 4, 5, 6).
fn coatings() -> [(&'static str, CoatedHalfSpace); 3] {
    [
        (
            "rigid base (Table 4)",
            CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        ),
        (
            "soft layer (Table 5)",
            CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        ),
        (
            "hard layer (Table 6)",
            CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        ),
    ]
}

fn curve(m: CoatedHalfSpace, lam: f64, ap: Approximation) -> LoadingCurve {
    LoadingCurve::new(&Solver::new(Accuracy::default()), m, lam, ap)
        .unwrap_or_else(|e| panic!("{m:?} a/H {lam} {ap:?}: {e}"))
}

/// the largest absolute and relative difference of `got` against `want`.
fn worst(pairs: impl Iterator<Item = (f64, f64)>) -> (f64, f64) {
    pairs.fold((0.0f64, 0.0f64), |(a, r), (g, w)| {
        let d = (g - w).abs();
        (a.max(d), r.max(d / w.abs().max(f64::MIN_POSITIVE)))
    })
}

/// homogeneous pairs (three Poisson ratios, a/H = 0 and a coating of the substrate's own
/// material at a/H = 3), both approximations: the virgin curve, both branches of the loop and
/// the energy per cycle against Mindlin-Deresiewicz to 1e-10 (the tolerance), for
/// amplitudes from 1e-4 to 0.999; the reversal stiffness is Mindlin's $4/(2-\nu)$.
#[test]
fn homogeneous_pairs_follow_mindlin_deresiewicz() {
    let amplitudes = [1e-4, 1e-3, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999];
    let mut overall = (0.0f64, 0.0f64);
    for (m, lam) in [
        (CoatedHalfSpace::homogeneous(0.3).unwrap(), 0.0),
        (CoatedHalfSpace::homogeneous(0.0).unwrap(), 0.0),
        (CoatedHalfSpace::homogeneous(0.45).unwrap(), 0.0),
        (CoatedHalfSpace::new(1.0, 0.25, 0.25).unwrap(), 3.0),
    ] {
        let nu = m.nu1;
        for ap in APPROXIMATIONS {
            let c = curve(m, lam, ap);
            let mut loop_diff = (0.0f64, 0.0f64);
            let mut energy_diff = (0.0f64, 0.0f64);
            for &q in &amplitudes {
                let cy = c.cycle(q).unwrap();
                let (down, up) = cy.branches(200);
                let scale = md::loading(nu, q);
                let d = worst(
                    down.iter()
                        .map(|p| (p.1, md::unloading(nu, q, p.0)))
                        .chain(up.iter().map(|p| (p.1, md::reloading(nu, q, p.0))))
                        .chain(std::iter::once((cy.displacement_amplitude(), scale))),
                );
                // the branches cross zero: relative to the loop's amplitude
                loop_diff = (loop_diff.0.max(d.0), loop_diff.1.max(d.0 / scale));
                let w = cy.outputs().unwrap().energy_per_cycle;
                let e = worst(std::iter::once((w, md::energy_per_cycle(nu, q))));
                energy_diff = (energy_diff.0.max(e.0), energy_diff.1.max(e.1));
            }
            println!(
                "nu {nu} a/H {lam} {ap:?}: loop max abs {:.2e} rel (to s*) {:.2e}; energy max abs {:.2e} rel {:.2e}",
                loop_diff.0, loop_diff.1, energy_diff.0, energy_diff.1
            );
            assert!(
                loop_diff.1 < 1e-10 && energy_diff.1 < 1e-10,
                "nu {nu} a/H {lam} {ap:?}: loop max abs {:.3e} rel {:.3e}, energy max abs {:.3e} rel {:.3e}",
                loop_diff.0,
                loop_diff.1,
                energy_diff.0,
                energy_diff.1
            );
            let k = c.cycle(0.5).unwrap().outputs().unwrap();
            for (name, v) in [
                ("reversal", k.reversal_stiffness),
                ("loop tangent", k.loop_tangent_stiffness),
            ] {
                let r = (v / md::reversal_stiffness(nu) - 1.0).abs();
                assert!(r < 1e-10, "nu {nu} {ap:?}: {name} stiffness rel {r:.2e}");
            }
            let g = (c.gross_sliding_energy() / md::energy_per_cycle(nu, 1.0) - 1.0).abs();
            assert!(
                g < 1e-10,
                "nu {nu} {ap:?}: gross-sliding energy rel {g:.2e}"
            );
            overall = (overall.0.max(loop_diff.1), overall.1.max(energy_diff.1));
        }
    }
    println!(
        "worst: loop {:.2e}, energy {:.2e} (relative)",
        overall.0, overall.1
    );
}

/// small amplitudes: $W \approx \frac{2-\nu}{18}q^{*3}(1 + \frac23q^* + \dots)$ for homogeneous
/// pairs (the series' first two terms), and $W \propto q^{*3}$ for the coated ones: the local
/// exponent $d\ln W/d\ln q^*$ between $10^{-3}$ and $2\cdot10^{-3}$ is 3 to $O(q^*)$.
#[test]
fn small_amplitudes_dissipate_like_the_cube() {
    let nu = 0.3;
    let c = curve(
        CoatedHalfSpace::homogeneous(nu).unwrap(),
        0.0,
        Approximation::Soft,
    );
    for q in [1e-4, 1e-3, 1e-2] {
        let w = c.cycle(q).unwrap().outputs().unwrap().energy_per_cycle;
        let lead = (2.0 - nu) / 18.0 * q.powi(3) * (1.0 + 2.0 * q / 3.0);
        let r = (w / lead - 1.0).abs();
        println!(
            "homogeneous q* {q:.0e}: W/q*^3 = {:.10}, two-term series rel {r:.2e}",
            w / q.powi(3)
        );
        // the next term of the series is O(q*^2)
        assert!(
            r < 2.0 * q * q,
            "q* {q}: W {w:.6e} vs two terms {lead:.6e}, rel {r:.2e}"
        );
    }
    for (name, m) in coatings() {
        for ap in APPROXIMATIONS {
            let c = curve(m, 5.0, ap);
            let w = |q: f64| c.cycle(q).unwrap().outputs().unwrap().energy_per_cycle;
            let (q0, q1) = (1e-3, 2e-3);
            let exponent = (w(q1) / w(q0)).ln() / (q1 / q0).ln();
            println!("{name} {ap:?}: d ln W/d ln q* at 1e-3..2e-3 = {exponent:.6}");
            assert!(
                (exponent - 3.0).abs() < 5.0 * q1,
                "{name} {ap:?}: exponent {exponent}"
            );
        }
    }
}

/// the loop closes after one cycle and repeats: through [`coated_contact::fretting::LoadHistory`]
/// three cycles between $\pm q^*$ retrace the same branches (every point equal to the first
/// cycle's to 1e-14 of $s^*$) and each returns to $s_l(q^*)$; the branches of
/// [`coated_contact::fretting::Cycle`] meet at both tips. Memory: a minor loop
/// $0.6 \to 0.2 \to 0.4 \to 0.2$ inside the unloading from 0.6 leaves that branch unchanged
/// beyond it, and loading past the earlier peak rejoins the virgin curve.
#[test]
fn loops_close_repeat_and_remember() {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    for ap in APPROXIMATIONS {
        let c = curve(m, 5.0, ap);
        let q = 0.6;
        let top = c.relative_displacement(q).unwrap();
        let mut h = c.history();
        h.trace(q, 20).unwrap();
        let mut cycles = Vec::new();
        for _ in 0..3 {
            let mut pts = h.trace(-q, 40).unwrap();
            pts.extend(h.trace(q, 40).unwrap());
            cycles.push(pts);
        }
        let mut repeat = 0.0f64;
        for cyc in &cycles[1..] {
            for (a, b) in cyc.iter().zip(&cycles[0]) {
                repeat = repeat.max((a.1 - b.1).abs() / top);
            }
            let end = cyc.last().unwrap().1;
            assert!(
                (end - top).abs() < 1e-14 * top,
                "{ap:?}: cycle ends at {end} not {top}"
            );
        }
        let cy = c.cycle(q).unwrap();
        let closes = [
            (cy.unloading(-q) + top).abs(),
            (cy.reloading(q) - top).abs(),
            (cy.unloading(q) - top).abs(),
        ]
        .into_iter()
        .fold(0.0f64, f64::max)
            / top;
        // the history's branches are the cycle's
        let along = cycles[1][..40]
            .iter()
            .map(|p| (p.1 - cy.unloading(p.0)).abs() / top)
            .fold(0.0f64, f64::max);
        println!("{ap:?}: cycles repeat to {repeat:.1e}, tips meet to {closes:.1e}, history = cycle to {along:.1e} (of s*)");
        assert!(
            repeat < 1e-14 && closes < 1e-14 && along < 1e-14,
            "{ap:?}: repeat {repeat:.2e} closes {closes:.2e} along {along:.2e}"
        );

        // memory: a minor loop inside the unloading branch from 0.6
        let mut direct = c.history();
        direct.go_to(0.6).unwrap();
        let want = direct.go_to(-0.3).unwrap();
        let mut minor = c.history();
        for x in [0.6, 0.2, 0.4, 0.2, -0.3] {
            minor.go_to(x).unwrap();
        }
        let d = (minor.displacement() - want).abs() / top;
        assert!(
            d < 1e-14,
            "{ap:?}: minor loop changed the branch by {d:.2e} of s*"
        );
        assert_eq!(
            minor.reversals().len(),
            1,
            "{ap:?}: the minor loop's reversals are forgotten"
        );
        // past the first peak the virgin curve again
        minor.go_to(0.8).unwrap();
        let v = c.relative_displacement(0.8).unwrap();
        assert!((minor.displacement() - v).abs() < 1e-14 * v);
        assert!(minor.reversals().is_empty());
        // and a negative peak beyond -0.6 reached from the first unloading
        let mut deep = c.history();
        deep.go_to(0.6).unwrap();
        deep.go_to(-0.7).unwrap();
        let v = c.relative_displacement(-0.7).unwrap();
        assert!((deep.displacement() - v).abs() < 1e-14 * v.abs());
    }
}

/// the loop's area two ways: through the loading curve, $8q^*r^* - 16\int_0^{q^*}r\,dq$, and by
/// Gauss-Legendre on $s_u - s_r$ over the load with an inversion of the curve at every point;
/// agreement to 1e-11 on the three coatings in both approximations, amplitudes 0.01 to 0.999.
#[test]
fn energy_two_ways() {
    let mut worst_rel = 0.0f64;
    for (name, m) in coatings() {
        for ap in APPROXIMATIONS {
            let c = curve(m, 5.0, ap);
            for q in [0.01, 0.1, 0.4, 0.7, 0.9, 0.99, 0.999] {
                let cy = c.cycle(q).unwrap();
                let (a, b) = (cy.energy_per_cycle(), cy.energy_by_branches(24));
                let r = (a - b).abs() / a;
                assert!(
                    r < 1e-11,
                    "{name} {ap:?} q* {q}: closed form {a:.15e} vs branches {b:.15e}: abs {:.2e} rel {r:.2e}",
                    (a - b).abs()
                );
                worst_rel = worst_rel.max(r);
            }
        }
    }
    println!("energy: closed form vs branch quadrature, max rel difference {worst_rel:.2e}");
}

/// at a reversal the whole contact sticks: the unloading branch's slope at $q^*$ is the
/// no-slip stiffness $1/(C_x\mu_1a)$ of the tangential solver. The stiff approximation's loop
/// meets it to 1e-9; the soft one's loop is softer there by its own no-slip error (it imposes
/// $\tau_{zy} = 0$ instead of $u_y = 0$ in the stick circle), between $10^{-5}$ and
/// $2\cdot10^{-3}$ at a/H = 5, and the reported `reversal_stiffness` is the no-slip value in
/// both. The secant stiffness lies below the tangent.
#[test]
fn reversal_stiffness_is_the_no_slip_stiffness() {
    for (name, m) in coatings() {
        for ap in APPROXIMATIONS {
            let c = curve(m, 5.0, ap);
            for q in [0.2, 0.8] {
                let cy = c.cycle(q).unwrap();
                let o = cy.outputs().unwrap();
                let slope = cy.unloading_stiffness(q);
                let exact = c.no_slip_stiffness();
                let r = slope / exact - 1.0;
                println!("{name} {ap:?} q* {q}: slope at reversal {slope:.10} no-slip {exact:.10} rel {r:+.2e}; secant {:.6}", o.secant_stiffness);
                assert_eq!(o.reversal_stiffness, exact);
                assert!((slope / o.loop_tangent_stiffness - 1.0).abs() < 1e-12);
                match ap {
                    Approximation::Stiff => assert!(r.abs() < 1e-9, "{name}: rel {r:.2e}"),
                    Approximation::Soft => assert!(r < -1e-5 && r > -2e-3, "{name}: rel {r:.2e}"),
                }
                assert!(o.secant_stiffness < slope);
            }
        }
    }
}

/// the energy is positive, grows with the amplitude (checked on 120 amplitudes from 1e-3 to
/// 0.999) and tends to the gross-sliding value $W_1 = 8d(1) - 16\int_0^1d\,dq$ as $q^* \to 1$:
/// with $x = 1 - q^*$ the gap is $W_1 - W = A\,x^{2/3}(1 - Bx^{1/3} + \dots)$ (Cattaneo-Mindlin's
/// structure, $q = 1 - O(\gamma^3)$, $d = d_1 - O(\gamma^2)$ at $c/a = \gamma \to 0$; for
/// homogeneous pairs $A = \frac34(2-\nu)$, $B = 1$), so $\mathrm{gap}/x^{2/3}$ converges, its
/// changes shrinking by $10^{1/3}$ per decade of $x$ (to 12 %, the $O(x^{1/3})$ corrections, over $x = 10^{-3}..10^{-7}$;
/// beyond, $c^*/a$ falls below the smallest interpolation node, 0.0024).
#[test]
fn energy_grows_and_tends_to_gross_sliding() {
    for (name, m) in coatings() {
        for ap in APPROXIMATIONS {
            let c = curve(m, 5.0, ap);
            let w = |q: f64| c.cycle(q).unwrap().outputs().unwrap().energy_per_cycle;
            let mut last = 0.0;
            for k in 0..120 {
                let q = 1e-3 * (999.0f64).powf(k as f64 / 119.0);
                let v = w(q);
                assert!(
                    v > 0.0 && v > last,
                    "{name} {ap:?}: W({q}) = {v:.6e} after {last:.6e}"
                );
                last = v;
            }
            let gross = c.gross_sliding_energy();
            let scaled: Vec<f64> = (3..=7)
                .map(|k| {
                    let x = 10f64.powi(-k);
                    (gross - w(1.0 - x)) / x.powf(2.0 / 3.0)
                })
                .collect();
            let changes: Vec<f64> = scaled.windows(2).map(|g| g[0] - g[1]).collect();
            let ratios: Vec<f64> = changes.windows(2).map(|g| g[0] / g[1]).collect();
            println!(
                "{name} {ap:?}: gross-sliding W {gross:.10}, gap/x^(2/3) {scaled:.6?}, ratios of changes {ratios:.3?}"
            );
            assert!(
                scaled.iter().all(|&g| g > 0.0),
                "{name} {ap:?}: W above its limit: {scaled:?}"
            );
            for r in ratios {
                // O(x^{1/3}) corrections: 0.1 at x = 1e-3
                assert!(
                    (r / 10f64.powf(1.0 / 3.0) - 1.0).abs() < 0.12,
                    "{name} {ap:?}: ratio {r}"
                );
            }
        }
    }
}

/// every error estimate against far-refined curves (target 1e-10 with the refined $\beta$
/// rule: slip solves to 1e-12, interpolants to 1e-10): at targets 1e-6 and 1e-8 the true error
/// of the energy, the displacement amplitude and the stiffnesses is below the estimate for
/// amplitudes 0.01 to 0.99, on two coatings (a/H = 5 and 2) in both approximations, and the
/// curve's own estimate covers its $P_x/(fP_z)$ at fixed stick ratios. The
/// estimate is a bound (the slip solves' estimates propagated in the worst, alternating,
/// pattern; the energy's sensitivity to them grows like $1/q^*$, its two terms being
/// $O(q^{*2})$ and their difference $O(q^{*3})$): it stays below $2\cdot$target$/q^*$.
#[test]
fn error_estimates_bound_far_refined_values() {
    let fine = Solver::new(Accuracy {
        tolerance: 1e-10,
        beta_rule: BetaRule::refined(),
        ..Accuracy::default()
    });
    let mut ratios = Vec::new();
    for (m, lam) in [
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 5.0),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 2.0),
    ] {
        for ap in APPROXIMATIONS {
            let r = LoadingCurve::new(&fine, m, lam, ap).unwrap();
            for target in [1e-6, 1e-8] {
                let c =
                    LoadingCurve::new(&Solver::new(Accuracy::with_tolerance(target)), m, lam, ap)
                        .unwrap();
                // the curve's own estimate covers its values at fixed stick ratios
                for g in [0.02, 0.3, 0.6, 0.9, 0.99] {
                    let (a, b) = (c.load_ratio(g).unwrap(), r.load_ratio(g).unwrap());
                    let err = (a - b).abs() / b;
                    assert!(
                        err <= c.error_estimate(),
                        "mu1/mu0 {} {ap:?} target {target:.0e} c/a {g}: P_x/(f P_z) error {err:.3e} above the curve's estimate {:.3e}",
                        m.mu_ratio,
                        c.error_estimate()
                    );
                }
                for q in [0.01, 0.1, 0.5, 0.9, 0.99] {
                    let o = c.cycle(q).unwrap().outputs().unwrap();
                    let f = r.cycle(q).unwrap().outputs().unwrap();
                    let err = [
                        (o.energy_per_cycle, f.energy_per_cycle),
                        (o.displacement_amplitude, f.displacement_amplitude),
                        (o.secant_stiffness, f.secant_stiffness),
                        (o.reversal_stiffness, f.reversal_stiffness),
                        (o.loop_tangent_stiffness, f.loop_tangent_stiffness),
                    ]
                    .iter()
                    .map(|(a, b)| (a - b).abs() / b.abs())
                    .fold(0.0f64, f64::max);
                    println!(
                        "mu1/mu0 {} a/H {lam} {ap:?} target {target:.0e} q* {q}: true error {err:.2e}, estimate {:.2e} (ratio {:.1e}), reference estimate {:.1e}",
                        m.mu_ratio,
                        o.error_estimate,
                        err / o.error_estimate,
                        f.error_estimate
                    );
                    assert!(
                        err <= o.error_estimate,
                        "mu1/mu0 {} {ap:?} target {target:.0e} q* {q}: true error {err:.3e} above the estimate {:.3e}",
                        m.mu_ratio,
                        o.error_estimate
                    );
                    assert!(
                        o.error_estimate < 2.0 * target / q,
                        "mu1/mu0 {} {ap:?} target {target:.0e} q* {q}: estimate {:.3e}",
                        m.mu_ratio,
                        o.error_estimate
                    );
                    ratios.push(err / o.error_estimate);
                }
            }
        }
    }
    let max = ratios.iter().cloned().fold(0.0, f64::max);
    println!("true error / estimate: largest {max:.3}");
}

/// refusals name the field and the range; nothing returns NaN.
#[test]
fn bad_amplitudes_and_loads_are_refused() {
    let c = curve(
        CoatedHalfSpace::homogeneous(0.3).unwrap(),
        0.0,
        Approximation::Soft,
    );
    for q in [0.0, 1.0, -0.5, 1.5, f64::NAN, f64::INFINITY] {
        let e = c.cycle(q).unwrap_err().to_string();
        assert!(
            e.contains("cycle_amplitude") && e.contains("between 0 and 1"),
            "{e}"
        );
    }
    let mut h = c.history();
    for q in [1.0, -1.0, f64::NAN] {
        let e = h.go_to(q).unwrap_err().to_string();
        assert!(e.contains("load_ratio"), "{e}");
    }
    assert!(c.relative_displacement(1.5).is_err() && c.stick_ratio(-0.1).is_err());
}
