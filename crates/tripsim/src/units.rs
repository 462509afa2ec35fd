//! Dimensional values in scenario files: "number unit" text to SI `f64`.
//!
//! Written by hand on purpose. General unit crates don't cover the oilfield spellings
//! drillers use: mud weight in `ppg`, yield point and gel strength in `lbf/100ft2`, mass
//! per length in `ppf`, and pipe or hole sizes written as mixed fractions of an inch
//! (`"8 1/2 in"`, `"9-5/8\""`). Every unit is a plain factor to SI (no offset units are
//! needed) built from the exact definitions below.
//!
//! Matching is case-sensitive. A few customary spellings where case never changes the
//! meaning (`ft`, `psi`, `ppg`, `cP`, `kg`, ...) also match in any ASCII case. Metric
//! prefixes always need the right case, so `mPa` is never read as `MPa`.

/// International inch, exactly 0.0254 m (International Yard and Pound Agreement, 1959).
pub const INCH_M: f64 = 0.0254;
/// International foot, 12 inches, exactly 0.3048 m (1959 agreement).
pub const FOOT_M: f64 = 0.3048;
/// Avoirdupois pound, exactly 0.453 592 37 kg (1959 agreement).
pub const POUND_KG: f64 = 0.453_592_37;
/// Standard acceleration of gravity `g_n`, exactly 9.806 65 m/s² (3rd CGPM, 1901).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;
/// Pound-force: weight of one avoirdupois pound under standard gravity (4.448 221 615 260 5 N).
pub const POUND_FORCE_N: f64 = POUND_KG * STANDARD_GRAVITY_M_S2;
/// US liquid gallon, defined as 231 cubic inches, exactly 3.785 411 784e-3 m³.
pub const US_GALLON_M3: f64 = 231.0 * INCH_M * INCH_M * INCH_M;
/// Pound-force per square inch (psi), about 6894.757 Pa.
pub const PSI_PA: f64 = POUND_FORCE_N / (INCH_M * INCH_M);
/// Pound (mass) per US gallon (ppg), about 119.826 kg/m³.
pub const PPG_KG_M3: f64 = POUND_KG / US_GALLON_M3;
/// Pound-force per 100 square feet (yield point, gel strength), about 0.478 803 Pa.
pub const LBF_PER_100FT2_PA: f64 = POUND_FORCE_N / (100.0 * FOOT_M * FOOT_M);
/// Mechanical horsepower, 550 ft lbf/s, about 745.6999 W.
pub const HORSEPOWER_W: f64 = 550.0 * FOOT_M * POUND_FORCE_N;
/// Centipoise: 1 cP = 1 mPa s, so exactly 1e-3 Pa s (the poise is 0.1 Pa s by CGS definition).
pub const CENTIPOISE_PA_S: f64 = 1e-3;

/// Physical dimension that a scenario value must have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dimension {
    Length,
    Mass,
    Time,
    Density,
    Pressure,
    Force,
    MassPerLength,
    Speed,
    Acceleration,
    Viscosity,
    Stiffness,
    DampingCoefficient,
    Angle,
    Frequency,
    Area,
    /// Pressure per length (pore and fracture gradients).
    PressureGradient,
    /// Power (drawworks input power).
    Power,
}

impl Dimension {
    /// SI unit symbol, e.g. "m", "kg/m3", "Pa", "N s/m", "rad", "Hz".
    #[must_use]
    pub fn si_unit(self) -> &'static str {
        self.units()[0].names[0]
    }

    /// Human name used in messages, e.g. "length", "density", "pressure or stress".
    #[must_use]
    pub fn name(self) -> &'static str {
        DIMENSIONS[self as usize].1
    }

    /// Accepted units; the first one is the SI unit (factor 1).
    fn units(self) -> &'static [Unit] {
        DIMENSIONS[self as usize].2
    }

    /// Primary spellings of the accepted units, comma separated, for messages.
    fn unit_list(self) -> String {
        let names: Vec<&str> = self.units().iter().map(|u| u.names[0]).collect();
        names.join(", ")
    }
}

/// One unit: its spellings (the first is shown in messages; all are normalized), the
/// factor to SI, and whether the spellings also match in any ASCII case.
struct Unit {
    names: &'static [&'static str],
    factor: f64,
    any_case: bool,
}

const fn exact(names: &'static [&'static str], factor: f64) -> Unit {
    Unit {
        names,
        factor,
        any_case: false,
    }
}

const fn any_case(names: &'static [&'static str], factor: f64) -> Unit {
    Unit {
        names,
        factor,
        any_case: true,
    }
}

const LB_FT3: f64 = POUND_KG / (FOOT_M * FOOT_M * FOOT_M);
const LBF_FT: f64 = POUND_FORCE_N / FOOT_M;
const LBF_IN: f64 = POUND_FORCE_N / INCH_M;
const DEG: f64 = std::f64::consts::PI / 180.0;

