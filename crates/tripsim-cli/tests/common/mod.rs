//! Helpers shared by the command-line test files: run the real `tripsim` binary in a
//! working directory and read what it prints. Each test file uses a part of them.
#![allow(dead_code)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;
use std::process::Output;

/// Run `tripsim ARGS` with `dir` as the working directory.
pub fn tripsim(dir: &Path, args: &[&str]) -> Output {
    Command::cargo_bin("tripsim")
        .unwrap()
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

/// Run and insist on success; returns stdout.
pub fn ok(dir: &Path, args: &[&str]) -> String {
    let o = tripsim(dir, args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "tripsim {args:?} failed: {stderr}");
    String::from_utf8(o.stdout).unwrap()
}

/// Parse JSON output, showing the text when it is not JSON.
pub fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

pub const EXAMPLE: &str = include_str!("../../../../examples/paper-4500m.toml");

pub const FIGURES: [&str; 7] = [
    "displacement",
    "velocity",
    "acceleration",
    "tension",
    "hook_load",
    "pressure",
    "window_margin",
];

pub fn num(v: &Value, pointer: &str) -> f64 {
    v.pointer(pointer)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{pointer} is not a number"))
}

/// Sorted names of the entries of `dir`.
pub fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Every file a run writes.
pub fn output_files() -> Vec<String> {
    let mut files = vec![
        "report.html".to_string(),
        "summary.json".to_string(),
        "trace.csv".to_string(),
        "tripsim-manifest.txt".to_string(),
    ];
    for f in FIGURES {
        files.extend([format!("{f}.png"), format!("{f}.svg")]);
    }
    files.sort();
    files
}

/// Run, insist on failure before any work, and return stderr.
pub fn refused(dir: &Path, args: &[&str]) -> String {
    let o = tripsim(dir, args);
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "tripsim {args:?}: {stderr}");
    assert!(o.stdout.is_empty(), "tripsim {args:?} printed results");
    assert!(stderr.contains("--out"), "{stderr}");
    stderr
}

/// A spawned `tripsim` that is killed if the test fails before it ends.
#[cfg(unix)]
pub struct Spawned(pub std::process::Child);

#[cfg(unix)]
impl Spawned {
    pub fn new(dir: &Path, args: &[&str]) -> Self {
        let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("tripsim"))
            .current_dir(dir)
            .args(args)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        Self(child)
    }

    /// Send `signal` (e.g. "-INT") with kill(1).
    pub fn signal(&self, signal: &str) {
        let sent = std::process::Command::new("kill")
            .args([signal, &self.0.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
    }
}

#[cfg(unix)]
impl Drop for Spawned {
    fn drop(&mut self) {
        if let Ok(None) = self.0.try_wait() {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}
