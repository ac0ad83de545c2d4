//! full stick and partial slip on the grid against the axisymmetric solutions: Mindlin and
//! Table 3 (`solve_tangential`), Cattaneo-Mindlin for homogeneous pairs with the exact
//! solution's deviation from it against Poisson's ratio, the limits of small load and of
//! gross sliding, and Coulomb's law cell by cell (KKT) on the result.

mod surface_common;

use coated_contact::limits::cattaneo_mindlin;
use coated_contact::materials::CoatedHalfSpace;
use coated_contact::surface::normal::IterationControls;
use coated_contact::surface::slip::{kkt_report, solve_slip_step, TractionState};
use coated_contact::surface::sphere::Request;
use coated_contact::surface::{
    FftPlanner, Grid, InfluenceCoefficients, NormalOperator, TangentialOperator,
};
use coated_contact::tangential::solve_tangential;
use coated_contact::Accuracy;
use surface_common::*;

const CELLS: [usize; 4] = [45, 63, 91, 127];

/// full-stick compliance $C_x\mu_1a$ against Mindlin $(2-\nu)/4$ (homogeneous) and the
/// Nystrom no-slip solution at Table 3's Case 1 (rigid base) and Case 4 ($\Gamma = 2$), a/H = 1.
/// The traction's inverse-square-root edge on a staircase boundary makes this output converge
/// irregularly (the extrapolation moves more than the finest value's error): the finest grid
/// (127 cells) is checked, at the Nystrom radius ($\delta_x/P_x$ alone, $a = 1$) to
/// $2\cdot10^{-3}$ and with the grid's fitted radius to $3\cdot10^{-3}$.
#[test]
fn full_stick_compliance() {
    let cases = [
        (
            "Mindlin nu = 0.3",
            CoatedHalfSpace::homogeneous(0.3).unwrap(),
            0.0,
        ),
        (
            "Table 3 Case 1",
            CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
            1.0,
        ),
        (
            "Table 3 Case 4",
            CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
            1.0,
        ),
    ];
    for (label, m, lam) in cases {
        let (problem, _) = paper_pair(&m, lam);
        let want = solve_tangential(m, lam, &Accuracy::default())
            .unwrap()
            .compliance;
        let lv = levels(
            &problem,
            &CELLS,
            &Request {
                stick: true,
                load_ratio: None,
            },
            1e-10,
        );
        let mut at_nystrom_radius = refined(&lv, 2.0, |l| l.compliance.unwrap() / l.contact_radius);
        at_nystrom_radius.value = at_nystrom_radius.finest;
        check(
            &format!("{label} C_x mu1 a (at a = 1, finest grid)"),
            &at_nystrom_radius,
            want,
            2e-3,
        );
        let mut own = refined(&lv, 2.0, |l| l.compliance.unwrap());
        own.value = own.finest;
        check(
            &format!("{label} C_x mu1 a (fitted a, finest grid)"),
            &own,
            want,
            3e-3,
        );
    }
}

/// partial slip of homogeneous pairs against Cattaneo-Mindlin at load ratios 0.2, 0.5, 0.8:
/// for $\nu = 0$ the exact solution is Cattaneo's (the tangential problem uncouples into
/// parallel shear), so the stick ratio, $\Delta\mu a/P_x$ and the centre shear agree to
/// $2\cdot10^{-3}$ (the discretisation at 127 cells, extrapolated); for $\nu = 0.3$ the
/// deviation of $\Delta\mu a/P_x$ from Cattaneo-Mindlin is printed and must be below 1% and
/// smaller than at $\nu = 0.45$ (Munisamy, Hills & Nowell 1994: it grows with $\nu$).
#[test]
fn cattaneo_mindlin_and_poisson_deviation() {
    let mut deviation = Vec::new();
    for nu in [0.0, 0.3, 0.45] {
        let m = CoatedHalfSpace::homogeneous(nu).unwrap();
        let (problem, _) = paper_pair(&m, 0.0);
        for ratio in [0.2, 0.5, 0.8] {
            let lv = levels(
                &problem,
                &CELLS,
                &Request {
                    stick: false,
                    load_ratio: Some(ratio),
                },
                1e-8,
            );
            let g = cattaneo_mindlin::stick_ratio(ratio);
            let stick = refined(&lv, 1.0, |l| l.slip.unwrap().stick_ratio * l.contact_radius);
            let disp = refined(&lv, 1.0, |l| {
                l.slip.unwrap().delta_mu1_a_over_px / l.contact_radius
            });
            let shear = refined(&lv, 1.0, |l| {
                l.slip.unwrap().centre_shear / l.contact_radius.powi(2)
            });
            let aspect = lv.last().unwrap().slip.unwrap().stick_aspect;
            let kkt = lv.last().unwrap().slip.unwrap().kkt;
            println!(
                "nu {nu} load ratio {ratio}: stick aspect {aspect:.5}, KKT stick slip {:.1e} across {:.1e} against {:.1e} excess {:.1e}",
                kkt.stick_slip, kkt.slip_across, kkt.slip_against, kkt.bound_excess
            );
            let d = disp.value / cattaneo_mindlin::displacement(nu, g) - 1.0;
            println!("nu {nu} load ratio {ratio}: Delta mu a/P_x deviation from Cattaneo-Mindlin {d:+.3e} (estimate {:.1e})", disp.estimate / disp.value);
            if nu == 0.0 {
                check(&format!("nu 0 ratio {ratio} stick ratio"), &stick, g, 2e-3);
                check(
                    &format!("nu 0 ratio {ratio} Delta mu a/P_x"),
                    &disp,
                    cattaneo_mindlin::displacement(nu, g),
                    2e-3,
                );
                check(
                    &format!("nu 0 ratio {ratio} centre shear"),
                    &shear,
                    cattaneo_mindlin::centre_shear(g),
                    2e-3,
                );
                assert!(
                    (aspect - 1.0).abs() < 5e-3,
                    "nu = 0: stick zone aspect {aspect}"
                );
            } else {
                deviation.push((nu, ratio, d, aspect));
            }
        }
    }
    for &(nu, ratio, d, _) in &deviation {
        assert!(
            d.abs() < 1e-2,
            "nu {nu} ratio {ratio}: deviation {d:.3e} above 1%"
        );
    }
    for k in 0..3 {
        let (a, b) = (deviation[k], deviation[k + 3]);
        assert!(
            a.2.abs() < b.2.abs(),
            "deviation at nu {} ({:.2e}) not below nu {} ({:.2e})",
            a.0,
            a.2,
            b.0,
            b.2
        );
    }
}

