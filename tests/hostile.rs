//! hostile input: a table of cases, each with its expected outcome (solved with finite
//! output, or refused naming the field), each run as the real binary under a watchdog that
//! fails the test on a hang (a minute; the refusals are meant to be instant, so this is a hang
//! detector, not a speed assertion). Numbers (NaN, inf, huge, tiny, negative zero), ranges,
//! scene types and structure, files (empty, huge, a directory, missing, an unwritable output),
//! and the thin, stiff and soft extremes.

use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// what a case must end in.
#[derive(Debug, Clone, Copy)]
enum Expect {
    /// exit 0, no NaN or inf on stdout.
    Solved,
    /// exit 2, stderr names this (the field or the reason), no panic.
    Refused(&'static str),
}

const WATCHDOG: Duration = Duration::from_secs(60);

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("coated-contact-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// runs the binary with `args`, killing it (and failing) after [`WATCHDOG`].
fn run(args: &[String]) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_coated-contact"))
        .args(args)
        .current_dir(dir())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary starts");
    let start = Instant::now();
    // drain the pipes on threads so a large output cannot block the child
    let mut so = child.stdout.take().expect("piped");
    let mut se = child.stderr.take().expect("piped");
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = so.read_to_string(&mut s);
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = se.read_to_string(&mut s);
        s
    });
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        if start.elapsed() > WATCHDOG {
            let _ = child.kill();
            panic!("hang: {args:?} still running after {WATCHDOG:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    (
        status.code().unwrap_or(-1),
        out.join().unwrap_or_default(),
        err.join().unwrap_or_default(),
    )
}

fn check(name: &str, args: Vec<String>, expect: Expect) {
    let (code, out, err) = run(&args);
    assert!(!err.contains("panicked"), "{name}: panic: {err}");
    match expect {
        Expect::Solved => {
            assert_eq!(code, 0, "{name}: exit {code}: {err}");
            let lower = out.to_ascii_lowercase();
            assert!(
                !lower.contains("nan") && !lower.contains(" inf") && !lower.contains(": inf"),
                "{name}: non-finite output: {out}"
            );
        }
        Expect::Refused(needle) => {
            assert_eq!(code, 2, "{name}: exit {code}, stdout {out}");
            assert!(err.contains(needle), "{name}: '{needle}' not in: {err}");
            assert!(
                !err.to_ascii_lowercase().contains("nan "),
                "{name}: NaN in the message: {err}"
            );
        }
    }
}

