//! Output folders (`--out`): written whole, replaced only when tripsim wrote them.
//!
//! - A folder is replaced only when it is empty or holds nothing but the files its
//!   manifest ([`MANIFEST`], left in every folder tripsim writes) lists; anything else in
//!   it stops the command before any work is done.
//! - The working folder, its parents, and the scenario's folder and its parents are never
//!   an output folder (compared as canonical paths, so `../b` from inside `a/b` is `a/b`).
//! - The files are written into a temporary folder `.tripsim-out-*` beside the target,
//!   which then takes the target's place: the previous output stays until the new one is
//!   complete, a failed move puts it back (or says where it is), and the files of the
//!   previous output are removed by name, never by a recursive delete.
//! - SIGINT and SIGTERM while a folder is being written remove the temporary folder before
//!   the process exits with status 130 ([`install_signal_cleanup`]).
//! - A temporary folder left by a process that could not clean up (SIGKILL, a power cut)
//!   is removed by the next command writing into the same parent folder, and only when
//!   tripsim can prove it is its own and stale ([`remove_stale`]): its name carries the
//!   writer's process id and start time (`.tripsim-out-<pid>-<start>-<random>`), it holds
//!   the manifest tripsim writes into it at its creation, naming the same process, and
//!   that process is gone (no `/proc/<pid>`, or a `/proc/<pid>` started at another time:
//!   the id was reused). The process's identity is exact where an age rule would guess:
//!   a run with `--allow-long` may write for hours.
//! - `--out` is normalised before the checks: `sub/.` and `sub/./` are `sub`.

use anyhow::{bail, Context, Result};
use std::io::Write;
use std::path::{Component, Path, PathBuf};
use std::sync::Mutex;

/// The manifest tripsim leaves in every output folder: a comment, then the names of the
/// files it wrote there, one a line.
pub const MANIFEST: &str = "tripsim-manifest.txt";

/// Prefix of the temporary folders beside the target (the new output while it is being
/// written, and the previous output while it is being removed).
const STAGING_PREFIX: &str = ".tripsim-out-";

/// An output folder that has passed the checks of [`Target::new`].
#[derive(Debug)]
pub struct Target {
    /// As given on the command line (for messages and the rename).
    path: PathBuf,
    /// Folders it must never be nor contain: the working folder and the scenario's folder.
    protected: Vec<(PathBuf, String)>,
}

impl Target {
    /// Check `--out` before any work is done. `scenario` is the scenario file, if one was
    /// given.
    pub fn new(path: &Path, scenario: Option<&Path>) -> Result<Self> {
        let mut protected = Vec::new();
        let cwd = std::env::current_dir()
            .and_then(|d| d.canonicalize())
            .context("cannot read the working folder")?;
        protected.push((cwd, "the working folder".to_string()));
        if let Some(file) = scenario {
            let file = canonical(file)
                .with_context(|| format!("cannot resolve the path of {}", file.display()))?;
            if let Some(dir) = file.parent() {
                protected.push((
                    dir.to_path_buf(),
                    format!("the folder of the scenario {}", file.display()),
                ));
            }
        }
        let target = Self {
            path: normalised(path),
            protected,
        };
        target.check()?;
        Ok(target)
    }

    pub fn display(&self) -> std::path::Display<'_> {
        self.path.display()
    }

    /// The folder's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Everything [`Target::new`] checks; run again just before the folder is replaced.
    fn check(&self) -> Result<()> {
        let out = &self.path;
        if out.file_name().is_none() {
            bail!(
                "--out {}: name a folder of its own for the output, not . or ..",
                out.display()
            );
        }
        if out.is_symlink() {
            bail!(
                "--out {}: is a symbolic link; not replacing it (name the folder itself)",
                out.display()
            );
        }
        if out.exists() && !out.is_dir() {
            bail!(
                "--out {}: exists and is not a folder; not replacing it",
                out.display()
            );
        }
        let resolved = canonical(out)
            .with_context(|| format!("--out {}: cannot resolve the path", out.display()))?;
        for (dir, what) in &self.protected {
            if dir.starts_with(&resolved) {
                let how = if *dir == resolved { "is" } else { "contains" };
                bail!(
                    "--out {}: {how} {what} ({}); tripsim replaces its output folder as a whole, so name a folder of its own, e.g. --out out",
                    out.display(),
                    dir.display()
                );
            }
        }
        if out.is_dir() {
            foreign_entry(out)?;
        }
        Ok(())
    }
}

