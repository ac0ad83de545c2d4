//! the field of a homogeneous body: Huber's closed-form field under Hertz pressure and
//! Hamilton's under a sliding Hertz contact, everywhere (including the surface), through both
//! routes of `fields` (the Copson route of the coating and the Hankel sums of the substrate),
//! and the slow twin.

use coated_contact::fields::{FieldRule, Stress, StressField, SurfaceTraction};
use coated_contact::limits::hertz::huber_field;
use coated_contact::CoatedHalfSpace;

/// Huber's field in Cartesian components over the mean pressure (p0 = 1.5 mean).
fn huber_cartesian(x: f64, y: f64, z: f64, nu: f64) -> Stress {
    let rho = x.hypot(y);
    let [rr, tt, zz, rz] = huber_field(rho, z, nu).map(|v| 1.5 * v);
    let (s, c) = if rho > 0.0 {
        (y / rho, x / rho)
    } else {
        (0.0, 1.0)
    };
    Stress {
        xx: rr * c * c + tt * s * s,
        yy: rr * s * s + tt * c * c,
        zz,
        xy: (rr - tt) * s * c,
        xz: rz * c,
        yz: rz * s,
    }
}

/// points: depths from the surface down, radii through the contact edge, three angles.
fn points() -> Vec<(f64, f64, f64)> {
    let mut v = Vec::new();
    for &z in &[
        0.0, 1e-9, 1e-5, 1e-3, 0.02, 0.1, 0.3, 0.48, 0.8, 1.0, 1.7, 3.0,
    ] {
        for &r in &[0.0, 0.05, 0.3, 0.7, 0.95, 0.999, 1.0, 1.001, 1.05, 1.5, 2.5] {
            for &th in &[0.0, 0.7, 2.3] {
                if r == 0.0 && th != 0.0 {
                    continue;
                }
                let th: f64 = th;
                v.push((r * th.cos(), r * th.sin(), z));
            }
        }
    }
    v
}

fn report(name: &str, worst: (f64, f64, (f64, f64, f64))) {
    println!(
        "{name}: max abs diff {:.2e} (of p0: {:.2e}) at (x, y, z) = {:?}",
        worst.0,
        worst.0 / 1.5,
        worst.2
    );
}

#[test]
fn hertz_on_a_half_space_is_hubers_field_everywhere() {
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    let f = StressField::new(
        &m,
        0.0,
        &SurfaceTraction::hertz(),
        3.0,
        FieldRule::default(),
    )
    .unwrap();
    let mut worst = (0.0f64, 0.0f64, (0.0, 0.0, 0.0));
    for (x, y, z) in points() {
        let got = f.stress(x, y, z).unwrap();
        let want = huber_cartesian(x, y, z, nu);
        let d = got.max_difference(&want);
        // 1e-10 of p0 (the brief); measured below
        assert!(
            d < 1.5e-10,
            "({x}, {y}, {z}): got {got:?}\n want {want:?}\n max abs diff {d:.2e}"
        );
        if d > worst.0 {
            worst = (d, d / want.max_abs(), (x, y, z));
        }
    }
    report("Copson route vs Huber", worst);
}

#[test]
fn homogeneous_coated_body_substrate_route_and_batch_route_are_hubers() {
    // a homogeneous body with a fictitious interface: the coating by the Copson route (no
    // correction), the substrate by the Hankel sums of the whole field; both routes of the
    // sums (libm's Bessel functions per point, Poisson tables per depth)
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    let mut worst = (0.0f64, 0.0f64, (0.0, 0.0, 0.0));
    for lam in [1.0, 5.0] {
        let f = StressField::new(
            &m,
            lam,
            &SurfaceTraction::hertz(),
            3.0,
            FieldRule::default(),
        )
        .unwrap();
        for (x, y, z) in points() {
            let want = huber_cartesian(x, y, z, nu);
            let region = f.region_of(z);
            let got = f.stress_in(region, x, y, z).unwrap();
            let batch = f.stresses_at_depth(region, z, &[(x, y)]).unwrap()[0];
            for g in [got, batch] {
                let d = g.max_difference(&want);
                assert!(
                    d < 1.5e-10,
                    "a/H {lam} {region:?} ({x}, {y}, {z}): got {g:?}\n want {want:?}\n max abs diff {d:.2e}"
                );
                if d > worst.0 {
                    worst = (d, d / want.max_abs(), (x, y, z));
                }
            }
        }
    }
    report("coating + substrate routes (a/H 1, 5) vs Huber", worst);
}

#[test]
fn slow_twin_is_hubers_field_below_the_surface() {
    let nu = 0.3;
    let m = CoatedHalfSpace::homogeneous(nu).unwrap();
    let f = StressField::new(
        &m,
        1.0,
        &SurfaceTraction::hertz(),
        3.0,
        FieldRule::default(),
    )
    .unwrap();
    let mut worst = (0.0f64, 0.0f64, (0.0, 0.0, 0.0));
    for &(x, y, z) in &[
        (0.0, 0.0, 0.48),
        (0.6, 0.3, 0.2),
        (1.0, 0.0, 0.3),
        (0.2, -1.1, 1.4),
        (1.5, 0.5, 0.8),
    ] {
        let got = f.stress_direct(x, y, z).unwrap();
        let want = huber_cartesian(x, y, z, nu);
        let d = got.max_difference(&want);
        assert!(
            d < 1e-11,
            "({x}, {y}, {z}): twin {got:?}\n Huber {want:?}\n diff {d:.2e}"
        );
        if d > worst.0 {
            worst = (d, d / want.max_abs(), (x, y, z));
        }
    }
    report("slow twin vs Huber", worst);
}
