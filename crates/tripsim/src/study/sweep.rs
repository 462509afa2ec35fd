//! Parameter sweeps: the cases of a sweep over scenario key paths, one case's row of the
//! result table, and the sensitivity of the results to each varied input.
//!
//! A sweep varies scenario values by the same key paths and value texts as `--set`
//! ([`apply_override`](crate::scenario::apply_override)): each case is a list of
//! `key.path=value` overrides applied to the base scenario's text, so a case is validated
//! exactly like a scenario file.
//!
//! - `key=start:stop:count`: `count` evenly spaced values, both ends included;
//! - `key=a,b,c`: the values as written (`"1200 kg/m3,1260 kg/m3"`, or names);
//! - `key=lo:hi`: a plain range, sampled by a Latin hypercube (with a sample count).
//!
//! Range ends are bare numbers (the key's SI unit) or numbers with one and the same unit
//! (`"10 ppg:11 ppg:5"`); values between are spaced in that unit and passed on with it.
//! Counted ranges and lists make a full grid; the first varied key changes slowest.

use crate::scenario::{Scenario, ScenarioError};
use crate::study::run::{RunError, SummaryRecord};
use crate::units::{parse_quantity, Dimension};
use rand_chacha::rand_core::{Rng, SeedableRng};

pub mod trips;

/// Most cases a sweep may have (a typo in a count should not start a week of runs).
pub const MAX_CASES: usize = 1_000_000;

/// A sweep specification that cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}: {reason}", flag(spec))]
pub struct SweepError {
    /// The `--vary` text (or flag) that is wrong.
    pub spec: String,
    pub reason: String,
}

/// The argument an error is about: `--vary key=...`, or a flag (`--samples`) as is.
fn flag(spec: &str) -> String {
    if spec.starts_with("--") {
        spec.to_string()
    } else if spec.is_empty() {
        "--vary".to_string()
    } else {
        format!("--vary {spec}")
    }
}

impl SweepError {
    fn new(spec: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            spec: spec.into(),
            reason: reason.into(),
        }
    }
}

/// A range end: a number in a unit as written (empty unit: the key's SI unit).
#[derive(Clone, Debug, PartialEq)]
pub struct Endpoint {
    pub value: f64,
    pub unit: String,
}

impl Endpoint {
    fn parse(spec: &str, text: &str) -> Result<Self, SweepError> {
        let text = text.trim().trim_matches('"').trim();
        let split = text
            .find(|c: char| c.is_whitespace() || (c.is_alphabetic() && c != 'e' && c != 'E'))
            .unwrap_or(text.len());
        let (number, unit) = text.split_at(split);
        let value: f64 = number.trim().parse().map_err(|_| {
            SweepError::new(
                spec,
                format!("range end \"{text}\" is not a number with an optional unit"),
            )
        })?;
        if !value.is_finite() {
            return Err(SweepError::new(
                spec,
                format!("range end \"{text}\" is not finite"),
            ));
        }
        Ok(Self {
            value,
            unit: unit.trim().to_string(),
        })
    }

    /// The value text passed on as an override: `1230` or `10.25 ppg`.
    fn text(&self, value: f64) -> String {
        let v = value + 0.0; // -0 -> 0
        if self.unit.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {}", self.unit)
        }
    }
}

/// The values one key takes.
#[derive(Clone, Debug, PartialEq)]
pub enum Values {
    /// `start:stop:count`: evenly spaced, both ends included.
    Range {
        start: Endpoint,
        stop: Endpoint,
        count: usize,
    },
    /// `a,b,c`: the value texts as written.
    List(Vec<String>),
    /// `lo:hi`: sampled by a Latin hypercube.
    Interval { lo: Endpoint, hi: Endpoint },
}

/// One varied key: `key.path` and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    pub key: String,
    pub values: Values,
    /// The specification as written (for messages and figure labels).
    pub spec: String,
}

