//! interface stresses under normal load: for a homogeneous pair the "interface" at z = H is
//! a plane inside a half-space, where Huber's closed-form Hertz stresses hold.

use coated_contact::limits::hertz::huber_stresses;
use coated_contact::normal::{solve_normal, NormalOptions};
use coated_contact::Materials;

#[test]
fn homogeneous_interface_stresses_are_hubers() {
    let m = Materials::homogeneous(0.3).unwrap();
    let mut worst = 0.0f64;
    for lam in [0.5, 1.0, 2.0, 5.0] {
        let s = solve_normal(&m, lam, &NormalOptions::default()).unwrap();
        let rho: Vec<f64> = (0..=30).map(|k| 0.1 * k as f64).collect();
        let got = s.interface_stresses(&rho);
        for g in &got {
            // Huber is over p0 = 1.5 x mean pressure
            let (zz, rz) = huber_stresses(g.rho, 1.0 / lam);
            let (zz, rz) = (1.5 * zz, 1.5 * rz);
            let d = (g.normal - zz).abs().max((g.shear - rz).abs());
            assert!(
                d < 1e-9,
                "a/H {lam} r/a {}: ({}, {}) vs Huber ({zz}, {rz})",
                g.rho,
                g.normal,
                g.shear
            );
            worst = worst.max(d);
        }
    }
    println!("max abs difference from Huber: {worst:.2e} (mean-pressure units)");
}
