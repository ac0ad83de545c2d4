//! indentation curves and fitting a coating to one: the curve agrees with point-by-point load
//! control and lies between the Hertz bounds, the fit recovers a synthetic modulus, its
//! standard error is the scatter of noisy fits, and bad data is refused with its line.

use coated_contact::fit::{fit, loads_at_depths, parse_curve, Unknown};
use coated_contact::scene::indent::indentation_curve;
use coated_contact::scene::{parse_scene, solve_scene, Scene};

const INDENTER: &str = "[body1]\nradius = 10e-6\nrigid = true\n[body2]\nflat = true\n\
youngs_modulus = 130e9\npoisson_ratio = 0.28\n[body2.coating]\nthickness = 0.5e-6\n\
youngs_modulus = 150e9\npoisson_ratio = 0.2\n[load]\nnormal = 1e-3\n";

fn scene(text: &str) -> Scene {
    parse_scene(text).unwrap_or_else(|e| panic!("{e}"))
}

/// the curve's points are the scene's own load control at each load (to 1e-10: both solve
/// the load relation to 1e-13 in ln a, at the normal solves' 1e-8, from other starts), they
/// grow with the load, and a coating stiffer than its substrate puts the curve between the
/// all-substrate and the all-coating Hertz curves.
#[test]
fn the_curve_is_load_control_point_by_point_and_lies_between_the_hertz_bounds() {
    let s = scene(INDENTER);
    let loads: Vec<f64> = (1..=20).map(|k| 0.25e-3 * k as f64).collect();
    let c = indentation_curve(&s, &loads, None).unwrap();
    assert_eq!(c.curve.len(), 20);
    let (soft, stiff) = (
        c.hertz_substrate.as_ref().unwrap(),
        c.hertz_coating.as_ref().unwrap(),
    );
    for (k, p) in c.curve.iter().enumerate() {
        assert!((p.load - loads[k]).abs() < 1e-12 * loads[k]);
        let one = solve_scene(
            &scene(&INDENTER.replace("normal = 1e-3", &format!("normal = {:e}", loads[k]))),
            &std::env::temp_dir(),
            "i",
        )
        .unwrap();
        for (x, y) in [
            (p.approach, one.approach),
            (p.contact_radius, one.contact_radius),
        ] {
            assert!((x - y).abs() < 1e-10 * y, "load {}: {x} vs {y}", loads[k]);
        }
        // the stiffer coating indents less than the substrate alone, more than the coating
        assert!(
            p.approach < soft[k] && p.approach > stiff[k],
            "{} {} {}",
            p.approach,
            soft[k],
            stiff[k]
        );
        if k > 0 {
            assert!(p.approach > c.curve[k - 1].approach);
        }
    }
}

fn synthetic(s: &Scene, depths: &[f64]) -> Vec<(f64, f64)> {
    depths
        .iter()
        .copied()
        .zip(loads_at_depths(s, depths).unwrap())
        .collect()
}

fn depths() -> Vec<f64> {
    (1..=10).map(|k| 2e-9 * k as f64).collect()
}

/// without noise the fit returns the modulus the curve was made with (1e-6 asked; the load
/// relation is solved to 1e-10, so the recovery is limited by that and by the fit's xtol),
/// from a start 30 % off; the thickness and the substrate modulus likewise.
#[test]
fn the_fit_recovers_a_synthetic_coating() {
    let truth = scene(INDENTER);
    let data = synthetic(&truth, &depths());
    for (path, start) in [
        (
            "body2.coating.youngs_modulus",
            "youngs_modulus = 105e9\npoisson_ratio = 0.2",
        ),
        ("body2.coating.thickness", "thickness = 0.7e-6"),
        (
            "body2.youngs_modulus",
            "youngs_modulus = 100e9\npoisson_ratio = 0.28",
        ),
    ] {
        let from = INDENTER.replacen(
            if path.contains("thickness") {
                "thickness = 0.5e-6"
            } else if path.contains("coating") {
                "youngs_modulus = 150e9\npoisson_ratio = 0.2"
            } else {
                "youngs_modulus = 130e9\npoisson_ratio = 0.28"
            },
            start,
            1,
        );
        let s = scene(&from);
        let u = Unknown::parse(path, &s).unwrap();
        let r = fit(&s, &u, &data, None).unwrap();
        let want = u.value(&truth).unwrap();
        let rel = (r.value - want).abs() / want;
        println!(
            "{path}: {} vs {want} (rel {rel:.1e}), {} evaluations",
            r.value, r.evaluations
        );
        assert!(rel < 1e-6, "{path}: {} vs {want}", r.value);
        assert!(r.points == 10 && r.residual_rms < 1e-9 * data[9].1);
    }
}

