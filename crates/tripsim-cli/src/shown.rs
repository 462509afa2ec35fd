//! The unit system of what a command prints, writes to its tables and draws (`--units`,
//! `[output] units`; SI by default). Values are SI everywhere inside; this is the one
//! place they are converted on their way out, by the factors of
//! [`tripsim::units::FIELD_SUFFIXES`]. summary.json and the `--json` documents stay SI.

use std::sync::OnceLock;
use tripsim::study::sweep::{Cell, Column};
use tripsim::units::{field_key, from_si, Dimension, UnitSystem};

static SYSTEM: OnceLock<UnitSystem> = OnceLock::new();

/// Choose the unit system once, when the scenario has been read.
pub fn set(system: UnitSystem) {
    let _ = SYSTEM.set(system);
}

pub fn system() -> UnitSystem {
    SYSTEM.get().copied().unwrap_or_default()
}

pub fn field() -> bool {
    system() == UnitSystem::Field
}

/// A table column's name in the chosen system, and the SI value of one unit of it.
pub fn key(name: &str) -> (String, f64) {
    if field() {
        field_key(name)
    } else {
        (name.to_string(), 1.0)
    }
}

/// A table's columns in the chosen system: names with the field unit, numbers divided by
/// the factor, the Parquet `unit` metadata spelled as the name's suffix.
pub fn columns(columns: Vec<Column>) -> Vec<Column> {
    if !field() {
        return columns;
    }
    columns
        .into_iter()
        .map(|c| {
            let (name, factor) = field_key(&c.name);
            if factor == 1.0 {
                return Column { name, ..c };
            }
            let unit = field_unit(&c.unit);
            Column {
                name,
                unit,
                cells: c
                    .cells
                    .into_iter()
                    .map(|cell| match cell {
                        Cell::Number(v) => Cell::Number(v / factor),
                        t => t,
                    })
                    .collect(),
            }
        })
        .collect()
}

/// The field spelling of an SI unit symbol, for Parquet metadata.
fn field_unit(si: &str) -> String {
    match si {
        "N" => "klbf",
        "Pa" => "psi",
        "kg/m3" => "ppg",
        "m" => "ft",
        "m/s" => "ft/min",
        "m/s2" => "ft/s2",
        "m3" => "bbl",
        "kg/m" => "lb/ft",
        "N/m" => "lbf/ft",
        "N m" => "klbf ft",
        "Pa s" => "cP",
        other => other,
    }
    .to_string()
}

/// A quantity's kind for axes and the terminal: its SI display unit and scale, its field
/// unit and the SI value of one field unit (the factors of `FIELD_SUFFIXES`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Force,
    Length,
    Speed,
    Pressure,
    Density,
}

impl Kind {
    /// (unit, SI value of one unit) in the chosen system.
    fn unit_factor(self) -> (&'static str, f64) {
        let si = |k: &str| field_key(k).1;
        match (self, field()) {
            (Kind::Force, false) => ("kN", 1e3),
            (Kind::Force, true) => ("klbf", si("x_N")),
            (Kind::Length, false) => ("m", 1.0),
            (Kind::Length, true) => ("ft", si("x_m")),
            (Kind::Speed, false) => ("m/s", 1.0),
            (Kind::Speed, true) => ("ft/min", si("x_m_s")),
            (Kind::Pressure, false) => ("kPa", 1e3),
            (Kind::Pressure, true) => ("psi", si("x_Pa")),
            (Kind::Density, false) => ("kg/m3", 1.0),
            (Kind::Density, true) => ("ppg", si("x_kg_m3")),
        }
    }

    /// The display unit: `kN`, `klbf`, `m`, `ft`, ...
    pub fn unit(self) -> &'static str {
        self.unit_factor().0
    }

    /// An SI value in the display unit.
    pub fn of(self, si: f64) -> f64 {
        si / self.unit_factor().1
    }

    /// Decimals that show a value of this kind to the rig's resolution.
    fn decimals(self) -> usize {
        match (self, field()) {
            (Kind::Speed, false) => 3,
            (Kind::Speed, true) => 0,
            (Kind::Density, true) => 2,
            _ => 1,
        }
    }

    /// An SI value with its display unit, e.g. `"1234.5 kN"`, `"277.5 klbf"`; a pressure in
    /// both systems (`"25.3 kPa (3.7 psi)"`, `"3.7 psi (25.3 kPa)"`, MPa from 10 MPa on).
    pub fn show(self, si: f64) -> String {
        if self == Kind::Pressure {
            return pressure(si);
        }
        let d = self.decimals();
        format!("{:.d$} {}", self.of(si), self.unit())
    }

    /// An axis or column label: `"hook load [klbf]"`.
    pub fn label(self, what: &str) -> String {
        format!("{what} [{}]", self.unit())
    }
}

/// A pressure in kPa (MPa from 10 MPa on) and psi, the chosen system's first.
pub fn pressure(p: f64) -> String {
    let psi = from_si(p, "psi", Dimension::Pressure).unwrap_or(f64::NAN);
    let si = if p.abs() >= 1e7 {
        format!("{:.2} MPa", p / 1e6)
    } else {
        format!("{:.1} kPa", p / 1e3)
    };
    let psi = format!("{psi:.1} psi");
    if field() {
        format!("{psi} ({si})")
    } else {
        format!("{si} ({psi})")
    }
}
