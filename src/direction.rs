//! The module graph points one way. `src/lib.rs` states the order of the crate's
//! modules in one line starting `//! Direction:`, and a module folder may state the
//! order of its own children the same way (`src/tui/mod.rs`): modules separated by `←`
//! use only those to their left, and modules separated by commas do not use each other.
//! This test reads every source file, resolves each `crate::…` and `super::…` path, and
//! fails on a reference that points the wrong way or at a module the line leaves out.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One `Direction:` line: the folder it rules (as a module path) and each child's layer.
struct Rule {
    scope: Vec<String>,
    layer: BTreeMap<String, usize>,
    source: String,
}

fn parse_rule(scope: Vec<String>, line: &str, source: &str) -> Rule {
    let mut layer = BTreeMap::new();
    for (i, group) in line.split('←').enumerate() {
        for name in group.split(',') {
            let name = name.trim().trim_matches('`').trim();
            if !name.is_empty() {
                layer.insert(name.to_string(), i);
            }
        }
    }
    Rule {
        scope,
        layer,
        source: source.to_string(),
    }
}

/// The module path of a source file: src/tui/view/figures.rs is tui::view::figures,
/// src/tui/view/mod.rs is tui::view, src/lib.rs is the root.
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if let Some(last) = parts.pop() {
        let stem = last.trim_end_matches(".rs");
        if !matches!(stem, "mod" | "lib" | "main") {
            parts.push(stem.to_string());
        }
    }
    parts
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Code without its comments (line comments only: the crate has no block comments).
fn code(source: &str) -> String {
    source
        .lines()
        .map(|l| l.split_once("//").map_or(l, |(code, _)| code))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every path the code names through `crate::` or `super::`, resolved to an absolute
/// module path (its first few segments), from a file whose own module is `here`.
fn references(code: &str, here: &[String]) -> Vec<Vec<String>> {
    let bytes = code.as_bytes();
    let ident = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = (i == 0 || !ident(bytes[i - 1]))
            && (bytes[i..].starts_with(b"crate::") || bytes[i..].starts_with(b"super::"));
        if !starts {
            i += 1;
            continue;
        }
        // `super` is the parent of the file's module (a mod.rs file is its folder's).
        let mut base: Vec<String> = here.to_vec();
        let mut rest = &code[i..];
        if let Some(r) = rest.strip_prefix("crate::") {
            base.clear();
            rest = r;
        } else {
            while let Some(r) = rest.strip_prefix("super::") {
                base.pop();
                rest = r;
            }
        }
        let mut path = base;
        for segment in rest.split("::").take(3) {
            let name: String = segment
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if name.is_empty() {
                break;
            }
            let whole = name.len() == segment.len();
            path.push(name);
            if !whole {
                break;
            }
        }
        found.push(path);
        i += 1;
    }
    found
}

