//! The pore/fracture window of the formation the well exposes, and the annulus pressure
//! along it.
//!
//! The window is a property of the formation, not of the bit: the pressure of the mud must
//! stay above the pore pressure plus the trip margin (else the well flows) and below the
//! fracture pressure less the margin (else mud is lost) at every depth of the open hole,
//! from the casing shoe down to the hole depth. Inside the casing no formation is exposed.
//!
//! The annulus pressure at measured depth z with the bit at z_b is
//!
//! - below the bit, where the mud is static relative to the hole:
//!   p(z) = p_bit + rho g (z - z_b) cos I;
//! - above the bit: the hydrostatic pressure at z plus the part of the bit's pressure
//!   change dp that has built up from the surface down to z, S(z) dp, with S the cumulative
//!   share of the steady model's annular section drops ([`PressureShare`]).
//!
//! Both are p(z) = rho g cos I (z - h) + S(z) dp, S = 1 below the bit, h the fall of the
//! mud level (the hydrostatic pressure is zero above the level). The steady calculators
//! take S from the exact section drops at their speed; the dynamic runs distribute the
//! bit's dynamic change (friction, gel and inertia) with the share of the steady model at
//! the stand's cruise (or the run's commanded) speed. That is a rigid-column
//! approximation: the gel-breaking pressure builds up in proportion to L/(D_h - D_p), the
//! inertia to L A_p/A_a, the flow drop to each section's gradient times its length, and a
//! pressure wave would reach the depths above the bit with a delay the rigid column does
//! not have (physics brief, sections 10 and 11).
//!
//! The margins p(z) - (pore + margin)(z) and (fracture - margin)(z) - p(z) are piecewise
//! linear in z between breakpoints: the shoe, the bit, the hole depth, the mud level, the
//! annular-section boundaries (where S changes slope) and the rows of a pressure profile
//! (where the edges change slope). A piecewise linear function takes its least value at
//! a breakpoint, so evaluating the margins at the breakpoints only is exact
//! ([`FormationWindow::margins`]).

use crate::geometry::Well;
use crate::swab::SectionReport;
use crate::GRAVITY_M_S2;
use serde::Serialize;

/// One row of a pore and fracture pressure profile, SI: the pressures at a true vertical
/// depth. Pressures are linear in true vertical depth between rows.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PressureRow {
    pub tvd_m: f64,
    pub pore_pa: f64,
    pub fracture_pa: f64,
}

/// A window edge point: pore + margin and fracture - margin at one measured depth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
struct EdgePoint {
    depth_m: f64,
    lower_pa: Option<f64>,
    upper_pa: Option<f64>,
}

/// The window edges over the exposed open hole (casing shoe to hole depth, measured):
/// pore pressure + trip margin and fracture pressure - trip margin, each where given,
/// linear in depth between breakpoints.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FormationWindow {
    /// Top of the exposed open hole: the casing shoe (0 without casing), measured.
    pub top_m: f64,
    /// Bottom: the hole depth, measured.
    pub bottom_m: f64,
    pub cos_inclination: f64,
    points: Vec<EdgePoint>,
}

/// The least margin to one edge of the window and the depth where it is reached.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Critical {
    /// Pore side: pressure - (pore + margin); fracture side: (fracture - margin) -
    /// pressure. Negative: the window is broken there, Pa.
    pub margin_pa: f64,
    /// Where, measured and true vertical depth.
    pub depth_m: f64,
    pub tvd_m: f64,
    /// The edge's pressure there, Pa.
    pub edge_pa: f64,
}

/// The least margins to both edges over the exposed open hole, each where the edge is
/// given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Margins {
    pub pore: Option<Critical>,
    pub fracture: Option<Critical>,
}

/// The annulus at one instant: where the bit is, the pressure change there, the mud.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnnulusState {
    /// Measured bit depth.
    pub bit_depth_m: f64,
    /// Pressure change at the bit (swab negative, surge positive), Pa.
    pub pressure_change_pa: f64,
    /// Fall of the mud level below the surface, along the hole, m.
    pub level_drop_m: f64,
    /// Hydrostatic gradient of the mud per measured metre, rho g cos I, Pa/m.
    pub gradient_pa_m: f64,
}

