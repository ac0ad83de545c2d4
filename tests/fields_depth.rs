//! the depth transfer functions of `kernels` (closed forms in decaying exponentials) against
//! the numerical boundary-value twin `kernels::boundary_system` (raw basis, no closed form) and
//! against their derived limits; first the surface coupling $K_C$.

use coated_contact::kernels::{boundary_system::solve_mode, LayeredBody};
use coated_contact::CoatedHalfSpace;
use proptest::prelude::*;

/// $K_C$ from the twin: $\mu_1\xi X(0) = \tfrac{1-2\nu_1}{2}(1 + K_C)$ under a unit pressure, and
/// (reciprocity) $\mu_1\xi Z(0)$ under the twin's unit shear, both with $\mu_1 = H = 1$.
fn coupling_vs_system(m: &CoatedHalfSpace, beta: f64) -> (f64, f64) {
    let body = LayeredBody::new(m);
    let n = solve_mode(m, beta, 1.0, 0.0);
    let t = solve_mode(m, beta, 0.0, 1.0);
    assert!(n.residual < 1e-12 && t.residual < 1e-12);
    let unit = 0.5 * (1.0 - 2.0 * m.nu1);
    let from_x = beta * n.surface_x / unit - 1.0;
    let from_z = beta * t.surface_z / unit - 1.0;
    let kc = body.coupling(beta);
    // the raw basis loses about e^{2 beta} of relative accuracy (tests/kernels.rs: 5e-12 e^{2 beta}
    // covers it over these pairs); dividing X(0) by (1 - 2 nu1)/2 amplifies its absolute
    // error by 2/(1 - 2 nu1)
    let allowed = 5e-12 * (2.0 * beta).exp().max(1.0) * kc.abs().max(1.0) / (1.0 - 2.0 * m.nu1);
    let d = (kc - from_x).abs().max((kc - from_z).abs());
    assert!(
        d <= allowed,
        "K_C at beta {beta}, {m:?}: closed {kc:.16e}, system (pressure) {from_x:.16e}, \
         (shear) {from_z:.16e}: max abs diff {d:.2e} (rel {:.2e}) > {allowed:.1e}",
        d / kc.abs().max(1e-300)
    );
    (d, d / kc.abs().max(1.0))
}

#[test]
fn coupling_matches_the_boundary_value_system_on_the_paper_pairs() {
    let pairs = [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        CoatedHalfSpace::new(1.0, 0.28, 0.33).unwrap(),
        CoatedHalfSpace::new(100.0, 0.45, 0.2).unwrap(),
        CoatedHalfSpace::new(0.01, -0.5, 0.45).unwrap(),
    ];
    let (mut abs, mut rel) = (0.0f64, 0.0f64);
    for m in &pairs {
        for &beta in &[1e-3, 0.05, 0.3, 1.0, 2.5, 5.0, 9.0] {
            let (a, r) = coupling_vs_system(m, beta);
            abs = abs.max(a);
            rel = rel.max(r);
        }
    }
    println!("K_C closed form vs system: max abs diff {abs:.2e}, rel (to max(1,|K_C|)) {rel:.2e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn coupling_matches_the_system_for_random_pairs(
        gamma in prop_oneof![Just(0.0), 1e-3f64..1e3],
        nu1 in -0.9f64..0.45,
        nu0 in -0.9f64..0.49,
        beta in 1e-3f64..8.0,
    ) {
        let m = CoatedHalfSpace::new(gamma, nu1, nu0).unwrap();
        coupling_vs_system(&m, beta);
    }
}

#[test]
fn coupling_limits() {
    // homogeneous: exactly zero
    for nu in [-0.5, 0.0, 0.3, 0.45] {
        let body = LayeredBody::new(&CoatedHalfSpace::homogeneous(nu).unwrap());
        for beta in [0.0, 1e-8, 0.1, 1.0, 7.3, 40.0, 1e4] {
            assert_eq!(body.coupling(beta), 0.0, "nu {nu} beta {beta}");
        }
    }
    // beta -> 0: the ratio of the half-spaces' couplings Gamma (1 - 2 nu0)/(1 - 2 nu1); rigid: -1
    for (g, n1, n0) in [
        (2.0, 0.3, 0.28),
        (0.33, 0.33, 0.28),
        (50.0, 0.2, 0.45),
        (0.0, 0.3, 0.0),
    ] {
        let body = LayeredBody::new(&CoatedHalfSpace::new(g, n1, n0).unwrap());
        let expect = g * (1.0 - 2.0 * n0) / (1.0 - 2.0 * n1) - 1.0;
        let k = body.coupling(0.0);
        assert!(
            (k - expect).abs() < 1e-14 * (1.0 + expect.abs()),
            "{k} vs {expect}"
        );
    }
    // large beta: finite, decaying like beta^2 e^{-2 beta}
    let body = LayeredBody::new(&CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap());
    for beta in [400.0, 710.0, 1e3, 1e9] {
        let k = body.coupling(beta);
        assert!(k.is_finite() && k.abs() < 1e-300, "beta {beta}: {k:e}");
    }
}

