//! the influence coefficients and the DC-FFT operators of `coated_contact::surface`.

use coated_contact::materials::CoatedHalfSpace;
use coated_contact::surface::radial::{hankel_direct, RadialTable};
use coated_contact::surface::{
    Component, FftPlanner, Grid, InfluenceCoefficients, NormalOperator, SurfaceBody, SurfacePair,
    TangentialOperator,
};

fn coated(mu_ratio: f64, nu1: f64, nu0: f64, h: f64) -> SurfaceBody {
    SurfaceBody::coated(1.0, h, &CoatedHalfSpace::new(mu_ratio, nu1, nu0).unwrap()).unwrap()
}

/// a deterministic pseudo-random field in [-1, 1].
fn field(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

/// DC-FFT products equal the aperiodic sums $u_m = \sum_n c_{m-n} p_n$ (to rounding: the
/// tolerance is $10^{-13}$ of $\sum|c||p|$, about 100 times the FFT's rounding), on rectangular
/// grids and for the coupled tangential components; the shapes include odd padded lengths
/// ($27 = 3^3$, $81 = 3^4$, $9$), whose last row-spectrum entry is an ordinary frequency (a
/// Nyquist-style truncation of its imaginary part once made products on such grids wrong by
/// $10^{-3}$).
#[test]
fn dc_fft_equals_direct_sum() {
    let pair = SurfacePair::identical(coated(2.0, 0.3, 0.25, 0.4)).unwrap();
    let mut planner = FftPlanner::new();
    for (nx, ny) in [(9usize, 6usize), (14, 5), (41, 3)] {
        let mut grid = Grid::centred(nx, 1.0).unwrap();
        grid.ny = ny;
        let coefficients = InfluenceCoefficients::new(&pair, &grid);
        let mut normal = NormalOperator::new(&coefficients, &mut planner);
        let mut tangential = TangentialOperator::new(&coefficients, &mut planner);
        let n = grid.len();
        let (p, qx, qy) = (field(n, 1), field(n, 2), field(n, 3));
        let mut u = vec![0.0; n];
        normal.apply(&p, &mut u);
        let (mut ux, mut uy) = (vec![0.0; n], vec![0.0; n]);
        tangential.apply(&qx, &qy, &mut ux, &mut uy);
        let mut worst = 0.0f64;
        for m in 0..n {
            let (mi, mj) = ((m / grid.ny) as i64, (m % grid.ny) as i64);
            let (mut d, mut dx, mut dy, mut scale) = (0.0, 0.0, 0.0, 0.0);
            for k in 0..n {
                let (ki, kj) = ((k / grid.ny) as i64, (k % grid.ny) as i64);
                let c = coefficients.at(mi - ki, mj - kj);
                d += c[0] * p[k];
                dx += c[1] * qx[k] + c[3] * qy[k];
                dy += c[3] * qx[k] + c[2] * qy[k];
                scale += c[0].abs() + c[1].abs() + c[2].abs() + c[3].abs();
            }
            for (a, b) in [(u[m], d), (ux[m], dx), (uy[m], dy)] {
                worst = worst.max((a - b).abs() / scale);
            }
        }
        println!("{nx} x {ny}: DC-FFT vs direct sum: max |difference| / sum|c| = {worst:.2e}");
        assert!(
            worst < 1e-13,
            "{nx} x {ny}: DC-FFT differs from the direct sum by {worst:.2e} of sum|c||p|"
        );
    }
}

/// the tabulated radial transforms against the independent adaptive Clenshaw-Curtis route at
/// points between the table's nodes, for a stiff layer, a soft layer and a rigid base, every
/// component. Tolerance $10^{-12}$ of $|k(0)|/(2\pi H) + \max|R|$ (the table's Chebyshev
/// interpolants converge to about $10^{-15}$; the quadrature crate's estimate is not a bound).
#[test]
fn radial_tables_against_direct_hankel() {
    let bodies = [
        ("stiff layer", coated(2.0, 0.3, 0.28, 1.0)),
        ("soft layer", coated(0.33, 0.33, 0.28, 1.0)),
        ("rigid base", coated(0.0, 0.3, 0.0, 1.0)),
    ];
    let mut worst = 0.0f64;
    for (name, body) in bodies {
        for (c, order) in [
            (Component::Normal, 0),
            (Component::TangentialMean, 0),
            (Component::TangentialDeviatoric, 2),
        ] {
            let k = |b: f64| body.correction(c, b);
            let table = RadialTable::build(&k, order, 1.0, 40.0);
            let scale = k(0.0).abs() / (2.0 * std::f64::consts::PI)
                + table.value(0.0).abs()
                + table.value(1.0).abs();
            for &r in &[0.0, 0.13, 0.77, 1.31, 2.9, 6.1, 13.7, 27.3, 39.0] {
                let direct = hankel_direct(&k, order, 1.0, r, 1e-16);
                let d = (table.value(r) - direct).abs() / scale;
                worst = worst.max(d);
                assert!(
                    d < 1e-12,
                    "{name} {c:?} at r/H = {r}: table {} direct {direct} (rel {d:.2e})",
                    table.value(r)
                );
            }
        }
    }
    println!("radial tables vs direct Hankel quadrature: max relative difference {worst:.2e}");
}

/// cell coefficients of a coated pair against a route that shares neither the table nor the
/// cell rule: a 12 x 12 Gauss product rule on 3 x 3 sub-cells of direct Hankel quadrature of
/// the whole layered compliance minus the homogeneous part (which is closed form in both).
/// Sample cells: the self cell, neighbours, a diagonal and a far cell, on grids with
/// $h/H = 0.1$ and $h/H = 2$ (thin coating). Tolerance $10^{-10}$ relative to the self
/// coefficient.
#[test]
fn cell_coefficients_against_direct_integration() {
    let mut worst = 0.0f64;
    for &(h_over_thickness, lags) in &[
        (0.1, [(0i64, 0i64), (1, 0), (3, 2), (25, 7)]),
        (2.0, [(0, 0), (1, 0), (1, 1), (6, 3)]),
    ] {
        let body = coated(2.0, 0.3, 0.28, 1.0);
        let pair = SurfacePair::identical(body).unwrap();
        let grid = Grid::centred(32, 16.0 * h_over_thickness).unwrap();
        let coeffs = InfluenceCoefficients::new(&pair, &grid);
        let h = grid.h;
        let homogeneous =
            SurfacePair::identical(SurfaceBody::homogeneous(1.0, 0.3).unwrap()).unwrap();
        let hom = InfluenceCoefficients::new(&homogeneous, &grid);
        let self_c = coeffs.at(0, 0)[0];
        let (g, w) = coated_contact::quadrature::gauss_legendre(12);
        for (lx, ly) in lags {
            let (x, y) = (lx as f64 * h, ly as f64 * h);
            let mut direct = [0.0; 4];
            let sub = h / 3.0;
            for a in 0..3 {
                for b in 0..3 {
                    let (cx, cy) = (
                        x - h / 2.0 + (a as f64 + 0.5) * sub,
                        y - h / 2.0 + (b as f64 + 0.5) * sub,
                    );
                    for (gi, wi) in g.iter().zip(&w) {
                        for (gj, wj) in g.iter().zip(&w) {
                            let (u, v) = (cx + sub / 2.0 * gi, cy + sub / 2.0 * gj);
                            let r = u.hypot(v);
                            let rn = hankel_direct(
                                &|b| body.correction(Component::Normal, b),
                                0,
                                1.0,
                                r,
                                1e-15,
                            );
                            let rm = hankel_direct(
                                &|b| body.correction(Component::TangentialMean, b),
                                0,
                                1.0,
                                r,
                                1e-15,
                            );
                            let rd = hankel_direct(
                                &|b| body.correction(Component::TangentialDeviatoric, b),
                                2,
                                1.0,
                                r,
                                1e-15,
                            );
                            let (c2, s2) = if r > 0.0 {
                                ((u * u - v * v) / (r * r), 2.0 * u * v / (r * r))
                            } else {
                                (0.0, 0.0)
                            };
                            let wt = wi * wj * sub * sub / 4.0 * 2.0;
                            direct[0] += wt * rn;
                            direct[1] += wt * (rm - rd * c2);
                            direct[2] += wt * (rm + rd * c2);
                            direct[3] += wt * (-rd * s2);
                        }
                    }
                }
            }
            let c = coeffs.at(lx, ly);
            let c0 = hom.at(lx, ly);
            for k in 0..4 {
                let d = (c[k] - c0[k] - direct[k]).abs() / self_c;
                worst = worst.max(d);
                assert!(d < 1e-10, "h/H = {h_over_thickness}, lag ({lx}, {ly}), component {k}: {} vs {} (rel {d:.2e})", c[k] - c0[k], direct[k]);
            }
        }
    }

    println!(
        "cell coefficients vs direct integration: max difference / self coefficient {worst:.2e}"
    );
}