#[test]
fn modules_point_one_way() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    all.sort();
    let mut rules = Vec::new();
    for path in &all {
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        let rel = path.strip_prefix(&src).unwrap_or(path);
        for line in text.lines() {
            if let Some(spec) = line.strip_prefix("//! Direction:") {
                rules.push(parse_rule(module_of(rel), spec, &rel.display().to_string()));
            }
        }
    }
    assert!(
        rules.iter().any(|r| r.scope.is_empty()),
        "src/lib.rs states no `//! Direction:` line"
    );
    let mut wrong = Vec::new();
    for path in &all {
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        let rel = path.strip_prefix(&src).unwrap_or(path);
        let here = module_of(rel);
        // This file's own examples are not references.
        if rel == Path::new("direction.rs") {
            continue;
        }
        for target in references(&code(&text), &here) {
            for rule in &rules {
                let depth = rule.scope.len();
                // Both inside the rule's folder, in different children of it.
                let (Some(from), Some(to)) = (here.get(depth), target.get(depth)) else {
                    continue;
                };
                if !here.starts_with(&rule.scope) || !target.starts_with(&rule.scope) {
                    continue;
                }
                if from == to {
                    continue;
                }
                match (rule.layer.get(from), rule.layer.get(to)) {
                    (Some(a), Some(b)) if b < a => {}
                    (Some(_), Some(_)) => wrong.push(format!(
                        "{}: {} uses {}, which {} places at or after it",
                        rel.display(),
                        from,
                        target.join("::"),
                        rule.source
                    )),
                    // Names that are not modules (items of the folder's own mod.rs).
                    (Some(_), None) if !is_module(&src, &rule.scope, to) => {}
                    _ => wrong.push(format!(
                        "{}: {} uses {}, and {} leaves one of them out",
                        rel.display(),
                        from,
                        target.join("::"),
                        rule.source
                    )),
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Every folder of two or more modules states the order of its children, so that no
/// folder's files can point at each other in a circle unseen.
#[test]
fn every_folder_states_its_direction() {
    fn folders(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                out.push(path.clone());
                folders(&path, out);
            }
        }
    }
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    folders(&src, &mut all);
    let mut silent = Vec::new();
    for dir in all {
        let children = std::fs::read_dir(&dir)
            .map(|entries| {
                entries
                    .flatten()
                    .filter(|e| {
                        let p = e.path();
                        (p.extension().is_some_and(|x| x == "rs")
                            && p.file_name().is_some_and(|n| n != "mod.rs"))
                            || p.join("mod.rs").exists()
                    })
                    .count()
            })
            .unwrap_or(0);
        let states = std::fs::read_to_string(dir.join("mod.rs"))
            .is_ok_and(|t| t.lines().any(|l| l.starts_with("//! Direction:")));
        if children >= 2 && !states {
            silent.push(dir.strip_prefix(&src).unwrap_or(&dir).display().to_string());
        }
    }
    assert!(
        silent.is_empty(),
        "these folders state no `//! Direction:` line in their mod.rs: {silent:?}"
    );
}

/// Whether `name` is a module file or folder inside the folder of `scope`.
fn is_module(src: &Path, scope: &[String], name: &str) -> bool {
    let dir = scope.iter().fold(src.to_path_buf(), |d, s| d.join(s));
    dir.join(format!("{name}.rs")).exists() || dir.join(name).join("mod.rs").exists()
}

#[test]
fn an_upward_reference_is_caught() {
    let rule = parse_rule(Vec::new(), " `model` ← `lessons` ← `tui`", "lib.rs");
    let here = vec!["lessons".to_string()];
    let refs = references(
        "use crate::model::Params;\nfn f() { crate::tui::run(); super::tui::x(); }",
        &here,
    );
    let up: Vec<_> = refs
        .iter()
        .filter(|t| rule.layer.get(&t[0]) > rule.layer.get("lessons"))
        .collect();
    assert_eq!(up.len(), 2, "{refs:?}");
    assert_eq!(rule.layer.get("model"), Some(&0));
}

/// The line mode is a second front end over the tutor's state: it may use `tui`'s state,
/// its update, Practice, the checkpoint and the shared words, but nothing that draws the
/// full screen or reads its keys — so nothing of the screen is written twice to build
/// it, and nothing of it can leak escape codes into the lines.
#[test]
fn the_line_mode_reaches_no_drawing_code() {
    const SCREEN_ONLY: [&str; 8] = [
        "view", "terminal", "input", "theme", "wire", "tty", "layout", "update",
    ];
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src")
        .join("line");
    let mut all = Vec::new();
    files(&dir, &mut all);
    assert!(!all.is_empty(), "no src/line/");
    let mut wrong = Vec::new();
    for path in &all {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let rel = path
            .strip_prefix(Path::new(env!("CARGO_MANIFEST_DIR")).join("src"))
            .unwrap_or(path);
        let code = code(&text);
        for target in references(&code, &module_of(rel)) {
            if target.first().is_some_and(|t| t == "tui")
                && target
                    .get(1)
                    .is_some_and(|m| SCREEN_ONLY.contains(&m.as_str()))
            {
                wrong.push(format!("{}: {}", rel.display(), target.join("::")));
            }
        }
        for lib in ["ratatui", "crossterm"] {
            if code.contains(lib) {
                wrong.push(format!("{}: {lib}", rel.display()));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
