//! the no-slip tangential solution: Mindlin's limits, the thin bonded layer as a shear spring,
//! the substrate limit, convergence, and the F/F1/F2 kernel reduction against a brute-force
//! route that integrates the beta products directly.

use coated_contact::fredholm::nystrom::half_range_rule;
use coated_contact::kernels::LayeredBody;
use coated_contact::tangential::{solve_tangential, TangentialKernels};
use coated_contact::transform::BetaRule;
use coated_contact::transform::TransformCache;
use coated_contact::Accuracy;
use coated_contact::{CoatedHalfSpace, PairCompliance};
use faer::prelude::*;

fn qf(x: f64) -> f64 {
    if x.abs() < 1e-3 {
        x * x / 3.0 - x.powi(4) / 30.0
    } else {
        x.sin() / x - x.cos()
    }
}

/// int_0^inf K(beta) f(beta) d beta by adaptive Clenshaw-Curtis on short pieces (slow twin).
fn brute(k: &dyn Fn(f64) -> f64, f: &dyn Fn(f64) -> f64, xmax: f64) -> f64 {
    let bmax = 40.0;
    let pieces = (bmax * xmax.max(1.0) / 2.0).ceil() as usize;
    let h = bmax / pieces as f64;
    let mut edges = vec![0.0, h / 100.0, h / 10.0];
    edges.extend((1..=pieces).map(|i| h * i as f64));
    edges
        .windows(2)
        .map(|p| {
            quadrature::clenshaw_curtis::integrate(|b| k(b) * f(b), p[0], p[1], 1e-16).integral
        })
        .sum()
}

#[test]
fn kernel_reduction_matches_direct_beta_integrals() {
    let mut worst = 0.0f64;
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
    ] {
        let body = LayeredBody::new(&m);
        let lam = 3.0;
        let k = TangentialKernels::for_pair(
            &TransformCache::new(),
            &PairCompliance::identical(&m),
            lam,
            BetaRule::default(),
        )
        .unwrap();
        let kl = |b: f64| body.tangential_longitudinal(b);
        let kt = |b: f64| body.tangential_transverse(b);
        for &(p, q) in &[
            (0.01, 2.0),
            (1.3, 0.05),
            (2.9, 2.7),
            (0.4, 0.3),
            (3.0, 3.0),
            (0.002, 0.001),
        ] {
            let xm = p + q;
            let c = (
                brute(&kl, &|b| (b * p).cos() * (b * q).cos(), xm),
                brute(&kt, &|b| (b * p).cos() * (b * q).cos(), xm),
            );
            let qq = (
                brute(&kl, &|b| (b * p).cos() * qf(b * q), xm),
                brute(&kt, &|b| (b * p).cos() * qf(b * q), xm),
            );
            let d = (
                brute(&kl, &|b| qf(b * p) * qf(b * q), xm),
                brute(&kt, &|b| qf(b * p) * qf(b * q), xm),
            );
            for (name, got, want) in [
                ("C", k.c(p, q), c),
                ("Q", k.q(p, q), qq),
                ("D", k.d(p, q), d),
            ] {
                let diff = (got.0 - want.0).abs().max((got.1 - want.1).abs());
                assert!(
                    diff < 1e-12,
                    "{name} at ({p}, {q}): {got:?} vs {want:?} (max abs diff {diff:.1e})"
                );
                worst = worst.max(diff);
            }
        }
    }
    println!("max abs difference reduced vs direct kernels: {worst:.2e}");
}

#[test]
fn mindlin_at_zero_a_over_h_and_for_homogeneous_pairs() {
    for nu in [0.0, 0.28, 0.3, 0.45] {
        let exact = (2.0 - nu) / 4.0;
        let m = CoatedHalfSpace::homogeneous(nu).unwrap();
        for lam in [0.0, 1.0, 5.0, 20.0] {
            let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
            assert!(
                (s.compliance - exact).abs() < 1e-12 * exact,
                "nu {nu} a/H {lam}: {}",
                s.compliance
            );
            assert!(s.y.iter().all(|y| y.abs() < 1e-14), "Psi must vanish");
        }
        let layered = CoatedHalfSpace::new(2.0, nu, 0.2).unwrap();
        let s = solve_tangential(layered, 0.0, &Accuracy::default()).unwrap();
        assert!((s.compliance - exact).abs() < 1e-12 * exact);
    }
}

