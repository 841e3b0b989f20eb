//! The architecture as a check: every module of `src/` sits in a layer, imports only from its own
//! layer or below, and no modules import each other around a loop; every file stays short enough
//! to read in one sitting. The table below is the module map of `src/lib.rs` and the README.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Layers, lowest first: physics and lines below the backends, below the case, below the
/// drivers, below ensembles and benchmarks (and the CLI, `src/main.rs` and the commands it runs,
/// `src/commands/`, above all: see [`CLI`]).
const LAYERS: &[&[&str]] = &[
    &["error", "vec3"],
    &["physics"],
    &["kinematics", "line", "waves", "hydro"],
    &["motion", "platform", "statics", "stats", "output", "plot"],
    &["backend", "gpu"],
    &["case"],
    &["drive"],
    &["ensemble", "bench"],
];

/// The files of the binary, not of the library: above every layer, they may use any module.
const CLI: &[&str] = &["main", "commands"];

/// Longest file allowed in `src/` [lines].
const MAX_LINES: usize = 500;

fn layer(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top-level modules `text` refers to as `crate::NAME`, outside comments and unit tests.
fn imports(text: &str) -> BTreeSet<String> {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    let mut out = BTreeSet::new();
    for line in code.lines() {
        let line = line.split("//").next().unwrap_or("");
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            rest = &rest[i + 7..];
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            // `crate::Error` and `crate::Result` are the error module's, re-exported at the root.
            out.insert(if name == "Error" || name == "Result" {
                "error".into()
            } else {
                name
            });
        }
    }
    out
}

/// Top-level module -> the top-level modules it names; and every file with its length.
type Graph = (BTreeMap<String, BTreeSet<String>>, Vec<(PathBuf, usize)>);

fn graph() -> Graph {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = vec![];
    rust_files(&src, &mut files);
    let mut deps: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut sizes = vec![];
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        sizes.push((f.clone(), text.lines().count()));
        let rel = f.strip_prefix(&src).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if top == "lib" || CLI.contains(&top.as_str()) {
            continue;
        }
        let d = deps.entry(top.clone()).or_default();
        d.extend(imports(&text).into_iter().filter(|m| *m != top));
    }
    (deps, sizes)
}

#[test]
fn every_module_imports_only_from_its_layer_or_below() {
    let (deps, _) = graph();
    let mut wrong = vec![];
    for (m, ds) in &deps {
        let lm = layer(m).unwrap_or_else(|| panic!("module `{m}` is in no layer: add it to LAYERS"));
        for d in ds {
            let ld = layer(d).unwrap_or_else(|| panic!("`{m}` imports `{d}`, which is in no layer"));
            if ld > lm {
                wrong.push(format!("{m} (layer {lm}) imports {d} (layer {ld})"));
            }
        }
    }
    assert!(wrong.is_empty(), "upward imports:\n{}", wrong.join("\n"));
}

/// The module path of a file under `src/` (`drive/mod.rs` is `drive`, `drive/coupled.rs` is
/// `drive::coupled`).
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel.iter().map(|c| c.to_string_lossy().to_string()).collect();
    let last = parts.pop().unwrap();
    let stem = last.trim_end_matches(".rs");
    if stem != "mod" && stem != "lib" {
        parts.push(stem.to_string());
    }
    parts
}

/// The paths a `use` tree names, e.g. `a::{b, c::{d, e as f}}` gives `a::b`, `a::c::d`, `a::c::e`.
fn expand_use(tree: &str) -> Vec<Vec<String>> {
    fn go(prefix: &[String], s: &str, out: &mut Vec<Vec<String>>) {
        let s = s.trim();
        if let Some(open) = s.find('{') {
            let head: Vec<String> = s[..open]
                .split("::")
                .map(str::trim)
                .filter(|x| !x.is_empty())
                .map(String::from)
                .collect();
            let mut p = prefix.to_vec();
            p.extend(head);
            let inner = &s[open + 1..s.rfind('}').unwrap()];
            let (mut depth, mut start) = (0, 0);
            for (i, ch) in inner.char_indices() {
                match ch {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        go(&p, &inner[start..i], out);
                        start = i + 1;
                    }
                    _ => {}
                }
            }
            go(&p, &inner[start..], out);
        } else if !s.is_empty() {
            let s = s.split(" as ").next().unwrap();
            let mut p = prefix.to_vec();
            p.extend(
                s.split("::")
                    .map(|x| x.trim().to_string())
                    .filter(|x| !x.is_empty() && x != "self"),
            );
            out.push(p);
        }
    }
    let mut out = vec![];
    go(&[], tree, &mut out);
    out
}

