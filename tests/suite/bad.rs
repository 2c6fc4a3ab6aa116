//! The bad-input corpus (tests/bad): every case exits 1 with its expected first diagnostic at the
//! expected file and line; the rendered diagnostics are snapshots.

use std::path::PathBuf;

use crate::common::{at_root, effectc};

struct Case {
    name: String,
    entry: PathBuf,
    code: String,
    /// `file:line` relative to the case folder, or `-`.
    at: String,
    args: Vec<String>,
}

fn cases() -> Vec<Case> {
    at_root();
    let mut out = Vec::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir("tests/bad")
        .expect("tests/bad exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    for dir in dirs {
        let expect = std::fs::read_to_string(dir.join("expect"))
            .unwrap_or_else(|_| panic!("{}/expect missing", dir.display()));
        let mut lines = expect.lines();
        let first = lines.next().unwrap_or_default();
        let (code, at) = first.split_once(' ').unwrap_or((first, "-"));
        let args = lines
            .find_map(|l| l.strip_prefix("args:"))
            .map(|a| a.split_whitespace().map(String::from).collect())
            .unwrap_or_default();
        let entry = std::fs::read_dir(&dir)
            .expect("case dir")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                let n = p
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                n == "effect.ron" || n.starts_with("shader.")
            })
            .min()
            .unwrap_or_else(|| panic!("{}: no effect.ron or shader.* entry", dir.display()));
        out.push(Case {
            name: dir
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            entry,
            code: code.trim().to_string(),
            at: at.trim().to_string(),
            args,
        });
    }
    out
}

#[test]
fn the_corpus_has_at_least_25_cases() {
    assert!(cases().len() >= 25, "{} cases", cases().len());
}

#[test]
fn every_bad_case_fails_at_the_expected_place() {
    let mut wrong = Vec::new();
    for case in cases() {
        let entry = case.entry.to_string_lossy().into_owned();
        let mut args = vec!["check", entry.as_str(), "--message-format", "json"];
        args.extend(case.args.iter().map(String::as_str));
        let (code, out, err) = effectc(&args);
        if code != 1 {
            wrong.push(format!("{}: exit {code}, expected 1\n{err}", case.name));
            continue;
        }
        let json: serde_json::Value = match serde_json::from_str(&out) {
            Ok(v) => v,
            Err(e) => {
                wrong.push(format!("{}: no JSON ({e}): {out}", case.name));
                continue;
            }
        };
        let first = json
            .as_array()
            .and_then(|a| a.iter().find(|d| d["severity"] == "error"));
        let Some(first) = first else {
            wrong.push(format!("{}: no error reported", case.name));
            continue;
        };
        let got_code = first["code"].as_str().unwrap_or_default();
        let primary = first["labels"]
            .as_array()
            .and_then(|l| l.iter().find(|l| l["primary"] == true));
        let dir = format!(
            "{}/",
            case.entry
                .parent()
                .map(|p| p.to_string_lossy().into_owned())
                .unwrap_or_default()
        );
        let got_at = primary
            .map(|l| {
                format!(
                    "{}:{}",
                    l["file"]
                        .as_str()
                        .unwrap_or_default()
                        .trim_start_matches(&dir),
                    l["line"]
                )
            })
            .unwrap_or_else(|| "-".into());
        if got_code != case.code || got_at != case.at {
            wrong.push(format!(
                "{}: got {got_code} {got_at}, expected {} {}",
                case.name, case.code, case.at
            ));
        }
        // The human rendering is a snapshot too.
        let mut args = vec!["check", entry.as_str(), "--color", "never"];
        args.extend(case.args.iter().map(String::as_str));
        let (_, _, rendered) = effectc(&args);
        insta::assert_snapshot!(format!("bad__{}", case.name), rendered);
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_missing_file_and_a_usage_error_have_their_exit_codes() {
    assert_eq!(effectc(&["compile", "no/such/effect.ron"]).0, 1);
    assert_eq!(effectc(&["compile", "--no-such-flag", "x.ron"]).0, 2);
    assert_eq!(effectc(&["compile"]).0, 2);
}

/// `effectc compile` reads the written WGSL back only with `--verify`, but WGSL nested too
/// deeply for the WGSL parsers is still read back and refused (E0303), as `check` refuses it.
#[test]
fn compile_without_verify_still_refuses_wgsl_nested_too_deeply() {
    at_root();
    let out = tempfile::tempdir().expect("temp dir");
    let dir = out.path().to_string_lossy().into_owned();
    let shader = "tests/bad/wgsl_too_deep/shader.frag";
    for verify in [false, true] {
        let mut args = vec!["compile", shader, "-o", dir.as_str(), "--color", "never"];
        if verify {
            args.push("--verify");
        }
        let (code, _, err) = effectc(&args);
        assert_eq!(code, 1, "--verify {verify}: {err}");
        assert!(err.contains("error[E0303]"), "--verify {verify}: {err}");
    }
}