impl Vary {
    /// Parse `key.path=start:stop:count`, `key.path=a,b,c` or `key.path=lo:hi`.
    pub fn parse(spec: &str) -> Result<Self, SweepError> {
        let (key, values) = spec.split_once('=').ok_or_else(|| {
            SweepError::new(
                spec,
                "not of the form key.path=start:stop:count, key.path=a,b,c or key.path=lo:hi",
            )
        })?;
        let key = key.trim();
        if key.is_empty() {
            return Err(SweepError::new(spec, "empty key path"));
        }
        let text = values.trim();
        let values = if text.contains(',') {
            let items: Vec<String> = text
                .split(',')
                .map(|v| v.trim().trim_matches('"').trim().to_string())
                .collect();
            if items.iter().any(String::is_empty) {
                return Err(SweepError::new(spec, "empty value in the list"));
            }
            if items.len() > MAX_CASES {
                return Err(SweepError::new(
                    spec,
                    format!(
                        "the list has {} values, past the limit of {MAX_CASES} cases of a sweep",
                        items.len()
                    ),
                ));
            }
            Values::List(items)
        } else {
            let parts: Vec<&str> = text.split(':').collect();
            match parts.as_slice() {
                [one] => Values::List(vec![one.trim().trim_matches('"').trim().to_string()]),
                [lo, hi] => {
                    let (lo, hi) = (Endpoint::parse(spec, lo)?, Endpoint::parse(spec, hi)?);
                    same_unit(spec, &lo, &hi)?;
                    Values::Interval { lo, hi }
                }
                [start, stop, count] => {
                    let (start, stop) =
                        (Endpoint::parse(spec, start)?, Endpoint::parse(spec, stop)?);
                    same_unit(spec, &start, &stop)?;
                    let count = range_count(spec, count.trim())?;
                    if count == 0 || (count == 1 && start.value != stop.value) {
                        return Err(SweepError::new(
                            spec,
                            format!("count must be at least 2 for a range, got {count}"),
                        ));
                    }
                    Values::Range { start, stop, count }
                }
                _ => {
                    return Err(SweepError::new(
                        spec,
                        "a range is start:stop:count or lo:hi",
                    ))
                }
            }
        };
        Ok(Self {
            key: key.to_string(),
            values,
            spec: spec.to_string(),
        })
    }

    /// How many grid levels a counted range or list has (`None` for a plain range).
    pub fn level_count(&self) -> Option<usize> {
        match &self.values {
            Values::List(items) => Some(items.len()),
            Values::Range { count, .. } => Some(*count),
            Values::Interval { .. } => None,
        }
    }

    /// The grid levels of a counted range or list, as value texts.
    fn levels(&self) -> Option<Vec<String>> {
        match &self.values {
            Values::List(items) => Some(items.clone()),
            Values::Range { start, stop, count } => Some(
                (0..*count)
                    .map(|i| {
                        let v = if *count == 1 {
                            start.value
                        } else if i + 1 == *count {
                            stop.value
                        } else {
                            start.value + (stop.value - start.value) * i as f64 / (count - 1) as f64
                        };
                        start.text(v)
                    })
                    .collect(),
            ),
            Values::Interval { .. } => None,
        }
    }
}

/// The count of `start:stop:count`: a whole number up to [`MAX_CASES`], refused here, as
/// written, before any level is made (a count of 1e9 would otherwise allocate its levels).
fn range_count(spec: &str, text: &str) -> Result<usize, SweepError> {
    let digits = !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit());
    if !digits {
        return Err(SweepError::new(
            spec,
            format!("count \"{text}\" is not a whole number"),
        ));
    }
    match text.parse::<usize>() {
        Ok(count) if count <= MAX_CASES => Ok(count),
        _ => Err(SweepError::new(
            spec,
            format!("count {text} is past the limit of {MAX_CASES} cases of a sweep"),
        )),
    }
}

fn same_unit(spec: &str, a: &Endpoint, b: &Endpoint) -> Result<(), SweepError> {
    if a.unit == b.unit {
        Ok(())
    } else {
        Err(SweepError::new(
            spec,
            format!(
                "both ends need the same unit, got \"{}\" and \"{}\"",
                a.unit, b.unit
            ),
        ))
    }
}

/// How the cases are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// Every combination of the levels of counted ranges and lists.
    Grid,
    /// `samples` Latin-hypercube samples over plain ranges (McKay, Beckman and Conover 1979:
    /// each range is cut into `samples` equal strata and each stratum is used exactly once),
    /// drawn from ChaCha8 seeded with `seed`.
    LatinHypercube { samples: usize, seed: u64 },
}

/// The varied keys and how they are sampled.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub varies: Vec<Vary>,
    pub sampling: Sampling,
}

/// One key's value in a case: the text passed as `key=text`, and its SI value where the
/// text is a number or a quantity with a unit (NaN for a name such as `general_steel`).
#[derive(Clone, Debug, PartialEq)]
pub struct CaseValue {
    pub key: String,
    pub text: String,
    pub si: f64,
    /// Grid level (index into the key's levels); `None` for Latin-hypercube samples.
    pub level: Option<usize>,
}

