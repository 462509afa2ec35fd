//! `tripsim check` names the gel's build-up law and refuses gels no law can carry.

mod common;
use common::*;

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");

/// The model table names the law and its readings; `--set mud.gel_law` switches it; a
/// 30-minute gel below the 10-minute one is refused before anything runs, naming the key
/// and the value as written, and nothing is written.
#[test]
fn check_prints_the_gel_law() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    let text = ok(dir.path(), &["check", "out.toml"]);
    let line = text
        .lines()
        .find(|l| l.contains("gel build-up with rest time"))
        .unwrap_or_else(|| panic!("no gel law in: {text}"));
    assert!(
        line.contains("log law") && line.contains("2.8728 Pa at 10 s"),
        "{line}"
    );
    let text = ok(
        dir.path(),
        &["check", "out.toml", "--set", "mud.gel_law=\"first-order\""],
    );
    assert!(text.contains("first-order law"), "{text}");
    assert!(text.contains("law = \"first-order\""), "{text}");
    let o = tripsim(
        dir.path(),
        &[
            "trip",
            "out.toml",
            "--out",
            "res",
            "--set",
            "mud.gel_30min=\"15 lbf/100ft2\"",
        ],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("mud.gel_30min") && err.contains("\"15 lbf/100ft2\""),
        "{err}"
    );
    assert!(!dir.path().join("res").exists());
}
