//! `tripsim modes`: the axial natural frequencies and mode shapes of the finite-element
//! string, and its folder (modes.csv and the mode-shape figures).

use super::input::{quantity, Input};
use crate::figures::chart::{write_figure, Figure};
use crate::terminal::modes_table;
use crate::write::csv::number;
use crate::write::folder::{self, write_dir_atomically, Target};
use anyhow::{Context, Result};

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Top {
    Fixed,
    Line,
    Free,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum MassFlag {
    Consistent,
    Lumped,
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn modes(
    input: &Input,
    top: Top,
    elements: Option<usize>,
    element_length: Option<&str>,
    count: usize,
    mass: Option<MassFlag>,
    out: Option<&std::path::Path>,
    json: bool,
) -> Result<()> {
    use tripsim::scenario::ModelKind;
    use tripsim::string::mesh::{MassModel, Mesh, TopBoundary};
    let flag_mesh = match (elements, element_length) {
        (Some(0), _) => anyhow::bail!("--elements: must be at least 1"),
        (Some(n), _) => Some(Mesh::Elements(n)),
        (None, Some(h)) => Some(Mesh::ElementLength(quantity(
            "--element-length",
            h,
            tripsim::units::Dimension::Length,
        )?)),
        (None, None) => None,
    };
    if count == 0 {
        anyhow::bail!("--count: must be at least 1");
    }
    let (scenario, name) = input.load()?;
    let out = &folder::Target::new(
        &input.out_folder(out, "out-modes"),
        input.scenario.as_deref(),
    )?;
    // Flags override the scenario's [model]; without either, 10 m consistent elements.
    let (scenario_mesh, scenario_mass) = match &scenario.model {
        ModelKind::Distributed { mesh, mass, .. } => (Some(*mesh), Some(*mass)),
        ModelKind::TwoMass => (None, None),
    };
    let (mesh, mesh_from) = match (flag_mesh, scenario_mesh) {
        (Some(m), _) => (m, "flag"),
        (None, Some(m)) => (m, "scenario [model]"),
        (None, None) => (Mesh::ElementLength(10.0), "default"),
    };
    let (mass, mass_from) = match (mass, scenario_mass) {
        (Some(MassFlag::Lumped), _) => (MassModel::Lumped, "flag"),
        (Some(MassFlag::Consistent), _) => (MassModel::Consistent, "flag"),
        (None, Some(m)) => (m, "scenario [model]"),
        (None, None) => (MassModel::Consistent, "default"),
    };
    let boundary = match top {
        Top::Fixed => TopBoundary::Fixed,
        Top::Free => TopBoundary::Free,
        Top::Line => match TopBoundary::hoist_at_rest(scenario.system()) {
            line @ TopBoundary::Line(_) => line,
            _ => anyhow::bail!("--top line: the hoist is a prescribed force, so there is no drilling line; use --top free or --top fixed"),
        },
    };
    // The tridiagonal solver: O(n) per mode, so any mesh the mesher accepts is solved
    // for the modes asked for.
    let modes =
        tripsim::string::mesh::modes_tridiagonal(scenario.system(), mesh, mass, boundary, count)
            .map_err(|e| anyhow::anyhow!("modes of {name}: {e}"))?;
    let written = write_modes(out, &modes)?;
    if json {
        // `frequencies_Hz` ascending, `shapes`, `node_depths_m`.
        let doc = crate::write::json::unit_keys(serde_json::to_value(&modes)?);
        outln!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        out!(
            "{}",
            modes_table::modes_table(
                &name,
                &modes,
                modes.node_depths_m.len() - 1,
                mesh_from,
                mass_from
            )
        );
    }
    super::wrote(out, "modes.csv, mode shapes .png/.svg", written, json)
}

/// modes.csv (frequencies and shapes by node) and figures of the first mode shapes, two per
/// figure, scaled to unit largest displacement.
fn write_modes(out: &Target, modes: &tripsim::string::mesh::Modes) -> Result<folder::Written> {
    write_dir_atomically(out, |dir| {
        let path = dir.join("modes.csv");
        let mut w = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        let (depth_name, depth_unit) = crate::shown::key("depth_m");
        let mut header = vec![depth_name];
        header.extend(
            modes
                .frequencies_hz
                .iter()
                .enumerate()
                .map(|(j, f)| format!("mode_{}_{}_Hz", j + 1, number(*f))),
        );
        w.write_record(&header)?;
        for (i, depth) in modes.node_depths_m.iter().enumerate() {
            let mut rec = vec![number(*depth / depth_unit)];
            rec.extend(modes.shapes.iter().map(|shape| number(shape[i])));
            w.write_record(&rec)?;
        }
        w.flush()?;
        let unit = |shape: &[f64]| {
            let m = shape.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            shape
                .iter()
                .map(|v| if m > 0.0 { v / m } else { 0.0 })
                .collect::<Vec<f64>>()
        };
        let shapes: Vec<Vec<f64>> = modes.shapes.iter().map(|s| unit(s)).collect();
        for pair in 0..shapes.len().min(4).div_ceil(2) {
            let (a, b) = (2 * pair, (2 * pair + 1).min(shapes.len() - 1));
            let label = |j: usize| format!("mode {}: {:.4} Hz", j + 1, modes.frequencies_hz[j]);
            let (la, lb) = (label(a), label(b));
            let stem = format!("mode_shapes_{}_{}", a + 1, b + 1);
            write_figure(
                dir,
                &Figure {
                    file_stem: &stem,
                    title: "Axial mode shapes of the string (largest displacement = 1)",
                    y_label: "axial displacement [-]",
                    x_label: "depth [m]",
                    x: &modes.node_depths_m,
                    top: &shapes[a],
                    bottom: &shapes[b],
                    top_label: &la,
                    bottom_label: &lb,
                    marker: None,
                    level: None,
                },
            )?;
        }
        Ok(())
    })
}
