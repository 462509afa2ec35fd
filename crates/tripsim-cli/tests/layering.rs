//! The command-line crate's layering, read from its sources: `commands/` may use `write/`,
//! `figures/` and `terminal/`; those three never use `commands/`, and use one another only
//! where their `mod.rs` says so; no two files import each other, directly or round a circle.
//!
//! The file-level import graph is built from `use crate::...`, `use super::...` and paths
//! written out in the code (`crate::write::csv::number(..)`, `super::bounded(..)`, a child
//! module's name), with comments, string literals and `#[cfg(test)]` parts left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The folders below `commands/`, and what each may use of the other two (module paths);
/// `shown` (the unit system of the outputs) is below all three and uses none of them.
const LOWER: [(&str, &[&str]); 4] = [
    ("write", &["shown"]),
    ("figures", &["shown"]),
    ("terminal", &["figures::tornado", "shown"]),
    ("shown", &[]),
];

/// A source file: its module path (`["commands", "run"]`; `[]` for main.rs) and its code.
struct Source {
    module: Vec<String>,
    code: String,
}

/// The module path of a file under src/: `main.rs` -> [], `a/mod.rs` -> [a], `a/b.rs` -> [a, b].
fn module_of(relative: &str) -> Vec<String> {
    let mut parts: Vec<String> = relative
        .trim_end_matches(".rs")
        .split('/')
        .map(str::to_string)
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("main" | "lib" | "mod")
    ) {
        parts.pop();
    }
    parts
}

