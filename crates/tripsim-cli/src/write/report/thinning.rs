//! The trace thinned for the charts: min and max per time bucket, so that no peak is lost.

use super::page::*;
use serde_json::{json, Value};

/// Time buckets of the overview charts: one per pixel of a chart 1200 pixels wide.
pub const CHART_BUCKETS: usize = 1200;

/// Rows of a run's trace kept for its zoomed chart (the whole trace when it is shorter).
pub const DETAIL_BUCKETS: usize = 20_000;

/// Rows of the stands' own thinned series together: each stand gets
/// `STAND_ROW_BUDGET / stands` buckets (at least [`MIN_STAND_BUCKETS`], at most
/// [`CHART_BUCKETS`]).
pub const STAND_ROW_BUDGET: usize = 60_000;

pub const MIN_STAND_BUCKETS: usize = 200;

/// The rows of `t[range]` kept for a chart `buckets` pixels wide: `range` cut into
/// `buckets` equal spans of time, and in each the rows of the least and the largest value
/// of every series, plus the first and last row; in time order, each row once. A range of
/// at most `buckets` rows is kept whole. Every series' least and largest value over the
/// range is therefore among the rows kept, whatever the bucket count.
pub(super) fn decimate(
    t: &[f64],
    series: &[&[f64]],
    range: std::ops::Range<usize>,
    buckets: usize,
) -> Vec<usize> {
    let (start, end) = (range.start, range.end.min(t.len()));
    if end <= start {
        return Vec::new();
    }
    if end - start <= buckets.max(1) {
        return (start..end).collect();
    }
    let (t0, t1) = (t[start], t[end - 1]);
    let span = (t1 - t0).max(f64::MIN_POSITIVE);
    let bucket_of = |i: usize| (((t[i] - t0) / span * buckets as f64) as usize).min(buckets - 1);
    let mut kept = vec![start, end - 1];
    let mut i = start;
    while i < end {
        let b = bucket_of(i);
        let mut j = i;
        while j < end && bucket_of(j) == b {
            j += 1;
        }
        for s in series {
            let (mut lo, mut hi) = (i, i);
            for k in i..j {
                if s[k] < s[lo] {
                    lo = k;
                }
                if s[k] > s[hi] {
                    hi = k;
                }
            }
            kept.extend([lo, hi]);
        }
        i = j;
    }
    kept.sort_unstable();
    kept.dedup();
    kept
}

/// A number for the JSON, rounded to `decimals` (1 ms, 1 N, 1 mm are far below a pixel).
pub(super) fn rounded(v: f64, decimals: i32) -> Value {
    if !v.is_finite() {
        return Value::Null;
    }
    let p = 10f64.powi(decimals);
    let r = (v * p).round() / p;
    if decimals <= 0 {
        json!(r as i64)
    } else {
        json!(r)
    }
}

/// One series of a chart: its key in the data, label, dimension and JSON rounding.
pub(super) struct Series<'a> {
    pub(super) key: &'static str,
    pub(super) label: &'static str,
    pub(super) dim: Dim,
    pub(super) decimals: i32,
    pub(super) values: &'a [f64],
}

/// The rows `rows` of time `t` and `series` as a JSON object of arrays keyed as the
/// series (time as `t_s`).
pub(super) fn columns(t: &[f64], series: &[Series], rows: &[usize]) -> Value {
    let mut map = serde_json::Map::new();
    map.insert(
        "t_s".into(),
        Value::Array(rows.iter().map(|&i| rounded(t[i], 3)).collect()),
    );
    for s in series {
        map.insert(
            s.key.into(),
            Value::Array(
                rows.iter()
                    .map(|&i| rounded(s.values[i], s.decimals))
                    .collect(),
            ),
        );
    }
    Value::Object(map)
}

pub(super) fn series_json(series: &[Series]) -> Value {
    Value::Array(
        series
            .iter()
            .map(|s| json!({"key": s.key, "label": s.label, "dim": s.dim.key()}))
            .collect(),
    )
}

pub(super) fn decimation_note(kept: usize, rows: usize, buckets: usize, extra: &str) -> String {
    format!(
        "The chart shows {} of the trace's {} rows: in each of {} equal spans of time (one per \
         pixel of a {}-pixel-wide chart) the rows holding the least and the largest value of \
         each curve are kept, so no peak is lost.{extra} The full trace is in the folder's \
         trace file.",
        thousands(kept),
        thousands(rows),
        thousands(buckets),
        buckets
    )
}

/// The stands' row ranges in the trace: (stand number, first row, one past the last).
pub(super) fn stand_ranges(stand: &[u32]) -> Vec<(u32, usize, usize)> {
    let mut out: Vec<(u32, usize, usize)> = Vec::new();
    for (i, &k) in stand.iter().enumerate() {
        match out.last_mut() {
            Some(last) if last.0 == k => last.2 = i + 1,
            _ => out.push((k, i, i + 1)),
        }
    }
    out
}

/// Buckets of each stand's own series for a trip of `stands` stands.
pub(super) fn stand_buckets(stands: usize) -> usize {
    (STAND_ROW_BUDGET / stands.max(1)).clamp(MIN_STAND_BUCKETS, CHART_BUCKETS)
}
