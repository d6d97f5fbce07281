//! The layers of `shared/DESIGN.md`, checked over the sources: a module may `use crate::` only
//! modules on its own layer or below. The few upward imports that remain are listed with why;
//! the check fails on any other, and on a listed one that is gone (so the list only shrinks).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Each top-level module of `server/`, and its layer (DESIGN.md, "Layers", as `server/lib.rs`
/// draws it).
const LAYERS: [(&str, u8); 20] = [
    ("cli", 5),
    ("api", 4),
    ("eval", 4),
    ("train", 4),
    ("live", 4),
    ("record", 3),
    ("episode", 3),
    ("control", 2),
    ("shield", 2),
    ("link", 2),
    // ROS 2 nodes, topics and messages: under the DDS link (link/ros2.rs) and the console's
    // bridge (api/ros2.rs).
    ("ros2", 2),
    ("reference", 1),
    ("scene", 1),
    ("sim", 1),
    ("robot", 0),
    // Above what it configures: the `Setup` holds the parameter types of every layer below
    // (the controllers' among them), and only drivers and subscribers of the loop read it.
    ("config", 3),
    ("checks", 0),
    ("sync", 0),
    ("lib", 6),
    ("main", 6),
];

/// Upward imports that remain, as (importing module, imported module), each with why. None
/// remain; an entry added here must say why it cannot point down.
const KNOWN: [(&str, &str); 0] = [];

fn layer(module: &str) -> Option<u8> {
    LAYERS.iter().find(|(m, _)| *m == module).map(|(_, l)| *l)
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
fn modules_import_only_their_own_layer_and_below() {
    let server = Path::new(env!("CARGO_MANIFEST_DIR")).join("server");
    let mut files = Vec::new();
    sources(&server, &mut files);
    files.sort();
    let mut upward = BTreeSet::new();
    for file in &files {
        let from = module_of(&server, file);
        let from_layer =
            layer(&from).unwrap_or_else(|| panic!("{from} (in {}) has no layer in DESIGN.md", file.display()));
        let text = std::fs::read_to_string(file).expect("source is readable");
        for to in imported(&text) {
            let Some(to_layer) = layer(&to) else { continue };
            if to != from && to_layer > from_layer {
                upward.insert((
                    from.clone(),
                    to,
                    file.strip_prefix(&server).expect("under server/").display().to_string(),
                ));
            }
        }
    }
    let unexpected: Vec<_> = upward
        .iter()
        .filter(|(from, to, _)| !KNOWN.contains(&(from.as_str(), to.as_str())))
        .collect();
    assert!(unexpected.is_empty(), "imports up the layers: {unexpected:?}");
    for (from, to) in KNOWN {
        assert!(
            upward.iter().any(|(f, t, _)| f == from && t == to),
            "{from} no longer imports {to}: take it off KNOWN"
        );
    }
}

/// DESIGN.md: "control (pure: no I/O, no threads)": controllers, the reward and the learner
/// compute; files, sockets and threads belong to the drivers above them.
#[test]
fn control_does_no_io_and_starts_no_threads() {
    let control = Path::new(env!("CARGO_MANIFEST_DIR")).join("server/control");
    let mut files = Vec::new();
    sources(&control, &mut files);
    assert!(files.len() > 5, "control/ is where DESIGN.md says");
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