#[test]
fn thin_layer_on_rigid_base_is_a_shear_spring() {
    // simple shear of the layer: q = mu1 Delta / H, so C_x mu1 a -> (2/pi)(H/a); the relative
    // deviation shrinks like H/a (the sheared layer beyond the contact edge)
    let m = CoatedHalfSpace::rigid_substrate(0.3).unwrap();
    let mut prev: Option<f64> = None;
    for lam in [5.0, 10.0, 20.0, 40.0] {
        let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let spring = 2.0 / std::f64::consts::PI / lam;
        let dev = 1.0 - s.compliance / spring;
        println!(
            "a/H {lam}: C_x mu1 a {:.6}, 1 - C/spring {dev:.4e}",
            s.compliance
        );
        assert!(dev > 0.0);
        if let Some(p) = prev {
            let rate = (p / dev).log2();
            assert!(rate > 0.8 && rate < 1.2, "rate {rate:.2}");
        }
        prev = Some(dev);
    }
}

#[test]
fn elastic_substrate_limit_is_the_substrate_mindlin_value() {
    // Gamma (2 - nu0)/4 as a/H grows; the approach is slow, O((H/a) ln(a/H)): monotone decrease
    // of the deviation is asserted, its size printed
    for (g, n1, n0) in [(2.0, 0.3, 0.28), (0.33, 0.33, 0.28)] {
        let m = CoatedHalfSpace::new(g, n1, n0).unwrap();
        let limit = g * (2.0 - n0) / 4.0;
        let mut prev = f64::INFINITY;
        for lam in [5.0, 10.0, 20.0, 40.0] {
            let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
            let dev = (s.compliance / limit - 1.0).abs();
            println!(
                "Gamma {g} a/H {lam}: {:.5} (limit {limit:.4}), rel deviation {dev:.3e}",
                s.compliance
            );
            assert!(dev < prev);
            prev = dev;
        }
    }
}

#[test]
fn table3_entries_converge_in_nodes_and_beta_rule() {
    let mut worst = 0.0f64;
    for (g, n1, n0) in [(0.0, 0.3, 0.0), (0.33, 0.33, 0.28), (2.0, 0.3, 0.28)] {
        let m = CoatedHalfSpace::new(g, n1, n0).unwrap();
        for lam in [0.2, 1.0, 2.0, 5.0, 20.0] {
            let a = solve_tangential(m, lam, &Accuracy::default()).unwrap();
            let b = solve_tangential(
                m,
                lam,
                &Accuracy {
                    tolerance: 1e-12,
                    beta_rule: BetaRule::refined(),
                    ..Default::default()
                },
            )
            .unwrap();
            assert!(a.error_estimate < 1e-8);
            worst = worst.max((a.compliance - b.compliance).abs() / b.compliance);
        }
    }
    println!("max rel difference between resolutions and beta rules: {worst:.2e}");
    assert!(worst < 1e-8);
}