// ---- the field at any depth ----

use coated_contact::kernels::boundary_system::{solve_antiplane_field, solve_mode_field};
use coated_contact::kernels::{ModeField, ModeLoad};

/// the twin's field turned into the convention of `kernels::depth` (shear: a factor -i).
fn twin_field(m: &CoatedHalfSpace, load: ModeLoad, beta: f64, depth: f64) -> (ModeField, f64) {
    match load {
        ModeLoad::Antiplane => {
            let ([w, syz, sxy], res) = solve_antiplane_field(m, beta, depth);
            (
                ModeField {
                    uy: beta * w,
                    syz,
                    sxy,
                    ..ModeField::default()
                },
                res,
            )
        }
        _ => {
            let shear = load == ModeLoad::Shear;
            let (p, q) = if shear { (0.0, 1.0) } else { (1.0, 0.0) };
            let f = solve_mode_field(m, beta, p, q, depth);
            let s = if shear { -1.0 } else { 1.0 };
            (
                ModeField {
                    ux: beta * f.x,
                    uz: s * beta * f.z,
                    szz: s * f.szz,
                    sxx: s * f.sxx,
                    syy: s * f.syy,
                    sxz: f.sxz,
                    ..ModeField::default()
                },
                f.residual,
            )
        }
    }
}

fn components(f: &ModeField) -> [f64; 9] {
    [f.ux, f.uy, f.uz, f.sxx, f.syy, f.szz, f.sxy, f.sxz, f.syz]
}

/// largest difference of the components, and its ratio to max(1, largest |component| of `b`).
fn field_difference(a: &ModeField, b: &ModeField) -> (f64, f64) {
    let d = components(a)
        .iter()
        .zip(components(b))
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    (d, d / b.max_abs().max(1.0))
}

const LOADS: [ModeLoad; 3] = [ModeLoad::Pressure, ModeLoad::Shear, ModeLoad::Antiplane];

/// closed form against the twin at one point; returns the normwise relative difference.
fn depth_vs_system(m: &CoatedHalfSpace, beta: f64, depth: f64) -> f64 {
    let body = LayeredBody::new(m);
    let mut worst = 0.0f64;
    for load in LOADS {
        let closed = body.mode_field(load, beta, depth).unwrap();
        let (twin, res) = twin_field(m, load, beta, depth);
        assert!(res < 1e-12, "twin residual {res:.1e}");
        let (abs, rel) = field_difference(&closed, &twin);
        // the raw basis: 5e-12 e^{2 beta} of the mode's scale (the measured conditioning of
        // tests/kernels.rs); its substrate solution e^{-beta z} carries a coefficient of size
        // e^{beta} whose rounding the depth does not reduce
        let allowed = 5e-12 * (2.0 * beta).exp().max(1.0);
        assert!(
            rel <= allowed,
            "{load:?} beta {beta} depth {depth} {m:?}:\n closed {closed:?}\n twin   {twin:?}\n \
             max abs diff {abs:.2e}, rel to the mode's scale {rel:.2e} > {allowed:.1e}"
        );
        worst = worst.max(rel);
    }
    worst
}

