//! The commands, one file each (check, swab, envelope, modes, run, trip, sweep) and their input.
//! May use `write/`, `figures/` and `terminal/`; none of those uses this folder.

pub(crate) mod check;
pub(crate) mod drag;
pub(crate) mod envelope;
pub(crate) mod input;
pub(crate) mod modes;
pub(crate) mod run;
pub(crate) mod swab;
pub(crate) mod sweep;
pub(crate) mod trip;

use anyhow::Result;

/// Refuse work estimated past the bounds unless `--allow-long`, which lifts the time and
/// output bounds but never the memory bound (past it the process would abort allocating).
pub(crate) fn bounded(work: tripsim::study::workload::Workload, allow_long: bool) -> Result<()> {
    if let Some(why) = work.memory_excess() {
        anyhow::bail!("{why}; --allow-long lifts the time bound, never the memory bound");
    }
    match work.excess() {
        Some(why) if !allow_long => {
            anyhow::bail!("{why}; pass --allow-long to run it anyway")
        }
        _ => Ok(()),
    }
}

/// Tell what a command wrote and, when it replaced an earlier tripsim output, that it did
/// (on standard output; on standard error when standard output carries JSON).
pub(crate) fn wrote(
    out: &crate::write::folder::Target,
    files: &str,
    written: crate::write::folder::Written,
    json: bool,
) -> Result<()> {
    let mut line = format!("wrote {}/ ({files})", out.display());
    if written == crate::write::folder::Written::Replaced {
        line.push_str(&format!(
            "\nreplaced the earlier tripsim output in {}/",
            out.display()
        ));
    }
    let report = crate::write::report::REPORT_FILE;
    if out.path().join(report).is_file() {
        line.push_str(&format!("\nopen {}/{report} in a browser", out.display()));
    }
    if json {
        use std::io::Write;
        let _ = writeln!(std::io::stderr(), "{line}");
    } else {
        outln!("{line}");
    }
    Ok(())
}
