//! The annulus pressure over depth and time: the transient mud model's cell pressures on
//! output rows (annulus_pressure.csv, the pressure map).

use crate::mud::transient::TransientMud;
use serde::Serialize;

/// The pressure of every annulus cell of a transient mud model on sampled rows, SI.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct AnnulusPressureMap {
    /// Depth of each cell's centre (the columns), measured, m.
    pub depths_m: Vec<f64>,
    /// Each cell's pressure at rest (the mud's compressible hydrostatic column), Pa gauge.
    pub static_pa: Vec<f64>,
    /// Times of the rows, s.
    pub times_s: Vec<f64>,
    /// `pressure_pa[row][cell]`, Pa gauge.
    pub pressure_pa: Vec<Vec<f64>>,
}

impl AnnulusPressureMap {
    /// No rows yet, the columns of `tm`'s annulus.
    pub fn of(tm: &TransientMud) -> Self {
        let cells = tm.annulus_cells();
        Self {
            depths_m: (0..cells.count)
                .map(|i| (i as f64 + 0.5) * cells.dz)
                .collect(),
            static_pa: tm.annulus_static_pressures_pa().to_vec(),
            times_s: Vec::new(),
            pressure_pa: Vec::new(),
        }
    }

    /// Whether `tm`'s annulus has these columns (a trip's models share the hole's cells).
    pub fn fits(&self, tm: &TransientMud) -> bool {
        tm.annulus_cells().count == self.depths_m.len()
    }

    /// A row at `t_s`: `after`, or with `before` the values linear between them, weight
    /// `w` of `after`.
    pub fn push(&mut self, t_s: f64, after: &[f64], before: Option<(&[f64], f64)>) {
        self.times_s.push(t_s);
        self.pressure_pa.push(match before {
            None => after.to_vec(),
            Some((a, w)) => a.iter().zip(after).map(|(a, b)| a + w * (b - a)).collect(),
        });
    }

    /// The last row again at `t_s` (a rest stepped over: nothing changes).
    pub fn repeat_last(&mut self, t_s: f64) {
        if let Some(last) = self.pressure_pa.last().cloned() {
            self.times_s.push(t_s);
            self.pressure_pa.push(last);
        }
    }

    pub fn len(&self) -> usize {
        self.times_s.len()
    }

    pub fn is_empty(&self) -> bool {
        self.times_s.is_empty()
    }
}

/// The least and the largest pressure of every annulus cell over one stand of a trip,
/// tracked at every step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StandEnvelope {
    pub stand: u32,
    /// Trip times of the stand's first and last step, s.
    pub start_s: f64,
    pub end_s: f64,
    /// Per cell, Pa gauge (the unfilled level's hydrostatic taken off).
    pub min_pa: Vec<f64>,
    pub max_pa: Vec<f64>,
}

/// A trip's annulus pressure: each stand's envelope over every step
/// (annulus_pressure.csv of a trip, its pressure map). A trip of 160 stands on 10 m cells
/// at the trace's 0.1 s would hold some 10^7 rows of 450 cells; the stand's envelope
/// keeps what the window is judged on (the extremes at every depth, every step) in two
/// rows per stand.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct TripAnnulusEnvelope {
    /// Depth of each cell's centre, m, and its pressure at rest, Pa gauge.
    pub depths_m: Vec<f64>,
    pub static_pa: Vec<f64>,
    pub stands: Vec<StandEnvelope>,
    /// A model's pressures at these depths when its cells are others.
    #[serde(skip)]
    scratch: Vec<f64>,
}

impl TripAnnulusEnvelope {
    /// No stands yet, the columns of `tm`'s annulus.
    pub fn of(tm: &TransientMud) -> Self {
        let map = AnnulusPressureMap::of(tm);
        Self {
            depths_m: map.depths_m,
            static_pa: map.static_pa,
            stands: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// Take the annulus pressures of `tm` less `less_pa` of stand `stand` at trip time
    /// `t_s` (a new stand opens its envelope). A model whose annulus has other cells (its
    /// mesh's longest element is another) is read at these cells' depths, linear between
    /// its own ([`TransientMud::annulus_pressure_at`]).
    #[inline]
    pub fn take(&mut self, stand: u32, t_s: f64, tm: &TransientMud, less_pa: f64) {
        let n = self.depths_m.len();
        let own = tm.annulus_pressures_pa();
        let pressure_pa = if own.len() == n {
            own
        } else {
            self.scratch.clear();
            self.scratch
                .extend(self.depths_m.iter().map(|&z| tm.annulus_pressure_at(z)));
            &self.scratch[..]
        };
        if self.stands.last().is_none_or(|s| s.stand != stand) {
            self.stands.push(StandEnvelope {
                stand,
                start_s: t_s,
                end_s: t_s,
                min_pa: vec![f64::INFINITY; n],
                max_pa: vec![f64::NEG_INFINITY; n],
            });
        }
        let s = self.stands.last_mut().expect("pushed");
        s.end_s = t_s;
        let (lo, hi) = (&mut s.min_pa[..n], &mut s.max_pa[..n]);
        for i in 0..n {
            let p = pressure_pa[i] - less_pa;
            lo[i] = lo[i].min(p);
            hi[i] = hi[i].max(p);
        }
    }
}