/// `path` without its `.` components (`sub/.` is `sub`, `./a/./b` is `a/b`), so that the
/// folder checked is the folder renamed; `.` stays `.` (refused by the checks).
fn normalised(path: &Path) -> PathBuf {
    let kept: PathBuf = path
        .components()
        .filter(|c| !matches!(c, Component::CurDir))
        .collect();
    if kept.as_os_str().is_empty() {
        path.to_path_buf()
    } else {
        kept
    }
}

/// Fail when the folder `dir` holds anything tripsim did not write there.
fn foreign_entry(dir: &Path) -> Result<()> {
    let entries = names_in(dir)?;
    if entries.is_empty() {
        return Ok(());
    }
    let listed = match read_manifest(dir)? {
        Some(listed) => listed,
        None => bail!(
            "--out {}: the folder holds files tripsim did not write (it has no {MANIFEST}); not replacing it: empty it, or choose another folder",
            dir.display()
        ),
    };
    for name in &entries {
        let path = dir.join(name);
        let own = name == MANIFEST || listed.iter().any(|l| l == name);
        if !own || !path.is_file() || path.is_symlink() {
            bail!(
                "--out {}: holds {name}, which tripsim did not write; not replacing the folder: move {name} away, or choose another folder",
                dir.display()
            );
        }
    }
    Ok(())
}

/// Names of the entries of `dir`, sorted.
fn names_in(dir: &Path) -> Result<Vec<String>> {
    let mut names = Vec::new();
    for entry in std::fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))? {
        let entry = entry.with_context(|| format!("cannot read {}", dir.display()))?;
        names.push(entry.file_name().to_string_lossy().into_owned());
    }
    names.sort();
    Ok(names)
}

/// The file names a folder's manifest lists, or `None` when it has none.
fn read_manifest(dir: &Path) -> Result<Option<Vec<String>>> {
    let path = dir.join(MANIFEST);
    if !path.is_file() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    Ok(Some(
        text.lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .map(str::to_string)
            .collect(),
    ))
}

/// List the files of a freshly written folder in its manifest.
fn write_manifest(dir: &Path) -> Result<()> {
    let mut text = format!(
        "{MANIFEST_HEADER} {}. A later tripsim command with --out on this folder replaces\n\
         # the files listed here, and refuses to replace the folder if it holds anything else.\n",
        env!("CARGO_PKG_VERSION")
    );
    // The folder's own manifest (written at its creation) is not one of its files.
    for name in names_in(dir)?.into_iter().filter(|n| n != MANIFEST) {
        text.push_str(&name);
        text.push('\n');
    }
    let path = dir.join(MANIFEST);
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// Remove a folder tripsim wrote: the files its manifest lists, the manifest, then the
/// folder itself (which fails, keeping them, if it holds anything else).
fn remove_output(dir: &Path) -> std::io::Result<()> {
    if let Ok(Some(listed)) = read_manifest(dir) {
        for name in listed.iter().filter(|n| is_plain_name(n)) {
            match std::fs::remove_file(dir.join(name)) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(e),
                _ => {}
            }
        }
        std::fs::remove_file(dir.join(MANIFEST))?;
    }
    std::fs::remove_dir(dir)
}

/// A file name without any path in it.
fn is_plain_name(name: &str) -> bool {
    let mut c = Path::new(name).components();
    matches!((c.next(), c.next()), (Some(Component::Normal(_)), None))
}