/// Name and units of every dimension, in the declaration order of [`Dimension`].
#[rustfmt::skip]
const DIMENSIONS: [(Dimension, &str, &[Unit]); 17] = [
    (Dimension::Length, "length", &[
        exact(&["m"], 1.0), exact(&["mm"], 1e-3), exact(&["cm"], 1e-2), exact(&["km"], 1e3),
        any_case(&["in", "\"", "″", "inch", "inches"], INCH_M),
        any_case(&["ft", "'", "′", "foot", "feet"], FOOT_M),
    ]),
    (Dimension::Mass, "mass", &[
        any_case(&["kg"], 1.0), exact(&["g"], 1e-3), exact(&["t", "tonne", "tonnes"], 1e3),
        any_case(&["lb", "lbm", "lbs"], POUND_KG), any_case(&["klb", "klbm"], 1e3 * POUND_KG),
        exact(&["sh_ton", "short ton"], 2e3 * POUND_KG),
    ]),
    (Dimension::Time, "time", &[
        exact(&["s", "sec"], 1.0), exact(&["ms"], 1e-3), any_case(&["min"], 60.0),
        exact(&["h", "hr"], 3600.0),
    ]),
    (Dimension::Density, "density", &[
        exact(&["kg/m3"], 1.0), exact(&["g/cm3", "g/cc"], 1e3), any_case(&["sg"], 1e3),
        any_case(&["ppg"], PPG_KG_M3), any_case(&["lb/gal", "lbm/gal"], PPG_KG_M3),
        any_case(&["lb/ft3", "lbm/ft3", "pcf"], LB_FT3),
    ]),
    (Dimension::Pressure, "pressure or stress", &[
        exact(&["Pa", "N/m2"], 1.0), exact(&["kPa"], 1e3), exact(&["MPa", "N/mm2"], 1e6),
        exact(&["GPa"], 1e9), any_case(&["bar"], 1e5), any_case(&["psi", "lbf/in2"], PSI_PA),
        any_case(&["ksi"], 1e3 * PSI_PA),
        any_case(&["lbf/100ft2", "lb/100ft2", "lbf/100 ft2", "lb/100 ft2"], LBF_PER_100FT2_PA),
        any_case(&["atm"], 101_325.0),
    ]),
    (Dimension::Force, "force", &[
        exact(&["N"], 1.0), exact(&["daN"], 10.0), exact(&["kN"], 1e3), exact(&["MN"], 1e6),
        any_case(&["lbf"], POUND_FORCE_N), any_case(&["klbf"], 1e3 * POUND_FORCE_N),
        any_case(&["kip", "kips"], 1e3 * POUND_FORCE_N),
        any_case(&["kgf"], STANDARD_GRAVITY_M_S2), any_case(&["tf"], 1e3 * STANDARD_GRAVITY_M_S2),
    ]),
    (Dimension::MassPerLength, "mass per length", &[
        exact(&["kg/m"], 1.0), any_case(&["lb/ft", "lbm/ft", "lbs/ft"], POUND_KG / FOOT_M),
        any_case(&["ppf"], POUND_KG / FOOT_M),
    ]),
    (Dimension::Speed, "speed", &[
        exact(&["m/s"], 1.0), exact(&["m/min"], 1.0 / 60.0), exact(&["m/h", "m/hr"], 1.0 / 3600.0),
        any_case(&["ft/s", "ft/sec"], FOOT_M), any_case(&["ft/min", "fpm"], FOOT_M / 60.0),
        any_case(&["ft/h", "ft/hr"], FOOT_M / 3600.0), exact(&["km/h"], 1.0 / 3.6),
    ]),
    (Dimension::Acceleration, "acceleration", &[
        exact(&["m/s2"], 1.0), any_case(&["ft/s2"], FOOT_M), exact(&["g"], STANDARD_GRAVITY_M_S2),
    ]),
    (Dimension::Viscosity, "dynamic viscosity", &[
        exact(&["Pa s", "Pas"], 1.0), exact(&["mPa s", "mPas"], 1e-3),
        any_case(&["cP"], CENTIPOISE_PA_S), exact(&["P"], 0.1),
    ]),
    (Dimension::Stiffness, "stiffness", &[
        exact(&["N/m"], 1.0), exact(&["kN/m", "N/mm"], 1e3), exact(&["MN/m"], 1e6),
        any_case(&["lbf/ft"], LBF_FT), any_case(&["lbf/in"], LBF_IN),
    ]),
    (Dimension::DampingCoefficient, "damping coefficient", &[
        exact(&["N s/m", "Ns/m"], 1.0), exact(&["kN s/m", "kNs/m"], 1e3),
        any_case(&["lbf s/ft"], LBF_FT), any_case(&["lbf s/in"], LBF_IN),
    ]),
    (Dimension::Angle, "angle", &[
        any_case(&["rad"], 1.0), any_case(&["deg", "°", "degree", "degrees"], DEG),
    ]),
    (Dimension::Frequency, "frequency", &[any_case(&["Hz"], 1.0), exact(&["1/s", "s-1"], 1.0)]),
    (Dimension::Area, "area", &[
        exact(&["m2"], 1.0), exact(&["cm2"], 1e-4), exact(&["mm2"], 1e-6),
        any_case(&["in2"], INCH_M * INCH_M), any_case(&["ft2"], FOOT_M * FOOT_M),
    ]),
    (Dimension::PressureGradient, "pressure gradient", &[
        exact(&["Pa/m"], 1.0), exact(&["kPa/m"], 1e3), exact(&["MPa/m"], 1e6),
        any_case(&["bar/m"], 1e5), any_case(&["psi/ft"], PSI_PA / FOOT_M),
    ]),
    (Dimension::Power, "power", &[
        exact(&["W"], 1.0), exact(&["kW"], 1e3), exact(&["MW"], 1e6),
        any_case(&["hp"], HORSEPOWER_W),
    ]),
];