#[test]
fn brute_force_nystrom_agrees_with_the_reduced_kernels() {
    // the whole system assembled with direct beta integrals (no transform, no F1/F2), n = 10
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let body = LayeredBody::new(&m);
    let (lam, nu, n) = (1.5, 0.3, 12);
    let (s, w) = half_range_rule(n);
    let kl = |b: f64| body.tangential_longitudinal(b);
    let kt = |b: f64| body.tangential_transverse(b);
    let a_k = |b: f64| (1.0 - nu) * kl(b) + kt(b);
    let b_k = |b: f64| (1.0 - nu) * kl(b) - kt(b);
    let lmt = |b: f64| kl(b) - kt(b);
    let lpt = |b: f64| kl(b) + kt(b);
    let c = 2.0 * (1.0 - nu) / (2.0 - nu);
    let f = 2.0 * lam / std::f64::consts::PI;
    // Volterra by a direct Legendre fit through the same even interpolation (independent code)
    let mut a = faer::Mat::<f64>::zeros(2 * n, 2 * n);
    let interp_int = |i: usize, j: usize| -> f64 {
        // (1/s_i) int_0^{s_i} L_j(t) dt for the even Lagrange basis L_j on +-s_j
        let (x, wq) = coated_contact::quadrature::gauss_legendre_on(40, 0.0, s[i]);
        let lag = |t: f64| -> f64 {
            let mut v = 1.0;
            for k in 0..n {
                if k != j {
                    v *= (t * t - s[k] * s[k]) / (s[j] * s[j] - s[k] * s[k]);
                }
            }
            v
        };
        x.iter().zip(&wq).map(|(t, ww)| ww * lag(*t)).sum::<f64>() / s[i]
    };
    for i in 0..n {
        let p = lam * s[i];
        a[(i, i)] += 2.0 - nu;
        a[(n + i, n + i)] += 4.0 * (1.0 - nu) / (2.0 - nu);
        a[(n + i, i)] -= nu;
        for j in 0..n {
            let q = lam * s[j];
            let xm = p + q;
            a[(n + i, j)] += nu * interp_int(i, j);
            a[(i, j)] += f * w[j] * brute(&a_k, &|b| (b * p).cos() * (b * q).cos(), xm);
            a[(i, n + j)] -= f * w[j] * c * brute(&lmt, &|b| (b * p).cos() * qf(b * q), xm);
            a[(n + i, j)] -= f * w[j] * brute(&b_k, &|b| qf(b * p) * (b * q).cos(), xm);
            a[(n + i, n + j)] += f * w[j] * c * brute(&lpt, &|b| qf(b * p) * qf(b * q), xm);
        }
    }
    let rhs = faer::Mat::<f64>::from_fn(2 * n, 1, |i, _| if i < n { 1.0 } else { 0.0 });
    let sol = a.partial_piv_lu().solve(&rhs);
    let ix: f64 = (0..n).map(|i| w[i] * sol[(i, 0)]).sum();
    let brute_c = 1.0 / (4.0 * ix);
    let fast = solve_tangential(m, lam, &Accuracy::default()).unwrap();
    // n = 12 resolves a/H = 1.5 to ~1e-12 (the fast solver doubles from 8 to 16)
    let d = (brute_c - fast.compliance).abs() / fast.compliance;
    println!(
        "brute force {brute_c:.17e} vs solver {:.17e}: rel diff {d:.1e}",
        fast.compliance
    );
    assert!(d < 1e-9, "rel diff {d:.2e}");
}

#[test]
fn homogeneous_surface_shear_is_mindlins() {
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let s = solve_tangential(m, 2.0, &Accuracy::default()).unwrap();
    let rho: Vec<f64> = (0..19).map(|k| 0.05 * k as f64).collect();
    for v in s.surface_shear(&rho) {
        let exact = -0.5 / (1.0 - v.rho * v.rho).sqrt();
        assert!(
            (v.symmetric - exact).abs() < 1e-12 && v.asymmetric.abs() < 1e-12,
            "{v:?}"
        );
    }
}

#[test]
fn layered_surface_shear_carries_the_load() {
    // the symmetric part integrates to the load: 2 int_0^1 (-q0) rho d rho = -1 (units P/(pi a^2))
    for m in [
        CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
        CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
    ] {
        let s = solve_tangential(m, 1.0, &Accuracy::default()).unwrap();
        // rho = sin(phi) removes the edge singularity of q0
        let (phi, w) =
            coated_contact::quadrature::gauss_legendre_on(60, 0.0, std::f64::consts::FRAC_PI_2);
        let rho: Vec<f64> = phi.iter().map(|p| p.sin()).collect();
        let sh = s.surface_shear(&rho);
        let load: f64 = sh
            .iter()
            .zip(&phi)
            .zip(&w)
            .map(|((v, p), w)| 2.0 * w * v.symmetric * p.sin() * p.cos())
            .sum();
        assert!((load + 1.0).abs() < 1e-9, "{m:?}: {load}");
    }
}