/// The absolute path with symbolic links resolved, also for a path that does not exist
/// yet: the longest existing prefix is canonicalised and the rest appended (a component
/// that does not exist is not a link, so its `..` is resolved by name).
fn canonical(path: &Path) -> std::io::Result<PathBuf> {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()?.join(path)
    };
    let components: Vec<Component> = absolute.components().collect();
    for split in (1..=components.len()).rev() {
        let prefix: PathBuf = components[..split].iter().collect();
        if let Ok(mut resolved) = prefix.canonicalize() {
            for c in &components[split..] {
                match c {
                    Component::ParentDir => {
                        resolved.pop();
                    }
                    Component::Normal(name) => resolved.push(name),
                    _ => {}
                }
            }
            return Ok(resolved);
        }
    }
    Ok(absolute)
}

/// The first line of every manifest.
const MANIFEST_HEADER: &str = "# Written by tripsim";

/// This process as the name and manifest of its temporary folders record it: the process
/// id and its start time in clock ticks since boot (field 22 of `/proc/<pid>/stat`), which
/// tells a reused id apart. `None` where there is no `/proc` (then no folder is ever
/// proven stale).
fn process_identity(pid: u32) -> Option<u64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // "pid (comm) state ppid ...": comm may hold spaces and parentheses; the fields after
    // the last ')' start at field 3, so the start time (field 22) is the 20th of them.
    let rest = &stat[stat.rfind(')')? + 1..];
    rest.split_whitespace().nth(19)?.parse().ok()
}

/// The prefix of this process's temporary folders: `.tripsim-out-<pid>-<start>-`.
fn staging_prefix() -> String {
    let pid = std::process::id();
    let start = process_identity(pid).unwrap_or(0);
    format!("{STAGING_PREFIX}{pid}-{start}-")
}

/// The manifest line naming the process that wrote a folder.
fn writer_line(pid: u32, start: u64) -> String {
    format!("# writer pid {pid} start {start}")
}

/// This process's [`writer_line`].
fn this_writer() -> String {
    let pid = std::process::id();
    writer_line(pid, process_identity(pid).unwrap_or(0))
}

/// The manifest written into a temporary folder when it is created, naming its writer:
/// it proves the folder tripsim's own until the final manifest (the same in every run)
/// replaces it just before the folder takes the target's place.
fn write_staging_manifest(dir: &Path, what: &str) -> Result<()> {
    let text = format!(
        "{MANIFEST_HEADER} {}: the {what} while it is written.\n{}\n",
        env!("CARGO_PKG_VERSION"),
        this_writer()
    );
    let path = dir.join(MANIFEST);
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// The writer `(pid, start)` a temporary folder's name records, if it has tripsim's form.
fn staging_writer(name: &str) -> Option<(u32, u64)> {
    let mut parts = name.strip_prefix(STAGING_PREFIX)?.splitn(3, '-');
    let pid = parts.next()?.parse().ok()?;
    let start = parts.next()?.parse().ok()?;
    parts.next()?;
    Some((pid, start))
}

/// A stale temporary folder that holds the previous output moved aside: its writer was
/// stopped while replacing the target, and the target may be missing, so it is kept.
const HOLDS_PREVIOUS: &str = "it holds the previous output of an interrupted replacement";

/// Why the temporary folder `dir` (named `name`) is not provably tripsim's own and stale;
/// `None` when it is: its name and its manifest name the same writer, that process is
/// gone, and it holds only the manifest and plain files. One holding the previous output
/// moved aside (`old`) is kept ([`HOLDS_PREVIOUS`]).
fn not_stale(dir: &Path, name: &str) -> Option<&'static str> {
    let Some((pid, start)) = staging_writer(name) else {
        return Some("its name is not tripsim's");
    };
    if start == 0 {
        return Some("its writer is unknown");
    }
    if dir.is_symlink() || !dir.is_dir() {
        return Some("it is not a folder");
    }
    let Ok(text) = std::fs::read_to_string(dir.join(MANIFEST)) else {
        return Some("it has no manifest");
    };
    let marker = writer_line(pid, start);
    if !text.starts_with(MANIFEST_HEADER) || !text.lines().any(|l| l == marker) {
        return Some("its manifest does not name its writer");
    }
    if process_identity(pid) == Some(start) {
        return Some("its writer is running");
    }
    let Ok(entries) = names_in(dir) else {
        return Some("it cannot be read");
    };
    for entry in entries {
        let path = dir.join(&entry);
        if entry == "old" && path.is_dir() {
            return Some(HOLDS_PREVIOUS);
        }
        if !path.is_file() || path.is_symlink() {
            return Some("it holds a folder or link tripsim did not write");
        }
    }
    None
}