/// Why a text could not be converted. `Display` gives one sentence without the key path.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// The text does not start with a number (the text, trimmed).
    #[error("\"{0}\" is not a number followed by a unit")]
    NotANumber(String),
    /// The unit is not one of the accepted units of this dimension.
    #[error("{}", unknown_unit_message(unit, dimension))]
    UnknownUnit { unit: String, dimension: Dimension },
    /// The number, or its SI value, is NaN or infinite.
    #[error("value is not finite (NaN or infinity)")]
    NotFinite,
    /// A bare number was given where the SI unit is not assumed (angles: rad or deg?).
    #[error(
        "missing unit for {}; expected one of {}",
        with_article(dimension.name()),
        dimension.unit_list()
    )]
    MissingUnit { dimension: Dimension },
}

fn with_article(name: &str) -> String {
    let vowel = name.starts_with(['a', 'e', 'i', 'o', 'u']);
    format!("{} {name}", if vowel { "an" } else { "a" })
}

/// "unknown unit" with the accepted units, and the dimension the unit belongs to if any.
fn unknown_unit_message(unit: &str, dimension: &Dimension) -> String {
    let mut text = format!(
        "unknown unit \"{unit}\" for {}; expected one of {}",
        with_article(dimension.name()),
        dimension.unit_list()
    );
    let other = DIMENSIONS
        .iter()
        .map(|d| d.0)
        .find(|&d| lookup(unit, d).is_some());
    if let Some(d) = other {
        text.push_str(&format!(" (\"{unit}\" is a unit of {})", d.name()));
    }
    text
}

/// Parse "number [unit]" into SI.
///
/// The number may carry a sign, a decimal point and an exponent, or be a fraction of
/// integers: `"1/2 in"`, `"8 1/2 in"`, `"9-5/8 in"`. A text with no unit is taken as SI
/// (`"4500"` for a length is 4500 m), except for an angle, where radians and degrees are
/// too easily confused and a unit is required. Whitespace is free around and inside the
/// unit; multiplication may be written with a space, `*` or `·`, exponents as `m3`,
/// `m^3` or `m³`.
///
/// # Errors
///
/// [`UnitError::NotANumber`] if the text does not start with a number (or has a zero
/// denominator), [`UnitError::UnknownUnit`] if the unit is not one of this dimension's,
/// [`UnitError::NotFinite`] for NaN, infinity or overflow, and [`UnitError::MissingUnit`]
/// for a bare number given as an angle.
pub fn parse_quantity(text: &str, dimension: Dimension) -> Result<f64, UnitError> {
    let text = text.trim();
    let (value, unit) =
        split_number(text).ok_or_else(|| UnitError::NotANumber(text.to_string()))?;
    if !value.is_finite() {
        return Err(UnitError::NotFinite);
    }
    let unit = unit.trim();
    let factor = if unit.is_empty() {
        if dimension == Dimension::Angle {
            return Err(UnitError::MissingUnit { dimension });
        }
        1.0
    } else {
        lookup(unit, dimension).ok_or_else(|| UnitError::UnknownUnit {
            unit: unit.to_string(),
            dimension,
        })?
    };
    let si = value * factor;
    if si.is_finite() {
        Ok(si)
    } else {
        Err(UnitError::NotFinite)
    }
}

/// Convert an SI value to the given unit of this dimension (for messages and tests);
/// returns `None` for an unknown unit.
#[must_use]
pub fn from_si(value_si: f64, unit: &str, dimension: Dimension) -> Option<f64> {
    lookup(unit, dimension).map(|factor| value_si / factor)
}

/// A number for messages: four significant digits, trailing zeros dropped, and an
/// exponent outside 1e-3..1e6 (`9.576`, `4500`, `0.0925`, `2.07e11`, `1e-320`), so that
/// no value prints hundreds of digits.
#[must_use]
pub fn format_number(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    let v = value + 0.0; // -0 -> 0
    if v == 0.0 {
        return "0".to_string();
    }
    let trim = |t: String| -> String {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    };
    // Four significant digits in exponent form decide the magnitude after rounding.
    let text = format!("{v:.3e}");
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if (-3..6).contains(&exponent) {
        let decimals = (3 - exponent).max(0) as usize;
        trim(format!("{v:.decimals$}"))
    } else {
        format!("{}e{exponent}", trim(mantissa.to_string()))
    }
}

/// A value of a dimension in its SI unit for messages, e.g. `"-9.576 Pa"`.
#[must_use]
pub fn format_si(value_si: f64, dimension: Dimension) -> String {
    format!("{} {}", format_number(value_si), dimension.si_unit())
}

/// Factor to SI of `unit` in `dimension`: exact spelling first, then any-case spellings.
fn lookup(unit: &str, dimension: Dimension) -> Option<f64> {
    let unit = normalize(unit);
    let units = dimension.units();
    units
        .iter()
        .find(|u| u.names.contains(&unit.as_str()))
        .or_else(|| {
            let folded =
                |u: &&Unit| u.any_case && u.names.iter().any(|n| n.eq_ignore_ascii_case(&unit));
            units.iter().find(folded)
        })
        .map(|u| u.factor)
}

/// Canonical spelling: `*`/`·` become spaces, `^` is dropped, `²`/`³` become digits,
/// whitespace runs become one space, and no space is kept next to `/`.
fn normalize(unit: &str) -> String {
    let mapped: String = unit
        .chars()
        .filter(|&c| c != '^')
        .map(|c| match c {
            '*' | '·' | '⋅' => ' ',
            '²' => '2',
            '³' => '3',
            c => c,
        })
        .collect();
    let joined = mapped.split_whitespace().collect::<Vec<_>>().join(" ");
    joined.replace(" /", "/").replace("/ ", "/")
}

