//! the exact micro-slip of identical pairs on grid sequences ([`coated_contact::surface::exact`],
//! the route of `coefficients --load-ratio Q --approx exact`): Cattaneo-Mindlin at $\nu = 0$
//! (where the exact solution is Cattaneo's), and every output's error estimate at the default
//! target $10^{-3}$ against a far-refined solve of the same problem.

use coated_contact::limits::cattaneo_mindlin;
use coated_contact::materials::CoatedHalfSpace;
use coated_contact::normal::solve_normal;
use coated_contact::surface::exact::{ExactSlip, Refinement, SlipGrids};
use coated_contact::Accuracy;

fn exact(m: CoatedHalfSpace, lam: f64, ratio: f64, refinement: &Refinement) -> ExactSlip {
    let n = solve_normal(m, lam, &Accuracy::default()).unwrap();
    let mut g = SlipGrids::new(&n).unwrap();
    let t0 = std::time::Instant::now();
    let (e, _) = g.refine(ratio, refinement).unwrap();
    let newton: Vec<_> = e
        .levels
        .iter()
        .map(|l| (l.cells_across, l.counts))
        .collect();
    println!(
        "  a/H = {lam} P_x/fP_z = {ratio}: target {:.0e}, {:.2} s, grid {}, estimate {:.1e}; per grid (cells across, Newton counts) {newton:?}",
        refinement.target,
        t0.elapsed().as_secs_f64(),
        e.grid,
        e.error_estimate
    );
    e
}

fn outputs(e: &ExactSlip) -> [f64; 4] {
    [
        e.stick_ratio,
        e.stick_aspect,
        e.delta_mu1_a_over_px,
        e.center_symmetric_shear,
    ]
}

const NAMES: [&str; 4] = ["stick ratio", "aspect", "Delta mu1 a/P_x", "centre shear"];

/// $\nu = 0$: the exact solution is Cattaneo-Mindlin (parallel shear, circular stick zone), so
/// the stick ratio, aspect (1), displacement and centre shear must agree to the result's own
/// estimate (target $10^{-3}$) at load ratios 0.3 and 0.8.
#[test]
fn cattaneo_mindlin_at_nu_zero() {
    let m = CoatedHalfSpace::homogeneous(0.0).unwrap();
    for ratio in [0.3, 0.8] {
        let e = exact(m, 0.0, ratio, &Refinement::default());
        let g = cattaneo_mindlin::stick_ratio(ratio);
        let want = [
            g,
            1.0,
            cattaneo_mindlin::displacement(0.0, g),
            cattaneo_mindlin::centre_shear(g),
        ];
        let got = outputs(&e);
        for k in 0..4 {
            let err = (got[k] - want[k]).abs();
            println!(
                "  {}: exact {:.6} Cattaneo-Mindlin {:.6} error {err:.1e} estimate {:.1e}",
                NAMES[k], got[k], want[k], e.estimates[k]
            );
            assert!(
                err <= e.estimates[k],
                "{}: error {err:.2e} above the estimate {:.2e}",
                NAMES[k],
                e.estimates[k]
            );
            assert!(
                err <= 1e-3 * want[k].abs(),
                "{}: error {err:.2e} beyond 1e-3",
                NAMES[k]
            );
        }
    }
}

/// the estimates at the default target against a solve refined to $3\cdot10^{-4}$ (grids up
/// to 601 cells): a rigid base and a hard coating at a/H = 5, and a soft coating at a/H = 2.
/// Each output's distance to the far-refined value must lie within its estimate plus the
/// far-refined one's.
#[test]
fn estimates_against_far_refined() {
    let far = Refinement {
        target: 3e-4,
        max_cells: 601,
        min_levels: 3,
    };
    let cases = [
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 5.0, 0.5),
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 5.0, 0.8),
        (CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(), 2.0, 0.3),
    ];
    for (m, lam, ratio) in cases {
        let e = exact(m, lam, ratio, &Refinement::default());
        let f = exact(m, lam, ratio, &far);
        let (got, want) = (outputs(&e), outputs(&f));
        for k in 0..4 {
            let err = (got[k] - want[k]).abs();
            let allowed = e.estimates[k] + f.estimates[k];
            println!(
                "  {}: {:.6} far-refined {:.6} difference {err:.1e}, estimate {:.1e} (+ far {:.1e}): ratio {:.2}",
                NAMES[k], got[k], want[k], e.estimates[k], f.estimates[k], err / allowed
            );
            assert!(
                err <= allowed,
                "{}: difference {err:.2e} above the estimates {allowed:.2e}",
                NAMES[k]
            );
        }
    }
}