/// One case of a sweep, numbered from 0 in the order of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    pub index: usize,
    pub values: Vec<CaseValue>,
}

impl Case {
    /// A case from its `key.path=value` overrides (as [`Case::overrides`] gives them).
    pub fn from_overrides(index: usize, overrides: &[String]) -> Result<Self, SweepError> {
        let values = overrides
            .iter()
            .map(|o| {
                let (key, text) = o
                    .split_once('=')
                    .ok_or_else(|| SweepError::new(o, "not of the form key.path=value"))?;
                Ok(case_value(key.trim(), text.trim().to_string(), None))
            })
            .collect::<Result<Vec<_>, SweepError>>()?;
        Ok(Self { index, values })
    }

    /// The case's `key.path=value` overrides, applied after the sweep's fixed `--set`s.
    pub fn overrides(&self) -> Vec<String> {
        self.values
            .iter()
            .map(|v| format!("{}={}", v.key, v.text))
            .collect()
    }
}

/// Every dimension a scenario value can have, for reading the SI value of a value text.
const DIMENSIONS: [Dimension; 15] = [
    Dimension::Length,
    Dimension::Mass,
    Dimension::Time,
    Dimension::Density,
    Dimension::Pressure,
    Dimension::Force,
    Dimension::MassPerLength,
    Dimension::Speed,
    Dimension::Acceleration,
    Dimension::Viscosity,
    Dimension::Stiffness,
    Dimension::DampingCoefficient,
    Dimension::Angle,
    Dimension::Frequency,
    Dimension::Area,
];

/// SI value of a value text and the SI unit, if it has one: a bare number is already SI
/// (unit unknown: ""), a quantity with a unit is converted by the dimension that unit
/// belongs to; anything else (a name) is NaN.
pub fn si_value(text: &str) -> (f64, &'static str) {
    let t = text.trim().trim_matches('"').trim();
    if let Ok(v) = t.parse::<f64>() {
        return (v, "");
    }
    for d in DIMENSIONS {
        if let Ok(v) = parse_quantity(t, d) {
            return (v, d.si_unit());
        }
    }
    (f64::NAN, "")
}

fn case_value(key: &str, text: String, level: Option<usize>) -> CaseValue {
    CaseValue {
        key: key.to_string(),
        si: si_value(&text).0,
        text,
        level,
    }
}

impl Plan {
    /// Check the plan and count its cases without making them: every key varied once, the
    /// sampling fits the ranges, and the number of cases (the product of the grid's level
    /// counts, or the samples) within [`MAX_CASES`].
    pub fn case_count(&self) -> Result<usize, SweepError> {
        if self.varies.is_empty() {
            return Err(SweepError::new("", "give at least one --vary"));
        }
        for (i, v) in self.varies.iter().enumerate() {
            if self.varies[..i].iter().any(|w| w.key == v.key) {
                return Err(SweepError::new(&v.spec, "this key is varied twice"));
            }
        }
        match self.sampling {
            Sampling::Grid => {
                let mut total = 1usize;
                for v in &self.varies {
                    let n = v.level_count().ok_or_else(|| {
                        SweepError::new(
                            &v.spec,
                            "a plain range lo:hi is sampled: give --samples N, or a count (lo:hi:count)",
                        )
                    })?;
                    // Saturating: any product past the limit is refused the same way.
                    total = total.saturating_mul(n);
                }
                if total > MAX_CASES {
                    let specs: Vec<&str> = self.varies.iter().map(|v| v.spec.as_str()).collect();
                    let product = self
                        .varies
                        .iter()
                        .map(|v| v.level_count().unwrap_or(0).to_string())
                        .collect::<Vec<_>>()
                        .join(" x ");
                    return Err(SweepError::new(
                        specs.join(" --vary "),
                        format!(
                            "the grid has {product} cases, past the limit of {MAX_CASES} cases of a sweep"
                        ),
                    ));
                }
                Ok(total)
            }
            Sampling::LatinHypercube { samples, .. } => {
                if samples == 0 || samples > MAX_CASES {
                    return Err(SweepError::new(
                        "--samples",
                        format!("must be 1 to {MAX_CASES} (the limit of cases of a sweep), got {samples}"),
                    ));
                }
                if let Some(v) = self
                    .varies
                    .iter()
                    .find(|v| !matches!(v.values, Values::Interval { .. }))
                {
                    return Err(SweepError::new(
                        &v.spec,
                        "with --samples every --vary is a plain range lo:hi",
                    ));
                }
                Ok(samples)
            }
        }
    }

