//! pressure_map.png: the transient mud model's annulus pressure less its pressure at rest
//! (the hydrostatic column) over depth (down) and time (across), as the force map draws
//! the string's force: blue a swab, red a surge, white the mud at rest. A run's map has
//! its output rows as columns; a trip's has one column per stand (at the stand's start),
//! each cell the stand's largest departure from rest there, swab or surge, over every
//! step of the stand.

use super::heatmap::{write_depth_time_map, DepthTimeMap};
use anyhow::Result;
use std::path::Path;
use tripsim::sim::annulus_map::{AnnulusPressureMap, TripAnnulusEnvelope};

/// The run's map, kPa.
pub(crate) fn write_run_map(dir: &Path, map: &AnnulusPressureMap) -> Result<()> {
    let values: Vec<Vec<f64>> = map
        .pressure_pa
        .iter()
        .map(|row| {
            row.iter()
                .zip(&map.static_pa)
                .map(|(p, p0)| (p - p0) / 1e3)
                .collect()
        })
        .collect();
    write_depth_time_map(
        dir,
        &DepthTimeMap {
            file_stem: "pressure_map",
            title: "Annulus pressure less hydrostatic (swab < 0 < surge)",
            value_label: "pressure - hydrostatic [kPa]",
            times_s: &map.times_s,
            depths_m: &map.depths_m,
            values: &values,
        },
    )
}

/// The trip's map, kPa: per stand and cell the envelope's end further from rest. Needs
/// two stands (a map of one column is not drawn).
pub(crate) fn write_trip_map(dir: &Path, env: &TripAnnulusEnvelope) -> Result<()> {
    if env.stands.len() < 2 {
        return Ok(());
    }
    let times: Vec<f64> = env.stands.iter().map(|s| s.start_s).collect();
    let values: Vec<Vec<f64>> = env
        .stands
        .iter()
        .map(|s| {
            (0..env.depths_m.len())
                .map(|i| {
                    let (lo, hi) = (
                        s.min_pa[i] - env.static_pa[i],
                        s.max_pa[i] - env.static_pa[i],
                    );
                    if hi.abs() >= lo.abs() {
                        hi / 1e3
                    } else {
                        lo / 1e3
                    }
                })
                .collect()
        })
        .collect();
    write_depth_time_map(
        dir,
        &DepthTimeMap {
            file_stem: "pressure_map",
            title: "Annulus pressure less hydrostatic, each stand's extreme",
            value_label: "pressure - hydrostatic [kPa]",
            times_s: &times,
            depths_m: &env.depths_m,
            values: &values,
        },
    )
}
