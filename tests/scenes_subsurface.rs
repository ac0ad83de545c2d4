//! the stresses inside a scene's bodies (`yield_strength`, `[output] subsurface`, the
//! `solve --json` keys): homogeneous pairs against Hertz and Huber's closed forms (values,
//! locations, first yield), coated pairs against the dimensionless indicators at the scene's
//! a/H, the keys present and absent, the maps written, bad values refused.

use std::f64::consts::PI;

use coated_contact::fields::{indicators, IndicatorOptions};
use coated_contact::normal::solve_normal;
use coated_contact::scene::{parse_scene, solve_scene, Scene};
use coated_contact::{Accuracy, CoatedHalfSpace};
use serde_json::Value;

fn scene(text: &str) -> Scene {
    parse_scene(text).unwrap_or_else(|e| panic!("{e}"))
}

fn tmp(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cc-subsurface-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn json(s: &Scene, tag: &str) -> Value {
    let r = solve_scene(s, &tmp(tag), "t").unwrap_or_else(|e| panic!("{e}"));
    serde_json::to_value(&r).unwrap()
}

fn num(j: &Value, key: &str) -> f64 {
    j[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing or not a number in {j}"))
}

fn vec3(j: &Value, key: &str) -> Vec<f64> {
    j[key]
        .as_array()
        .unwrap_or_else(|| panic!("{key} missing"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

/// Huber's field on the axis over $p_0$ at depth $\zeta = z/a$ (Johnson, eq. 3.45):
/// $\sigma_z = -1/(1+\zeta^2)$, $\sigma_r = -(1+\nu)(1-\zeta\arctan(1/\zeta)) + 1/(2(1+\zeta^2))$;
/// the von Mises stress there is $|\sigma_r - \sigma_z|$. Written here, not taken from the
/// library.
fn axis_von_mises(nu: f64, zeta: f64) -> f64 {
    let sz = -1.0 / (1.0 + zeta * zeta);
    let sr = -(1.0 + nu) * (1.0 - zeta * (1.0 / zeta).atan()) + 0.5 / (1.0 + zeta * zeta);
    (sr - sz).abs()
}

/// its maximum over $\zeta$ by golden section (to $10^{-12}$ in $\zeta$): (value, depth).
fn axis_max(nu: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (0.1, 1.5);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    while hi - lo > 1e-12 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if axis_von_mises(nu, x1) > axis_von_mises(nu, x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let z = 0.5 * (lo + hi);
    (axis_von_mises(nu, z), z)
}

const E: f64 = 210e9;
const NU: f64 = 0.3;
const RADIUS: f64 = 0.01;
const LOAD: f64 = 100.0;
const YIELD: f64 = 1.2e9;

/// two identical homogeneous steel spheres as a pair, each with a yield strength.
fn homogeneous_pair() -> String {
    format!(
        "[body1]\nradius = {RADIUS}\nyoungs_modulus = {E}\npoisson_ratio = {NU}\n\
         yield_strength = {YIELD}\n[body2]\nradius = {RADIUS}\nyoungs_modulus = {E}\n\
         poisson_ratio = {NU}\nyield_strength = {YIELD}\n[load]\nnormal = {LOAD}\n"
    )
}

/// Hertz for the pair at load `p`: (a, p0), $E^* = E/(2(1-\nu^2))$, $R$ = radius/2.
fn hertz(p: f64) -> (f64, f64) {
    let e_star = E / (2.0 * (1.0 - NU * NU));
    let r = RADIUS / 2.0;
    let a = (3.0 * p * r / (4.0 * e_star)).cbrt();
    (a, 3.0 * p / (2.0 * PI * a * a))
}

#[test]
fn huber_classical_maxima() {
    // the literature's 0.62 p0 at z = 0.48a (Johnson, fig. 3.9), to the digits it prints
    let (v, z) = axis_max(NU);
    assert!(
        (v - 0.62).abs() < 5e-3 && (z - 0.48).abs() < 5e-3,
        "{v} {z}"
    );
}

#[test]
fn homogeneous_pair_matches_huber_through_the_scene() {
    let j = json(&scene(&homogeneous_pair()), "huber");
    let (a, p0) = hertz(LOAD);
    let (k, zk) = axis_max(NU);
    // the scene's contact radius is Hertz's to its tolerance (1e-8 relative by default)
    assert!((num(&j, "contact_radius") / a - 1.0).abs() < 1e-8);
    assert_eq!(j["subsurface_body"], "both");
    // a homogeneous body's maxima are its `_substrate` keys; no coating, no interface
    for absent in [
        "max_von_mises_coating",
        "max_tension_coating",
        "interface_max_shear",
        "interface_center_normal",
    ] {
        assert!(j.get(absent).is_none(), "{absent} present: {j}");
    }
    let vm = num(&j, "max_von_mises_substrate");
    // value: the search's error estimate plus the contact radius' 1e-8 (p0 ~ a)
    let est = num(&j, "subsurface_error_estimate");
    assert!(est.is_finite() && est < 1e-6 * vm, "{est}");
    let tol = 3e-8 * vm + est;
    assert!(
        (vm - k * p0).abs() < tol,
        "{vm} vs {}: {:e}",
        k * p0,
        vm / (k * p0) - 1.0
    );
    // location: on the axis at z = 0.4805a; a flat maximum locates to the square root of the
    // value's accuracy, 1e-4 a is ample
    let at = vec3(&j, "max_von_mises_substrate_at");
    assert!(
        at[0].hypot(at[1]) < 1e-4 * a && (at[2] - zk * a).abs() < 1e-4 * a,
        "{at:?}"
    );
    // the largest tension: the surface radial stress (1 - 2 nu) p0 / 3 at r = a
    let t = num(&j, "max_tension_substrate");
    assert!((t - (1.0 - 2.0 * NU) * p0 / 3.0).abs() < tol, "{t}");
    let at = vec3(&j, "max_tension_substrate_at");
    assert!(
        (at[0].hypot(at[1]) - a).abs() < 1e-6 * a && at[2].abs() < 1e-9 * a,
        "{at:?}"
    );
    // the margin: the yield strength over the largest von Mises at the given load
    let m = num(&j, "yield_margin");
    assert!((m - YIELD / (k * p0)).abs() < 1e-7 * m, "{m}");
    assert_eq!(j["yield_margin_in"], "substrate");
}

#[test]
fn first_yield_load_matches_hertz() {
    let j = json(&scene(&homogeneous_pair()), "yield");
    let (k, _) = axis_max(NU);
    // von Mises k p0 = Y: p0 = Y/k, a = pi p0 R/(2 E*), P = 2 pi a^2 p0 / 3
    let e_star = E / (2.0 * (1.0 - NU * NU));
    let p0 = YIELD / k;
    let a = PI * p0 * (RADIUS / 2.0) / (2.0 * e_star);
    let p_y = 2.0 * PI * a * a * p0 / 3.0;
    let got = num(&j, "first_yield_load");
    // Brent to 1e-10 in ln a (3e-10 in P) and the maximum's 1e-8: 1e-7 relative
    assert!((got / p_y - 1.0).abs() < 1e-7, "{got} vs {p_y}");
    assert_eq!(j["first_yield_in"], "substrate");
    // the margin and the first-yield load agree: margin^3 = P_Y / P for Hertz
    let m = num(&j, "yield_margin");
    assert!(
        (m.powi(3) - got / LOAD).abs() < 1e-6 * m.powi(3),
        "{m} {got}"
    );
}

const COATED: &str = r#"
[bodies]
sphere_radius = 0.01
[coating]
thickness = 20e-6
youngs_modulus = 400e9
poisson_ratio = 0.25
yield_strength = 4e9
[substrate]
youngs_modulus = 210e9
poisson_ratio = 0.3
yield_strength = 1.5e9
[load]
normal = 50.0
[output]
subsurface = true
"#;

#[test]
fn coated_scene_keys_equal_the_indicators_at_its_a_over_h() {
    let s = scene(COATED);
    let dir = tmp("coated");
    let r = solve_scene(&s, &dir, "c").unwrap();
    let j = serde_json::to_value(&r).unwrap();
    let a = r.contact_radius;
    let lam = r.a_over_h.unwrap();
    let pm = 50.0 / (PI * a * a);
    // the same case through the library: Gamma = mu1/mu0 from E and nu
    let g = (400e9 / 2.5) / (210e9 / 2.6);
    let m = CoatedHalfSpace::new(g, 0.25, 0.3).unwrap();
    let sol = solve_normal(m, lam, &Accuracy::with_tolerance(1e-10)).unwrap();
    let ind = indicators(&m, lam, &sol.traction(), &IndicatorOptions::default()).unwrap();
    // the scene's solve is to 1e-8 relative; its error estimate adds the search's
    let est = num(&j, "subsurface_error_estimate");
    let close = |key: &str, want: f64| {
        let v = num(&j, key);
        assert!(
            (v - want).abs() < 2e-8 * want.abs() + est,
            "{key}: {v} vs {want}"
        );
    };
    close("max_von_mises_coating", ind.coating_von_mises.value * pm);
    close("max_tension_coating", ind.coating_max_principal.value * pm);
    close(
        "max_von_mises_substrate",
        ind.substrate_von_mises.unwrap().value * pm,
    );
    close(
        "max_tension_substrate",
        ind.substrate_max_principal.unwrap().value * pm,
    );
    close(
        "interface_max_shear",
        ind.interface_shear.unwrap().value * pm,
    );
    close(
        "interface_center_normal",
        ind.interface_normal_at_centre.unwrap().0 * pm,
    );
    // positions in m: z into the body (the coating's von Mises peak at or above z = H)
    let at = vec3(&j, "max_von_mises_coating_at");
    let e = ind.coating_von_mises;
    assert!((at[2] - e.depth * a).abs() < 1e-6 * a && (at[0] - e.x * a).abs() < 1e-6 * a);
    assert!(at[2] >= 0.0 && at[2] <= 20e-6 * (1.0 + 1e-12));
    let at = vec3(&j, "max_von_mises_substrate_at");
    assert!(at[2] >= 20e-6, "{at:?}");
    assert_eq!(vec3(&j, "interface_max_shear_at").len(), 2);
    // margins: each layer's strength over its own peak, the smaller reported
    let mc = 4e9 / num(&j, "max_von_mises_coating");
    let ms = 1.5e9 / num(&j, "max_von_mises_substrate");
    assert!((num(&j, "yield_margin") - mc.min(ms)).abs() < 1e-12 * mc.min(ms));
    assert_eq!(
        j["yield_margin_in"],
        if mc < ms { "coating" } else { "substrate" }
    );
    // first yield: above the load when the margin exceeds 1, in a named layer
    let py = num(&j, "first_yield_load");
    assert!((py > 50.0) == (mc.min(ms) > 1.0), "{py}");
    assert!(j["first_yield_in"] == "coating" || j["first_yield_in"] == "substrate");
    // the maps: SVG + CSV of von Mises and the largest principal stress, no temporary left
    let files: Vec<&str> = j["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert_eq!(files.len(), 4, "{files:?}");
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        assert!(!text.is_empty());
        if f.ends_with(".csv") {
            let mut lines = text.lines();
            assert_eq!(lines.next().unwrap().split(',').count(), 3);
            assert!(lines.all(|l| l.split(',').all(|v| v.parse::<f64>().unwrap().is_finite())));
        }
    }
    for e in std::fs::read_dir(&dir).unwrap() {
        let n = e.unwrap().file_name().into_string().unwrap();
        assert!(!n.ends_with(".tmp"), "{n}");
    }
    // the report shows the values in the scaling units too
    let text = coated_contact::scene::report(&s, &r);
    assert!(
        text.contains("p_m") && text.contains("first yield"),
        "{text}"
    );
}

#[test]
fn rigid_substrate_has_no_substrate_keys() {
    let s = scene(
        "[bodies]\nsphere_radius = 0.01\n[coating]\nthickness = 50e-6\nyoungs_modulus = 5e9\n\
         poisson_ratio = 0.4\nyield_strength = 60e6\n[substrate]\nrigid = true\n[load]\nnormal = 5.0\n",
    );
    let j = json(&s, "rigid");
    for key in [
        "max_von_mises_coating",
        "max_tension_coating",
        "interface_max_shear",
    ] {
        assert!(num(&j, key).is_finite(), "{key}");
    }
    for key in ["max_von_mises_substrate", "max_tension_substrate"] {
        assert!(j.get(key).is_none(), "{key} present for a rigid substrate");
    }
    assert_eq!(j["first_yield_in"], "coating");
}

#[test]
fn pair_bodies_take_yield_strengths() {
    // a ball on a coated flat: [body1], [body2] and [body2.coating]
    let s = scene(
        "[body1]\nradius = 0.003\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n\
         yield_strength = 2e9\n[body2]\nflat = true\nyoungs_modulus = 205e9\npoisson_ratio = 0.29\n\
         yield_strength = 1e9\n[body2.coating]\nthickness = 2e-6\nyoungs_modulus = 450e9\n\
         poisson_ratio = 0.25\nyield_strength = 3e9\n[load]\nnormal = 2.0\n",
    );
    let j = json(&s, "pair");
    assert_eq!(j["subsurface_body"], "body2");
    let bodies = j["subsurface_bodies"].as_array().unwrap();
    assert_eq!(bodies.len(), 2);
    assert!(bodies[0].get("max_von_mises_coating").is_none());
    assert!(num(&bodies[0], "max_von_mises_substrate") > 0.0);
    assert!(num(&bodies[1], "max_von_mises_coating") > 0.0);
    let m = num(&j, "yield_margin");
    let smallest = bodies
        .iter()
        .map(|b| num(b, "yield_margin"))
        .fold(f64::INFINITY, f64::min);
    assert_eq!(m, smallest);
}

#[test]
fn bad_yield_strengths_are_refused_by_name() {
    for (section, text, want) in [
        ("coating", "yield_strength = -1.0", "coating.yield_strength"),
        ("coating", "yield_strength = 0.0", "coating.yield_strength"),
        (
            "substrate",
            "yield_strength = inf",
            "substrate.yield_strength",
        ),
    ] {
        let s = COATED
            .replace("yield_strength = 4e9\n", "")
            .replace("yield_strength = 1.5e9\n", "")
            .replace(&format!("[{section}]\n"), &format!("[{section}]\n{text}\n"));
        let e = parse_scene(&s).unwrap_err().to_string();
        assert!(e.contains(want) && e.contains("> 0"), "{e}");
    }
    let e = parse_scene(
        "[bodies]\nsphere_radius = 0.01\n[coating]\nthickness = 50e-6\nyoungs_modulus = 5e9\n\
         poisson_ratio = 0.4\n[substrate]\nrigid = true\nyield_strength = 1e9\n[load]\nnormal = 5.0\n",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("substrate.yield_strength") && e.contains("rigid"),
        "{e}"
    );
    // a coating of no thickness has no strength of its own
    let e = parse_scene(&COATED.replace("thickness = 20e-6", "thickness = 0.0"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("coating.yield_strength") && e.contains("thickness 0"),
        "{e}"
    );
}