fn digit_count(s: &str) -> usize {
    s.bytes().take_while(u8::is_ascii_digit).count()
}

/// `num/den` at the start of `s` (integers): `Some((num, den, rest))`.
fn fraction(s: &str) -> Option<(f64, f64, &str)> {
    let num_len = digit_count(s);
    let after = s[num_len..].strip_prefix('/')?;
    let den_len = digit_count(after);
    if num_len == 0 || den_len == 0 {
        return None;
    }
    Some((
        s[..num_len].parse().ok()?,
        after[..den_len].parse().ok()?,
        &after[den_len..],
    ))
}

/// Split the leading number from the rest; `None` if there is no valid number.
fn split_number(text: &str) -> Option<(f64, &str)> {
    let (sign, rest) = match text.strip_prefix(['-', '−']) {
        Some(rest) => (-1.0, rest),
        None => (1.0, text.strip_prefix('+').unwrap_or(text)),
    };
    let word = rest.find(char::is_whitespace).unwrap_or(rest.len());
    if ["inf", "infinity", "nan"]
        .iter()
        .any(|w| rest[..word].eq_ignore_ascii_case(w))
    {
        return Some((f64::NAN, &rest[word..]));
    }
    // Longest prefix of number characters that parses: "1.5e3kg", "8-1/2", "2e-3 m".
    if !rest.starts_with(|c: char| c.is_ascii_digit() || c == '.') {
        return None;
    }
    let chars = rest
        .bytes()
        .take_while(|b| b"0123456789.eE+-".contains(b))
        .count();
    let len = (1..=chars)
        .rev()
        .find(|&n| rest[..n].parse::<f64>().is_ok())?;
    let (head, tail) = rest.split_at(len);
    let value: f64 = head.parse().ok()?;
    if head.bytes().all(|b| b.is_ascii_digit()) {
        // "1/2": the integer is the numerator.
        if let Some((_, den, after)) = fraction(rest) {
            return (den != 0.0).then(|| (sign * value / den, after));
        }
        // "8 1/2" or "8-1/2": whole inches plus a fraction.
        let gap = tail.trim_start();
        let gap = if gap.len() == tail.len() {
            tail.strip_prefix('-').unwrap_or("")
        } else {
            gap
        };
        if let Some((num, den, after)) = fraction(gap) {
            return (den != 0.0).then(|| (sign * (value + num / den), after));
        }
    }
    Some((sign * value, tail))
}

/// The name of a value in every output (CSV and Parquet columns, JSON keys, Python dict
/// keys and DataFrame columns) from the library's field name. The one convention: snake
/// case, lowercase words joined by `_`; a quantity with a unit ends in its SI unit's
/// symbol as the unit is written, its factors joined by `_` (`/` dropped, powers as
/// digits): `_m`, `_s`, `_kg`, `_m3`, `_rad`, `_m_s`, `_m_s2`, `_kg_m`, `_kg_m3`, `_N`,
/// `_N_m`, `_N_s_m`, `_Pa`, `_Pa_s`, `_J`, `_W`, `_Hz`; so capitals appear only in unit
/// symbols. Counts and ratios carry no unit. The library's fields are snake case
/// throughout (`peak_hook_load_n`); this spells their unit suffix (`peak_hook_load_N`)
/// and leaves every other name as it is, so it may be applied to a name twice.
pub fn output_key(field: &str) -> String {
    // Longest first: `_n_s_m` before `_n_m` before `_n`.
    const SUFFIXES: [(&str, &str); 8] = [
        ("_n_s_m", "_N_s_m"),
        ("_n_m", "_N_m"),
        ("_pa_s", "_Pa_s"),
        ("_n", "_N"),
        ("_pa", "_Pa"),
        ("_j", "_J"),
        ("_w", "_W"),
        ("_hz", "_Hz"),
    ];
    for (from, to) in SUFFIXES {
        if let Some(stem) = field.strip_suffix(from) {
            return format!("{stem}{to}");
        }
    }
    field.to_string()
}

/// Oil barrel, 42 US gallons, exactly 0.158 987 294 928 m³ (NIST SP 811, B.8: 1.589 873 E-01).
pub const BARREL_M3: f64 = 42.0 * US_GALLON_M3;

/// The unit system of what a command prints and writes (`--units`, `[output] units`):
/// SI, or the oilfield units of a North American rig's floor. Values are SI inside; they
/// are converted only where they are printed, written to a table or drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UnitSystem {
    #[default]
    Si,
    Field,
}

impl UnitSystem {
    /// The spelling of a scenario file and of `--units`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            UnitSystem::Si => "si",
            UnitSystem::Field => "field",
        }
    }
}

impl std::str::FromStr for UnitSystem {
    type Err = String;
    /// `"si"` or `"field"`, in any ASCII case.
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "si" => Ok(UnitSystem::Si),
            "field" => Ok(UnitSystem::Field),
            _ => Err(format!(
                "unknown unit system \"{s}\"; expected \"si\" or \"field\""
            )),
        }
    }
}

