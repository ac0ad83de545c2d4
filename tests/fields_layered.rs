//! the coated body's field: surface stresses equal the applied tractions, the interface
//! values are the solvers' interface stresses, tractions are continuous across z = H, the
//! load passes every horizontal plane, the field is in equilibrium, and the fast routes equal
//! the slow twin.

mod common;

use coated_contact::fields::{FieldRule, Region, Stress, StressField, SurfaceTraction};
use coated_contact::normal::solve_normal;
use coated_contact::tangential::solve_tangential;
use coated_contact::Accuracy;
use coated_contact::CoatedHalfSpace;

use common::stress_cases;

fn normal_field(
    m: &CoatedHalfSpace,
    lam: f64,
    reach: f64,
) -> (coated_contact::normal::NormalSolution, StressField) {
    let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
    let f = StressField::new(m, lam, &s.traction(), reach, FieldRule::default()).unwrap();
    (s, f)
}

#[test]
fn interface_values_are_the_solvers_interface_stresses() {
    let mut worst = (0.0f64, 0.0f64);
    for (k, (m, lam)) in stress_cases().into_iter().enumerate() {
        let h = 1.0 / lam;
        let rho = common::radii(lam, 71 + k as u64);
        let reach = 1.0 + 4.0 / lam;
        // normal load: sigma_zz and sigma_rz (along theta = 0.3: sigma_rz = cos sigma_xz + sin sigma_yz)
        let (s, f) = normal_field(&m, lam, reach);
        let want = s.interface_stresses(&rho);
        let th: f64 = 0.3;
        let pts: Vec<(f64, f64)> = rho.iter().map(|r| (r * th.cos(), r * th.sin())).collect();
        let mut regions = vec![Region::Coating];
        if !m.is_rigid_substrate() {
            regions.push(Region::Substrate);
        }
        let peak = want
            .iter()
            .fold(0.0f64, |a, w| a.max(w.normal.abs()).max(w.shear.abs()));
        for &region in &regions {
            let batch = f.stresses_at_depth(region, h, &pts).unwrap();
            for ((w, &(x, y)), b) in want.iter().zip(&pts).zip(&batch) {
                let single = f.stress_in(region, x, y, h).unwrap();
                for g in [single, *b] {
                    let rz = th.cos() * g.xz + th.sin() * g.yz;
                    let d = (g.zz - w.normal).abs().max((rz - w.shear).abs());
                    // both routes sum spectra of the same solution through different rules:
                    // measured <= 6e-14 of the peak; 1e-11 of the peak covers the
                    // interpolation of G by two different series
                    assert!(
                        d <= 1e-11 * peak,
                        "normal {m:?} a/H {lam} {region:?} r/a {}: field ({}, {rz}) vs interface ({}, {}): {d:.2e}",
                        w.rho, g.zz, w.normal, w.shear
                    );
                    worst.0 = worst.0.max(d / peak);
                }
            }
        }
        // tangential load: tau_zx = s0 + s2 cos 2theta, tau_zy = s2 sin 2theta, sigma_zz = n cos theta
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let tf = StressField::new(&m, lam, &t.traction(), reach, FieldRule::default()).unwrap();
        let want = t.interface_stresses(&rho);
        let peak = want.iter().fold(0.0f64, |a, w| {
            a.max(w.symmetric.abs())
                .max(w.asymmetric.abs())
                .max(w.normal.abs())
        });
        for &region in &regions {
            let batch = tf.stresses_at_depth(region, h, &pts).unwrap();
            for ((w, &(x, y)), b) in want.iter().zip(&pts).zip(&batch) {
                let single = tf.stress_in(region, x, y, h).unwrap();
                for g in [single, *b] {
                    let (c2, s2) = ((2.0 * th).cos(), (2.0 * th).sin());
                    let d = (g.xz - (w.symmetric + w.asymmetric * c2))
                        .abs()
                        .max((g.yz - w.asymmetric * s2).abs())
                        .max((g.zz - w.normal * th.cos()).abs());
                    assert!(
                        d <= 1e-11 * peak,
                        "tangential {m:?} a/H {lam} {region:?} r/a {}: field {g:?} vs interface {w:?}: {d:.2e}",
                        w.rho
                    );
                    worst.1 = worst.1.max(d / peak);
                }
            }
        }
    }
    println!(
        "z = H vs the solvers' interface stresses: max diff {:.2e} (normal), {:.2e} (tangential) of the peak",
        worst.0, worst.1
    );
}