fn coefficients(extra: &[&str]) -> Vec<String> {
    let mut a: Vec<String> = [
        "coefficients",
        "--mu-ratio",
        "2",
        "--nu1",
        "0.3",
        "--nu0",
        "0.28",
        "--a-over-h",
        "1",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    // later options override earlier ones: replace a given option's value
    let mut i = 0;
    while i < extra.len() {
        let (k, v) = (extra[i], extra.get(i + 1).copied());
        if let Some(p) = a.iter().position(|x| x == k) {
            if let Some(v) = v.filter(|v| !v.starts_with("--") || v.parse::<f64>().is_ok()) {
                a[p + 1] = v.to_string();
                i += 2;
                continue;
            }
        }
        a.push(k.to_string());
        i += 1;
    }
    a
}

/// the option values a user can mistype, and the extremes that must be solved or refused.
#[test]
fn hostile_query_values() {
    use Expect::*;
    let cases: Vec<(&str, Vec<&str>, Expect)> = vec![
        ("mu NaN", vec!["--mu-ratio", "NaN"], Refused("--mu-ratio")),
        ("mu inf", vec!["--mu-ratio", "inf"], Refused("--mu-ratio")),
        ("mu -inf", vec!["--mu-ratio", "-inf"], Refused("--mu-ratio")),
        (
            "mu negative",
            vec!["--mu-ratio", "-1"],
            Refused("--mu-ratio"),
        ),
        ("mu -0", vec!["--mu-ratio", "-0"], Solved),
        ("mu tiny", vec!["--mu-ratio", "1e-300"], Solved),
        ("mu 1e-3", vec!["--mu-ratio", "1e-3"], Solved),
        ("mu 1e3", vec!["--mu-ratio", "1e3"], Solved),
        ("mu 1e6", vec!["--mu-ratio", "1e6"], Solved),
        ("mu 1e12", vec!["--mu-ratio", "1e12"], Refused("--mu-ratio")),
        (
            "mu 1e308",
            vec!["--mu-ratio", "1e308"],
            Refused("--mu-ratio"),
        ),
        ("mu text", vec!["--mu-ratio", "two"], Refused("--mu-ratio")),
        ("nu1 0.5", vec!["--nu1", "0.5"], Refused("--nu1")),
        ("nu1 -1", vec!["--nu1", "-1"], Refused("--nu1")),
        ("nu1 0.4999", vec!["--nu1", "0.4999"], Solved),
        ("nu1 -0.99", vec!["--nu1", "-0.99"], Solved),
        ("nu0 NaN", vec!["--nu0", "nan"], Refused("--nu0")),
        ("a/H -0", vec!["--a-over-h", "-0"], Solved),
        ("a/H 0", vec!["--a-over-h", "0"], Solved),
        ("a/H 1e-300", vec!["--a-over-h", "1e-300"], Solved),
        ("a/H 1e3", vec!["--a-over-h", "1e3", "--tangential"], Solved),
        ("a/H 1e4", vec!["--a-over-h", "1e4"], Solved),
        ("a/H 1e5", vec!["--a-over-h", "1e5"], Refused("a_over_h")),
        (
            "a/H 1e300",
            vec!["--a-over-h", "1e300"],
            Refused("a_over_h"),
        ),
        ("a/H inf", vec!["--a-over-h", "inf"], Refused("--a-over-h")),
        (
            "tolerance tiny",
            vec!["--tolerance", "1e-30"],
            Refused("--tolerance"),
        ),
        (
            "tolerance 0",
            vec!["--tolerance", "0"],
            Refused("--tolerance"),
        ),
        (
            "tolerance NaN",
            vec!["--tolerance", "NaN"],
            Refused("--tolerance"),
        ),
        (
            "tolerance at the floor",
            vec!["--tolerance", "1e-13", "--a-over-h", "20"],
            Refused("did not converge"),
        ),
        (
            "stick 0",
            vec!["--stick-ratio", "0"],
            Refused("--stick-ratio"),
        ),
        (
            "stick 1",
            vec!["--stick-ratio", "1"],
            Refused("--stick-ratio"),
        ),
        (
            "stick tiny",
            vec!["--stick-ratio", "1e-300"],
            Refused("did not converge"),
        ),
        (
            "stick 0.999",
            vec!["--stick-ratio", "0.999", "--approx", "stiff"],
            Solved,
        ),
        (
            "approx unknown",
            vec!["--stick-ratio", "0.5", "--approx", "medium"],
            Refused("--approx"),
        ),
        (
            "method unknown",
            vec!["--method", "fem"],
            Refused("--method"),
        ),
        ("unknown flag", vec!["--colour", "red"], Refused("--colour")),
        ("missing value", vec!["--a-over-h"], Refused("--a-over-h")),
        ("subsurface", vec!["--subsurface"], Solved),
        (
            "subsurface a/H 0",
            vec!["--a-over-h", "0", "--subsurface"],
            Solved,
        ),
        (
            "subsurface a/H 1e3",
            vec!["--a-over-h", "1e3", "--subsurface"],
            Refused("--a-over-h"),
        ),
        (
            "subsurface a/H 1e-300",
            vec!["--a-over-h", "1e-300", "--subsurface"],
            Refused("--a-over-h"),
        ),
        (
            "subsurface a/H 0.01",
            vec!["--a-over-h", "0.01", "--subsurface"],
            Refused("--a-over-h"),
        ),
        (
            "subsurface a/H 0.05",
            vec!["--a-over-h", "0.05", "--subsurface"],
            Solved,
        ),
        (
            "subsurface sliding",
            vec!["--subsurface", "--sliding-friction", "0.5"],
            Solved,
        ),
        (
            "subsurface sliding 0",
            vec!["--subsurface", "--sliding-friction", "0"],
            Solved,
        ),
        (
            "subsurface micro-slip",
            vec![
                "--subsurface",
                "--stick-ratio",
                "0.5",
                "--sliding-friction",
                "0.3",
            ],
            Solved,
        ),
        // a stiff micro-slip target below the noise of a coating 1e3 times stiffer than its
        // substrate (fast route at a/H = 30): once refined for 20 minutes and 4.8 GB
        (
            "slip below its noise",
            vec![
                "--mu-ratio",
                "1e3",
                "--nu0",
                "0.3",
                "--nu1",
                "0.25",
                "--a-over-h",
                "30",
                "--stick-ratio",
                "0.5",
                "--approx",
                "stiff",
                "--tolerance",
                "1e-10",
            ],
            Refused("stalls"),
        ),
        (
            "subsurface exact",
            vec!["--subsurface", "--load-ratio", "0.5", "--approx", "exact"],
            Refused("--approx"),
        ),
        (
            "subsurface load ratio",
            vec!["--subsurface", "--load-ratio", "0.5", "--approx", "stiff"],
            Solved,
        ),
        (
            "subsurface sliding NaN",
            vec!["--subsurface", "--sliding-friction", "NaN"],
            Refused("--sliding-friction"),
        ),
        (
            "subsurface sliding -1",
            vec!["--subsurface", "--sliding-friction", "-1"],
            Refused("--sliding-friction"),
        ),
        (
            "subsurface sliding inf",
            vec!["--subsurface", "--sliding-friction", "inf"],
            Refused("--sliding-friction"),
        ),
        (
            "sliding without subsurface",
            vec!["--sliding-friction", "0.3"],
            Refused("--sliding-friction"),
        ),
        (
            "subsurface no slip",
            vec!["--subsurface", "--tangential"],
            Refused("--tangential"),
        ),
    ];
    for (name, extra, expect) in cases {
        check(name, coefficients(&extra), expect);
    }
    // a rigid substrate needs no nu0; a missing nu0 otherwise is refused
    check(
        "no nu0",
        [
            "coefficients",
            "--mu-ratio",
            "2",
            "--nu1",
            "0.3",
            "--a-over-h",
            "1",
        ]
        .map(String::from)
        .to_vec(),
        Refused("--nu0"),
    );
}

const SCENE: &str = "[bodies]\nsphere_radius = 0.01\n[coating]\nthickness = 20e-6\n\
youngs_modulus = 450e9\npoisson_ratio = 0.25\n[substrate]\nyoungs_modulus = 210e9\n\
poisson_ratio = 0.3\n[load]\nnormal = 50.0\ntangential = 5.0\nfriction = 0.3\n";

fn scene_file(name: &str, text: &str) -> String {
    let p = dir().join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

fn solve(path: String, extra: &[&str]) -> Vec<String> {
    let mut a = vec!["solve".to_string(), path, "--json".to_string()];
    a.extend(extra.iter().map(|s| s.to_string()));
    a
}

/// scene values, types and structure, and the thin, stiff and soft extremes in SI units.
#[test]
fn hostile_scenes() {
    use Expect::*;
    let r = |from: &str, to: &str| SCENE.replacen(from, to, 1);
    let cases: Vec<(&str, String, Expect)> = vec![
        ("as given", SCENE.to_string(), Solved),
        ("load NaN", r("normal = 50.0", "normal = nan"), Refused("load.normal")),
        ("load inf", r("normal = 50.0", "normal = inf"), Refused("load.normal")),
        ("load -0", r("normal = 50.0", "normal = -0.0"), Refused("load.normal")),
        ("load huge", r("normal = 50.0", "normal = 1e300"), Refused("load.normal")),
        ("load tiny", r("normal = 50.0\ntangential = 5.0\nfriction = 0.3\n", "normal = 1e-300\n"), Solved),
        ("load text", r("normal = 50.0", "normal = \"fifty\""), Refused("load.normal")),
        ("load array", r("normal = 50.0", "normal = [1, 2]"), Refused("load.normal")),
        ("load table", r("normal = 50.0", "normal = { value = 1 }"), Refused("load.normal")),
        ("radius -0", r("sphere_radius = 0.01", "sphere_radius = -0.0"), Refused("bodies.sphere_radius")),
        ("radius integer", r("sphere_radius = 0.01", "sphere_radius = 1"), Solved),
        ("thickness negative", r("thickness = 20e-6", "thickness = -1e-6"), Refused("coating.thickness")),
        ("thickness 1 um", r("thickness = 20e-6", "thickness = 1e-6"), Solved),
        ("thickness 0.2 um with friction", r("thickness = 20e-6", "thickness = 0.2e-6"), Solved),
        ("thickness 0.2 um normal only", r("tangential = 5.0\nfriction = 0.3\n", "").replace("thickness = 20e-6", "thickness = 0.2e-6"), Solved),
        ("thickness 1 nm", r("thickness = 20e-6", "thickness = 1e-9"), Refused("coating.thickness")),
        ("thickness > radius", r("thickness = 20e-6", "thickness = 0.02"), Refused("coating.thickness")),
        ("coating 1e30 Pa", r("youngs_modulus = 450e9", "youngs_modulus = 1e30"), Refused("coating.youngs_modulus")),
        ("coating 1e-3 Pa", r("youngs_modulus = 450e9", "youngs_modulus = 1e-3"), Refused("load.normal")),
        ("coating soft 10 MPa", r("youngs_modulus = 450e9", "youngs_modulus = 10e6").replace("normal = 50.0", "normal = 0.05"), Solved),
        ("nu 0.5", r("poisson_ratio = 0.25", "poisson_ratio = 0.5"), Refused("coating.poisson_ratio")),
        ("nu nearly incompressible", r("poisson_ratio = 0.25", "poisson_ratio = 0.499"), Solved),
        ("friction 0", r("friction = 0.3", "friction = 0.0"), Refused("load.friction")),
        ("friction NaN", r("friction = 0.3", "friction = nan"), Refused("load.friction")),
        ("tangential negative", r("tangential = 5.0", "tangential = -5.0"), Refused("load.tangential")),
        ("gross sliding", r("tangential = 5.0", "tangential = 500.0"), Solved),
        ("a/R beyond the theory", r("normal = 50.0", "normal = 1e7"), Refused("load.normal")),
        ("unknown key", r("[load]", "[load]\ncolour = 1"), Refused("colour")),
        ("unknown table", SCENE.to_string() + "[extra]\nx = 1\n", Refused("extra")),
        ("missing section", r("[substrate]\nyoungs_modulus = 210e9\npoisson_ratio = 0.3\n", ""), Refused("substrate")),
        ("duplicate key", r("normal = 50.0", "normal = 50.0\nnormal = 60.0"), Refused("load.normal = given twice")),
        ("both schemas", SCENE.to_string() + "[body1]\nradius = 0.01\nrigid = true\n", Refused("scene")),
        ("two rigid bodies", "[body1]\nradius = 0.01\nrigid = true\n[body2]\nflat = true\nrigid = true\n[load]\nnormal = 1.0\n".into(), Refused("rigid")),
        ("two flats", "[body1]\nflat = true\nyoungs_modulus = 1e9\npoisson_ratio = 0.3\n[body2]\nflat = true\nyoungs_modulus = 1e9\npoisson_ratio = 0.3\n[load]\nnormal = 1.0\n".into(), Refused("flat")),
        ("radius and flat", "[body1]\nradius = 0.01\nflat = true\nrigid = true\n[body2]\nflat = true\nyoungs_modulus = 1e9\npoisson_ratio = 0.3\n[load]\nnormal = 1.0\n".into(), Refused("body1.radius")),
        ("not TOML", "this is not toml".into(), Refused("scene")),
        ("binary garbage", "\u{0}\u{1}\u{2}[[[".into(), Refused("scene")),
        ("tolerance outside", SCENE.to_string() + "[solver]\ntolerance = 1e-20\n", Refused("solver.tolerance")),
        ("method unknown", SCENE.to_string() + "[solver]\nmethod = \"fem\"\n", Refused("solver.method")),
        ("tolerance 1e-10", SCENE.to_string() + "[solver]\ntolerance = 1e-10\n", Solved),
        ("subsurface maps", SCENE.to_string() + "[output]\nsubsurface = true\n", Solved),
        ("subsurface text", SCENE.to_string() + "[output]\nsubsurface = \"yes\"\n", Refused("subsurface")),
        ("yield NaN", r("poisson_ratio = 0.25", "poisson_ratio = 0.25\nyield_strength = nan"), Refused("coating.yield_strength")),
        ("yield -0", r("poisson_ratio = 0.25", "poisson_ratio = 0.25\nyield_strength = -0.0"), Refused("coating.yield_strength")),
        ("yield text", r("poisson_ratio = 0.3", "poisson_ratio = 0.3\nyield_strength = \"hard\""), Refused("substrate.yield_strength")),
        ("yield tiny", r("poisson_ratio = 0.3", "poisson_ratio = 0.3\nyield_strength = 1e-300"), Solved),
        ("yield huge", r("poisson_ratio = 0.3", "poisson_ratio = 0.3\nyield_strength = 1e300"), Solved),
        ("yield thick coating", r("poisson_ratio = 0.3", "poisson_ratio = 0.3\nyield_strength = 1e9").replace("thickness = 20e-6", "thickness = 5e-3"), Solved),
    ];
    for (name, text, expect) in cases {
        let p = scene_file(&name.replace([' ', '/'], "_"), &text);
        check(name, solve(p, &[]), expect);
    }
}

/// files: missing, empty, a directory, huge, and an output folder that cannot be written
/// (which must leave no partial file behind).
#[test]
fn hostile_files() {
    use Expect::*;
    let missing = dir().join("does-not-exist.toml").display().to_string();
    check("missing scene", solve(missing, &[]), Refused("scene file"));
    check(
        "empty scene",
        solve(scene_file("empty", ""), &[]),
        Refused("scene"),
    );
    check(
        "directory",
        solve(dir().display().to_string(), &[]),
        Refused("scene file"),
    );
    let huge = "# padding\n".repeat(1_000_000) + SCENE;
    check(
        "huge scene (10 MB of comments)",
        solve(scene_file("huge", &huge), &[]),
        Solved,
    );
    // an output folder below a regular file cannot be created
    let blocker = dir().join("blocker");
    std::fs::write(&blocker, "x").unwrap();
    let out = blocker.join("figures").display().to_string();
    let with_figures = SCENE.to_string() + "[output]\nsurface_stresses = true\n";
    check(
        "unwritable output",
        solve(scene_file("figures", &with_figures), &["--out", &out]),
        Refused("cannot use file"),
    );
    // fit data: missing, empty, not numbers
    let s = scene_file("fit", "[body1]\nradius = 10e-6\nrigid = true\n[body2]\nflat = true\nyoungs_modulus = 130e9\npoisson_ratio = 0.28\n[body2.coating]\nthickness = 0.5e-6\nyoungs_modulus = 150e9\npoisson_ratio = 0.2\n[load]\nnormal = 1e-3\n");
    for (name, data, needle) in [
        ("no data file", None, "cannot use file"),
        ("empty data", Some(""), "data"),
        (
            "nan data",
            Some("depth,load\n1e-9,nan\n2e-9,1e-4\n3e-9,2e-4\n"),
            "line 2",
        ),
    ] {
        let path = dir().join(format!("{}.csv", name.replace(' ', "_")));
        if let Some(d) = data {
            std::fs::write(&path, d).unwrap();
        }
        let args = [
            "fit",
            &s,
            "--data",
            &path.display().to_string(),
            "--unknown",
            "body2.coating.youngs_modulus",
        ]
        .map(String::from)
        .to_vec();
        check(name, args, Refused(needle));
    }
    // no temporary or partial files are left next to the outputs
    let leftovers: Vec<_> = std::fs::read_dir(dir())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}