/// The field unit of each SI unit suffix of an output key ([`output_key`]): (SI suffix,
/// field suffix, SI value of one field unit). Longest suffix first, so that a key matches
/// its own unit (`_kg_m3` before `_m3`, `_N_s_m` and `_N_m` before `_m`). A torque
/// (`torque_N_m`) and a force per length (`_N_m`) share a spelling; the torque is told by
/// its name, and a gel strength is in the driller's lbf/100ft2. The factors are the exact definitions above (1959 yard and pound, the US
/// gallon of 231 in³, standard gravity); NIST SP 811 (2008), Appendix B.8, lists them as
/// lbf 4.448 222 N, psi 6.894 757 kPa, lb/gal 119.8264 kg/m³, ft 0.3048 m, ft/min
/// 5.08e-3 m/s, bbl 0.158 987 3 m³, lb/ft 1.488 164 kg/m, lbf/ft 14.593 90 N/m,
/// lbf ft 1.355 818 N m, cP 1e-3 Pa s, hp 745.6999 W.
pub const FIELD_SUFFIXES: [(&str, &str, f64); 16] = [
    ("torque_N_m", "torque_klbf_ft", 1e3 * POUND_FORCE_N * FOOT_M),
    (
        "gel_strength_Pa",
        "gel_strength_lbf_100ft2",
        LBF_PER_100FT2_PA,
    ),
    ("_N_s_m", "_lbf_s_ft", POUND_FORCE_N / FOOT_M),
    ("_kg_m3", "_ppg", PPG_KG_M3),
    ("_m_s2", "_ft_s2", FOOT_M),
    ("_Pa_s", "_cP", CENTIPOISE_PA_S),
    ("_kg_m", "_lb_ft", POUND_KG / FOOT_M),
    ("_N_m", "_lbf_ft", POUND_FORCE_N / FOOT_M),
    ("_m_s", "_ft_min", FOOT_M / 60.0),
    ("_m3", "_bbl", BARREL_M3),
    ("_m2", "_in2", INCH_M * INCH_M),
    ("_Pa", "_psi", PSI_PA),
    ("_kg", "_lb", POUND_KG),
    ("_N", "_klbf", 1e3 * POUND_FORCE_N),
    ("_W", "_hp", HORSEPOWER_W),
    ("_m", "_ft", FOOT_M),
];

/// An output key in field units and the SI value of one unit of it: `hook_load_N` ->
/// (`hook_load_klbf`, 4448.22 N), so that a field value is the SI value divided by the
/// factor. A key without an SI suffix of [`FIELD_SUFFIXES`] (`t_s`, counts, ratios,
/// `_Hz`, texts) stays as it is, factor 1.
#[must_use]
pub fn field_key(si_key: &str) -> (String, f64) {
    let key = output_key(si_key);
    for (si, field, factor) in FIELD_SUFFIXES {
        if let Some(stem) = key.strip_suffix(si) {
            return (format!("{stem}{field}"), factor);
        }
    }
    (key, 1.0)
}