#[test]
fn surface_stresses_are_the_applied_tractions() {
    let mut worst = 0.0f64;
    for (m, lam) in stress_cases() {
        let (s, f) = normal_field(&m, lam, 3.0);
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let tf = StressField::new(&m, lam, &t.traction(), 3.0, FieldRule::default()).unwrap();
        let rho: Vec<f64> = (0..20).map(|k| 0.05 * k as f64).chain([1.2, 2.0]).collect();
        let shear = t.surface_shear(&rho);
        for (r, sh) in rho.iter().zip(&shear) {
            for th in [0.0f64, 1.1, 2.5] {
                let (x, y) = (r * th.cos(), r * th.sin());
                let g = f.stress(x, y, 0.0).unwrap();
                let p = s.pressure(*r);
                let d1 = (g.zz + p).abs().max(g.xz.abs()).max(g.yz.abs());
                // the tangential solver's surface shear: -q0 = symmetric, -q2 = asymmetric;
                // sigma_xz = -q_x = symmetric + asymmetric cos 2 theta
                let gt = tf.stress(x, y, 0.0).unwrap();
                let (c2, s2) = ((2.0 * th).cos(), (2.0 * th).sin());
                let d2 = (gt.xz - (sh.symmetric + sh.asymmetric * c2))
                    .abs()
                    .max((gt.yz - sh.asymmetric * s2).abs())
                    .max(gt.zz.abs());
                // the solvers' own Abel quadratures (n + 16 and n + 24 Gauss points; the
                // pressure from a separate Chebyshev series of G', which at a/H = 5 agrees with
                // the derivative of G's series to 1e-10) against the Copson route (which
                // equals an adaptive quadrature of the same data to 1e-13, test below):
                // measured 1.0e-10 (pressure, rigid base, a/H = 5) and 1.1e-8 (shear,
                // Gamma = 2, a/H = 20: n + 24 points for series of degree 130)
                assert!(
                    d1 < 1e-9 && d2 < 1e-7,
                    "{m:?} a/H {lam} r {r} th {th}: normal {g:?} vs p {p}; tangential {gt:?} vs {sh:?}"
                );
                worst = worst.max(d1).max(d2);
            }
        }
    }
    println!("surface stresses vs applied tractions: max abs diff {worst:.2e}");
}

#[test]
fn tractions_are_continuous_across_the_interface() {
    let mut worst = 0.0f64;
    for (m, lam) in stress_cases() {
        if m.is_rigid_substrate() {
            continue;
        }
        let (_, f) = normal_field(&m, lam, 3.0);
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let tf = StressField::new(
            &m,
            lam,
            &t.traction().plus(&f_traction(&m, lam)),
            3.0,
            FieldRule::default(),
        )
        .unwrap();
        for field in [&f, &tf] {
            for &(x, y) in &[(0.0, 0.0), (0.3, 0.2), (0.9, -0.5), (1.4, 0.7)] {
                let a = field.stress_in(Region::Coating, x, y, 1.0 / lam).unwrap();
                let b = field.stress_in(Region::Substrate, x, y, 1.0 / lam).unwrap();
                let d = (a.zz - b.zz)
                    .abs()
                    .max((a.xz - b.xz).abs())
                    .max((a.yz - b.yz).abs());
                // two routes (Copson + correction above, the whole Hankel sum below)
                assert!(
                    d < 1e-12 * a.max_abs().max(1.0),
                    "{m:?} a/H {lam}: {a:?} vs {b:?}"
                );
                worst = worst.max(d);
            }
        }
    }
    println!("traction jump across z = H: max {worst:.2e}");
}

