//! The one-way path from the scenario to the physics: the physics modules take their own
//! value types and never name the scenario; only the orchestration reads it.

use std::path::{Path, PathBuf};

/// Sources that may read a scenario (relative to `src/`): the scenario itself, the crate
/// root's module list and its one error type (over every layer's errors), and the
/// orchestration of runs, sweeps, trips, checks and workloads.
const ORCHESTRATION: [&str; 9] = [
    "scenario/",
    "lib.rs",
    "error.rs",
    "run.rs",
    "sweep.rs",
    "check.rs",
    "workload.rs",
    "trip/plan.rs",
    "trip/run.rs",
];

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("source folder") {
        let path = entry.expect("source entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a source file outside its unit tests, without comments.
fn library_code(text: &str) -> String {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    code.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Whether `code` names the scenario module or one of its own types as a word.
fn names_the_scenario(code: &str) -> Option<&'static str> {
    if code.contains("crate::scenario") {
        return Some("crate::scenario");
    }
    for word in ["Scenario", "ScenarioFile", "ScenarioError"] {
        let hit = code.match_indices(word).any(|(i, _)| {
            let before = code[..i].chars().next_back();
            let after = code[i + word.len()..].chars().next();
            let is_ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
            !is_ident(before) && !is_ident(after)
        });
        if hit {
            return Some(word);
        }
    }
    None
}

/// A `tests.rs` that its parent module (`x.rs` or `x/mod.rs` beside it, for `x/tests.rs`)
/// declares as `#[cfg(test)] mod tests;`: unit-test code as a whole, like the
/// `#[cfg(test)]` part of a file.
fn is_unit_test_file(path: &Path) -> bool {
    if path.file_name().is_none_or(|n| n != "tests.rs") {
        return false;
    }
    let dir = path.parent().expect("a folder");
    let parents = [dir.with_extension("rs"), dir.join("mod.rs")];
    parents
        .iter()
        .any(|p| std::fs::read_to_string(p).is_ok_and(|t| t.contains("#[cfg(test)]\nmod tests;")))
}

#[test]
fn physics_modules_never_see_the_scenario() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    assert!(files.len() > 20, "found {} sources", files.len());
    let mut offenders = Vec::new();
    for path in &files {
        let rel = path
            .strip_prefix(&src)
            .expect("under src")
            .to_string_lossy()
            .replace('\\', "/");
        if ORCHESTRATION.iter().any(|o| rel.starts_with(o)) {
            continue;
        }
        if is_unit_test_file(path) {
            continue;
        }
        let text = std::fs::read_to_string(path).expect("readable source");
        if let Some(word) = names_the_scenario(&library_code(&text)) {
            offenders.push(format!("{rel} ({word})"));
        }
    }
    assert!(
        offenders.is_empty(),
        "physics modules that name the scenario: {}",
        offenders.join(", ")
    );
}

#[test]
fn the_check_finds_a_scenario_in_code_but_not_in_comments_or_tests() {
    let code = library_code("use crate::scenario::Scenario;\n");
    assert_eq!(names_the_scenario(&code), Some("crate::scenario"));
    let code = library_code("pub fn new(s: &Scenario) -> Self {\n");
    assert_eq!(names_the_scenario(&code), Some("Scenario"));
    let code = library_code("/// Built from a `Scenario`.\npub fn f() {}\n");
    assert_eq!(names_the_scenario(&code), None);
    let code = library_code("pub fn f() {}\n#[cfg(test)]\nmod tests { use Scenario; }\n");
    assert_eq!(names_the_scenario(&code), None);
    let code = library_code("pub struct ScenarioLike; fn scenario_key() {}\n");
    assert_eq!(names_the_scenario(&code), None);
    // A unit-test file counts as test code only when its parent declares it so.
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    assert!(is_unit_test_file(&src.join("swab/tests.rs")));
    assert!(is_unit_test_file(&src.join("sim/tests.rs")));
    assert!(!is_unit_test_file(&src.join("swab.rs")));
    assert!(!is_unit_test_file(&src.join("geometry/tests.rs")));
}
