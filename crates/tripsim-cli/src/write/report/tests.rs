//! The report's parts against hand values.

use super::page::*;
use super::thinning::*;
use serde_json::{json, Value};
/// A spike of one sample in 10 000 survives 100 buckets, and at most two rows a
/// bucket (one series) plus the ends are kept.
#[test]
fn decimate_keeps_the_peak_and_the_trough() {
    let n = 10_000;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 0.01).collect();
    let mut v: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
    v[4321] = 50.0;
    v[777] = -20.0;
    let rows = decimate(&t, &[&v], 0..n, 100);
    assert!(rows.contains(&4321) && rows.contains(&777));
    assert!(rows.len() <= 2 * 100 + 2, "{} rows", rows.len());
    assert!(rows.len() >= 100, "{} rows", rows.len());
    assert_eq!((rows[0], *rows.last().unwrap()), (0, n - 1));
    assert!(rows.windows(2).all(|w| w[0] < w[1]));
    // A stride of the same count (every 50th row) misses the spike: the bucket's
    // extremes are what keeps it.
    assert!(!(0..n).step_by(n / 200).any(|i| i == 4321));
}

#[test]
fn decimate_keeps_a_short_range_whole() {
    let t = [0.0, 1.0, 2.0, 3.0, 4.0];
    let v = [1.0, 2.0, 3.0, 4.0, 5.0];
    assert_eq!(decimate(&t, &[&v], 1..4, 10), vec![1, 2, 3]);
    assert!(decimate(&t, &[&v], 3..3, 10).is_empty());
}

/// Two series: the extremes of each are kept, at most four rows a bucket.
#[test]
fn decimate_keeps_every_series_extremes() {
    let n = 5_000;
    let t: Vec<f64> = (0..n).map(|i| i as f64).collect();
    let mut a = vec![0.0; n];
    let mut b = vec![0.0; n];
    a[100] = 1.0;
    b[101] = -1.0;
    let rows = decimate(&t, &[&a, &b], 0..n, 50);
    assert!(rows.contains(&100) && rows.contains(&101));
    assert!(rows.len() <= 4 * 50 + 2);
}

#[test]
fn script_json_cannot_close_the_block() {
    let v = json!({"name": "a</script><script>alert(1)</script>"});
    let text = script_json(&v);
    assert!(!text.to_ascii_lowercase().contains("</script"));
    let back: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(back, v);
}

#[test]
fn vendored_scripts_cannot_close_their_block() {
    for s in [UPLOT_JS, REPORT_JS] {
        assert!(!s.to_ascii_lowercase().contains("</script"));
    }
}

/// Field units from the exact definitions: 1000 lbf = 4448.2216 N (0.45359237 kg x
/// 9.80665 m/s2 x 1000), 1 psi = 6894.757 Pa, 1 ppg = 119.826 kg/m3, 1 ft/min =
/// 0.00508 m/s.
#[test]
fn field_units_of_the_headline_numbers() {
    assert_eq!(Dim::Force.field(4448.2216152605), "1.0 klbf");
    assert_eq!(Dim::Force.si(1_500_000.0), "1500.0 kN");
    assert_eq!(Dim::Pressure.field(68_947.57), "10.0 psi");
    assert_eq!(Dim::Density.field(1260.0), "10.52 ppg");
    assert_eq!(Dim::Speed.field(0.508), "100.0 ft/min");
    assert_eq!(Dim::Length.field(4500.0), "14763.8 ft");
}

#[test]
fn stand_ranges_split_the_trace_by_stand() {
    assert_eq!(
        stand_ranges(&[1, 1, 2, 2, 2, 3]),
        vec![(1, 0, 2), (2, 2, 5), (3, 5, 6)]
    );
}