/// Remove the temporary folders in `parent` that a tripsim process which could not clean
/// up left behind (see the module's notes); anything not provably tripsim's own and stale
/// is left alone. Says on standard error what it removed.
pub fn remove_stale(parent: &Path) {
    let Ok(names) = names_in(parent) else {
        return;
    };
    for name in names.iter().filter(|n| n.starts_with(STAGING_PREFIX)) {
        let dir = parent.join(name);
        match not_stale(&dir, name) {
            None => {}
            Some(HOLDS_PREVIOUS) => {
                let _ = writeln!(
                    std::io::stderr(),
                    "warning: {} was left by a tripsim stopped while replacing its output; the previous output is kept in it (old)",
                    dir.display()
                );
                continue;
            }
            Some(_) => continue,
        }
        match remove_plain_folder(&dir) {
            Ok(()) => {
                let _ = writeln!(
                    std::io::stderr(),
                    "note: removed {}, left by an interrupted tripsim",
                    dir.display()
                );
            }
            Err(e) => {
                let _ = writeln!(
                    std::io::stderr(),
                    "warning: cannot remove {}, left by an interrupted tripsim ({e})",
                    dir.display()
                );
            }
        }
    }
}

/// Remove a folder that holds only plain files (checked by [`not_stale`]): its files by
/// name, then the folder, which fails if anything else appeared in it meanwhile.
fn remove_plain_folder(dir: &Path) -> std::io::Result<()> {
    for entry in names_in(dir).map_err(std::io::Error::other)? {
        std::fs::remove_file(dir.join(entry))?;
    }
    std::fs::remove_dir(dir)
}

/// What the signal handler removes: the temporary folders of the output being written.
/// Held locked while the new output takes the old one's place, so that a signal waits
/// for the swap to finish rather than interrupting it.
static CLEANUP: Mutex<Vec<Temporary>> = Mutex::new(Vec::new());

#[derive(Clone, Debug, PartialEq)]
enum Temporary {
    /// The new output being written: tripsim's own from its creation, removed whole.
    Staging(PathBuf),
    /// The previous output moved aside: removed by its manifest.
    Previous(PathBuf),
}

fn cleanup() -> std::sync::MutexGuard<'static, Vec<Temporary>> {
    CLEANUP.lock().unwrap_or_else(|e| e.into_inner())
}

/// On SIGINT or SIGTERM, remove the temporary folders of an output being written, then
/// exit with status 130.
pub fn install_signal_cleanup() {
    let installed = ctrlc::set_handler(|| {
        for t in cleanup().iter() {
            match t {
                Temporary::Staging(p) => {
                    let _ = std::fs::remove_dir_all(p);
                }
                Temporary::Previous(p) => {
                    let _ = remove_output(p);
                    if let Some(parent) = p.parent() {
                        let _ = std::fs::remove_file(parent.join(MANIFEST));
                        let _ = std::fs::remove_dir(parent);
                    }
                }
            }
        }
        let _ = writeln!(std::io::stderr(), "tripsim: interrupted");
        std::process::exit(130);
    });
    if let Err(e) = installed {
        let _ = writeln!(
            std::io::stderr(),
            "warning: cannot install the interrupt handler ({e}); an interrupted write may leave a {STAGING_PREFIX}* folder"
        );
    }
}

/// Removes a temporary folder from [`CLEANUP`] when dropped.
struct Registered(Temporary);

impl Drop for Registered {
    fn drop(&mut self) {
        cleanup().retain(|t| *t != self.0);
    }
}

/// What [`write_dir_atomically`] did to the folder that was there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Written {
    /// The folder was new (or empty).
    New,
    /// It replaced an earlier tripsim output (a folder with tripsim's manifest).
    Replaced,
}

