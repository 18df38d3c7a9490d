//! `fuzzy eval` end to end: the paper engine over reference points, exit codes and messages.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn paper() -> PathBuf {
    root().join("fuzzy-core/rule-bases/paper_table1.yaml")
}

/// `(e, ec, u)` rows of a reference file.
fn reference(name: &str) -> Vec<[f64; 3]> {
    let text = std::fs::read_to_string(root().join("fuzzy-core/testdata/paper-engine").join(name))
        .unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

fn write_points(name: &str, rows: &[[f64; 3]]) -> PathBuf {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let mut text = String::from("E,EC\n");
    for r in rows {
        text.push_str(&format!("{:?},{:?}\n", r[0], r[1]));
    }
    std::fs::write(&path, text).unwrap();
    path
}

fn fuzzy(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fuzzy"))
        .args(args)
        .output()
        .unwrap()
}

fn check(reference_file: &str, defuzzifier: Option<&str>) {
    let rows = reference(reference_file);
    let points = write_points(&format!("{reference_file}.points.csv"), &rows);
    let engine = paper();
    let mut args = vec![
        "eval",
        engine.to_str().unwrap(),
        "--input",
        points.to_str().unwrap(),
    ];
    if let Some(d) = defuzzifier {
        args.extend(["--defuzzifier", d]);
    }
    let out = fuzzy(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("E,EC,U"));
    let mut n = 0;
    for (line, row) in lines.zip(&rows) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!((v[0], v[1]), (row[0], row[1]), "inputs echoed exactly");
        assert!(
            (v[2] - row[2]).abs() < 1e-12,
            "{reference_file}: {line} vs {row:?}"
        );
        n += 1;
    }
    assert_eq!(n, rows.len());
}

#[test]
fn exact_centroid_by_default() {
    check("exact.csv", None);
}

#[test]
fn fuzzylite_midpoint_including_points_outside_the_universe() {
    check(
        "fuzzylite_midpoint_res100.csv",
        Some("centroid-midpoint:100"),
    );
}

#[test]
fn octave_trapezoid() {
    check("octave_n1001.csv", Some("centroid-trapezoid:1001"));
}