#[test]
fn depth_fields_match_the_boundary_value_system_on_the_paper_pairs() {
    let pairs = [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        CoatedHalfSpace::new(100.0, 0.45, 0.2).unwrap(),
        CoatedHalfSpace::new(0.01, -0.5, 0.45).unwrap(),
    ];
    let mut worst = 0.0f64;
    for m in &pairs {
        for &beta in &[1e-3, 0.05, 0.3, 1.0, 2.5, 5.0, 9.0] {
            for &depth in &[0.0, 0.2, 0.5, 0.9, 1.0, 1.3, 2.5] {
                if m.is_rigid_substrate() && depth > 1.0 {
                    continue;
                }
                worst = worst.max(depth_vs_system(m, beta, depth));
            }
        }
    }
    println!("depth fields vs system: max diff {worst:.2e} of the mode's scale");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn depth_fields_match_the_system_for_random_pairs(
        gamma in prop_oneof![Just(0.0), 1e-3f64..1e3],
        nu1 in -0.9f64..0.49,
        nu0 in -0.9f64..0.49,
        beta in 1e-3f64..8.0,
        depth in 0.0f64..3.0,
    ) {
        let m = CoatedHalfSpace::new(gamma, nu1, nu0).unwrap();
        let depth = if gamma == 0.0 { depth / 3.0 } else { depth };
        depth_vs_system(&m, beta, depth);
    }
}

/// the paper's pairs and a very stiff layer.
fn condition_pairs() -> [CoatedHalfSpace; 4] {
    [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        CoatedHalfSpace::new(1e3, 0.3, 0.28).unwrap(),
    ]
}

#[test]
fn depth_fields_satisfy_the_boundary_and_interface_conditions() {
    let mut worst = 0.0f64;
    for m in condition_pairs() {
        let body = LayeredBody::new(&m);
        let nu1 = m.nu1;
        for beta in [0.0, 1e-6, 0.01, 0.7, 3.0, 30.0, 800.0] {
            let f = |load, d| body.mode_field(load, beta, d).unwrap();
            let (p, s, a) = (
                f(ModeLoad::Pressure, 0.0),
                f(ModeLoad::Shear, 0.0),
                f(ModeLoad::Antiplane, 0.0),
            );
            let kc = 0.5 * (1.0 - 2.0 * nu1) * (1.0 + body.coupling(beta));
            let checks = [
                // surface tractions equal the applied ones
                (p.szz, -1.0),
                (p.sxz, 0.0),
                (s.szz, 0.0),
                (s.sxz, -1.0),
                (a.syz, -1.0),
                // surface displacements are the kernels K_N, K_L, K_T, K_C
                (p.uz, (1.0 - nu1) * (1.0 + body.normal(beta))),
                (
                    s.ux,
                    (1.0 - nu1) * (1.0 + body.tangential_longitudinal(beta)),
                ),
                // 1 + K_T = (1 + g E^2)/(1 - g E^2), with 1 - g E^2 = (1 - E^2) + (1 - g) E^2
                // (LayeredBody::tangential_transverse forms 1 - g E^2 directly and loses
                // eps/(1 - g) relative: 2e-14 at Gamma = 1000, beta = 0)
                (a.uy, {
                    let g = (m.mu_ratio - 1.0) / (m.mu_ratio + 1.0);
                    let e2 = (-2.0 * beta).exp();
                    (1.0 + g * e2) / (-(-2.0 * beta).exp_m1() + 2.0 / (m.mu_ratio + 1.0) * e2)
                }),
                (p.ux, kc),
                (s.uz, -kc),
            ];
            // relative to the mode's scale (rounding of its largest component; a stiff layer
            // at beta -> 0 has sigma_xx ~ 1e3): measured <= 2e-16
            let scale = p.max_abs().max(s.max_abs()).max(a.max_abs()).max(1.0);
            for (i, (got, want)) in checks.iter().enumerate() {
                let d = (got - want).abs() / scale;
                assert!(
                    d < 1e-14,
                    "{m:?} beta {beta} check {i}: {got:e} vs {want:e}"
                );
                worst = worst.max(d);
            }
            // at z = H: the interface stresses of LayeredBody, and (elastic substrate)
            // continuity of displacements and tractions
            let (p1, s1, a1) = (
                f(ModeLoad::Pressure, 1.0),
                f(ModeLoad::Shear, 1.0),
                f(ModeLoad::Antiplane, 1.0),
            );
            let (nzz, nxz) = body.normal_interface(beta);
            let (tzz, txz) = body.tangential_interface(beta);
            let iface = [
                (p1.szz, nzz),
                (p1.sxz, nxz),
                (s1.szz, -tzz),
                (s1.sxz, txz),
                (a1.syz, -body.transverse_interface(beta)),
            ];
            let scale = p1.max_abs().max(s1.max_abs()).max(a1.max_abs()).max(1.0);
            for (i, (got, want)) in iface.iter().enumerate() {
                let d = (got - want).abs() / scale;
                assert!(
                    d < 1e-14,
                    "{m:?} beta {beta} interface {i}: {got:e} vs {want:e}"
                );
                worst = worst.max(d);
            }
            if !m.is_rigid_substrate() {
                let below = 1.0 + 1e-300;
                for (load, top) in [
                    (ModeLoad::Pressure, p1),
                    (ModeLoad::Shear, s1),
                    (ModeLoad::Antiplane, a1),
                ] {
                    let b = f(load, below);
                    for (got, want) in [
                        (b.ux, top.ux),
                        (b.uy, top.uy),
                        (b.uz, top.uz),
                        (b.szz, top.szz),
                        (b.sxz, top.sxz),
                        (b.syz, top.syz),
                    ] {
                        let d = (got - want).abs() / top.max_abs().max(1.0);
                        assert!(
                            d < 1e-14,
                            "{m:?} {load:?} beta {beta}: continuity {got:e} vs {want:e}"
                        );
                        worst = worst.max(d);
                    }
                }
            } else {
                // a rigid base: no displacement at z = H, and no field below
                for t in [p1, s1, a1] {
                    assert!(
                        t.ux.abs().max(t.uy.abs()).max(t.uz.abs()) < 1e-13 * t.max_abs().max(1.0)
                    );
                }
                assert!(body.mode_field(ModeLoad::Pressure, beta, 1.5).is_err());
            }
        }
    }
    println!("boundary/interface conditions: max difference {worst:.2e}");
}