    /// Check the plan and list its cases, in table order.
    pub fn cases(&self) -> Result<Vec<Case>, SweepError> {
        let total = self.case_count()?;
        match self.sampling {
            Sampling::Grid => self.grid(total),
            Sampling::LatinHypercube { samples, seed } => self.latin_hypercube(samples, seed),
        }
    }

    /// The full grid of `total` cases (counted and checked by [`Plan::case_count`]).
    fn grid(&self, total: usize) -> Result<Vec<Case>, SweepError> {
        let mut levels = Vec::with_capacity(self.varies.len());
        for v in &self.varies {
            levels.push(v.levels().ok_or_else(|| {
                SweepError::new(
                    &v.spec,
                    "a plain range lo:hi is sampled: give --samples N, or a count (lo:hi:count)",
                )
            })?);
        }
        let mut cases = Vec::with_capacity(total);
        for index in 0..total {
            // Mixed-radix digits, the last key fastest.
            let mut rest = index;
            let mut digits = vec![0; levels.len()];
            for (d, l) in digits.iter_mut().zip(&levels).rev() {
                *d = rest % l.len();
                rest /= l.len();
            }
            let values = self
                .varies
                .iter()
                .zip(&levels)
                .zip(&digits)
                .map(|((v, l), &d)| case_value(&v.key, l[d].clone(), Some(d)))
                .collect();
            cases.push(Case { index, values });
        }
        Ok(cases)
    }

    fn latin_hypercube(&self, samples: usize, seed: u64) -> Result<Vec<Case>, SweepError> {
        let mut ranges = Vec::with_capacity(self.varies.len());
        for v in &self.varies {
            match &v.values {
                Values::Interval { lo, hi } => ranges.push((lo, hi)),
                _ => {
                    return Err(SweepError::new(
                        &v.spec,
                        "with --samples every --vary is a plain range lo:hi",
                    ))
                }
            }
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut columns = Vec::with_capacity(ranges.len());
        // Per key: a random permutation of the strata (Fisher-Yates), then one uniform
        // position inside each stratum.
        for (lo, hi) in &ranges {
            let mut strata: Vec<usize> = (0..samples).collect();
            for i in (1..samples).rev() {
                let j = below(&mut rng, i + 1);
                strata.swap(i, j);
            }
            let column: Vec<String> = strata
                .iter()
                .map(|&s| {
                    let u = unit_interval(&mut rng);
                    let fraction = (s as f64 + u) / samples as f64;
                    lo.text(lo.value + (hi.value - lo.value) * fraction)
                })
                .collect();
            columns.push(column);
        }
        Ok((0..samples)
            .map(|index| Case {
                index,
                values: self
                    .varies
                    .iter()
                    .zip(&columns)
                    .map(|(v, c)| case_value(&v.key, c[index].clone(), None))
                    .collect(),
            })
            .collect())
    }
}

/// Uniform in [0, 1) from the top 53 bits of one draw.
fn unit_interval(rng: &mut impl Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Uniform integer in 0..n by rejection (no modulo bias).
fn below(rng: &mut impl Rng, n: usize) -> usize {
    let n = n as u64;
    let zone = u64::MAX - (u64::MAX % n);
    loop {
        let x = rng.next_u64();
        if x < zone {
            return (x % n) as usize;
        }
    }
}

/// Build one case's scenario: the base text, the fixed overrides, then the case's.
pub fn case_scenario(
    base_toml: &str,
    fixed: &[String],
    case: &Case,
) -> Result<Scenario, ScenarioError> {
    let mut overrides = fixed.to_vec();
    overrides.extend(case.overrides());
    Scenario::from_toml_str_with_overrides(base_toml, &overrides)
}

/// A table cell.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    Number(f64),
    Text(String),
}

/// SI unit of a summary field, from its name's unit suffix (the library's naming rule);
/// empty for counts and ratios.
pub fn unit_of_field(name: &str) -> &'static str {
    const SUFFIXES: [(&str, &str); 9] = [
        ("_kg_m3", "kg/m3"),
        ("_m_s2", "m/s2"),
        ("_m_s", "m/s"),
        ("_pa", "Pa"),
        ("_n", "N"),
        ("_j", "J"),
        ("_s", "s"),
        ("_m", "m"),
        ("_hz", "Hz"),
    ];
    SUFFIXES
        .iter()
        .find(|(s, _)| name.ends_with(s))
        .map_or("", |(_, u)| u)
}

