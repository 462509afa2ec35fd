//! What `tripsim check --json` and the Python package's `Scenario.check()` report: the
//! validated scenario and every quantity derived from it before a run, as one document.

use crate::scenario::ScenarioFile;

/// The check document of a validated scenario file:
///
/// - `scenario`: the validated file (SI);
/// - `gel_breaking`: the gel-breaking pressure of the annulus and the bore and the path
///   that governs (needs only the well, string and mud);
/// - with the run tables, `derived` (the two-mass model: masses, stiffness, stretch,
///   frequencies, line, friction and gel forces) and `hoisting` (the static pick-up,
///   slack-off and hanging loads and the hoisting system holding the pick-up load);
/// - with a `[trip]` table, `trip_plan` and `trip_workload`.
///
/// Keys name SI quantities with their unit suffix as the types serialise them.
pub fn document(file: &ScenarioFile) -> Result<serde_json::Value, crate::trip::TripError> {
    let to_value = |v: serde_json::Result<serde_json::Value>| {
        v.expect("the check document's types serialise to JSON")
    };
    let mut doc = serde_json::json!({
        "scenario": to_value(serde_json::to_value(file)),
        "gel_breaking": to_value(serde_json::to_value(crate::trip_speeds::gel_breaking(
            file.wellbore()
        ))),
    });
    if let Ok(s) = file.clone().into_run() {
        let derived = s.two_mass().report(s.system());
        doc["derived"] = to_value(serde_json::to_value(derived));
        let loads =
            crate::trip::plan::static_loads(&s, s.well.bit_depth_m, s.friction.kinetic_coefficient);
        doc["hoisting"] = serde_json::json!({
            "static_loads": to_value(serde_json::to_value(loads)),
            "at_rest": to_value(serde_json::to_value(crate::trip::HoistingReport::new(
                &s.rig,
                loads.pick_up_n
            ))),
        });
        if s.trip.is_some() {
            doc["trip_plan"] = to_value(serde_json::to_value(crate::trip::plan(&s)?));
            doc["trip_workload"] = to_value(serde_json::to_value(crate::trip::workload(&s)?));
        }
    }
    Ok(doc)
}