#[test]
fn homogeneous_body_is_the_half_space_everywhere_and_the_split_decays() {
    for nu in [0.0, 0.28, 0.45] {
        let body = LayeredBody::new(&CoatedHalfSpace::homogeneous(nu).unwrap());
        for beta in [1e-4, 0.3, 2.0, 20.0] {
            for depth in [0.0, 0.4, 1.0, 1.7, 6.0] {
                for load in LOADS {
                    let s = body.mode_field_split(load, beta, depth).unwrap();
                    let want =
                        coated_contact::kernels::depth::half_space_mode(load, nu, beta * depth);
                    if depth <= 1.0 {
                        assert_eq!(s.correction, ModeField::default(), "{load:?}");
                    }
                    let got = s.half_space.add_scaled(1.0, &s.correction);
                    let (abs, _) = field_difference(&got, &want);
                    assert!(
                        abs < 1e-14,
                        "{load:?} nu {nu} beta {beta} depth {depth}: {abs:.1e}"
                    );
                }
            }
        }
    }
    // layered: the correction carries e^{-beta} at every depth of the layer
    let body = LayeredBody::new(&CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap());
    for load in LOADS {
        for depth in [0.0, 0.5, 1.0] {
            for beta in [20.0, 60.0] {
                let c = body.mode_field_split(load, beta, depth).unwrap().correction;
                let bound = 10.0 * (1.0 + beta).powi(2) * (-beta).exp();
                assert!(
                    c.max_abs() <= bound,
                    "{load:?} depth {depth} beta {beta}: {:e}",
                    c.max_abs()
                );
            }
        }
    }
}

