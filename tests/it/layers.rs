//! The layer table of `ARCHITECTURE.md`, checked over the sources: a module may name (`use
//! crate::…`, or a `crate::` path in code) only modules on a lower layer, never a sibling on its
//! own, and never a module its *Forbidden* table keeps it from; `server/lib.rs` declares exactly
//! the modules the table lists. The table is read from the document itself, so the picture a
//! newcomer reads is the one the build holds the code to. (rerun's `crates/README.md` and
//! `scripts/check_crate_layers.py` are the model.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Forbidden or upward imports that remain, as (importing module, imported module), each with
/// why. The check fails on any other, and on a listed one that is gone (so the list only
/// shrinks).
const KNOWN: [(&str, &str); 0] = [];

/// The document's tables: each module's layer, and the forbidden (module, imported) pairs.
struct Architecture {
    layers: BTreeMap<String, u8>,
    forbidden: BTreeSet<(String, String)>,
}

/// The backticked names in a table cell.
fn names(cell: &str) -> Vec<String> {
    cell.split('`').skip(1).step_by(2).map(str::to_owned).collect()
}

fn architecture() -> Architecture {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md");
    let text = std::fs::read_to_string(&path).expect("ARCHITECTURE.md is at the root");
    let mut layers = BTreeMap::new();
    let mut forbidden = BTreeSet::new();
    let mut section = "";
    for line in text.lines() {
        if let Some(heading) = line.strip_prefix('#') {
            section = if heading.trim_start_matches('#').trim() == "Forbidden" {
                "forbidden"
            } else if heading.trim_start_matches('#').trim() == "Layers" {
                "layers"
            } else {
                ""
            };
            continue;
        }
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 || !line.starts_with('|') {
            continue;
        }
        match section {
            "layers" => {
                let Ok(layer) = cells[1].parse::<u8>() else { continue };
                for module in names(cells[2]) {
                    assert!(
                        layers.insert(module.clone(), layer).is_none(),
                        "{module} is listed twice"
                    );
                }
            }
            "forbidden" => {
                if let ([from], [to]) = (&names(cells[1])[..], &names(cells[2])[..]) {
                    forbidden.insert((from.clone(), to.clone()));
                }
            }
            _ => {}
        }
    }
    assert!(layers.len() > 10, "ARCHITECTURE.md's layer table was not found");
    assert!(
        !forbidden.is_empty(),
        "ARCHITECTURE.md's forbidden pairs were not found"
    );
    for entry in ["lib", "main"] {
        layers.insert(entry.to_owned(), u8::MAX);
    }
    Architecture { layers, forbidden }
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("server/ is readable").flatten() {
        let path = entry.path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module a file of `server/` belongs to.
fn module_of(server: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(server).expect("under server/");
    let first = relative
        .components()
        .next()
        .expect("a path")
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_owned()
}

/// Every top-level module named by a `crate::` path in `text` (in `use` lines and in code).
fn imported(text: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(at) = rest.find("crate::") {
            let after = &rest[at + "crate::".len()..];
            let name: String = after.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            if !name.is_empty() {
                found.insert(name);
            }
            rest = after;
        }
    }
    found
}

#[test]
fn modules_import_only_lower_layers_and_never_a_forbidden_one() {
    let architecture = architecture();
    let layer = |module: &str| architecture.layers.get(module).copied();
    let server = Path::new(env!("CARGO_MANIFEST_DIR")).join("server");
    let mut files = Vec::new();
    sources(&server, &mut files);
    files.sort();
    let mut wrong = BTreeSet::new();
    for file in &files {
        let from = module_of(&server, file);
        let from_layer =
            layer(&from).unwrap_or_else(|| panic!("{from} (in {}) has no layer in ARCHITECTURE.md", file.display()));
        let text = std::fs::read_to_string(file).expect("source is readable");
        for to in imported(&text) {
            let Some(to_layer) = layer(&to) else { continue };
            let forbidden = architecture.forbidden.contains(&(from.clone(), to.clone()));
            if to != from && (to_layer >= from_layer || forbidden) {
                wrong.insert((
                    from.clone(),
                    to,
                    file.strip_prefix(&server).expect("under server/").display().to_string(),
                ));
            }
        }
    }
    let unexpected: Vec<_> = wrong
        .iter()
        .filter(|(from, to, _)| !KNOWN.contains(&(from.as_str(), to.as_str())))
        .collect();
    assert!(
        unexpected.is_empty(),
        "imports sideways, up the layers or forbidden: {unexpected:?}"
    );
    for (from, to) in KNOWN {
        assert!(
            wrong.iter().any(|(f, t, _)| f == from && t == to),
            "{from} no longer imports {to}: take it off KNOWN"
        );
    }
}

/// `server/lib.rs` declares the modules of the table, no more and no fewer.
#[test]
fn the_library_declares_the_modules_of_the_table() {
    let architecture = architecture();
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("server/lib.rs"))
        .expect("server/lib.rs is readable");
    let declared: BTreeSet<String> = lib
        .lines()
        .filter_map(|line| line.trim().strip_prefix("pub mod ")?.strip_suffix(';'))
        .map(str::to_owned)
        .collect();
    let mut listed: BTreeSet<String> = architecture.layers.keys().cloned().collect();
    listed.remove("lib");
    listed.remove("main");
    // The binary's own modules: server/main.rs declares `mod cli`.
    listed.remove("cli");
    assert_eq!(
        declared, listed,
        "server/lib.rs and ARCHITECTURE.md's layer table disagree"
    );
}

/// ARCHITECTURE.md: "controllers (pure: no I/O, no threads)": controllers, the reward and the learner
/// compute; files, sockets and threads belong to the drivers above them.
#[test]
fn control_does_no_io_and_starts_no_threads() {
    let control = Path::new(env!("CARGO_MANIFEST_DIR")).join("server/control");
    let mut files = Vec::new();
    sources(&control, &mut files);
    assert!(files.len() > 5, "control/ is where ARCHITECTURE.md says");
    let forbidden = [
        "std::fs",
        "std::net",
        "std::thread",
        "std::process",
        "File::",
        "tokio",
        "rayon",
    ];
    let mut found = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("source is readable");
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for word in forbidden.iter().filter(|w| code.contains(**w)) {
                found.push(format!("{}:{}: {word}", file.display(), n + 1));
            }
        }
    }
    assert!(found.is_empty(), "I/O or threads in control/: {found:?}");
}