fn f_traction(m: &CoatedHalfSpace, lam: f64) -> SurfaceTraction {
    solve_normal(m, lam, &Accuracy::default())
        .unwrap()
        .traction()
}

#[test]
fn fast_routes_equal_the_slow_twin() {
    let mut worst = 0.0f64;
    for (m, lam) in [
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 1.0),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 2.0),
        (CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap(), 5.0),
    ] {
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let traction = f_traction(&m, lam).plus(&t.traction().scaled(0.3));
        let f = StressField::new(&m, lam, &traction, 2.0, FieldRule::default()).unwrap();
        let h = 1.0 / lam;
        for &(x, y, z) in &[
            (0.2, 0.1, 0.3 * h),
            (0.8, -0.6, 0.9 * h),
            (1.3, 0.4, h),
            (0.5, 0.5, 1.5 * h + 0.1),
        ] {
            if m.is_rigid_substrate() && z > h {
                continue;
            }
            let fast = f.stress(x, y, z).unwrap();
            let batch = f.stresses_at_depth(f.region_of(z), z, &[(x, y)]).unwrap()[0];
            let slow = f.stress_direct(x, y, z).unwrap();
            for g in [fast, batch] {
                let d = g.max_difference(&slow);
                assert!(
                    d < 1e-11 * slow.max_abs(),
                    "{m:?} a/H {lam} ({x}, {y}, {z}): fast {g:?}\n slow {slow:?}\n {d:.2e}"
                );
                worst = worst.max(d / slow.max_abs());
            }
        }
    }
    println!("fast routes vs slow twin: max diff {worst:.2e} of the largest component");
}

/// $\partial_j\sigma_{ij}$ by fourth-order central differences of step `h`.
fn divergence(f: &StressField, x: f64, y: f64, z: f64, h: f64) -> [f64; 3] {
    let d = |dx: f64, dy: f64, dz: f64| -> Stress { f.stress(x + dx, y + dy, z + dz).unwrap() };
    let diff = |g: &dyn Fn(f64) -> Stress, comp: &dyn Fn(&Stress) -> f64| -> f64 {
        (-comp(&g(2.0 * h)) + 8.0 * comp(&g(h)) - 8.0 * comp(&g(-h)) + comp(&g(-2.0 * h)))
            / (12.0 * h)
    };
    let gx = |s: f64| d(s, 0.0, 0.0);
    let gy = |s: f64| d(0.0, s, 0.0);
    let gz = |s: f64| d(0.0, 0.0, s);
    [
        diff(&gx, &|s| s.xx) + diff(&gy, &|s| s.xy) + diff(&gz, &|s| s.xz),
        diff(&gx, &|s| s.xy) + diff(&gy, &|s| s.yy) + diff(&gz, &|s| s.yz),
        diff(&gx, &|s| s.xz) + diff(&gy, &|s| s.yz) + diff(&gz, &|s| s.zz),
    ]
}

#[test]
fn the_field_is_in_equilibrium() {
    // fourth-order differences with h = 1e-3: truncation ~ h^4 |sigma^(5)| and rounding
    // ~ 1e-15/h: 1e-9 of the stress scale (measured below)
    let mut worst = 0.0f64;
    for (m, lam) in [
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 1.0),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 2.0),
    ] {
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let traction = f_traction(&m, lam).plus(&t.traction().scaled(0.4));
        let f = StressField::new(&m, lam, &traction, 3.0, FieldRule::default()).unwrap();
        let h = 1.0 / lam;
        for &(x, y, z) in &[
            (0.3, 0.2, 0.4 * h),
            (0.9, -0.5, 0.7 * h),
            (1.2, 0.6, 0.5 * h),
            (0.4, 0.1, 1.6 * h),
        ] {
            if m.is_rigid_substrate() && z > h {
                continue;
            }
            let div = divergence(&f, x, y, z, 1e-3);
            let scale = f.stress(x, y, z).unwrap().max_abs();
            let d = div.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            assert!(
                d < 1e-8 * scale.max(1.0),
                "{m:?} a/H {lam} ({x}, {y}, {z}): div sigma = {div:?}"
            );
            worst = worst.max(d / scale.max(1.0));
        }
    }
    println!("equilibrium: max |div sigma| {worst:.2e} of the stress scale");
}