/// The summary's numbers as flat named values (`distributed.force.peak_force_n` for nested
/// entries); an absent time (a body that never moved) is NaN.
pub fn summary_values(record: &SummaryRecord) -> Vec<(String, f64)> {
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, f64)>) {
        match v {
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    let name = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(&name, v, out);
                }
            }
            serde_json::Value::Number(n) => {
                out.push((prefix.to_string(), n.as_f64().unwrap_or(f64::NAN)))
            }
            serde_json::Value::Null => out.push((prefix.to_string(), f64::NAN)),
            serde_json::Value::Bool(b) => out.push((prefix.to_string(), f64::from(u8::from(*b)))),
            serde_json::Value::String(_) | serde_json::Value::Array(_) => {}
        }
    }
    let mut out = Vec::new();
    let value = serde_json::to_value(record).expect("a summary serialises");
    walk("", &value, &mut out);
    out
}

/// One case's outcome as the sweep table keeps it: its inputs and summary (or why it
/// failed), never its trace.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseResult {
    pub case: Case,
    pub outcome: Result<Vec<(String, f64)>, String>,
}

/// Run one case (validated beforehand) and keep only its summary.
pub fn run_case(base_toml: &str, fixed: &[String], case: &Case) -> CaseResult {
    let outcome = case_scenario(base_toml, fixed, case)
        .map_err(|e| e.to_string())
        .and_then(|s| {
            crate::study::run::run(&s)
                .map(|r| summary_values(&r.summary_record()))
                .map_err(|e: RunError| e.to_string())
        });
    CaseResult {
        case: case.clone(),
        outcome,
    }
}

/// A column of the sweep table.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    pub name: String,
    /// SI unit, empty for texts, counts and numbers whose unit the sweep cannot know.
    pub unit: String,
    pub cells: Vec<Cell>,
}

/// The sweep table: one row per case in the order given. Columns: `case`; per varied key
/// (those of the first case) the value as passed (`mud.density`) and its SI value
/// (`mud.density_si`); every summary output, named by [`crate::units::output_key`]
/// (`peak_hook_load_N`); `error` (empty when the case ran).
pub fn table(results: &[CaseResult]) -> Vec<Column> {
    let n = results.len();
    let mut columns = vec![Column {
        name: "case".into(),
        unit: String::new(),
        cells: results
            .iter()
            .map(|r| Cell::Number(r.case.index as f64))
            .collect(),
    }];
    let keys: Vec<String> = results
        .first()
        .map(|r| r.case.values.iter().map(|v| v.key.clone()).collect())
        .unwrap_or_default();
    for (k, key) in keys.iter().enumerate() {
        let unit = results
            .first()
            .map_or("", |r| si_value(&r.case.values[k].text).1);
        columns.push(Column {
            name: key.clone(),
            unit: String::new(),
            cells: results
                .iter()
                .map(|r| Cell::Text(r.case.values[k].text.clone()))
                .collect(),
        });
        columns.push(Column {
            name: format!("{key}_si"),
            unit: unit.to_string(),
            cells: results
                .iter()
                .map(|r| Cell::Number(r.case.values[k].si))
                .collect(),
        });
    }
    // Output names in the order of the first case that ran (then any others').
    let mut names: Vec<String> = Vec::new();
    for r in results {
        if let Ok(values) = &r.outcome {
            for (name, _) in values {
                if !names.contains(name) {
                    names.push(name.clone());
                }
            }
        }
    }
    for name in &names {
        let cells = results
            .iter()
            .map(|r| {
                let v = r
                    .outcome
                    .as_ref()
                    .ok()
                    .and_then(|values| values.iter().find(|(k, _)| k == name).map(|(_, v)| *v));
                Cell::Number(v.unwrap_or(f64::NAN))
            })
            .collect();
        let field = name.rsplit('.').next().unwrap_or(name);
        columns.push(Column {
            name: crate::units::output_key(name),
            unit: unit_of_field(field).to_string(),
            cells,
        });
    }
    columns.push(Column {
        name: "error".into(),
        unit: String::new(),
        cells: results
            .iter()
            .map(|r| Cell::Text(r.outcome.as_ref().err().cloned().unwrap_or_default()))
            .collect(),
    });
    debug_assert!(columns.iter().all(|c| c.cells.len() == n));
    columns
}