#[test]
fn numbers_read_back_to_the_same_bits() {
    let rows = [[0.1, -1.0 / 3.0, 0.0], [5.999999999999999, 1e-300, 0.0]];
    let points = write_points("bits.csv", &rows);
    let out = fuzzy(&[
        "eval",
        paper().to_str().unwrap(),
        "--input",
        points.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let engine = fuzzy_core::Engine::from_yaml_file(paper()).unwrap();
    for (line, row) in String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .skip(1)
        .zip(&rows)
    {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let u = engine.eval(&[row[0], row[1]]).unwrap()[0];
        assert_eq!(v[2].to_bits(), u.to_bits(), "{line}");
        assert_eq!(v[0].to_bits(), row[0].to_bits());
    }
}

/// The command fails with exit code `code` (1: bad input, 2: bad usage) and a message on stderr
/// that says `needle`, one line unless clap wrote it.
fn fails_with(args: &[&str], code: i32, needle: &str) {
    let out = fuzzy(args);
    assert_eq!(
        out.status.code(),
        Some(code),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains(needle), "{args:?}: {err}");
    if code == 1 || err.starts_with("fuzzy: ") {
        // Ours are one line; clap's own usage messages are several.
        assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    }
}

#[test]
fn bad_input_is_one_line_and_exit_code_1() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let p = paper();
    let paper = p.to_str().unwrap();
    // (file name, contents, what the one-line error must say)
    for (name, contents, needle) in [
        (
            "bad_number.csv",
            "E,EC\n1,2\n3,x\n",
            "line 3, field 2 (`EC`): `x` is not a number",
        ),
        (
            "bad_column.csv",
            "E,ECC\n1,2\n",
            "column `ECC` is not a variable of the engine",
        ),
        ("missing_column.csv", "E\n1\n", "no column for input `EC`"),
        (
            "short_row.csv",
            "E,EC\n1,2\n3\n",
            "line 3: 1 field, but the header names 2 columns",
        ),
        (
            "empty_field.csv",
            "E,EC\n1,\n",
            "line 2, field 2 (`EC`): empty, where a number is expected",
        ),
        (
            "bad_number.fld",
            "\u{feff}E EC # a mark, then names\n1 2\n\n3 x\n",
            "line 4, column 3: `x` is not a number",
        ),
        (
            "empty.csv",
            "",
            "empty (expected a header naming the inputs)",
        ),
        ("nan.csv", "E,EC\nnan,0\n", "input `E` is NaN"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, contents).unwrap();
        fails_with(
            &["eval", paper, "--input", path.to_str().unwrap()],
            1,
            needle,
        );
    }
    // A line without end is refused at its bound, not held whole (reliability F10, streamed).
    let long = dir.join("long.csv");
    std::fs::write(&long, "E,EC\n".to_string() + &"1".repeat(17 << 20)).unwrap();
    fails_with(
        &["eval", paper, "--input", long.to_str().unwrap()],
        1,
        "a line longer than 16777216 bytes",
    );
    let ok = dir.join("ok.csv");
    std::fs::write(&ok, "EC,E\n0,0\n").unwrap();
    fails_with(
        &[
            "eval",
            paper,
            "--input",
            ok.to_str().unwrap(),
            "--defuzzifier",
            "median",
        ],
        2,
        "unknown defuzzifier",
    );
    fails_with(
        &[
            "eval",
            "/no/such/engine.yaml",
            "--input",
            ok.to_str().unwrap(),
        ],
        1,
        "/no/such/engine.yaml",
    );
    let broken = dir.join("broken.yaml");
    std::fs::write(&broken, "name: [\n").unwrap();
    fails_with(
        &[
            "eval",
            broken.to_str().unwrap(),
            "--input",
            ok.to_str().unwrap(),
        ],
        1,
        "line ",
    );
}

#[test]
fn bad_usage_is_exit_code_2() {
    fails_with(&["eval"], 2, "Usage");
    fails_with(&["frobnicate"], 2, "unrecognized subcommand");
    // Bad flag values are bad usage too, checked before any input is read.
    let paper = paper();
    let p = paper.to_str().unwrap();
    fails_with(
        &["surface", p, "--resolution", "0", "--out", "s.svg"],
        2,
        "--resolution 0",
    );
    fails_with(
        &["eval", p, "--input", "-", "--defuzzifier", "wobble"],
        2,
        "wobble",
    );
    fails_with(&["surface", p, "--out", "x.png"], 2, ".svg or .csv");
    fails_with(
        &[
            "stability",
            "no-such-plant.yaml",
            "--ts",
            "0",
            "--k1",
            "1",
            "--k2",
            "1",
        ],
        2,
        "--ts 0",
    );
    fails_with(
        &["eval", p, "--input", "-", "--semantics", "wobble"],
        2,
        "wobble",
    );
}

#[test]
fn columns_in_any_order() {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("swapped.csv");
    std::fs::write(&path, "EC,E\n-6,-6\n").unwrap();
    let out = fuzzy(&[
        "eval",
        paper().to_str().unwrap(),
        "--input",
        path.to_str().unwrap(),
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().nth(1), Some("-6,-6,5.3222103698428649"));
}

#[test]
fn stability_report_and_map() {
    let plant = root().join("examples/plants/first_order.yaml");
    let plant = plant.to_str().unwrap();
    let out = fuzzy(&[
        "stability",
        plant,
        "--k1",
        "80.3",
        "--k2",
        "0.1365",
        "--ts",
        "0.001",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for key in [
        "\"stable\": true",
        "\"phi\"",
        "\"p\"",
        "\"eigenvalues\"",
        "\"re\"",
        "\"im\"",
        "\"residual\"",
    ] {
        assert!(text.contains(key), "{key} missing in {text}");
    }
    let out = fuzzy(&[
        "stability",
        plant,
        "--k1",
        "80.3",
        "--k2",
        "136.5",
        "--ts",
        "0.001",
    ]);
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("\"stable\": false")
    );
    // Continuous time sees no problem with the same gains.
    let out = fuzzy(&["stability", plant, "--k1", "80.3", "--k2", "136.5"]);
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("\"stable\": true")
    );
    fails_with(
        &[
            "stability",
            plant,
            "--k1",
            "1",
            "--k2",
            "-0.05",
            "--form",
            "paper",
        ],
        1,
        "1 + K2 C B = 0",
    );
    let out = fuzzy(&[
        "stability",
        plant,
        "--map",
        "0:100:3,0:200:3",
        "--ts",
        "0.001",
    ]);
    let csv = String::from_utf8(out.stdout).unwrap();
    assert_eq!(csv.lines().next(), Some("k1,k2,stable,margin"));
    assert_eq!(csv.lines().count(), 10);
    assert!(csv.contains("50,0,true,"), "{csv}");
    fails_with(&["stability", plant, "--map", "0:1"], 2, "K1MIN:K1MAX:N");
    fails_with(&["stability", plant], 2, "--k1");
}

/// Tables as people save them: a byte-order mark, CRLF line ends, columns in any order, output
/// columns skipped; FLD comments and blank lines.
#[test]
fn tables_with_marks_crlf_and_comments_read() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let p = paper();
    let paper = p.to_str().unwrap();
    let engine = fuzzy_core::Engine::from_yaml_file(paper).unwrap();
    let u = engine.eval(&[0.5, -0.25]).unwrap()[0];
    for (name, contents) in [
        ("crlf.csv", &b"\xEF\xBB\xBFEC,U,E\r\n-0.25,9,0.5\r\n"[..]),
        (
            "comments.fld",
            &b"# made by hand\n\nE EC\n0.5 -0.25 # a point\n\n"[..],
        ),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, contents).unwrap();
        let out = fuzzy(&["eval", paper, "--input", path.to_str().unwrap()]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        let last = text.lines().nth(1).unwrap();
        let sep = if name.ends_with(".fld") { ' ' } else { ',' };
        let v: f64 = last.split(sep).nth(2).unwrap().parse().unwrap();
        assert_eq!(v.to_bits(), u.to_bits(), "{name}: {text}");
    }
}

/// Rows are evaluated a block of 1024 at a time: a row the engine refuses in the second block
/// (an unreadable one, or a NaN) still gets its line number, and every row before it is written.
#[test]
fn a_bad_row_past_the_first_block_is_named_and_the_rows_before_written() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    for (name, bad) in [("nan.csv", "NaN,0"), ("text.csv", "x,0")] {
        let mut text = String::from("E,EC\n");
        for k in 0..1499 {
            text.push_str(&format!("{},0\n", -6.0 + 12.0 * k as f64 / 1500.0));
        }
        text.push_str(bad);
        text.push_str("\n1,1\n");
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let out = fuzzy(&[
            "eval",
            paper().to_str().unwrap(),
            "--input",
            path.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(1), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("line 1501"), "{name}: {err}");
        let stdout = String::from_utf8(out.stdout).unwrap();
        // The header and the 1499 good rows.
        assert_eq!(stdout.lines().count(), 1500, "{name}");
    }
}