#[test]
fn homogeneous_interface_stresses_are_cerruti_over_mindlin() {
    // Cerruti's point force Q in x at the surface: sigma_xz = -3Q x^2 z/(2 pi R^5),
    // sigma_yz = -3Q x y z/(2 pi R^5), sigma_zz = -3Q x z^2/(2 pi R^5) (independent of nu),
    // integrated over Mindlin's traction P/(2 pi a sqrt(a^2 - r^2)) with r = a sin(phi)
    let m = CoatedHalfSpace::homogeneous(0.3).unwrap();
    let lam = 1.0;
    let s = solve_tangential(m, lam, &Accuracy::default()).unwrap();
    let z = 1.0 / lam;
    let (phi, wp) =
        coated_contact::quadrature::gauss_legendre_on(60, 0.0, std::f64::consts::FRAC_PI_2);
    let (th, wt) =
        coated_contact::quadrature::gauss_legendre_on(120, 0.0, 2.0 * std::f64::consts::PI);
    let field = |x0: f64, y0: f64| -> (f64, f64, f64) {
        let (mut xz, mut yz, mut zz) = (0.0, 0.0, 0.0);
        for (p, w1) in phi.iter().zip(&wp) {
            for (t, w2) in th.iter().zip(&wt) {
                let r = p.sin();
                // traction density per unit P: 1/(2 pi sqrt(1 - r^2)); dA = r dr dtheta = r cos(phi) dphi dtheta
                let q = r / (2.0 * std::f64::consts::PI) * w1 * w2;
                let (dx, dy) = (x0 - r * t.cos(), y0 - r * t.sin());
                let rr = (dx * dx + dy * dy + z * z).sqrt();
                let c = -3.0 / (2.0 * std::f64::consts::PI * rr.powi(5));
                xz += q * c * dx * dx * z;
                yz += q * c * dx * dy * z;
                zz += q * c * dx * z * z;
            }
        }
        // in units of P/(pi a^2)
        let u = std::f64::consts::PI;
        (u * xz, u * yz, u * zz)
    };
    let mut worst = 0.0f64;
    for &r in &[0.0, 0.4, 0.9, 1.6] {
        let st = s.interface_stresses(&[r])[0];
        let c45 = std::f64::consts::FRAC_1_SQRT_2;
        let (xz0, _, zz0) = field(r, 0.0);
        let (xz45, yz45, _) = field(r * c45, r * c45);
        for (got, want) in [
            (st.symmetric + st.asymmetric, xz0),
            (st.symmetric, xz45),
            (st.asymmetric, yz45),
            (st.normal, zz0),
        ] {
            let d = (got - want).abs();
            assert!(
                d < 1e-8,
                "r/a {r}: {got} vs Cerruti {want} (abs diff {d:.1e})"
            );
            worst = worst.max(d);
        }
    }
    println!("max abs difference from Cerruti-over-Mindlin: {worst:.2e}");
}

#[test]
fn the_shared_kernel_evaluation_equals_the_separate_ones() {
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let k = TangentialKernels::for_pair(
        &TransformCache::new(),
        &PairCompliance::identical(&m),
        4.0,
        BetaRule::default(),
    )
    .unwrap();
    for &(p, q) in &[(0.3, 3.9), (2.0, 1.1), (3.7, 3.7), (0.1, 0.05), (1.0, 0.2)] {
        let all = k.all(p, q);
        let sep = [k.c(p, q), k.q(p, q), k.q(q, p), k.d(p, q)];
        for (a, b) in all.iter().zip(&sep) {
            assert!(
                (a.0 - b.0).abs() < 1e-13 && (a.1 - b.1).abs() < 1e-13,
                "({p}, {q}): {a:?} vs {b:?}"
            );
        }
    }
}