/// $\sum_k a_k P_k(u)$ and its derivative in $u$.
fn legendre_value(a: &[f64], u: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, u);
    let (mut d0, mut d1) = (0.0, 1.0);
    let (mut v, mut dv) = (a.first().copied().unwrap_or(0.0), 0.0);
    for (k, &c) in a.iter().enumerate().skip(1) {
        v += c * p1;
        dv += c * d1;
        let kf = k as f64;
        let p2 = ((2.0 * kf + 1.0) * u * p1 - kf * p0) / (kf + 1.0);
        let d2 = d0 + (2.0 * kf + 1.0) * p1;
        (p0, p1, d0, d1) = (p1, p2, d1, d2);
    }
    (v, dv)
}

/// the surface value of the zeroth-order Copson inversion of a spectrum made of centred
/// pieces: $c(t_1)/\sqrt{t_1^2-\rho^2} - \int_\rho^{t_1}(c' - s)/\sqrt{t^2-\rho^2}\,dt$ in
/// $t = \sqrt{\rho^2 + u^2}$ by composite 24-point Gauss on panels doubling from $u = \rho$
/// and at most 0.01 wide (the independent route to the surface traction from the same data).
fn abel_surface(spectrum: &coated_contact::fields::Spectrum, rho: f64) -> f64 {
    let mut total = 0.0;
    for p in &spectrum.pieces {
        assert!(p.is_centred());
        let t1 = p.hi;
        if rho >= t1 {
            continue;
        }
        let (c1, _) = legendre_value(&p.cos, 1.0);
        let f = |u: f64| {
            let t = (rho * rho + u * u).sqrt();
            let (_, dc) = legendre_value(&p.cos, t / t1);
            let (sv, _) = legendre_value(&p.sin, t / t1);
            (dc / t1 - sv) / t
        };
        let umax = (t1 * t1 - rho * rho).sqrt();
        let mut breaks = vec![0.0];
        let mut b = rho;
        while b < umax {
            breaks.push(b);
            b *= 2.0;
        }
        breaks.push(umax);
        let mut fine = vec![0.0];
        for w in breaks.windows(2) {
            let k = ((w[1] - w[0]) / 0.01).ceil().max(1.0) as usize;
            for i in 1..=k {
                fine.push(w[0] + (w[1] - w[0]) * i as f64 / k as f64);
            }
        }
        let q = coated_contact::quadrature::composite_rule(&fine, 24).integrate(f);
        total += c1 / umax - q;
    }
    total
}

#[test]
fn surface_stresses_are_the_abel_inversion_of_the_traction_data() {
    // sigma_zz = -p and, at theta = pi/4 (cos 2 theta = 0), sigma_xz = -q0
    let mut worst = 0.0f64;
    for (m, lam) in stress_cases() {
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let traction = s.traction().plus(&t.traction());
        let f = StressField::new(&m, lam, &traction, 2.0, FieldRule::default()).unwrap();
        let (p, q0, _) = traction.spectra();
        for k in 0..20 {
            let r = 0.05 * k as f64 + 0.01;
            let c = std::f64::consts::FRAC_1_SQRT_2;
            let g = f.stress(r * c, r * c, 0.0).unwrap();
            let (pw, qw) = (abel_surface(&p, r), abel_surface(&q0, r));
            let d = (g.zz + pw).abs().max((g.xz + qw).abs());
            // the double-exponential quadrature is asked for 1e-15; the two routes share
            // only the Legendre data: measured below
            assert!(
                d < 1e-12 * pw.abs().max(qw.abs()).max(1.0),
                "{m:?} a/H {lam} r {r}: {g:?} vs p {pw}, q0 {qw}"
            );
            worst = worst.max(d);
        }
    }
    println!("surface stresses vs composite-Gauss Abel quadrature of the traction data: max abs diff {worst:.2e}");
}

