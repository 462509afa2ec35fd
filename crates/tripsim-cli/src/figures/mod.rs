//! The figures, one file per family: the line chart, a run's, a trip's, the force map, the tornado.
//! May use no other folder of the crate; `crate::shown` gives the unit system of the outputs.

pub(crate) mod chart;
pub(crate) mod drag_figures;
pub(crate) mod heatmap;
pub(crate) mod plot;
pub(crate) mod pressure_map;
pub(crate) mod run_figures;
pub(crate) mod tornado;
pub(crate) mod trip_figures;
