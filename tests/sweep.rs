//! design sweeps: ranges and lists, the product's order, refusals naming the key, rows equal to
//! the scene solved alone, failed designs recorded without stopping the sweep, rows that do
//! not depend on the threads, the CSV and the design map of `coated-contact sweep`.

use std::path::{Path, PathBuf};
use std::process::Command;

use coated_contact::scene::{parse_scene, solve_scene};
use coated_contact::sweep::{run, Cell, Spacing, Sweep, Table};
use coated_contact::Error;

/// two identical steel balls (R = 5 mm effective) with a TiN-like coating, 3 x 2 designs.
const MAP: &str = r#"
[bodies]
sphere_radius = 0.01
[coating]
thickness = { from = 1e-5, to = 1e-4, steps = 3, spacing = "log" }
youngs_modulus = [250e9, 450e9]
poisson_ratio = 0.25
[substrate]
youngs_modulus = 210e9
poisson_ratio = 0.3
[load]
normal = 50.0
"#;

fn scene(thickness: f64, modulus: f64, nu: f64, load: &str) -> String {
    format!(
        "[bodies]\nsphere_radius = 0.01\n[coating]\nthickness = {thickness:e}\n\
         youngs_modulus = {modulus:e}\npoisson_ratio = {nu}\n[substrate]\n\
         youngs_modulus = 210e9\npoisson_ratio = 0.3\n[load]\n{load}\n"
    )
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "coated-contact-sweep-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn cell<'a>(t: &'a Table, row: usize, column: &str) -> &'a Cell {
    let c = t
        .column(column)
        .unwrap_or_else(|| panic!("no column {column}: {:?}", t.columns));
    &t.rows[row][c]
}

fn invalid_field(e: Error) -> String {
    match e {
        Error::InvalidInput { field, .. } => field,
        other => panic!("expected an invalid input, got {other:?}"),
    }
}

#[test]
fn ranges_and_lists_make_the_product_with_the_last_axis_fastest() {
    let s = Sweep::parse(MAP).unwrap();
    let paths: Vec<&str> = s.axes().iter().map(|a| a.path.as_str()).collect();
    assert_eq!(paths, ["coating.thickness", "coating.youngs_modulus"]);
    assert_eq!(s.len(), 6);
    let t = s.axes()[0].numbers().unwrap();
    assert_eq!(s.axes()[0].spacing, Spacing::Log);
    // the ends as written, the middle at the geometric mean
    assert_eq!((t[0], t[2]), (1e-5, 1e-4));
    assert!(
        (t[1] / (1e-5f64 * 1e-4).sqrt() - 1.0).abs() < 1e-15,
        "{}",
        t[1]
    );
    let v = |d: usize| -> Vec<f64> { s.values(d).iter().map(|v| v.as_float().unwrap()).collect() };
    assert_eq!(v(0), [1e-5, 250e9]);
    assert_eq!(v(1), [1e-5, 450e9]);
    assert_eq!(v(2), [t[1], 250e9]);
    assert_eq!(v(5), [1e-4, 450e9]);

    let lin = Sweep::parse(&MAP.replace(
        "{ from = 1e-5, to = 1e-4, steps = 3, spacing = \"log\" }",
        "{ from = 1e-5, to = 2e-5, steps = 5 }",
    ))
    .unwrap();
    let t = lin.axes()[0].numbers().unwrap();
    let want = [1e-5, 1.25e-5, 1.5e-5, 1.75e-5, 2e-5];
    assert!(
        t.iter().zip(want).all(|(a, b)| (a - b).abs() <= 1e-20),
        "{t:?}"
    );
    assert_eq!(lin.axes()[0].spacing, Spacing::Linear);

    let strings = Sweep::parse(&format!(
        "{MAP}tangential = 5.0\nfriction = 0.3\napproximation = {{ values = [\"soft\", \"stiff\"] }}\n"
    ))
    .unwrap();
    assert_eq!(strings.len(), 12);
    assert_eq!(strings.axes()[2].path, "load.approximation");
    assert_eq!(strings.values(1)[2].as_str(), Some("stiff"));
    assert!(strings
        .scene_text(1)
        .unwrap()
        .contains("approximation = \"stiff\""));
}