/// 40-digit values (`docs/derivation/fields.py`, `references()`): (shear?, beta, depth,
/// [U, W, szz, sxx, syy, sxz] in the twin's convention) for Gamma = 1000, nu1 = 0.3, nu0 = 0.28.
#[allow(clippy::excessive_precision)]
#[rustfmt::skip]
const STIFF_REFERENCE: [(bool, f64, f64, [f64; 6]); 24] = [
    (false, 1.000000e-04, 0.0, [1.82503191541864169e+02, 7.08511499006694976e+02, -1.00000000000000000e+00, -5.21866261548183274e+02, -1.56859878464454994e+02, -1.29381587582470237e-172]),
    (false, 1.000000e-04, 0.3, [1.82481936396657545e+02, 7.08513836768231954e+02, -9.99999765169291677e-01, -5.21805532461237021e+02, -1.56841659667921903e+02, 1.56550769077907943e-02]),
    (false, 1.000000e-04, 1.0, [1.82432342611358337e+02, 7.08519290482435736e+02, -9.99997391006074321e-01, -5.21663834914312133e+02, -1.56799149691595460e+02, 5.21765047360805978e-02]),
    (false, 1.000000e-04, 1.5, [1.82399526884854112e+02, 7.08507559740956253e+02, -9.99994781061320448e-01, -8.95552211759552796e-01, -5.30753157989844460e-01, 5.22212846508838605e-02]),
    (false, 1.000000e-02, 0.0, [1.34589962581021236e+01, 6.53786294573962209e+02, -1.00000000000000000e+00, -3.88828464517203543e+01, -1.19648539355161052e+01, 1.32486745684449523e-169]),
    (false, 1.000000e-02, 0.3, [1.14977805314926176e+01, 6.53801481091606888e+02, -9.99833432756485507e-01, -3.32793015611602598e+01, -1.02837404981750229e+01, 1.08243057404898521e-01]),
    (false, 1.000000e-02, 1.0, [6.92253872567520823e+00, 6.53827112868764516e+02, -9.98367154778429633e-01, -2.02065537111199198e+01, -6.36147625976950515e+00, 2.95441993507749023e-01]),
    (false, 1.000000e-02, 1.5, [5.13946415123430000e+00, 6.52314684807450249e+02, -9.96884874357643946e-01, -4.01953740448067920e-01, -3.91674812145599349e-01, 2.97465566954788041e-01]),
    (false, 5.000000e-01, 0.0, [7.82509489459708352e+00, 3.31910185271251521e+01, -1.00000000000000000e+00, -2.27859854131345259e+01, -7.13579562394035793e+00, 3.23453968956175593e-173]),
    (false, 5.000000e-01, 0.3, [3.02351571003516639e+00, 3.34983056265955526e+01, -7.96136998835828003e-01, -8.97981788531583014e+00, -2.93278646524549735e+00, 2.37327972760980677e+00]),
    (false, 5.000000e-01, 1.0, [-7.93530324047008051e+00, 3.31027119833077208e+01, -5.44249347678403758e-02, 2.26489700007282977e+01, 6.77836351978813756e+00, 2.76510956797152256e-02]),
    (false, 5.000000e-01, 1.5, [-8.78645623354461236e+00, 2.83868538703446873e+01, -4.75990535277191276e-02, 5.89607983239981773e-03, -1.16768326346894068e-02, 2.67475666800594709e-02]),
    (true, 1.000000e-04, 0.0, [5.97189865165185438e+02, 1.82503191541864169e+02, 6.62433728422247614e-170, -1.70625675761481557e+03, -5.11877027284444637e+02, -1.00000000000000000e+00]),
    (true, 1.000000e-04, 0.3, [5.97184360722080328e+02, 1.82510869661759955e+02, -2.92321868163563373e-05, -1.70624104316259536e+03, -5.11872321718434648e+02, -9.48812532996016977e-01]),
    (true, 1.000000e-04, 1.0, [5.97171522097548291e+02, 1.82528784998763541e+02, -9.14688035087507994e-05, -1.70620438805105368e+03, -5.11861343855957216e+02, -8.29376943001078337e-01]),
    (true, 1.000000e-04, 1.5, [5.97120928594409861e+02, 1.82540394461156296e+02, -1.32935577153950216e-04, -1.65872094326447606e+00, -4.64479086075656411e-01, -8.29294003843661143e-01]),
    (true, 1.000000e-02, 0.0, [3.35044034244272098e+01, 1.34589962581021236e+01, -5.17526350329880948e-172, -9.57268669269348749e+01, -2.87180600780804625e+01, -1.00000000000000000e+00]),
    (true, 1.000000e-02, 0.3, [3.34613924365530551e+01, 1.35020444572100171e+01, -2.56941242564473395e-03, -9.56050795669054310e+01, -2.86822946937993244e+01, -7.13002510758428576e-01]),
    (true, 1.000000e-02, 1.0, [3.33638761740886594e+01, 1.36022727966364574e+01, -5.22039075591222441e-03, -9.53275978077201245e+01, -2.85998454595428093e+01, -4.47435975108166212e-02]),
    (true, 1.000000e-02, 1.5, [3.30731861678685419e+01, 1.36587181576255023e+01, -5.44292790757294320e-03, -9.39866557636909739e-02, -2.78402834279538984e-02, -4.42718639280590132e-02]),
    (true, 5.000000e-01, 0.0, [2.73054402006146901e+00, 7.82509489459708352e+00, -1.29381587582470237e-172, -7.80155434303276873e+00, -2.34046630290983071e+00, -1.00000000000000000e+00]),
    (true, 5.000000e-01, 0.3, [1.46992996310810886e+00, 7.95738702611802395e+00, -7.58758933847275691e-02, -4.23231813461662298e+00, -1.29245820840040504e+00, -1.00843324806776852e-01]),
    (true, 5.000000e-01, 1.0, [-1.26553452713951153e+00, 7.96755358783633660e+00, -1.27979918706656488e-02, 3.61032808102546232e+00, 1.07925902674643903e+00, 5.66818435928604768e-03]),
    (true, 5.000000e-01, 1.5, [-1.67968673986650385e+00, 6.89922443249667250e+00, -1.13552610088685849e-02, 2.49861662846950002e-04, -3.10951181688605763e-03, 5.80256133585776730e-03]),
];