/// The code without comments and string or character literals (their text could name a
/// path), lines kept.
fn strip_comments_and_strings(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < c.len() {
        if c[i] == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && c.get(i + 1) == Some(&'*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && (c.get(i + 1) == Some(&'"') || c.get(i + 1) == Some(&'#'))
            && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            // A raw string r"..." or r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            j += 1;
            while j < c.len() {
                if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                if c[j] == '\n' {
                    out.push('\n');
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c[i] == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                if c.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if c[i] == '\'' && (c.get(i + 2) == Some(&'\'') || (c.get(i + 1) == Some(&'\\'))) {
            // A character literal ('x', '\n', '\''); a lifetime has no closing quote.
            let mut j = i + 1;
            if c.get(j) == Some(&'\\') {
                j += 1;
            }
            j += 1;
            while j < c.len() && c[j] != '\'' {
                j += 1;
            }
            out.push_str("' '");
            i = j + 1;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// The code without its `#[cfg(test)]` items (a test module in braces or the item that
/// follows), and the names of `#[cfg(test)] mod name;` files, which are test code too.
fn strip_cfg_test(code: &str) -> (String, Vec<String>) {
    let mut out = String::new();
    let mut test_files = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at + "#[cfg(test)]".len()..];
        // The item ends at its first `;` outside brackets or at the brace closing its body.
        let mut depth = 0usize;
        let mut end = after.len();
        for (k, ch) in after.char_indices() {
            match ch {
                '{' | '(' | '[' => depth += 1,
                ')' | ']' => depth = depth.saturating_sub(1),
                '}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        end = k + 1;
                        break;
                    }
                }
                ';' if depth == 0 => {
                    end = k + 1;
                    break;
                }
                _ => {}
            }
        }
        let item = &after[..end];
        let words: Vec<&str> = item
            .split(|ch: char| !(ch.is_alphanumeric() || ch == '_'))
            .filter(|w| !w.is_empty())
            .collect();
        if item.trim_end().ends_with(';') {
            if let Some(k) = words.iter().position(|w| *w == "mod") {
                if let Some(name) = words.get(k + 1) {
                    test_files.push(name.to_string());
                }
            }
        }
        out.extend(item.chars().filter(|ch| *ch == '\n'));
        rest = &after[end..];
    }
    out.push_str(rest);
    (out, test_files)
}

/// The paths of a `use` tree: `a::{b, c::{d, e as f}}` -> a::b, a::c::d, a::c::e.
fn expand_use_tree(tree: &str) -> Vec<String> {
    // `x as y` -> `x`, then no spaces: `a::{b,c::{d,e}}`.
    let words: Vec<&str> = tree.split_whitespace().collect();
    let mut k = 0;
    let mut kept = String::new();
    while k < words.len() {
        if words[k] == "as" && k + 1 < words.len() {
            let alias = words[k + 1];
            let tail = alias.trim_start_matches(|ch: char| ch.is_alphanumeric() || ch == '_');
            kept.push_str(tail);
            k += 2;
        } else {
            kept.push_str(words[k]);
            k += 1;
        }
    }
    fn expand(prefix: &str, tree: &str, out: &mut Vec<String>) {
        match tree.find('{') {
            None => out.push(format!("{prefix}{tree}")),
            Some(open) => {
                let head = &tree[..open];
                let body = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
                let mut depth = 0;
                let mut start = 0;
                for (k, ch) in body.char_indices() {
                    match ch {
                        '{' => depth += 1,
                        '}' => depth -= 1,
                        ',' if depth == 0 => {
                            expand(&format!("{prefix}{head}"), &body[start..k], out);
                            start = k + 1;
                        }
                        _ => {}
                    }
                }
                expand(&format!("{prefix}{head}"), &body[start..], out);
            }
        }
    }
    let mut out = Vec::new();
    expand("", &kept, &mut out);
    out.into_iter()
        .map(|p| p.trim_end_matches("::self").to_string())
        .filter(|p| !p.is_empty() && !p.ends_with("::"))
        .collect()
}

/// Every path a file's code names: its `use` trees expanded, and each `a::b::c` written
/// out anywhere else.
fn paths_in(code: &str) -> Vec<String> {
    let mut paths = Vec::new();
    let mut rest = String::new();
    let mut k = 0;
    while let Some(found) = code[k..].find("use ") {
        let at = k + found;
        let word_start = code[..at]
            .chars()
            .next_back()
            .is_none_or(|ch| !(ch.is_alphanumeric() || ch == '_'));
        if !word_start {
            rest.push_str(&code[k..at + 4]);
            k = at + 4;
            continue;
        }
        rest.push_str(&code[k..at]);
        let end = code[at..].find(';').map_or(code.len(), |e| at + e);
        paths.extend(expand_use_tree(&code[at + 4..end]));
        rest.push(' ');
        k = (end + 1).min(code.len());
    }
    rest.push_str(&code[k..]);
    let mut current = String::new();
    let mut chars = rest.chars().peekable();
    while let Some(ch) = chars.next() {
        if ch.is_alphanumeric() || ch == '_' {
            current.push(ch);
        } else if ch == ':' && chars.peek() == Some(&':') && !current.is_empty() {
            chars.next();
            current.push_str("::");
        } else {
            if current.contains("::") {
                paths.push(current.trim_end_matches("::").to_string());
            }
            current.clear();
        }
    }
    if current.contains("::") {
        paths.push(current);
    }
    paths
}

/// The file a path from module `from` lands in: the longest module prefix that is a file.
fn resolve(
    from: &[String],
    children: &BTreeSet<String>,
    path: &str,
    modules: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let segs: Vec<&str> = path.split("::").collect();
    let mut abs: Vec<String> = match segs[0] {
        "crate" | "$crate" => Vec::new(),
        "super" | "self" => from.to_vec(),
        first if children.contains(first) => from.to_vec(),
        _ => return None,
    };
    let mut k = usize::from(matches!(segs[0], "crate" | "$crate" | "self"));
    while segs.get(k) == Some(&"super") {
        abs.pop()?;
        k += 1;
    }
    abs.extend(segs[k..].iter().map(|s| s.to_string()));
    (0..=abs.len())
        .rev()
        .map(|n| abs[..n].to_vec())
        .find(|m| modules.contains(m))
}

/// The file-level import graph: module path -> the module paths it uses.
fn graph(sources: &[Source]) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let mut prepared = Vec::new();
    let mut test_modules = BTreeSet::new();
    for s in sources {
        let code = strip_comments_and_strings(&s.code);
        let (code, tests) = strip_cfg_test(&code);
        for t in tests {
            let mut m = s.module.clone();
            m.push(t);
            test_modules.insert(m);
        }
        prepared.push((s.module.clone(), code));
    }
    prepared.retain(|(m, _)| !test_modules.iter().any(|t| m.starts_with(t)));
    let modules: BTreeSet<Vec<String>> = prepared.iter().map(|(m, _)| m.clone()).collect();
    let mut edges = BTreeMap::new();
    for (module, code) in &prepared {
        let children: BTreeSet<String> = modules
            .iter()
            .filter(|m| m.len() == module.len() + 1 && m.starts_with(module))
            .map(|m| m[module.len()].clone())
            .collect();
        let targets: BTreeSet<Vec<String>> = paths_in(code)
            .iter()
            .filter_map(|p| resolve(module, &children, p, &modules))
            .filter(|t| t != module)
            .collect();
        edges.insert(module.clone(), targets);
    }
    edges
}

/// A circle in the graph, as its modules in order, if there is one.
fn find_cycle(edges: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Option<Vec<String>> {
    fn visit(
        node: &Vec<String>,
        edges: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        state: &mut BTreeMap<Vec<String>, u8>,
        stack: &mut Vec<Vec<String>>,
    ) -> Option<Vec<String>> {
        state.insert(node.clone(), 1);
        stack.push(node.clone());
        for next in edges.get(node).into_iter().flatten() {
            match state.get(next).copied().unwrap_or(0) {
                1 => {
                    let from = stack.iter().position(|m| m == next).unwrap_or(0);
                    let mut circle: Vec<String> = stack[from..].iter().map(|m| name(m)).collect();
                    circle.push(name(next));
                    return Some(circle);
                }
                0 => {
                    if let Some(c) = visit(next, edges, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(node.clone(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for node in edges.keys() {
        if state.get(node).copied().unwrap_or(0) == 0 {
            let mut stack = Vec::new();
            if let Some(c) = visit(node, edges, &mut state, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

fn name(module: &[String]) -> String {
    if module.is_empty() {
        "crate".to_string()
    } else {
        module.join("::")
    }
}

/// What is wrong with the layering of these sources (empty when nothing is).
fn problems(sources: &[Source]) -> Vec<String> {
    let edges = graph(sources);
    let mut found = Vec::new();
    for (from, targets) in &edges {
        let Some((folder, allowed)) = LOWER
            .iter()
            .find(|(f, _)| from.first().map(String::as_str) == Some(*f))
        else {
            continue;
        };
        for to in targets {
            let to_folder = to.first().map(String::as_str).unwrap_or("");
            let own = to_folder == *folder;
            let granted = allowed.iter().any(|a| name(to).starts_with(a));
            if !own && !granted {
                found.push(format!("{} uses {}", name(from), name(to)));
            }
        }
    }
    if let Some(circle) = find_cycle(&edges) {
        found.push(format!("import circle: {}", circle.join(" -> ")));
    }
    found
}

fn read_sources(dir: &Path, root: &Path, out: &mut Vec<Source>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            read_sources(&path, root, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let relative = path
                .strip_prefix(root)
                .expect("under src")
                .to_string_lossy()
                .replace('\\', "/");
            out.push(Source {
                module: module_of(&relative),
                code: std::fs::read_to_string(&path).expect("source text"),
            });
        }
    }
}

#[test]
fn the_cli_sources_keep_their_layering() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut sources = Vec::new();
    read_sources(&root, &root, &mut sources);
    assert!(
        sources.iter().any(|s| s.module == ["commands", "run"]),
        "the sources were not found under {}",
        root.display()
    );
    let edges = graph(&sources);
    // The graph sees the imports: a command uses the lower folders.
    assert!(edges[&vec!["commands".to_string(), "run".to_string()]]
        .iter()
        .any(|m| m.first().map(String::as_str) == Some("write")));
    let found = problems(&sources);
    assert!(found.is_empty(), "layering broken:\n{}", found.join("\n"));
}

fn sources(files: &[(&str, &str)]) -> Vec<Source> {
    files
        .iter()
        .map(|(path, code)| Source {
            module: module_of(path),
            code: code.to_string(),
        })
        .collect()
}

#[test]
fn checker_finds_a_lower_folder_using_a_command() {
    let found = problems(&sources(&[
        ("main.rs", "mod commands;\nmod write;\n"),
        ("commands/mod.rs", "pub mod run;\n"),
        ("commands/run.rs", "use crate::write::csv::number;\n"),
        ("write/mod.rs", "pub mod csv;\n"),
        (
            "write/csv.rs",
            "pub fn number() { crate::commands::run::go(); }\n",
        ),
    ]));
    assert!(
        found.iter().any(|p| p == "write::csv uses commands::run"),
        "{found:?}"
    );
    assert!(
        found.iter().any(|p| p.starts_with("import circle")),
        "{found:?}"
    );
}

#[test]
fn checker_finds_a_circle_through_use_trees_and_super() {
    let found = problems(&sources(&[
        ("main.rs", "mod commands;\n"),
        (
            "commands/mod.rs",
            "pub mod a;\npub mod b;\nuse self::{a::{x, y as z}};\n",
        ),
        ("commands/a.rs", "pub fn x() { super::b::w() }\n"),
        ("commands/b.rs", "pub fn w() {}\n"),
    ]));
    assert!(found.is_empty(), "no circle yet: {found:?}");
    let found = problems(&sources(&[
        ("main.rs", "mod commands;\n"),
        ("commands/mod.rs", "pub mod a;\npub mod b;\n"),
        ("commands/a.rs", "use super::{b::{self, w}};\n"),
        ("commands/b.rs", "pub fn w() { super::a::x() }\n"),
    ]));
    assert_eq!(
        found,
        ["import circle: commands::a -> commands::b -> commands::a"],
        "{found:?}"
    );
    // The root and a child: the child naming the root's item closes a circle.
    let found = problems(&sources(&[
        (
            "main.rs",
            "mod commands;\nfn main() { commands::run::run() }\nfn bounded() {}\n",
        ),
        ("commands/mod.rs", "pub mod run;\n"),
        ("commands/run.rs", "pub fn run() { crate::bounded() }\n"),
    ]));
    assert_eq!(found, ["import circle: crate -> commands::run -> crate"]);
}

#[test]
fn use_trees_expand_to_paths() {
    assert_eq!(
        expand_use_tree("crate::write::{csv::{number as n, Cases}, folder::{self, Target}}"),
        [
            "crate::write::csv::number",
            "crate::write::csv::Cases",
            "crate::write::folder",
            "crate::write::folder::Target"
        ]
    );
    assert_eq!(
        paths_in("use super::bases as b;\nfn f() { let µ = \"\"; crate::x::y(µ) }\n"),
        ["super::bases", "crate::x::y"]
    );
}

#[test]
fn checker_ignores_comments_strings_and_test_code() {
    let found = problems(&sources(&[
        ("main.rs", "mod commands;\nmod terminal;\n"),
        ("commands/mod.rs", "pub mod run;\n"),
        ("commands/run.rs", "use crate::terminal::table;\n"),
        ("terminal/mod.rs", "pub mod table;\n"),
        (
            "terminal/table.rs",
            "// crate::commands::run in a comment\n\
             /* and /* nested */ crate::commands::run */\n\
             pub fn t() -> &'static str { \"crate::commands::run\" }\n\
             pub fn c() -> char { '\"' }\n\
             #[cfg(test)]\nmod tests {\n    use crate::commands::run;\n    fn f() { let _ = \"}\"; }\n}\n\
             #[cfg(test)]\nmod more;\n",
        ),
        ("terminal/table/more.rs", "use crate::commands::run;\n"),
    ]));
    assert!(found.is_empty(), "{found:?}");
}

#[test]
fn checker_keeps_the_lower_folders_apart_unless_granted() {
    let files = |used: &str| {
        sources(&[
            ("main.rs", "mod figures;\nmod terminal;\nmod write;\n"),
            ("figures/mod.rs", "pub mod tornado;\npub mod chart;\n"),
            ("figures/tornado.rs", "pub const OUTPUTS: u8 = 3;\n"),
            ("figures/chart.rs", "pub fn draw() {}\n"),
            ("write/mod.rs", "pub mod csv;\n"),
            ("write/csv.rs", "pub fn number() {}\n"),
            ("terminal/mod.rs", "pub mod sweep_table;\n"),
            ("terminal/sweep_table.rs", used),
        ])
    };
    assert!(problems(&files("use crate::figures::tornado::OUTPUTS;\n")).is_empty());
    assert_eq!(
        problems(&files("use crate::figures::chart::draw;\n")),
        ["terminal::sweep_table uses figures::chart"]
    );
    assert_eq!(
        problems(&files("fn f() { crate::write::csv::number() }\n")),
        ["terminal::sweep_table uses write::csv"]
    );
}