/// composite Gauss nodes and weights on [0, r_max]: panels of 0.125 up to 2, then growing by
/// 1.25 (the field is smooth below the surface; it decays like a power beyond the contact).
fn radial_rule(r_max: f64) -> coated_contact::quadrature::Rule {
    let mut breaks: Vec<f64> = (0..=16).map(|k| 0.125 * k as f64).collect();
    let mut w = 0.125;
    while *breaks.last().unwrap() < r_max {
        w *= 1.25;
        let next = (breaks.last().unwrap() + w).min(r_max);
        breaks.push(next);
    }
    coated_contact::quadrature::composite_rule(&breaks, 20)
}

#[test]
fn horizontal_planes_carry_the_load() {
    // int sigma_zz dA = -P_z = -pi (mean-pressure units) and int sigma_xz dA = -P_x = -pi
    // (units P_x/(pi a^2)) at every depth: the integral is taken to R = 40 and the rest from
    // the field's own power-law decay there, sigma ~ C r^-p with p from the values at R and
    // R/1.25 (5 for a half-space's sigma_zz; a coating makes sigma_zz decay more slowly at
    // shallow depth), tail = 2 pi sigma(R) R^2/(p - 2); the tail model's error is estimated by
    // the same fit at R/1.25 and R/1.5625 and allowed tenfold. On a rigid base the field
    // decays exponentially and the integral is exact; on an elastic substrate sigma_xz decays
    // like r^-3 (a tail of order z/R, which this fit cannot pin down to better than 1e-2):
    // its load is checked on the rigid base here and, for every pair, at the mode level
    // (`tests/fields_depth.rs`, slab equilibrium at beta -> 0).
    let mut worst = (0.0f64, 0.0f64);
    for (m, lam) in [
        (CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(), 1.0),
        (CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 2.0),
    ] {
        let h = 1.0 / lam;
        let s = solve_normal(m, lam, &Accuracy::default()).unwrap();
        let t = solve_tangential(m, lam, &Accuracy::default()).unwrap();
        let mut cases = vec![(Region::Coating, 0.3 * h), (Region::Coating, h)];
        if !m.is_rigid_substrate() {
            cases.push((Region::Substrate, h));
            cases.push((Region::Substrate, 2.0 * h));
        }
        let r_max = 40.0;
        let tractions = if m.is_rigid_substrate() {
            vec![(s.traction(), false), (t.traction(), true)]
        } else {
            vec![(s.traction(), false)]
        };
        for (traction, shear) in tractions {
            let f = StressField::new(&m, lam, &traction, r_max, FieldRule::default()).unwrap();
            let rule = radial_rule(r_max);
            for &(region, z) in &cases {
                let c = std::f64::consts::FRAC_1_SQRT_2;
                let mut radii = rule.nodes.clone();
                let far = [r_max / 1.5625, r_max / 1.25, r_max];
                radii.extend(far);
                let pts: Vec<(f64, f64)> = if shear {
                    // the theta average of sigma_xz: theta = pi/4 and 3 pi/4
                    radii
                        .iter()
                        .flat_map(|&r| [(r * c, r * c), (-r * c, r * c)])
                        .collect()
                } else {
                    radii.iter().map(|&r| (r, 0.0)).collect()
                };
                let st = f.stresses_at_depth(region, z, &pts).unwrap();
                let per_r: Vec<f64> = if shear {
                    st.chunks(2).map(|p| 0.5 * (p[0].xz + p[1].xz)).collect()
                } else {
                    st.iter().map(|p| p.zz).collect()
                };
                let n = rule.nodes.len();
                let inner: f64 = rule
                    .nodes
                    .iter()
                    .zip(&rule.weights)
                    .zip(&per_r)
                    .map(|((r, w), v)| 2.0 * std::f64::consts::PI * r * w * v)
                    .sum();
                let (s0, s1, s2) = (per_r[n], per_r[n + 1], per_r[n + 2]);
                let tail_from = |a: f64, b: f64, rb: f64| -> f64 {
                    // sigma(b)/sigma(a) = 1.25^-p
                    // below the sums' rounding (1e-16 of their size) times R^2: no tail
                    if (b * rb * rb).abs() < 1e-10 || a.signum() != b.signum() {
                        return 0.0;
                    }
                    let p = (a / b).ln() / 1.25f64.ln();
                    assert!(p > 2.5, "decay too slow to integrate: p = {p}");
                    2.0 * std::f64::consts::PI * b * rb * rb / (p - 2.0)
                        * (r_max / rb).powf(2.0 - p)
                };
                let tail = tail_from(s1, s2, r_max);
                let tail_check = tail_from(s0, s1, r_max / 1.25);
                let total = inner + tail;
                let d = (total + std::f64::consts::PI).abs() / std::f64::consts::PI;
                let model = (tail - tail_check).abs() / std::f64::consts::PI;
                println!(
                    "Gamma {} a/H {lam} {region:?} z {z}: {} integral {inner:.10} + tail {tail:.3e} = {total:.10} (-pi: rel {d:.1e}; tail model {model:.1e})",
                    m.mu_ratio,
                    if shear { "sigma_xz" } else { "sigma_zz" }
                );
                assert!(d < 10.0 * model + 1e-10, "load not carried: rel {d:.1e}");
                if shear {
                    worst.1 = worst.1.max(d);
                } else {
                    worst.0 = worst.0.max(d);
                }
            }
        }
    }
    println!(
        "plane integrals vs the load: max rel {:.1e} (normal), {:.1e} (shear)",
        worst.0, worst.1
    );
}