/// [`output_key`] applied to every key of a JSON value (objects within arrays too).
pub fn output_keys(value: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match value {
        Value::Object(map) => Value::Object(
            map.into_iter()
                .map(|(k, v)| (output_key(&k), output_keys(v)))
                .collect(),
        ),
        Value::Array(a) => Value::Array(a.into_iter().map(output_keys).collect()),
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Dimension::*;

    fn check(cases: &[(&str, Dimension, f64)]) {
        for &(text, dimension, expected) in cases {
            let got = parse_quantity(text, dimension).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            let tol = 1e-9 * expected.abs();
            assert!(
                (got - expected).abs() <= tol,
                "{text:?}: got {got}, expected {expected}"
            );
        }
    }

    #[test]
    fn constants_match_their_definitions() {
        assert!((POUND_FORCE_N - 4.448_221_615_260_5).abs() < 1e-12);
        assert!((PSI_PA - 6_894.757_293_168_361).abs() < 1e-9);
        assert!((US_GALLON_M3 - 3.785_411_784e-3).abs() < 1e-17);
        assert!((PPG_KG_M3 - 119.826_427_316_896_6).abs() < 1e-10);
        assert!((LBF_PER_100FT2_PA - 0.478_802_589_803_358_4).abs() < 1e-15);
        assert!((CENTIPOISE_PA_S - 1e-3).abs() < 1e-18);
        // 550 ft lbf/s = 745.699 871 582 270 22 W (NIST SP 811, B.8).
        assert!((HORSEPOWER_W - 745.699_871_582_270_2).abs() < 1e-9);
        assert_eq!(parse_quantity("1.5 MW", Dimension::Power), Ok(1.5e6));
        assert_eq!(parse_quantity("1500 kW", Dimension::Power), Ok(1.5e6));
        let hp = parse_quantity("2000 HP", Dimension::Power).unwrap();
        assert!((hp - 1_491_399.743_164_540_4).abs() < 1e-6);
    }

    /// Expected values computed by hand (exact rational arithmetic) from the definitions.
    #[test]
    #[rustfmt::skip]
    fn examples_from_the_field() {
        check(&[
            ("10.5 ppg", Density, 1_258.177_486_827_414_7), ("12 lbf/100ft2", Pressure, 5.745_631_077_640_301),
            ("12 lb/100ft2", Pressure, 5.745_631_077_640_301), ("270 ft/min", Speed, 1.3716),
            ("8 1/2 in", Length, 0.2159), ("3000 psi", Pressure, 20_684_271.879_505_083),
            ("16.6 lb/ft", MassPerLength, 24.703_521_463_254_592), ("30 t", Mass, 30_000.0),
            ("20 cP", Viscosity, 0.02), ("1.2 bar", Pressure, 120_000.0), ("4.5 in", Length, 0.1143),
            ("9 5/8 in", Length, 0.244_475), ("2 13/16 in", Length, 0.071_437_5), ("1.5e3 kg", Mass, 1_500.0),
            ("-3 m", Length, -3.0), ("207 GPa", Pressure, 207e9), ("5 deg", Angle, 0.087_266_462_599_716_48),
        ]);
    }

    #[test]
    #[rustfmt::skip]
    fn every_unit_of_every_dimension() {
        check(&[
            ("2 m", Length, 2.0), ("2 mm", Length, 2e-3), ("2 cm", Length, 0.02), ("2 km", Length, 2e3),
            ("2\"", Length, 0.0508), ("30 ft", Length, 9.144), ("30'", Length, 9.144), ("3 feet", Length, 0.9144),
            ("2 kg", Mass, 2.0), ("2 g", Mass, 2e-3), ("2 tonne", Mass, 2e3), ("2 lb", Mass, 0.907_184_74),
            ("2 lbm", Mass, 0.907_184_74), ("2 klb", Mass, 907.184_74), ("2 sh_ton", Mass, 1_814.369_48),
            ("2 s", Time, 2.0), ("2 ms", Time, 2e-3), ("2 min", Time, 120.0), ("2 h", Time, 7200.0),
            ("2 kg/m3", Density, 2.0), ("1.2 g/cm3", Density, 1200.0), ("1.2 sg", Density, 1200.0),
            ("3 lb/gal", Density, 359.479_281_950_689_9), ("3 lbm/gal", Density, 359.479_281_950_689_9),
            ("9.5 lb/ft3", Density, 152.175_402_052_621_34),
            ("2 Pa", Pressure, 2.0), ("2 kPa", Pressure, 2e3), ("2 MPa", Pressure, 2e6),
            ("2 N/m2", Pressure, 2.0), ("15 ksi", Pressure, 103_421_359.397_525_41), ("1 atm", Pressure, 101_325.0),
            ("2 N", Force, 2.0), ("2 kN", Force, 2e3), ("2 MN", Force, 2e6), ("2 daN", Force, 20.0),
            ("1 lbf", Force, 4.448_221_615_260_5), ("40 klbf", Force, 177_928.864_610_42),
            ("250 kip", Force, 1_112_055.403_815_125), ("2 tf", Force, 19_613.3),
            ("2 kg/m", MassPerLength, 2.0), ("16.6 lbm/ft", MassPerLength, 24.703_521_463_254_592),
            ("16.6 ppf", MassPerLength, 24.703_521_463_254_592),
            ("2 m/s", Speed, 2.0), ("60 m/min", Speed, 1.0), ("3600 m/h", Speed, 1.0), ("2 ft/s", Speed, 0.6096),
            ("3600 ft/h", Speed, 0.3048), ("36 km/h", Speed, 10.0),
            ("2 m/s2", Acceleration, 2.0), ("2 ft/s2", Acceleration, 0.6096), ("2 g", Acceleration, 19.6133),
            ("2 Pa s", Viscosity, 2.0), ("2 mPa s", Viscosity, 2e-3), ("2 P", Viscosity, 0.2),
            ("2 N/m", Stiffness, 2.0), ("2 kN/m", Stiffness, 2e3), ("2 MN/m", Stiffness, 2e6),
            ("1 lbf/ft", Stiffness, 14.593_902_937_206_364), ("1 lbf/in", Stiffness, 175.126_835_246_476_4),
            ("2 N s/m", DampingCoefficient, 2.0), ("2 kN s/m", DampingCoefficient, 2e3),
            ("1 lbf s/ft", DampingCoefficient, 14.593_902_937_206_364),
            ("2.5 lbf s/in", DampingCoefficient, 437.817_088_116_190_9),
            ("2 rad", Angle, 2.0), ("90°", Angle, std::f64::consts::FRAC_PI_2),
            ("2 Hz", Frequency, 2.0), ("2 1/s", Frequency, 2.0),
            ("2 m2", Area, 2.0), ("2 cm2", Area, 2e-4), ("2 mm2", Area, 2e-6), ("2 in2", Area, 1.290_32e-3),
            ("2 ft2", Area, 0.185_806_08),
        ]);
    }

    #[test]
    #[rustfmt::skip]
    fn notation_variants() {
        check(&[
            ("  4.5in ", Length, 0.1143), ("9-5/8\"", Length, 0.244_475), ("1/2 in", Length, 0.0127),
            ("-8 1/2 in", Length, -0.2159), ("8 1/2in", Length, 0.2159), ("+.5 m", Length, 0.5),
            ("−2 m", Length, -2.0), ("4500", Length, 4500.0), ("7 5/8", Length, 7.625),
            ("2 FT", Length, 0.6096), ("2 Psi", Pressure, 13_789.514_586_336_72), ("2 kg/m^3", Density, 2.0),
            ("2 kg/m³", Density, 2.0), ("2 kg / m3", Density, 2.0), ("2 SG", Density, 2000.0),
            ("12 lbf/100ft²", Pressure, 5.745_631_077_640_301), ("12 lbf/100 ft^2", Pressure, 5.745_631_077_640_301),
            ("2 Pa·s", Viscosity, 2.0), ("2 mPa*s", Viscosity, 2e-3), ("2 cp", Viscosity, 2e-3),
            ("2 N*s/m", DampingCoefficient, 2.0), ("2 m/s^2", Acceleration, 2.0), ("2 ft²", Area, 0.185_806_08),
        ]);
    }

    #[test]
    fn round_trips_for_every_spelling() {
        for (i, &(dimension, _, units)) in DIMENSIONS.iter().enumerate() {
            assert_eq!(
                dimension as usize, i,
                "DIMENSIONS is out of declaration order"
            );
            assert!(
                (units[0].factor - 1.0).abs() < f64::EPSILON,
                "{dimension:?}"
            );
            for name in units.iter().flat_map(|u| u.names) {
                assert_eq!(
                    normalize(name),
                    *name,
                    "table spelling {name:?} is not normalized"
                );
                let spelled: Vec<_> = units
                    .iter()
                    .flat_map(|u| u.names)
                    .filter(|n| n == &name)
                    .collect();
                assert_eq!(spelled.len(), 1, "{name:?} listed twice for {dimension:?}");
                let si = parse_quantity(&format!("1.234 {name}"), dimension).unwrap();
                let back = from_si(si, name, dimension).unwrap();
                assert!((back - 1.234).abs() < 1e-12, "{name}: {back}");
            }
            assert_eq!(from_si(3.0, dimension.si_unit(), dimension), Some(3.0));
        }
        assert_eq!(from_si(1.0, "ppgg", Density), None);
        assert_eq!(from_si(1.0, "", Length), None);
        let ppg = from_si(1_258.177_486_827_414_7, "ppg", Density).unwrap();
        assert!((ppg - 10.5).abs() < 1e-12);
    }

    #[test]
    #[rustfmt::skip]
    fn wrong_case_or_dimension_is_an_unknown_unit() {
        for (text, dimension) in [
            ("2 mPa", Pressure), ("2 MPa s", Viscosity), ("2 MM", Length), ("2 T", Mass),
            ("5 kg", Length), ("3 kip", Mass), ("3 klb", Force), ("3 rad/s", Frequency),
            ("3 rpm", Frequency), ("4 500 m", Length), ("1 in.", Length), ("1 5/8 m2", Length),
        ] {
            let result = parse_quantity(text, dimension);
            assert!(matches!(result, Err(UnitError::UnknownUnit { .. })), "{text:?}: {result:?}");
        }
    }

    #[test]
    fn error_cases() {
        let err = |text: &str, dimension| parse_quantity(text, dimension).unwrap_err();
        let nan = |text: &str| UnitError::NotANumber(text.into());
        assert_eq!(err("abc", Length), nan("abc"));
        assert_eq!(err("", Length), nan(""));
        assert_eq!(err("   ", Length), nan(""));
        assert_eq!(err("m", Length), nan("m"));
        assert_eq!(err("- 3 m", Length), nan("- 3 m"));
        assert_eq!(err("1/0 in", Length), nan("1/0 in"));
        assert_eq!(err("8 1/0 in", Length), nan("8 1/0 in"));
        assert_eq!(err("NaN m", Length), UnitError::NotFinite);
        assert_eq!(err("inf", Length), UnitError::NotFinite);
        assert_eq!(err("-Infinity kg", Mass), UnitError::NotFinite);
        assert_eq!(err("1e400 m", Length), UnitError::NotFinite);
        assert_eq!(err("1e308 km", Length), UnitError::NotFinite);
        assert_eq!(err("5", Angle), UnitError::MissingUnit { dimension: Angle });
        let unit = UnitError::UnknownUnit {
            unit: "kg".into(),
            dimension: Length,
        };
        assert_eq!(err(" 5  kg ", Length), unit);
    }

    #[test]
    #[rustfmt::skip]
    fn messages_list_the_accepted_units() {
        for (text, dimension, message) in [
            ("10 ppgg", Density, "unknown unit \"ppgg\" for a density; \
                expected one of kg/m3, g/cm3, sg, ppg, lb/gal, lb/ft3"),
            ("5 kg", Length, "unknown unit \"kg\" for a length; \
                expected one of m, mm, cm, km, in, ft (\"kg\" is a unit of mass)"),
            ("1 furlong", Pressure, "unknown unit \"furlong\" for a pressure or stress; \
                expected one of Pa, kPa, MPa, GPa, bar, psi, ksi, lbf/100ft2, atm"),
            ("1 x", Acceleration, "unknown unit \"x\" for an acceleration; expected one of m/s2, ft/s2, g"),
            ("abc", Length, "\"abc\" is not a number followed by a unit"),
            ("NaN m", Length, "value is not finite (NaN or infinity)"),
            ("5", Angle, "missing unit for an angle; expected one of rad, deg"),
        ] {
            assert_eq!(parse_quantity(text, dimension).unwrap_err().to_string(), message);
        }
    }

    #[test]
    fn numbers_in_messages_have_four_significant_digits() {
        let cases = [
            (-9.576_052_4, "-9.576"),
            (4500.0, "4500"),
            (0.0925, "0.0925"),
            (207e9, "2.07e11"),
            (1e-320, "1e-320"),
            (-0.0, "0"),
            (1_260.000_000_1, "1260"),
            (999_999.9, "1e6"),
            (0.000_123_46, "1.235e-4"),
            (123_456.0, "123456"),
            (1.0 / 3.0, "0.3333"),
            (f64::MAX, "1.798e308"),
        ];
        for (v, text) in cases {
            assert_eq!(format_number(v), text, "{v:e}");
        }
        assert_eq!(format_si(-9.576, Dimension::Pressure), "-9.576 Pa");
    }

    #[test]
    fn si_units_and_names() {
        assert_eq!(Length.si_unit(), "m");
        assert_eq!(Density.si_unit(), "kg/m3");
        assert_eq!(DampingCoefficient.si_unit(), "N s/m");
        assert_eq!(Viscosity.si_unit(), "Pa s");
        assert_eq!(Frequency.si_unit(), "Hz");
        assert_eq!(Pressure.name(), "pressure or stress");
        assert_eq!(MassPerLength.name(), "mass per length");
    }

    #[test]
    fn output_keys_spell_unit_symbols() {
        assert_eq!(output_key("peak_hook_load_n"), "peak_hook_load_N");
        assert_eq!(output_key("max_swab_pressure_pa"), "max_swab_pressure_Pa");
        assert_eq!(output_key("damping_n_s_m"), "damping_N_s_m");
        assert_eq!(output_key("stiffness_n_m"), "stiffness_N_m");
        assert_eq!(
            output_key("plastic_viscosity_pa_s"),
            "plastic_viscosity_Pa_s"
        );
        assert_eq!(output_key("energy_input_j"), "energy_input_J");
        assert_eq!(output_key("drawworks_power_w"), "drawworks_power_W");
        assert_eq!(
            output_key("natural_frequencies_hz"),
            "natural_frequencies_Hz"
        );
        assert_eq!(
            output_key("distributed.force.peak_force_n"),
            "distributed.force.peak_force_N"
        );
        // Lowercase symbols and unitless names stay; a spelt name is spelt already.
        assert_eq!(output_key("static_stretch_m"), "static_stretch_m");
        assert_eq!(
            output_key("peak_bha_acceleration_m_s2"),
            "peak_bha_acceleration_m_s2"
        );
        assert_eq!(output_key("lines_strung"), "lines_strung");
        assert_eq!(output_key("peak_hook_load_N"), "peak_hook_load_N");
        let nested = output_keys(serde_json::json!({"a_n": [{"b_pa": 1}], "c": {"d_w": 2}}));
        assert_eq!(
            nested,
            serde_json::json!({"a_N": [{"b_Pa": 1}], "c": {"d_W": 2}})
        );
    }

    #[test]
    fn field_keys_and_their_factors() {
        // 1 klbf = 1000 x 0.453 592 37 kg x 9.806 65 m/s2 = 4448.221 615 260 5 N.
        let (k, f) = field_key("hook_load_N");
        assert_eq!(k, "hook_load_klbf");
        assert!((f - 4_448.221_615_260_5).abs() < 1e-9);
        // 1 psi = 4.448 221 615 260 5 N / (0.0254 m)^2 = 6894.757 293 168 Pa.
        let (k, f) = field_key("max_swab_Pa");
        assert_eq!(k, "max_swab_psi");
        assert!((f - 6_894.757_293_168).abs() < 1e-6);
        // 1 ppg = 0.453 592 37 kg / 3.785 411 784e-3 m3 = 119.826 427 3 kg/m3.
        let (k, f) = field_key("min_emw_kg_m3");
        assert_eq!(k, "min_emw_ppg");
        assert!((f - 119.826_427_3).abs() < 1e-6);
        // 1 ft/min = 0.3048 m / 60 s = 0.00508 m/s.
        let (k, f) = field_key("cruise_speed_m_s");
        assert_eq!(k, "cruise_speed_ft_min");
        assert!((f - 0.005_08).abs() < 1e-15);
        assert_eq!(field_key("bit_depth_m").0, "bit_depth_ft");
        assert_eq!(field_key("ax_m_s2").0, "ax_ft_s2");
        // 1 bbl = 42 x 231 in3 = 9702 x 0.0254^3 m3 = 0.158 987 294 928 m3.
        let (k, f) = field_key("trip_tank_m3");
        assert_eq!(k, "trip_tank_bbl");
        assert!((f - 0.158_987_294_928).abs() < 1e-15);
        // A torque: 1 klbf ft = 4448.2216 N x 0.3048 m = 1355.817 948 N m.
        let (k, f) = field_key("rotating_torque_N_m");
        assert_eq!(k, "rotating_torque_klbf_ft");
        assert!((f - 1_355.817_948_331_4).abs() < 1e-6);
        // A force per length: 1 lbf/ft = 4.448 221 6 N / 0.3048 m = 14.593 903 N/m.
        let (k, f) = field_key("normal_force_N_m");
        assert_eq!(k, "normal_force_lbf_ft");
        assert!((f - 14.593_902_937).abs() < 1e-8);
        assert_eq!(field_key("damping_N_s_m").0, "damping_lbf_s_ft");
        // 1 lbf/100ft2 = 4.448 221 6 N / (100 x 0.3048^2 m2) = 0.478 802 6 Pa.
        let (k, f) = field_key("gel_strength_Pa");
        assert_eq!(k, "gel_strength_lbf_100ft2");
        assert!((f - 0.478_802_589_8).abs() < 1e-9);
        for unchanged in ["t_s", "stand", "window", "mode_1_0.5_Hz", "ton_miles"] {
            assert_eq!(field_key(unchanged), (unchanged.to_string(), 1.0));
        }
        assert_eq!("Field".parse::<UnitSystem>(), Ok(UnitSystem::Field));
        assert_eq!(
            "metric".parse::<UnitSystem>().unwrap_err(),
            "unknown unit system \"metric\"; expected \"si\" or \"field\""
        );
    }
}
