//! the surface normal solver against the axisymmetric Nystrom solutions (Tables 1-2 and cases
//! outside them) and Hertz, after Richardson extrapolation over grids of 63..255 cells per
//! side (a about 0.45 of the side). The load is the Nystrom load of $a = 1$ ($R = 1$), so
//! $C_1 = \delta$ and $C_3 = \pi p_{\max}/P_z$ compare the grid's approach and peak pressure at
//! that load; $C_2$ needs the grid's own contact radius (the fitted edge), whose accuracy is
//! checked separately and is lower.

mod surface_common;

use coated_contact::materials::CoatedHalfSpace;
use coated_contact::surface::sphere::Request;
use surface_common::*;

const CELLS: [usize; 5] = [63, 91, 127, 181, 255];

fn compare(label: &str, materials: &CoatedHalfSpace, a_over_h: f64, tol: f64, radius_tol: f64) {
    let (problem, nystrom) = paper_pair(materials, a_over_h);
    let lv = levels(&problem, &CELLS, &Request::default(), 1e-11);
    let p = problem.normal_load;
    let c1 = refined(&lv, 2.0, |l| l.approach);
    check(
        &format!("{label} a/H = {a_over_h} C1 (approach at the load of a = 1)"),
        &c1,
        nystrom[0],
        tol,
    );
    let c3 = refined(&lv, 2.0, |l| std::f64::consts::PI * l.peak_pressure / p);
    check(
        &format!("{label} a/H = {a_over_h} C3 (peak pressure at that load)"),
        &c3,
        nystrom[2],
        tol,
    );
    // the fitted radius carries the edge's staircase noise (not monotone): the finest grid
    // with its scatter, as `surface::coefficients` does
    let a = scattered(&lv, |l| l.contact_radius);
    check(
        &format!("{label} a/H = {a_over_h} a (fitted contact radius)"),
        &a,
        1.0,
        radius_tol,
    );
    let c2 = scattered(&lv, |l| l.c2);
    check(
        &format!("{label} a/H = {a_over_h} C2 (fitted radius)"),
        &c2,
        nystrom[1],
        3.0 * radius_tol,
    );
}

/// Hertz: a homogeneous pair, $C_1 = 1$, $C_2 = 3\pi/8$, $C_3 = 3/2$. Tolerance $10^{-4}$ (the
/// brief's target after extrapolation) for all three.
#[test]
fn hertz() {
    compare(
        "Hertz",
        &CoatedHalfSpace::homogeneous(0.3).unwrap(),
        0.0,
        1e-4,
        3e-5,
    );
}

/// Table 1 (rigid base, $\nu_1 = 0.3$) at a/H = 1 and 5: $C_1, C_3$ to $10^{-4}$; the fitted
/// radius to $5\cdot10^{-4}$ at a/H = 1 and $10^{-2}$ at a/H = 5 (measured: see
/// [`coated_contact::surface::sphere::contact_radius`]).
#[test]
fn table1_rigid_base() {
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    compare("Table 1", &m, 1.0, 1e-4, 5e-4);
    compare("Table 1", &m, 5.0, 1e-4, 1e-2);
}

/// Table 2 (hard coating $\Gamma = 2$) at a/H = 2, and a soft coating outside the tables
/// ($\Gamma = 0.33$, $\nu_1 = 0.33$, $\nu_0 = 0.28$, a/H = 3): $C_1, C_3$ to $10^{-4}$, the
/// radius to $5\cdot10^{-4}$ and $2\cdot10^{-3}$.
#[test]
fn table2_and_soft_coating() {
    compare(
        "Table 2",
        &CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        2.0,
        1e-4,
        5e-4,
    );
    compare(
        "soft coating",
        &CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        3.0,
        1e-4,
        2e-3,
    );
}