#[test]
fn stiff_layer_at_small_beta_against_forty_digit_values() {
    let m = CoatedHalfSpace::new(1000.0, 0.3, 0.28).unwrap();
    let body = LayeredBody::new(&m);
    let mut worst = 0.0f64;
    for (shear, beta, depth, r) in STIFF_REFERENCE {
        let load = if shear {
            ModeLoad::Shear
        } else {
            ModeLoad::Pressure
        };
        let f = body.mode_field(load, beta, depth).unwrap();
        let s = if shear { -1.0 } else { 1.0 };
        let want = ModeField {
            ux: r[0],
            uz: s * r[1],
            szz: s * r[2],
            sxx: s * r[3],
            syy: s * r[4],
            sxz: r[5],
            ..ModeField::default()
        };
        let (abs, rel) = field_difference(&f, &want);
        // measured 4e-15 .. 6e-14: cancellation left in small components (sigma_zz under
        // shear, sigma_xz under pressure) is bounded by rounding of the large ones
        assert!(
            rel < 1e-13,
            "shear {shear} beta {beta} depth {depth}: {f:?} vs {want:?}: abs {abs:.2e} rel {rel:.2e}"
        );
        worst = worst.max(rel);
    }
    println!("stiff layer vs 40 digits: max diff {worst:.2e} of the mode's scale");
}

#[test]
fn slab_equilibrium_every_plane_carries_the_load() {
    // at beta = 0 a mode is a uniform load: every horizontal plane carries it, sigma_zz = -1
    // under the pressure, sigma_xz = -1 under the in-plane and sigma_yz = -1 under the
    // antiplane shear, at every depth of layer and substrate (the plane integrals of a
    // localised traction's field are its spectrum at kappa = 0 times these). A layered body
    // adds terms linear in beta (|xi|: its algebraic far field): the limit beta -> 0 is also
    // taken by linear extrapolation from beta = 1e-10, 2e-10.
    let mut worst = 0.0f64;
    for m in condition_pairs() {
        let body = LayeredBody::new(&m);
        for depth in [0.0, 0.3, 1.0, 1.7, 4.0] {
            if m.is_rigid_substrate() && depth > 1.0 {
                continue;
            }
            let at = |beta: f64| {
                let p = body.mode_field(ModeLoad::Pressure, beta, depth).unwrap();
                let s = body.mode_field(ModeLoad::Shear, beta, depth).unwrap();
                let a = body.mode_field(ModeLoad::Antiplane, beta, depth).unwrap();
                let scale = p.max_abs().max(s.max_abs()).max(a.max_abs()).max(1.0);
                ([p.szz, s.sxz, a.syz], scale)
            };
            let (zero, scale) = at(0.0);
            let (one, _) = at(1e-10);
            let (two, _) = at(2e-10);
            for k in 0..3 {
                let extrapolated = 2.0 * one[k] - two[k];
                let d = (zero[k] + 1.0).abs().max((extrapolated + 1.0).abs());
                // rounding of the mode's scale (a stiff layer's is 1e3 at beta -> 0), amplified
                // 3x by the extrapolation
                assert!(
                    d < 1e-13 * scale,
                    "{m:?} depth {depth} component {k}: {} at 0, {extrapolated} extrapolated",
                    zero[k]
                );
                worst = worst.max(d / scale);
            }
        }
    }
    println!("slab equilibrium at beta -> 0: max |sigma + 1| {worst:.2e} of the mode's scale");
}
