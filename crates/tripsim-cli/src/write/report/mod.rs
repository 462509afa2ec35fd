//! report.html: one self-contained page per `run` and `trip` folder, to open in a browser
//! and share. It holds the window verdict, the headline numbers in SI and field units, for
//! a trip the stands table (sortable), and interactive charts drawn by uPlot (MIT licence,
//! vendored in `assets/uplot/` and embedded here, so the page loads nothing from a
//! network).
//!
//! The charts' data are embedded as JSON in a `<script type="application/json">` block,
//! every `<` written `\u003c` so that no text in it (a scenario name holding
//! `</script>`) can end the block. The trace is thinned for the charts by
//! [`thinning::decimate`]: in each of a fixed number of time buckets (one per pixel of a chart as
//! wide as [`thinning::CHART_BUCKETS`]) it keeps the rows holding the least and the largest value of
//! every series, so that no peak of the trace is lost. A trip embeds the whole trip so
//! thinned, and each stand's rows thinned the same way on their own (at most
//! [`thinning::STAND_ROW_BUDGET`] rows over all stands), which the chart shows when zoomed into a
//! stand.
//!
//! Values are embedded in SI; the page converts them for display with the factors of
//! [`tripsim::units`], which it is given in the JSON (`units`), so that every conversion
//! factor has one source.

//! Parts: `page` (the page, its units and escapes), `thinning` (the trace thinned for the
//! charts), `run_page` and `trip_page` (each command's page).

mod page;
mod run_page;
mod thinning;
mod trip_page;

pub use page::REPORT_FILE;
pub(crate) use run_page::write_run_report;
pub(crate) use trip_page::write_trip_report;

#[cfg(test)]
mod tests;