#[test]
fn malformed_ranges_are_refused_naming_the_key() {
    let with = |range: &str| {
        Sweep::parse(&MAP.replace(
            "{ from = 1e-5, to = 1e-4, steps = 3, spacing = \"log\" }",
            range,
        ))
    };
    let cases = [
        (
            "{ from = 1e-5, to = 1e-4, steps = 0 }",
            "coating.thickness.steps",
        ),
        (
            "{ from = 1e-5, to = 1e-4, steps = 2.5 }",
            "coating.thickness.steps",
        ),
        (
            "{ from = 1e-5, to = 1e-4, steps = 1 }",
            "coating.thickness.steps",
        ),
        (
            "{ from = 1e-5, to = 1e-4, steps = 3, spacing = \"cubic\" }",
            "coating.thickness.spacing",
        ),
        (
            "{ from = -1e-5, to = 1e-4, steps = 3, spacing = \"log\" }",
            "coating.thickness.from",
        ),
        (
            "{ from = 1e-5, to = 0.0, steps = 3, spacing = \"log\" }",
            "coating.thickness.to",
        ),
        (
            "{ from = 1e-5, to = inf, steps = 3 }",
            "coating.thickness.to",
        ),
        ("{ from = 1e-5, steps = 3 }", "coating.thickness.to"),
        (
            "{ from = 1e-5, to = 1e-4, steps = 3, stride = 2 }",
            "coating.thickness.stride",
        ),
        ("[]", "coating.thickness"),
        ("[1e-5, nan]", "coating.thickness[1]"),
        ("[1e-5, [2e-5]]", "coating.thickness[1]"),
        ("{ values = 3 }", "coating.thickness.values"),
    ];
    for (range, field) in cases {
        let e = with(range).expect_err(range);
        let text = e.to_string();
        assert_eq!(invalid_field(e), field, "{range}: {text}");
    }
    assert_eq!(
        invalid_field(Sweep::parse("[load\nnormal = 1").unwrap_err()),
        "sweep"
    );
    // a product beyond the limit is refused before anything is allocated
    let big = MAP
        .replace(
            "youngs_modulus = 210e9",
            "youngs_modulus = { from = 1e11, to = 3e11, steps = 1000000 }",
        )
        .replace(
            "poisson_ratio = 0.3",
            "poisson_ratio = { from = 0.2, to = 0.3, steps = 1000000 }",
        );
    match Sweep::parse(&big) {
        Err(Error::TooLarge { field, .. }) => assert_eq!(field, "sweep"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn every_row_is_its_scene_solved_alone_and_hertz_for_the_uncoated_pair() {
    let s = Sweep::parse(MAP).unwrap();
    let dir = tmp("alone");
    let t = run(&s, Some(2), &dir, "map").unwrap();
    assert_eq!(t.rows.len(), 6);
    assert_eq!(t.failures(), 0, "{:?}", t.first_error());
    for (d, (h, e)) in [1e-5, 10f64.powf(-4.5), 1e-4]
        .into_iter()
        .flat_map(|h| [(h, 250e9), (h, 450e9)])
        .enumerate()
    {
        let r = solve_scene(
            &parse_scene(&scene(h, e, 0.25, "normal = 50.0")).unwrap(),
            &dir,
            "x",
        )
        .unwrap();
        // the sweep solves each design as `solve` does: the same numbers, bit for bit
        assert_eq!(cell(&t, d, "design"), &Cell::Integer(d as i64));
        assert_eq!(cell(&t, d, "coating.thickness"), &Cell::Number(h));
        for (k, v) in [
            ("contact_radius", r.contact_radius),
            ("approach", r.approach),
            ("peak_pressure", r.peak_pressure),
            ("a_over_h", r.a_over_h.unwrap()),
            ("coefficients.1", r.coefficients[0]),
            ("coefficients.2", r.coefficients[1]),
            ("coefficients.3", r.coefficients[2]),
            ("error_estimate", r.error_estimate),
        ] {
            assert_eq!(cell(&t, d, k), &Cell::Number(v), "design {d} {k}");
        }
        // Hertz for the steel balls alone: a^3 = 3 P R / (4 E*), 1/E* = 2 (1 - nu^2)/E
        let e_star: f64 = 210e9 / (2.0 * (1.0 - 0.09));
        let a = (3.0 * 50.0 * 0.005 / (4.0 * e_star)).cbrt();
        let got = cell(&t, d, "uncoated.contact_radius").number().unwrap();
        assert!((got / a - 1.0).abs() < 1e-14, "{got} vs {a}");
        assert_eq!(cell(&t, d, "error"), &Cell::Empty);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_invalid_region_is_recorded_and_the_rest_is_solved() {
    let text = MAP
        .replace(
            "poisson_ratio = 0.25",
            "poisson_ratio = { from = 0.3, to = 0.6, steps = 4 }",
        )
        .replace("[250e9, 450e9]", "[450e9, 0.0]")
        .replace(
            "{ from = 1e-5, to = 1e-4, steps = 3, spacing = \"log\" }",
            "2e-5",
        );
    let s = Sweep::parse(&text).unwrap();
    assert_eq!(s.len(), 8);
    let dir = tmp("invalid");
    let t = run(&s, None, &dir, "bad").unwrap();
    let nu = |d: usize| cell(&t, d, "coating.poisson_ratio").number().unwrap();
    let mut solved = 0;
    for d in 0..8 {
        let e = cell(&t, d, "coating.youngs_modulus").number().unwrap();
        let error = cell(&t, d, "error").text();
        if nu(d) >= 0.5 {
            assert!(
                error.contains("coating.poisson_ratio") && error.contains("(-1, 0.5)"),
                "{error}"
            );
        } else if e == 0.0 {
            assert!(
                error.contains("coating.youngs_modulus") && error.contains("> 0"),
                "{error}"
            );
        } else {
            assert_eq!(error, "", "design {d}");
            let r = solve_scene(
                &parse_scene(&scene(2e-5, e, nu(d), "normal = 50.0")).unwrap(),
                &dir,
                "x",
            )
            .unwrap();
            assert_eq!(
                cell(&t, d, "contact_radius"),
                &Cell::Number(r.contact_radius)
            );
            solved += 1;
            continue;
        }
        // a failed design has no outputs
        assert_eq!(cell(&t, d, "contact_radius"), &Cell::Empty);
        assert_eq!(cell(&t, d, "plan"), &Cell::Empty);
    }
    assert_eq!(solved, 2);
    assert_eq!(t.failures(), 6);
    std::fs::remove_dir_all(&dir).ok();
}

/// the table's columns for a solved design: its `solve --json` keys, flattened by the
/// documented rule (written out here independently of the sweep module).
fn json_columns(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        serde_json::Value::Object(m) => m.iter().for_each(|(k, x)| json_columns(&key(k), x, out)),
        serde_json::Value::Array(a) if !a.is_empty() && a.iter().all(|x| x.is_number()) => {
            (1..=a.len()).for_each(|i| out.push(key(&i.to_string())))
        }
        _ => out.push(prefix.to_string()),
    }
}

#[test]
fn columns_are_the_solve_json_keys_and_rows_do_not_depend_on_threads() {
    let text =
        format!("{MAP}tangential = 5.0\nfriction = [0.3, 0.05]\napproximation = \"stiff\"\n");
    let s = Sweep::parse(&text).unwrap();
    let dir = tmp("threads");
    let one = run(&s, Some(1), &dir, "t").unwrap();
    let two = run(&s, Some(2), &dir, "t").unwrap();
    assert_eq!(one, two, "rows and columns independent of the threads");
    // friction 0.05: P_x = 5 N >= f P_z = 2.5 N slides as a whole (no stick radius)
    let sliding = (0..s.len())
        .filter(|&d| cell(&one, d, "gross_sliding") == &Cell::Bool(true))
        .count();
    assert_eq!(sliding, 6);
    assert_eq!(cell(&one, 1, "stick_radius"), &Cell::Empty);
    // the first design's JSON keys, in order, are the output columns
    let r = solve_scene(&s.scene(0).unwrap(), &dir, "x").unwrap();
    let v = serde_json::to_value(&r).unwrap();
    let mut keys = Vec::new();
    json_columns("", &v, &mut keys);
    let outputs = &one.columns[4..one.columns.len() - 1];
    assert_eq!(&outputs[..keys.len()], keys.as_slice());
    assert_eq!(
        one.columns[..4],
        [
            "design",
            "coating.thickness",
            "coating.youngs_modulus",
            "load.friction"
        ]
    );
    assert_eq!(one.columns.last().map(String::as_str), Some("error"));
    let plan: serde_json::Value = serde_json::from_str(&cell(&one, 0, "plan").text()).unwrap();
    assert!(plan[0]["effect"]
        .as_str()
        .unwrap()
        .starts_with("normal contact"));
    assert_eq!(
        cell(&one, 0, "tangential_compliance"),
        &Cell::Number(r.tangential_compliance.unwrap())
    );
    std::fs::remove_dir_all(&dir).ok();
}

fn cli(args: &[&str], dir: &Path) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_coated-contact"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn the_command_writes_the_csv_and_the_design_map_and_refuses_bad_options() {
    let dir = tmp("cli");
    std::fs::write(dir.join("map.toml"), MAP).unwrap();
    let (code, out, err) = cli(
        &[
            "sweep",
            "map.toml",
            "--out",
            "out/map.csv",
            "--threads",
            "2",
            "--plot",
            "coating.thickness,coating.youngs_modulus,peak_pressure",
        ],
        &dir,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("wrote out/map.csv (6 designs, 0 failed)"),
        "{out}"
    );
    let csv = std::fs::read_to_string(dir.join("out/map.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 7);
    assert!(lines[0].starts_with("design,coating.thickness,coating.youngs_modulus,contact_radius,"));
    assert!(lines[0].ends_with(",error"));
    assert!(lines[1].starts_with("0,1e-5,250000000000,"), "{}", lines[1]);
    let svg = std::fs::read_to_string(dir.join("out/map.svg")).unwrap();
    assert!(svg.contains("peak_pressure over coating.thickness and coating.youngs_modulus"));
    assert!(svg.matches("<rect").count() >= 6);
    // without --out the table is the standard output, the same bytes
    let (code, out, _) = cli(&["sweep", "map.toml", "--threads", "1"], &dir);
    assert_eq!(code, 0);
    assert_eq!(out, csv);

    for (args, says) in [
        (vec!["sweep", "map.toml", "--threads", "0"], "1 to 1024"),
        (
            vec![
                "sweep",
                "map.toml",
                "--plot",
                "coating.thickness,peak_pressure",
            ],
            "X,Y,Z",
        ),
        (
            vec![
                "sweep",
                "map.toml",
                "--plot",
                "load.normal,coating.thickness,peak_pressure",
            ],
            "load.normal",
        ),
        (vec!["sweep", "missing.toml"], "missing.toml"),
    ] {
        let (code, _, err) = cli(&args, &dir);
        assert_eq!(code, 2, "{args:?}");
        assert!(
            err.contains(says) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    // every design failing: the table is written, and the exit status says so
    std::fs::write(
        dir.join("bad.toml"),
        MAP.replace("poisson_ratio = 0.25", "poisson_ratio = [0.5, 0.7]"),
    )
    .unwrap();
    let (code, _, err) = cli(&["sweep", "bad.toml", "--out", "bad.csv"], &dir);
    assert_eq!(code, 2);
    assert!(
        err.contains("every design failed") && err.contains("coating.poisson_ratio"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("bad.csv"))
            .unwrap()
            .lines()
            .count(),
        13
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// a JSON value of `solve --json` flattened by the documented rule, as `(column, value)`.
fn json_cells(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, serde_json::Value)>) {
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        serde_json::Value::Object(m) => m.iter().for_each(|(k, x)| json_cells(&key(k), x, out)),
        serde_json::Value::Array(a) if !a.is_empty() && a.iter().all(|x| x.is_number()) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| out.push((key(&(i + 1).to_string()), x.clone()))),
        _ => out.push((prefix.to_string(), v.clone())),
    }
}

#[test]
fn the_csv_rows_of_an_invalid_region_carry_errors_and_the_rest_equal_solve_json() {
    let dir = tmp("region");
    // poisson_ratio 0.7 is outside (-1, 0.5): that half of the product must fail alone
    let text = MAP
        .replace(
            "poisson_ratio = 0.25",
            "poisson_ratio = { values = [0.25, 0.7] }",
        )
        .replace("[250e9, 450e9]", "450e9")
        .replace("steps = 3", "steps = 2")
        + "tangential = 5.0\nfriction = 0.3\n";
    std::fs::write(dir.join("region.toml"), &text).unwrap();
    let (code, out, err) = cli(
        &[
            "sweep",
            "region.toml",
            "--out",
            "region.csv",
            "--threads",
            "2",
        ],
        &dir,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("(4 designs, 2 failed)"), "{out}");
    let mut reader = csv::Reader::from_path(dir.join("region.csv")).unwrap();
    let header: Vec<String> = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_string)
        .collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("{name}: {header:?}"))
    };
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 4);
    let mut compared = 0;
    for (d, row) in rows.iter().enumerate() {
        assert_eq!(&row[col("design")], d.to_string().as_str(), "stable order");
        let nu: f64 = row[col("coating.poisson_ratio")].parse().unwrap();
        let h: f64 = row[col("coating.thickness")].parse().unwrap();
        let error = &row[col("error")];
        if nu > 0.5 {
            assert!(
                error.contains("coating.poisson_ratio")
                    && error.contains("0.7")
                    && error.contains("(-1, 0.5)"),
                "{error}"
            );
            // a failed design: every output empty
            for (j, c) in header.iter().enumerate() {
                if ![
                    "design",
                    "coating.thickness",
                    "coating.poisson_ratio",
                    "error",
                ]
                .contains(&c.as_str())
                {
                    assert_eq!(&row[j], "", "design {d} column {c}");
                }
            }
            continue;
        }
        assert_eq!(error, "", "design {d}");
        // the same design written as a plain scene and solved by `solve --json`
        let scene = scene(
            h,
            450e9,
            nu,
            "normal = 50.0\ntangential = 5.0\nfriction = 0.3",
        );
        std::fs::write(dir.join("one.toml"), scene).unwrap();
        let (code, json, err) = cli(&["solve", "one.toml", "--json"], &dir);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        let mut cells = Vec::new();
        json_cells("", &v, &mut cells);
        for (k, x) in cells {
            let got = &row[col(&k)];
            match x {
                serde_json::Value::Number(n) => {
                    let want = n.as_f64().unwrap();
                    let g: f64 = got
                        .parse()
                        .unwrap_or_else(|_| panic!("design {d} {k}: {got:?}"));
                    // round-trip text: the very same f64
                    assert_eq!(g.to_bits(), want.to_bits(), "design {d} {k}: {g} vs {want}");
                    assert!(g.is_finite());
                }
                serde_json::Value::Bool(b) => assert_eq!(got, b.to_string().as_str(), "{k}"),
                serde_json::Value::String(s) => assert_eq!(got, s.as_str(), "{k}"),
                serde_json::Value::Null => assert_eq!(got, "", "{k}"),
                other => assert_eq!(
                    serde_json::from_str::<serde_json::Value>(got).unwrap(),
                    other,
                    "{k}"
                ),
            }
        }
        compared += 1;
    }
    assert_eq!(compared, 2);
    std::fs::remove_dir_all(&dir).ok();
}