/// 1 % Gaussian noise on the loads, 200 fits: the reported 1-sigma error agrees with the
/// scatter of the fitted values within 30 % (the scatter of a 200-sample standard deviation
/// is itself 5 %), and the values centre on the truth (within 3 standard errors of the mean).
#[test]
fn the_standard_error_is_the_scatter_of_noisy_fits() {
    let truth = scene(INDENTER);
    let clean = synthetic(&truth, &depths());
    let start = scene(&INDENTER.replace("youngs_modulus = 150e9", "youngs_modulus = 140e9"));
    let u = Unknown::parse("body2.coating.youngs_modulus", &start).unwrap();
    // a fixed-seed generator (xorshift) and Box-Muller
    let mut state = 0x9E3779B97F4A7C15u64;
    let mut uniform = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut values, mut errors) = (Vec::new(), Vec::new());
    for _ in 0..200 {
        let noisy: Vec<(f64, f64)> = clean
            .iter()
            .map(|&(d, p)| {
                let (u1, u2) = (uniform().max(1e-300), uniform());
                let g = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
                (d, p * (1.0 + 0.01 * g))
            })
            .collect();
        // a noisy curve may be non-monotone; the fit itself needs no monotone data
        let r = fit(&start, &u, &noisy, None).unwrap();
        values.push(r.value);
        errors.push(r.std_error);
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let scatter = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let reported = errors.iter().sum::<f64>() / n;
    println!("scatter {scatter:.4e}, mean reported std_error {reported:.4e}, mean {mean:.6e}");
    assert!(
        (reported / scatter - 1.0).abs() < 0.3,
        "{reported} vs {scatter}"
    );
    assert!((mean - 150e9).abs() < 3.0 * scatter / n.sqrt(), "{mean}");
}

/// every kind of bad data is refused, naming the line (the header is line 1).
#[test]
fn bad_data_is_refused_with_its_line() {
    let cases = [
        ("depth,load\n1e-9,1e-4\n2e-9,2e-4\n", "at least 3"),
        ("depth,load\n1e-9,1e-4\n-2e-9,2e-4\n3e-9,3e-4\n", "line 3"),
        ("depth,load\n1e-9,1e-4\n2e-9,nan\n3e-9,3e-4\n", "line 3"),
        ("depth,load\n1e-9,3e-4\n2e-9,2e-4\n3e-9,4e-4\n", "line 3"),
        ("depth,load\n1e-9,1e-4\n2e-9,abc\n3e-9,4e-4\n", "line 3"),
        ("x,y\n1,2\n", "depth"),
        ("", "depth"),
    ];
    for (text, needle) in cases {
        let e = parse_curve(text).unwrap_err().to_string();
        assert!(
            e.contains(needle) && e.contains("expected"),
            "{text:?}: {e}"
        );
    }
    assert_eq!(
        parse_curve("load,depth,t\n1,3,0\n2,4,0\n3,5,0\n")
            .unwrap()
            .len(),
        3
    );
    let s = scene(INDENTER);
    for bad in [
        "body3.coating.thickness",
        "coating.thickness",
        "body1.coating.thickness",
        "body2.poisson_ratio",
    ] {
        assert!(Unknown::parse(bad, &s).is_err(), "{bad}");
    }
}