impl AnnulusState {
    /// The string at rest with the hole full: no pressure change, no level drop.
    pub fn at_rest(bit_depth_m: f64, gradient_pa_m: f64) -> Self {
        Self {
            bit_depth_m,
            pressure_change_pa: 0.0,
            level_drop_m: 0.0,
            gradient_pa_m,
        }
    }
}

/// How the bit's pressure change builds up along the annulus from the surface (share 0)
/// down to the bit (share 1): the share S at distances above the bit, linear between the
/// points. Below the bit S = 1.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PressureShare {
    /// (distance above the bit, share), from the bit (0, 1) up to the surface (the bit
    /// depth, 0); distances increasing.
    points: Vec<(f64, f64)>,
}

impl PressureShare {
    /// The cumulative share of the annular section drops of a steady model
    /// ([`crate::swab::SwabModel::sections_report`]), sections from the surface to the bit
    /// at `bit_depth_m`. Where the drops sum to zero (no flow) the share is taken in
    /// proportion to length.
    pub fn of_sections(bit_depth_m: f64, sections: &[SectionReport]) -> Self {
        let total: f64 = sections.iter().map(|s| s.pressure_change_pa).sum();
        let by_length = !(total.is_finite() && total.abs() > 0.0);
        let length: f64 = sections.iter().map(|s| s.length_m).sum();
        let mut points = vec![(bit_depth_m, 0.0)];
        let mut cum = 0.0;
        for s in sections {
            cum += if by_length {
                s.length_m
            } else {
                s.pressure_change_pa
            };
            let share = if by_length {
                if length > 0.0 {
                    cum / length
                } else {
                    1.0
                }
            } else {
                cum / total
            };
            points.push(((bit_depth_m - (s.top_m + s.length_m)).max(0.0), share));
        }
        // From the bit up; the last section ends at the bit (share 1 there).
        points.reverse();
        if let Some(p) = points.first_mut() {
            *p = (0.0, 1.0);
        }
        Self { points }
    }

    /// The share at `above_bit_m` above the bit (1 at and below the bit, 0 above the
    /// surface).
    pub fn at(&self, above_bit_m: f64) -> f64 {
        if above_bit_m <= 0.0 {
            return 1.0;
        }
        for w in self.points.windows(2) {
            let ((d0, s0), (d1, s1)) = (w[0], w[1]);
            if above_bit_m <= d1 {
                return if d1 > d0 {
                    s0 + (s1 - s0) * (above_bit_m - d0) / (d1 - d0)
                } else {
                    s1
                };
            }
        }
        0.0
    }

    /// Distances above the bit where the share changes slope.
    fn breakpoints(&self) -> impl Iterator<Item = f64> + '_ {
        self.points.iter().map(|p| p.0)
    }
}

impl FormationWindow {
    /// The window of `well` over its open hole (shoe to hole depth), edges as the well
    /// gives them: constant equivalent mud weights or the pressure profile, each with the
    /// trip margin (an EMW) taken off.
    pub fn of(well: &Well) -> Self {
        let cos_i = well.inclination_rad.cos();
        let top = well.casing_shoe_depth_m.min(well.hole_depth_m);
        let bottom = well.hole_depth_m;
        let margin = well.trip_margin_kg_m3;
        let tvd_of = |md: f64| md * cos_i;
        let profile = &well.pressure_profile;
        // Breakpoints: top, the profile's rows strictly inside, bottom.
        let mut depths = vec![top];
        for r in profile {
            let md = r.tvd_m / cos_i;
            if md > top && md < bottom {
                depths.push(md);
            }
        }
        depths.push(bottom);
        let points = depths
            .into_iter()
            .map(|md| {
                let tvd = tvd_of(md);
                let m = margin * GRAVITY_M_S2 * tvd;
                let (pore, fracture) = if profile.is_empty() {
                    (
                        well.pore_pressure_emw_kg_m3.map(|e| e * GRAVITY_M_S2 * tvd),
                        well.fracture_pressure_emw_kg_m3
                            .map(|e| e * GRAVITY_M_S2 * tvd),
                    )
                } else {
                    let (p, f) = profile_at(profile, tvd);
                    (Some(p), Some(f))
                };
                EdgePoint {
                    depth_m: md,
                    lower_pa: pore.map(|p| p + m),
                    upper_pa: fracture.map(|f| f - m),
                }
            })
            .collect();
        Self {
            top_m: top,
            bottom_m: bottom,
            cos_inclination: cos_i,
            points,
        }
    }