/// Code without comments and without the unit tests at the end.
fn code_of(text: &str) -> String {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    code.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every path of the crate that `code` names: `use` trees (relative to `module` when they start
/// with one of its children) and `crate::` / `super::` paths in the code.
fn named_paths(code: &str, module: &[String], children: &BTreeSet<String>) -> Vec<Vec<String>> {
    let mut out = vec![];
    let mut body = String::new();
    // `use` statements: an item at the start of a line, up to its `;`.
    let mut lines = code.lines();
    while let Some(line) = lines.next() {
        let t = line.trim_start();
        let t = t
            .strip_prefix("pub(crate) ")
            .or_else(|| t.strip_prefix("pub(super) "))
            .or_else(|| t.strip_prefix("pub "))
            .unwrap_or(t);
        if let Some(tree) = t.strip_prefix("use ") {
            let mut stmt = tree.to_string();
            while !stmt.contains(';') {
                match lines.next() {
                    Some(l) => stmt.push_str(l),
                    None => break,
                }
            }
            out.extend(expand_use(stmt.split(';').next().unwrap_or("")));
        } else {
            body.push_str(line);
            body.push('\n');
        }
    }
    // Inline paths.
    for start in ["crate::", "super::"] {
        let mut r = body.as_str();
        while let Some(i) = r.find(start) {
            let ok = i == 0 || !r[..i].ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_' || c == ':');
            let tail = &r[i..];
            let len = tail
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(tail.len());
            if ok {
                out.push(
                    tail[..len]
                        .split("::")
                        .filter(|x| !x.is_empty())
                        .map(String::from)
                        .collect(),
                );
            }
            r = &r[i + start.len()..];
        }
    }
    // Resolve to absolute paths within the crate; drop other crates.
    out.into_iter()
        .filter_map(|p| {
            let first = p.first()?.as_str();
            let mut abs: Vec<String> = match first {
                "crate" => vec![],
                "self" => module.to_vec(),
                "super" => module[..module.len().saturating_sub(1)].to_vec(),
                c if children.contains(c) => {
                    let mut m = module.to_vec();
                    m.push(c.to_string());
                    m.extend(p[1..].iter().cloned());
                    return Some(m);
                }
                _ => return None,
            };
            let mut tail = &p[1..];
            while tail.first().map(String::as_str) == Some("super") {
                abs.pop();
                tail = &tail[1..];
            }
            abs.extend(tail.iter().cloned());
            Some(abs)
        })
        .collect()
}

/// File-level import graph: module path -> the modules it names.
fn file_graph() -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = vec![];
    rust_files(&src, &mut files);
    let modules: BTreeMap<Vec<String>, PathBuf> = files
        .iter()
        .map(|f| (module_of(f.strip_prefix(&src).unwrap()), f.clone()))
        .filter(|(m, _)| !m.is_empty() && !CLI.contains(&m[0].as_str()))
        .collect();
    let mut g = BTreeMap::new();
    for (m, f) in &modules {
        let children: BTreeSet<String> = modules
            .keys()
            .filter(|k| k.len() == m.len() + 1 && k.starts_with(m))
            .map(|k| k.last().unwrap().clone())
            .collect();
        let code = code_of(&std::fs::read_to_string(f).unwrap());
        let mut targets = BTreeSet::new();
        for p in named_paths(&code, m, &children) {
            // The deepest module the path reaches (the rest names an item in it).
            let mut best = None;
            for n in 1..=p.len() {
                if modules.contains_key(&p[..n]) {
                    best = Some(p[..n].to_vec());
                }
            }
            if let Some(t) = best.filter(|t| t != m) {
                targets.insert(t);
            }
        }
        g.insert(m.clone(), targets);
    }
    g
}

#[test]
fn no_modules_import_each_other_around_a_loop() {
    // File by file: a `mod.rs` that defines items its children use, and also uses its children,
    // is a loop as much as two sibling files that use each other.
    let g = file_graph();
    fn visit(
        m: &Vec<String>,
        g: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        path: &mut Vec<Vec<String>>,
        done: &mut BTreeSet<Vec<String>>,
    ) -> Option<Vec<Vec<String>>> {
        if let Some(i) = path.iter().position(|p| p == m) {
            let mut cycle = path[i..].to_vec();
            cycle.push(m.clone());
            return Some(cycle);
        }
        if done.contains(m) {
            return None;
        }
        path.push(m.clone());
        for d in g.get(m).into_iter().flatten() {
            if let Some(c) = visit(d, g, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(m.clone());
        None
    }
    let mut done = BTreeSet::new();
    let mut loops = vec![];
    for m in g.keys() {
        let mut path = vec![];
        if let Some(c) = visit(m, &g, &mut path, &mut done) {
            loops.push(c.iter().map(|x| x.join("::")).collect::<Vec<_>>().join(" -> "));
            done.extend(c);
        }
    }
    assert!(loops.is_empty(), "modules import each other:\n{}", loops.join("\n"));
}

#[test]
fn the_graph_reads_use_trees_and_relative_paths() {
    let got = expand_use("crate::drive::{channels::Layout, run_loop, self, coupled::{a, b as c}}");
    let names: Vec<String> = got.iter().map(|p| p.join("::")).collect();
    assert_eq!(
        names,
        [
            "crate::drive::channels::Layout",
            "crate::drive::run_loop",
            "crate::drive",
            "crate::drive::coupled::a",
            "crate::drive::coupled::b"
        ]
    );
    let module = vec!["gpu".to_string(), "step".to_string()];
    let children: BTreeSet<String> = BTreeSet::new();
    let p = named_paths(
        "use super::backend::GpuBackend;\nfn f() { super::layout::x(); }",
        &module,
        &children,
    );
    let names: Vec<String> = p.iter().map(|p| p.join("::")).collect();
    assert_eq!(names, ["gpu::backend::GpuBackend", "gpu::layout::x"]);
}

#[test]
fn no_file_in_src_is_over_the_limit() {
    let (_, sizes) = graph();
    let long: Vec<String> = sizes
        .iter()
        .filter(|(_, n)| *n > MAX_LINES)
        .map(|(f, n)| format!("{} ({n} lines)", f.display()))
        .collect();
    assert!(long.is_empty(), "files over {MAX_LINES} lines: {}", long.join(", "));
}

#[test]
fn the_check_finds_an_import_and_ignores_comments_and_tests() {
    let text = "use crate::line::LineParams;\n// crate::drive in a comment\nfn f() -> crate::Result<()> { crate::vec3::V3::ZERO; }\n#[cfg(test)]\nmod tests { use crate::case::Case; }\n";
    let got: Vec<String> = imports(text).into_iter().collect();
    assert_eq!(got, ["error", "line", "vec3"]);
}

/// Longest function allowed in `src/` [lines], from its `fn` line to its closing brace.
const MAX_FN_LINES: usize = 80;

/// Every function of `text` as (name, first line, lines): a line that opens `fn NAME` (not a
/// declaration ending in `;`), to the first line after it that is a closing brace at the same
/// indentation.
fn functions(text: &str) -> Vec<(String, usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = vec![];
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i];
        let indent = l.len() - l.trim_start().len();
        let mut words = l.split_whitespace();
        let mut at_fn = false;
        for w in words.by_ref() {
            match w {
                _ if w == "pub" || w.starts_with("pub(") || w == "const" || w == "unsafe" || w == "async" => {}
                "fn" => {
                    at_fn = true;
                    break;
                }
                _ => break,
            }
        }
        let name = words
            .next()
            .map(|w| w.split(['(', '<']).next().unwrap_or("").to_string());
        if at_fn && l.trim_end().ends_with('}') && l.contains('{') {
            // A function on one line.
            out.push((name.unwrap_or_default(), i + 1, 1));
        } else if at_fn && !l.trim_end().ends_with(';') {
            let close = format!("{}}}", &l[..indent]);
            let end = (i + 1..lines.len())
                .find(|&j| lines[j].trim_end() == close)
                .unwrap_or(lines.len() - 1);
            out.push((name.unwrap_or_default(), i + 1, end - i + 1));
            i = end;
        }
        i += 1;
    }
    out
}

#[test]
fn no_function_in_src_is_over_the_limit() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = vec![];
    rust_files(&src, &mut files);
    let mut long = vec![];
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (name, at, n) in functions(&text) {
            if n > MAX_FN_LINES {
                long.push(format!("{}:{at} {name} ({n} lines)", f.display()));
            }
        }
    }
    assert!(
        long.is_empty(),
        "functions over {MAX_FN_LINES} lines (split them into named steps): {}",
        long.join(", ")
    );
}

#[test]
fn the_function_check_measures_from_fn_to_its_closing_brace() {
    let text = "pub fn a() {\n    1;\n}\n\nimpl X {\n    pub(crate) fn b(\n        x: u32,\n    ) -> u32 {\n        x\n    }\n    fn c();\n}\nconst fn d() {}\nfn e() {\n}\n";
    let got = functions(text);
    let want = [("a", 1, 3), ("b", 6, 5), ("d", 13, 1), ("e", 14, 2)];
    assert_eq!(got, want.map(|(n, a, l)| (n.to_string(), a, l)));
}

#[test]
fn no_test_file_is_over_the_limit() {
    let tests = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let mut files = vec![];
    rust_files(&tests, &mut files);
    let long: Vec<String> = files
        .iter()
        .map(|f| (f, std::fs::read_to_string(f).unwrap().lines().count()))
        .filter(|(_, n)| *n > MAX_LINES)
        .map(|(f, n)| format!("{} ({n} lines)", f.display()))
        .collect();
    assert!(
        long.is_empty(),
        "test files over {MAX_LINES} lines: {}",
        long.join(", ")
    );
}