#[test]
fn maps_are_the_pointwise_field_and_write_svg_and_csv() {
    use coated_contact::fields::{map, Quantity};
    let m = CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap();
    let (_, f) = normal_field(&m, 2.0, 2.0);
    let mp = map(&f, Quantity::VonMises, (0.0, 2.0), (0.0, 1.5), 21, 16).unwrap();
    let mut worst = 0.0f64;
    for (z, row) in mp.depths.iter().zip(&mp.values) {
        for (x, v) in mp.xs.iter().zip(row) {
            let s = f.stress(*x, 0.0, *z).unwrap();
            worst = worst.max((coated_contact::fields::von_mises(&s) - v).abs());
        }
    }
    println!("map vs pointwise von Mises: max abs diff {worst:.1e}");
    // Poisson tables vs Bessel sums: both converged to rounding of the sums
    assert!(worst < 1e-12);
    assert_eq!(mp.interface, Some(0.5));
    let dir = std::env::temp_dir().join("coated_contact_fields_map_test");
    let (svg, csv) = (dir.join("vm.svg"), dir.join("vm.csv"));
    coated_contact::plot::write_heat_map(&mp, "von Mises, Gamma 2, a/H 2", &svg, &csv).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 1 + 21 * 16);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    std::fs::remove_dir_all(&dir).ok();
    // refused: a rigid base has no substrate to map
    let (_, rigid) = normal_field(&CoatedHalfSpace::rigid_substrate(0.3).unwrap(), 2.0, 2.0);
    assert!(map(&rigid, Quantity::VonMises, (0.0, 2.0), (0.0, 1.0), 4, 4).is_err());
}