    /// Whether the pore and the fracture edge are given.
    pub fn has_lower(&self) -> bool {
        self.points.iter().all(|p| p.lower_pa.is_some())
    }

    pub fn has_upper(&self) -> bool {
        self.points.iter().all(|p| p.upper_pa.is_some())
    }

    /// Pore + margin and fracture - margin at measured depth `md` in the exposed
    /// interval (clamped to it), Pa.
    pub fn edges_at(&self, md: f64) -> (Option<f64>, Option<f64>) {
        let md = md.clamp(self.top_m, self.bottom_m);
        let lerp = |a: Option<f64>, b: Option<f64>, f: f64| match (a, b) {
            (Some(a), Some(b)) => Some(a + (b - a) * f),
            _ => None,
        };
        for w in self.points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if md <= b.depth_m {
                let f = if b.depth_m > a.depth_m {
                    (md - a.depth_m) / (b.depth_m - a.depth_m)
                } else {
                    0.0
                };
                return (
                    lerp(a.lower_pa, b.lower_pa, f),
                    lerp(a.upper_pa, b.upper_pa, f),
                );
            }
        }
        let last = self.points[self.points.len() - 1];
        (last.lower_pa, last.upper_pa)
    }

    /// The annulus pressure at measured depth `md`: rho g cos I (z - h), zero above the
    /// level h, plus S(z) dp (module docs), Pa.
    pub fn pressure_at(md: f64, share: &PressureShare, st: &AnnulusState) -> f64 {
        let hydrostatic = st.gradient_pa_m * (md - st.level_drop_m).max(0.0);
        hydrostatic + share.at(st.bit_depth_m - md) * st.pressure_change_pa
    }

    /// The least margins over the exposed open hole, and their depths (the shallowest
    /// where two are equal). Exact: the margins are piecewise linear between the
    /// breakpoints evaluated here (module docs).
    pub fn margins(&self, share: &PressureShare, st: &AnnulusState) -> Margins {
        let (top, bottom) = (self.top_m, self.bottom_m);
        let inside = move |z: f64| (z >= top && z <= bottom).then_some(z);
        let candidates = self
            .points
            .iter()
            .map(|p| Some(p.depth_m))
            .chain([inside(st.bit_depth_m), inside(st.level_drop_m)])
            .chain(share.breakpoints().map(|d| inside(st.bit_depth_m - d)))
            .flatten();
        let mut out = Margins::default();
        let keep = |slot: &mut Option<Critical>, c: Critical| match slot {
            Some(b) if b.margin_pa < c.margin_pa => {}
            Some(b) if b.margin_pa == c.margin_pa && b.depth_m <= c.depth_m => {}
            _ => *slot = Some(c),
        };
        for z in candidates {
            let p = Self::pressure_at(z, share, st);
            let (lower, upper) = self.edges_at(z);
            let tvd_m = z * self.cos_inclination;
            if let Some(lo) = lower {
                let c = Critical {
                    margin_pa: p - lo,
                    depth_m: z,
                    tvd_m,
                    edge_pa: lo,
                };
                keep(&mut out.pore, c);
            }
            if let Some(hi) = upper {
                let c = Critical {
                    margin_pa: hi - p,
                    depth_m: z,
                    tvd_m,
                    edge_pa: hi,
                };
                keep(&mut out.fracture, c);
            }
        }
        out
    }
}

/// Pore and fracture pressure of a profile at true vertical depth `tvd`, linear between
/// rows (the rows cover the exposed interval; outside them the nearest row's gradient
/// carries on).
fn profile_at(rows: &[PressureRow], tvd: f64) -> (f64, f64) {
    if rows.len() == 1 {
        let r = rows[0];
        let f = if r.tvd_m > 0.0 { tvd / r.tvd_m } else { 1.0 };
        return (r.pore_pa * f, r.fracture_pa * f);
    }
    let i = rows
        .windows(2)
        .position(|w| tvd <= w[1].tvd_m)
        .unwrap_or(rows.len() - 2);
    let (a, b) = (rows[i], rows[i + 1]);
    let f = (tvd - a.tvd_m) / (b.tvd_m - a.tvd_m);
    (
        a.pore_pa + (b.pore_pa - a.pore_pa) * f,
        a.fracture_pa + (b.fracture_pa - a.fracture_pa) * f,
    )
}