/// One bar of a tornado figure: the mean output at a varied input's low and high end,
/// around the mean over all cases.
#[derive(Clone, Debug, PartialEq)]
pub struct Effect {
    pub input: String,
    pub output: String,
    /// What "low" and "high" are, as value texts.
    pub low_label: String,
    pub high_label: String,
    /// Mean of the output over all cases that ran.
    pub baseline: f64,
    pub low: f64,
    pub high: f64,
}

/// Largest effect, relative to the output's mean over the cases, that is taken for the
/// results' numerical noise and reported as no effect rather than a bar.
///
/// An input that does not change an output still shows a difference: the mean over the
/// cases and the mean at a level are sums of the same number in another order and count,
/// which differ by a few units in the last place (relative 1e-16 to 1e-15 for the few to
/// a million cases of a sweep). The runs themselves repeat bit for bit (the same case
/// gives the same file), and an input that does change the output changes it by far more:
/// 1e-9 of a 1.7 MN hook load is 1.7 mN, of a trip's 8 h 29 us, of a 2.5 MPa swab
/// 2.5 mPa, below what any input worth sweeping moves and 1e6 times the round-off.
pub const NOISE_RELATIVE: f64 = 1e-9;

impl Effect {
    /// Whether the effect is within the results' numerical noise ([`NOISE_RELATIVE`] of
    /// the mean): both ends within it of the mean (an output that is zero in every case
    /// included).
    pub fn is_noise(&self) -> bool {
        let bound = NOISE_RELATIVE * self.baseline.abs();
        (self.low - self.baseline).abs() <= bound && (self.high - self.baseline).abs() <= bound
    }
}

/// Each varied input's effect on `output`.
///
/// On a grid: the mean output over the cases at the input's first level and at its last
/// level (the main effect; the other inputs averaged over their levels). For
/// Latin-hypercube samples: the least-squares line of the output against the input's SI
/// value, evaluated at the ends of its range. Cases that failed are left out.
pub fn sensitivity(plan: &Plan, results: &[CaseResult], output: &str) -> Vec<Effect> {
    let ok: Vec<(&Case, f64)> = results
        .iter()
        .filter_map(|r| {
            let values = r.outcome.as_ref().ok()?;
            let v = values.iter().find(|(k, _)| k == output)?.1;
            v.is_finite().then_some((&r.case, v))
        })
        .collect();
    if ok.is_empty() {
        return Vec::new();
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let all: Vec<f64> = ok.iter().map(|(_, y)| *y).collect();
    let baseline = mean(&all);
    let mut effects = Vec::new();
    for (k, vary) in plan.varies.iter().enumerate() {
        let (low, high, low_label, high_label) = match vary.levels() {
            Some(levels) => {
                let at = |level: usize| {
                    let ys: Vec<f64> = ok
                        .iter()
                        .filter(|(c, _)| c.values[k].level == Some(level))
                        .map(|(_, y)| *y)
                        .collect();
                    if ys.is_empty() {
                        f64::NAN
                    } else {
                        mean(&ys)
                    }
                };
                let last = levels.len() - 1;
                (at(0), at(last), levels[0].clone(), levels[last].clone())
            }
            None => {
                let Values::Interval { lo, hi } = &vary.values else {
                    continue;
                };
                let xs: Vec<f64> = ok.iter().map(|(c, _)| c.values[k].si).collect();
                let x_mean = mean(&xs);
                let sxx: f64 = xs.iter().map(|x| (x - x_mean).powi(2)).sum();
                let sxy: f64 = xs
                    .iter()
                    .zip(&all)
                    .map(|(x, y)| (x - x_mean) * (y - baseline))
                    .sum();
                let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
                let (x_lo, x_hi) = (
                    si_value(&lo.text(lo.value)).0,
                    si_value(&hi.text(hi.value)).0,
                );
                (
                    baseline + slope * (x_lo - x_mean),
                    baseline + slope * (x_hi - x_mean),
                    lo.text(lo.value),
                    hi.text(hi.value),
                )
            }
        };
        effects.push(Effect {
            input: vary.key.clone(),
            output: output.to_string(),
            low_label,
            high_label,
            baseline,
            low,
            high,
        });
    }
    effects
}

#[cfg(test)]
mod tests;