/// the limits: at $P_x/(fP_z) \to 0$ the slip zone vanishes and $\Delta\mu a/P_x$ tends to half
/// the full-stick compliance (the same grid, to $2\cdot10^{-3}$: the slip annulus at load ratio
/// 0.01 is about a cell wide); at $P_x \to fP_z$ the stick zone shrinks to a few cells, and at
/// $P_x \ge fP_z$ the step is refused (gross sliding). Coulomb's law holds cell by cell
/// (relative $10^{-6}$ of the shift) on every converged step.
#[test]
fn limits_and_kkt() {
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let (problem, _) = paper_pair(&m, 0.0);
    let mut planner = FftPlanner::new();
    let l = problem.half_width(&mut planner).unwrap();
    let controls = IterationControls {
        tolerance: 1e-9,
        max_iterations: 20000,
    };
    let (small, _) = problem
        .solve_level(
            91,
            l,
            &Request {
                stick: true,
                load_ratio: Some(0.01),
            },
            &controls,
            &mut planner,
        )
        .unwrap();
    let s = small.slip.unwrap();
    let half = 0.5 * small.compliance.unwrap();
    let d = (s.delta_mu1_a_over_px - half).abs() / half;
    println!("load ratio 0.01: Delta mu a/P_x {:.6} vs C_x mu a/2 {half:.6} (rel {d:.2e}), stick ratio {:.4}", s.delta_mu1_a_over_px, s.stick_ratio);
    assert!(d < 2e-3, "small-load limit: rel difference {d:.2e}");
    let (big, _) = problem
        .solve_level(
            91,
            l,
            &Request {
                stick: false,
                load_ratio: Some(0.995),
            },
            &controls,
            &mut planner,
        )
        .unwrap();
    let b = big.slip.unwrap();
    println!(
        "load ratio 0.995: stick ratio {:.4} (Cattaneo {:.4}), cells {:?}",
        b.stick_ratio_cells,
        cattaneo_mindlin::stick_ratio(0.995),
        b.kkt.cells
    );
    assert!(
        b.stick_ratio_cells < 0.25,
        "near gross sliding the stick zone must be small"
    );
    for k in [s.kkt, b.kkt] {
        assert!(
            k.stick_slip < 1e-6
                && k.slip_across < 1e-6
                && k.slip_against < 1e-6
                && k.bound_excess < 1e-12,
            "KKT: {k:?}"
        );
    }
    // gross sliding is refused
    let grid = Grid::centred(31, l).unwrap();
    let co = InfluenceCoefficients::new(&problem.pair, &grid);
    let mut op = NormalOperator::new(&co, &mut planner);
    let mut top = TangentialOperator::new(&co, &mut planner);
    let gap: Vec<f64> = grid.centres().map(|(x, y)| (x * x + y * y) / 2.0).collect();
    let n = coated_contact::surface::normal::solve_normal_contact(
        &mut op,
        &grid,
        &gap,
        problem.normal_load,
        &controls,
    )
    .unwrap();
    let err = solve_slip_step(
        &mut top,
        &grid,
        &n.pressure,
        (1.0001 * problem.normal_load, 0.0),
        &TractionState::rest(grid.len()),
        &controls,
    );
    println!("P_x = 1.0001 f P_z: {:?}", err.as_ref().err());
    assert!(err.is_err());
    // an incremental history: two steps to 0.5 then 0.8 against one step to 0.8
    let p = problem.normal_load;
    let one = solve_slip_step(
        &mut top,
        &grid,
        &n.pressure,
        (0.8 * p, 0.0),
        &TractionState::rest(grid.len()),
        &controls,
    )
    .unwrap();
    let first = solve_slip_step(
        &mut top,
        &grid,
        &n.pressure,
        (0.5 * p, 0.0),
        &TractionState::rest(grid.len()),
        &controls,
    )
    .unwrap();
    let second = solve_slip_step(
        &mut top,
        &grid,
        &n.pressure,
        (0.8 * p, 0.0),
        &first.state(),
        &controls,
    )
    .unwrap();
    let k = kkt_report(&second, &n.pressure, first.shift);
    let dd = (second.shift.0 - one.shift.0).abs() / one.shift.0;
    println!("history 0 -> 0.5 -> 0.8 vs 0 -> 0.8: shift differs by {dd:.2e}; KKT of the second step {k:?}");
    assert!(
        k.stick_slip < 1e-6 && k.slip_across < 1e-6 && k.slip_against < 1e-6,
        "KKT of the incremental step: {k:?}"
    );
    assert!(
        dd < 1e-3,
        "a monotonic history must nearly equal the one-step solution: {dd:.2e}"
    );
}
