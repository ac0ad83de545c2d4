//! any two bodies: the pair path reproduces the paper's identical pair bit for bit, dissimilar
//! homogeneous pairs are Hertz with E* and R, the bodies' order does not matter, degenerate
//! coatings reduce to their limits, and a rigid sphere on a coated flat maps onto Table 1.

use std::f64::consts::PI;

use coated_contact::kernels::PairCompliance;
use coated_contact::materials::{Elastic, Pair, Substrate};
use coated_contact::normal::{solve_normal, Method};
use coated_contact::scene::{parse_scene, solve_scene, SceneResult};
use coated_contact::slip::{Approximation, SlipProblem};
use coated_contact::tangential::solve_tangential;
use coated_contact::{Accuracy, CoatedHalfSpace};

fn tmp() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("coated-contact-pairs-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn solve(text: &str) -> SceneResult {
    let s = parse_scene(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    solve_scene(&s, &tmp(), "p").unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// a physical identical pair whose dimensionless form is `m` exactly (mu1 = Gamma, mu0 = 1).
fn physical_identical(m: &CoatedHalfSpace) -> Pair {
    let coating = Elastic::new("coating", m.mu_ratio.max(1.0), m.nu1).unwrap();
    let (coating, substrate) = if m.is_rigid_substrate() {
        (coating, Substrate::Rigid)
    } else {
        (
            Elastic::new("coating", m.mu_ratio, m.nu1).unwrap(),
            Substrate::Elastic(Elastic::new("substrate", 1.0, m.nu0).unwrap()),
        )
    };
    Pair::identical_coated_spheres(0.01, coating, 1.0, substrate).unwrap()
}

/// the paper's materials through the physical pair and `PairCompliance::of`: the very same
/// kernels, so Tables 1-6 come out bit for bit as through `CoatedHalfSpace` (asserted with
/// `==`, no tolerance).
#[test]
fn identical_pairs_through_the_pair_path_reproduce_the_tables_bit_for_bit() {
    let cases = [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(),
        CoatedHalfSpace::new(1.0, 0.28, 0.28).unwrap(),
    ];
    let acc = Accuracy::default();
    for m in cases {
        let (pair, scales) = PairCompliance::of(&physical_identical(&m)).unwrap();
        assert!(pair.is_identical());
        assert_eq!(scales.poisson_ratio, m.nu1);
        for lam in [0.2, 1.0, 2.5, 5.0] {
            let a = solve_normal(m, lam, &acc).unwrap();
            let b = solve_normal(&pair, lam, &acc).unwrap();
            assert_eq!([a.c1, a.c2, a.c3], [b.c1, b.c2, b.c3], "{m:?} a/H {lam}");
            let ta = solve_tangential(m, lam, &acc).unwrap();
            let tb = solve_tangential(&pair, lam, &acc).unwrap();
            assert_eq!(ta.compliance, tb.compliance, "{m:?} a/H {lam}");
        }
        let pa = SlipProblem::new(m, 5.0, &acc).unwrap();
        let pb = SlipProblem::new(&pair, 5.0, &acc).unwrap();
        for g in [0.2, 0.6] {
            for ap in [Approximation::Soft, Approximation::Stiff] {
                assert_eq!(
                    pa.solve(g, ap).unwrap(),
                    pb.solve(g, ap).unwrap(),
                    "{m:?} {g}"
                );
            }
        }
    }
}

fn homogeneous_pair_scene(r2: &str) -> String {
    format!(
        "[body1]\nradius = 0.004\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n\
         [body2]\n{r2}\nyoungs_modulus = 70e9\npoisson_ratio = 0.33\n\
         [load]\nnormal = 30.0\ntangential = 3.0\nfriction = 0.2\n"
    )
}

/// Hertz with $1/E^* = \sum(1-\nu_i^2)/E_i$ and $1/R = \sum 1/R_i$, written from scratch here;
/// Mindlin's $2\Delta/P_x = \sum(2-\nu_i)/(8\mu_ia)$ and Cattaneo's $c = a(1 - P_x/fP_z)^{1/3}$
/// likewise (closed forms against closed forms: 1e-12 is rounding).
#[test]
fn dissimilar_homogeneous_pairs_are_hertz_with_e_star_and_r() {
    for (r2, curvature2) in [("radius = 0.01", 1.0 / 0.01), ("flat = true", 0.0)] {
        let r = solve(&homogeneous_pair_scene(r2));
        let e_star = 1.0 / ((1.0 - 0.09) / 210e9 + (1.0 - 0.33f64 * 0.33) / 70e9);
        let radius = 1.0 / (1.0 / 0.004 + curvature2);
        let a = (3.0 * 30.0 * radius / (4.0 * e_star)).cbrt();
        let mu = |e: f64, nu: f64| e / (2.0 * (1.0 + nu));
        let compliance =
            (2.0 - 0.3) / (8.0 * mu(210e9, 0.3) * a) + (2.0 - 0.33) / (8.0 * mu(70e9, 0.33) * a);
        let c = a * (1.0f64 - 3.0 / (0.2 * 30.0)).cbrt();
        let checks = [
            ("contact radius", r.contact_radius, a),
            ("approach", r.approach, a * a / radius),
            ("peak pressure", r.peak_pressure, 1.5 * 30.0 / (PI * a * a)),
            (
                "tangential compliance",
                r.tangential_compliance.unwrap(),
                compliance,
            ),
            ("stick radius", r.stick_radius.unwrap(), c),
        ];
        for (what, got, want) in checks {
            let rel = (got - want).abs() / want;
            assert!(rel < 1e-12, "{r2}: {what} {got} vs {want} (rel {rel:.1e})");
        }
        assert!(
            r.plan.iter().all(|s| s.method.contains("closed form")),
            "{:?}",
            r.plan
        );
    }
    // the solvers' null-kernel path gives Hertz's coefficients
    let (pair, _) = PairCompliance::of(
        &parse_scene(&homogeneous_pair_scene("flat = true"))
            .unwrap()
            .pair,
    )
    .unwrap();
    let s = solve_normal(&pair, 2.0, &Accuracy::default()).unwrap();
    for (got, want) in [(s.c1, 1.0), (s.c2, 3.0 * PI / 8.0), (s.c3, 1.5)] {
        assert!((got - want).abs() < 1e-12 * want, "{got} vs {want}");
    }
}

const COATED_BALL_ON_ALUMINIUM: &str = "[body1]\nradius = 0.006\nyoungs_modulus = 210e9\n\
poisson_ratio = 0.3\n[body1.coating]\nthickness = 20e-6\nyoungs_modulus = 400e9\n\
poisson_ratio = 0.2\n[body2]\nradius = 0.01\nyoungs_modulus = 70e9\npoisson_ratio = 0.33\n\
[load]\nnormal = 20.0\ntangential = 2.0\nfriction = 0.15\n";

fn swap_bodies(text: &str) -> String {
    text.replace("[body1", "[bodyX")
        .replace("[body2", "[body1")
        .replace("[bodyX", "[body2")
}

/// the pair's kernel is a sum over the bodies, so the order only changes the order of the
/// terms: the results agree to rounding (1e-13 of each value; measured 0 to 2e-16).
#[test]
fn swapping_the_bodies_changes_nothing() {
    let a = solve(COATED_BALL_ON_ALUMINIUM);
    let b = solve(&swap_bodies(COATED_BALL_ON_ALUMINIUM));
    let pairs = [
        (a.contact_radius, b.contact_radius),
        (a.approach, b.approach),
        (a.peak_pressure, b.peak_pressure),
        (
            a.tangential_compliance.unwrap(),
            b.tangential_compliance.unwrap(),
        ),
        (a.stick_radius.unwrap(), b.stick_radius.unwrap()),
        (
            a.tangential_displacement.unwrap(),
            b.tangential_displacement.unwrap(),
        ),
        (a.dundurs_beta.unwrap(), b.dundurs_beta.unwrap()),
    ];
    for (x, y) in pairs {
        assert!((x - y).abs() <= 1e-13 * x.abs(), "{x} vs {y}");
    }
    assert!(
        a.warnings.iter().any(|w| w.contains("Goodman")),
        "{:?}",
        a.warnings
    );
    assert!(a.dundurs_beta.unwrap() > 0.0);
}

/// a coating of zero thickness, or of the substrate's own material, is the homogeneous body
/// (exactly: the scene reduces it before solving); a very thick one is the coating's
/// half-space, with an error first order in a/H.
#[test]
fn degenerate_coatings_reduce_to_their_limits() {
    // the coating on the flat (a coating thicker than a sphere's radius is refused)
    let base = |coating: &str| {
        format!(
            "[body1]\nradius = 0.005\nyoungs_modulus = 110e9\npoisson_ratio = 0.3\n\
             [body2]\nflat = true\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n{}\
             [load]\nnormal = 10.0\ntangential = 1.0\nfriction = 0.3\n",
            coating.replace("body1", "body2")
        )
    };
    let plain = solve(&base(""));
    for coating in [
        "[body1.coating]\nthickness = 0.0\nyoungs_modulus = 500e9\npoisson_ratio = 0.2\n",
        "[body1.coating]\nthickness = 3e-6\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n",
    ] {
        let r = solve(&base(coating));
        assert_eq!(r.contact_radius, plain.contact_radius, "{coating}");
        assert_eq!(r.stick_radius, plain.stick_radius, "{coating}");
    }
    // all coating: the coating material throughout
    let coating_only = solve(&base("").replace(
        "flat = true\nyoungs_modulus = 210e9\npoisson_ratio = 0.3",
        "flat = true\nyoungs_modulus = 400e9\npoisson_ratio = 0.25",
    ));
    // far below a thick coating the substrate only adds a uniform displacement, first order
    // in a/H (C1 = 1 + (4 lambda/(3 pi)) F(0)): the approach converges like a/H, the contact
    // radius and the pressure, which a uniform shift leaves alone, faster (measured: third
    // order, 8.6e-6 at a/H = 0.074 and 8.7e-9 at 0.0074)
    let mut errors = Vec::new();
    for thickness in [1e-3, 1e-2] {
        let r = solve(&base(&format!(
            "[body1.coating]\nthickness = {thickness}\nyoungs_modulus = 400e9\npoisson_ratio = 0.25\n"
        )));
        let rel = |x: f64, y: f64| (x - y).abs() / y;
        let e = (
            r.a_over_h.unwrap(),
            rel(r.approach, coating_only.approach),
            rel(r.contact_radius, coating_only.contact_radius),
        );
        println!(
            "a/H = {:.2e}: approach off the coating's Hertz by {:.2e}, contact radius by {:.2e}",
            e.0, e.1, e.2
        );
        errors.push(e);
    }
    let ratio = errors[0].1 / errors[1].1;
    assert!(
        (7.0..14.0).contains(&ratio),
        "first order in a/H: {errors:?}"
    );
    for e in &errors {
        assert!(e.1 < e.0 && e.2 < e.0 * e.0, "{errors:?}");
    }
}

/// the mapping: a rigid sphere of radius R on a flat with a coating (mu1, nu1, H) on a rigid
/// base has the kernel of Table 1's identical pair (bit for bit) and the normalisation
/// $s_N = (1-\nu_1)/\mu_1$ (half the identical pair's), $R$ the sphere's radius: so
/// $a^3 = C_2(a/H)(1-\nu_1)P_zR/(\pi\mu_1)$ with Table 1's $C_2$, and the same $C_1$, $C_3$.
#[test]
fn a_rigid_sphere_on_a_coated_flat_on_a_rigid_base_maps_onto_table_1() {
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let (h, radius, mu1): (f64, f64, f64) = (1e-6, 0.002, 100e9);
    let table1 = solve_normal(m, 1.0, &Accuracy::with_tolerance(1e-11)).unwrap();
    // the load that makes a/H = 1 according to Table 1's C2
    let a = h;
    let load = PI * a.powi(3) * mu1 / (table1.c2 * (1.0 - 0.3) * radius);
    let text = format!(
        "[body1]\nradius = {radius}\nrigid = true\n[body2]\nflat = true\nrigid = true\n\
         [body2.coating]\nthickness = {h}\nshear_modulus = {mu1}\npoisson_ratio = 0.3\n\
         [load]\nnormal = {load:e}\n[solver]\ntolerance = 1e-11\n"
    );
    let scene = parse_scene(&text).unwrap();
    let (pair, scales) = PairCompliance::of(&scene.pair).unwrap();
    assert_eq!(scales.normal_compliance, (1.0 - 0.3) / mu1);
    assert_eq!(scales.radius, radius);
    for beta in [0.0, 0.3, 1.7, 9.0] {
        assert_eq!(
            pair.normal(beta),
            coated_contact::kernels::LayeredBody::new(&m).normal(beta)
        );
    }
    let r = solve_scene(&scene, &tmp(), "m").unwrap();
    let lam = r.a_over_h.unwrap();
    assert!((lam - 1.0).abs() < 1e-9, "a/H = {lam}");
    for (got, want) in r.coefficients.iter().zip([table1.c1, table1.c2, table1.c3]) {
        assert!((got - want).abs() < 1e-9 * want, "{got} vs {want}");
    }
    // and the paper's printed Table 1 row a/H = 1 (reference/paper.json) to one unit of its
    // last digit
    for ((got, printed), unit) in r
        .coefficients
        .iter()
        .zip([0.648, 0.936, 1.55])
        .zip([1e-3, 1e-3, 1e-2])
    {
        assert!((got - printed).abs() <= unit, "{got} vs {printed}");
    }
}

/// the galerkin route of the pair path agrees with the Nystrom one (any pair, not only the
/// paper's): both at 1e-11, agreement to 1e-9.
#[test]
fn a_dissimilar_pair_by_galerkin_agrees_with_nystrom() {
    let scene = parse_scene(COATED_BALL_ON_ALUMINIUM).unwrap();
    let (pair, _) = PairCompliance::of(&scene.pair).unwrap();
    let solver = coated_contact::Solver::new(Accuracy::with_tolerance(1e-11));
    for lam in [0.5, 3.0, 12.0] {
        let n = solver.normal(&pair, lam, Method::Nystrom).unwrap();
        let g = solver.normal(&pair, lam, Method::Galerkin).unwrap();
        for (x, y) in [(n.c1, g.c1), (n.c2, g.c2), (n.c3, g.c3)] {
            assert!((x - y).abs() < 1e-9 * x.abs(), "a/H {lam}: {x} vs {y}");
        }
    }
}
