//! The layers of `src/` (docs/architecture.md), checked from the code's own
//! imports: every `crate::` or `super::` path a file names must lead to a
//! module of its own layer's folder or of a lower layer, and no files may
//! name each other in a circle. Unit tests (`mod tests`) may reach
//! anywhere; comments do not count.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The top-level modules of the library, lowest first; a module may use
/// those before it in this list, and its own folder.
const LAYERS: &[&[&str]] = &[
    &["error", "time", "net"],
    &["format"],
    &["config"],
    &["source"],
    &["sim"],
    &["pipeline"],
    &["report"],
    &["sink"],
    &["view"],
    &["driver"],
];

fn rank(top: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&top))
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

/// A file's module path: `src/pipeline/align.rs` is `["pipeline", "align"]`.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    parts
}

/// The code of a file without comments and without its unit tests.
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => text,
    };
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The module paths a file names, `crate::a::b` and `super::x` alike,
/// group imports (`crate::a::{b, c}`) included, as absolute paths.
fn named(module: &[String], code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let bytes = code.as_bytes();
    for head in ["crate::", "super::"] {
        let mut at = 0;
        while let Some(i) = code[at..].find(head) {
            let start = at + i;
            at = start + head.len();
            if start > 0 && (bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'_') {
                continue;
            }
            let tail: String = code[at..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            let mut path: Vec<String> = if head == "crate::" {
                Vec::new()
            } else {
                module[..module.len().saturating_sub(1)].to_vec()
            };
            let mut parts: Vec<&str> = tail.split("::").filter(|p| !p.is_empty()).collect();
            while parts.first() == Some(&"super") {
                parts.remove(0);
                path.pop();
            }
            path.extend(parts.iter().map(|s| s.to_string()));
            out.push(path);
        }
    }
    out
}

#[test]
fn every_import_goes_down_the_layers_and_none_runs_in_a_circle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    // The library only: main.rs and cmd/ are the binary, on top of all.
    files.retain(|f| {
        let rel = f.strip_prefix(&src).unwrap();
        !rel.starts_with("cmd") && rel != Path::new("main.rs")
    });
    let modules: BTreeMap<Vec<String>, PathBuf> = files
        .iter()
        .map(|f| (module_of(&src, f), f.clone()))
        .collect();
    let resolve = |path: &[String]| -> Option<Vec<String>> {
        (1..=path.len())
            .rev()
            .map(|n| path[..n].to_vec())
            .find(|p| modules.contains_key(p))
    };
    let mut upward = Vec::new();
    let mut edges: BTreeMap<Vec<String>, Vec<Vec<String>>> = BTreeMap::new();
    for (module, file) in &modules {
        if module.is_empty() {
            continue; // lib.rs declares every layer
        }
        let Some(own) = rank(&module[0]) else {
            panic!(
                "{}: module {} is in no layer of LAYERS",
                file.display(),
                module[0]
            );
        };
        let text = code(&std::fs::read_to_string(file).unwrap());
        for path in named(module, &text) {
            let Some(target) = resolve(&path) else {
                continue;
            };
            if target.is_empty() || &target == module {
                continue;
            }
            edges
                .entry(module.clone())
                .or_default()
                .push(target.clone());
            if target[0] == module[0] {
                continue;
            }
            match rank(&target[0]) {
                Some(r) if r < own => {}
                _ => upward.push(format!(
                    "{} names {} ({} is not below {})",
                    file.display(),
                    path.join("::"),
                    target[0],
                    module[0]
                )),
            }
        }
    }
    assert!(
        upward.is_empty(),
        "imports up the layers:\n{}",
        upward.join("\n")
    );

    // A circle among files: a file that reaches itself again.
    fn reaches(
        from: &Vec<String>,
        to: &Vec<String>,
        edges: &BTreeMap<Vec<String>, Vec<Vec<String>>>,
        seen: &mut Vec<Vec<String>>,
    ) -> bool {
        for next in edges.get(from).into_iter().flatten() {
            if next == to {
                return true;
            }
            if !seen.contains(next) {
                seen.push(next.clone());
                if reaches(next, to, edges, seen) {
                    return true;
                }
            }
        }
        false
    }
    let circles: Vec<String> = edges
        .keys()
        .filter(|m| reaches(m, m, &edges, &mut Vec::new()))
        .map(|m| modules[m].display().to_string())
        .collect();
    assert!(
        circles.is_empty(),
        "files in a circle of imports: {circles:?}"
    );
}

#[test]
fn the_layer_check_sees_an_upward_import() {
    // The checker itself: a path from a low layer to a high one is named.
    let module = vec!["config".to_string()];
    let paths = named(
        &module,
        "use crate::pipeline::plan::kept_bins;\nuse super::x;",
    );
    assert_eq!(paths[0], ["pipeline", "plan", "kept_bins"]);
    assert_eq!(paths[1], ["x"]);
    assert!(rank("pipeline") > rank("config"));
    assert_eq!(
        code("let a = 1; // crate::view\n#[cfg(test)]\nmod tests { crate::driver }"),
        "let a = 1; "
    );
}