/// Write an output folder with `fill` into a temporary folder beside `out`, list its files
/// in the manifest, then put it in the place of `out`: a failure leaves `out` as it was
/// and nothing behind. Says whether it replaced an earlier output.
pub fn write_dir_atomically(
    out: &Target,
    fill: impl FnOnce(&Path) -> Result<()>,
) -> Result<Written> {
    let target = &out.path;
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent)
        .with_context(|| format!("cannot create {}", parent.display()))?;
    remove_stale(&parent);
    let prefix = staging_prefix();
    let temp_dir = |what: &str| {
        let dir = tempfile::Builder::new()
            .prefix(&prefix)
            .tempdir_in(&parent)
            .with_context(|| format!("cannot create a temporary folder in {}", parent.display()))?;
        write_staging_manifest(dir.path(), what)?;
        Ok::<_, anyhow::Error>(dir)
    };
    // The guard removes the staging folder on every error path; the registration, on a
    // signal. The folder is created and registered under the lock, so that a signal cannot
    // fall between the two (the handler waits for the lock).
    let staging = {
        let mut lock = cleanup();
        let dir = temp_dir("new output")?;
        lock.push(Temporary::Staging(dir.path().to_path_buf()));
        dir
    };
    let _registered = Registered(Temporary::Staging(staging.path().to_path_buf()));
    fill(staging.path()).with_context(|| format!("cannot write {}", target.display()))?;
    write_manifest(staging.path())?;

    let mut lock = cleanup();
    // The folder may have changed while the output was written.
    out.check()?;
    let written = if target.is_dir() && matches!(read_manifest(target), Ok(Some(_))) {
        Written::Replaced
    } else {
        Written::New
    };
    let previous = if target.exists() {
        // Moved aside into a folder of its own, so that its name is free and unique.
        let aside = temp_dir("previous output (in old)")?.keep();
        let old = aside.join("old");
        if let Err(e) = std::fs::rename(target, &old) {
            let _ = std::fs::remove_file(aside.join(MANIFEST));
            let _ = std::fs::remove_dir(&aside);
            return Err(e)
                .with_context(|| format!("cannot move the old {} aside", target.display()));
        }
        lock.push(Temporary::Previous(old.clone()));
        Some((aside, old))
    } else {
        None
    };
    if let Err(e) = std::fs::rename(staging.path(), target) {
        let e = anyhow::Error::new(e)
            .context(format!("cannot move the output to {}", target.display()));
        if let Some((aside, old)) = previous {
            lock.retain(|t| *t != Temporary::Previous(old.clone()));
            if let Err(back) = std::fs::rename(&old, target) {
                return Err(e.context(format!(
                    "the previous output could not be put back ({back}) and is kept in {}",
                    old.display()
                )));
            }
            let _ = std::fs::remove_file(aside.join(MANIFEST));
            let _ = std::fs::remove_dir(&aside);
        }
        return Err(e);
    }
    // The staging folder is now the target: the guard must not remove it.
    let _ = staging.keep();
    drop(lock);
    if let Some((aside, old)) = previous {
        let removed = remove_output(&old)
            .and_then(|()| std::fs::remove_file(aside.join(MANIFEST)))
            .and_then(|()| std::fs::remove_dir(&aside));
        cleanup().retain(|t| *t != Temporary::Previous(old.clone()));
        if let Err(e) = removed {
            let _ = writeln!(
                std::io::stderr(),
                "warning: the previous output is kept in {} ({e})",
                old.display()
            );
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_resolves_missing_tails_by_name() {
        let dir = tempfile::tempdir().unwrap();
        let base = dir.path().canonicalize().unwrap();
        std::fs::create_dir(base.join("a")).unwrap();
        assert_eq!(canonical(&base.join("a/x/../y")).unwrap(), base.join("a/y"));
        assert_eq!(canonical(&base.join("a/..")).unwrap(), base);
    }

    #[test]
    fn manifest_names_must_be_plain() {
        assert!(is_plain_name("trace.csv"));
        assert!(!is_plain_name("../x"));
        assert!(!is_plain_name("/etc/passwd"));
        assert!(!is_plain_name("a/b"));
    }
}
