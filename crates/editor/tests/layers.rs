//! The editor's modules depend one way: the application on the views and
//! tools, they on the session, the session on the document, the document
//! on the core alone (no egui). A `crate::` path names a dependency; test
//! modules are left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Every top-level module of the editor and the top-level modules its
/// sources name through `crate::`.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut stack = vec![src.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            let rel = path.strip_prefix(&src).unwrap();
            let top = rel
                .components()
                .next()
                .unwrap()
                .as_os_str()
                .to_string_lossy()
                .trim_end_matches(".rs")
                .to_owned();
            if top == "lib" || top == "main" {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let code = text.split("#[cfg(test)]").next().unwrap();
            let deps = g.entry(top.clone()).or_default();
            for (i, _) in code.match_indices("crate::") {
                let name: String = code[i + 7..]
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if name != top && !name.is_empty() {
                    deps.insert(name);
                }
            }
        }
    }
    g
}

fn reaches(g: &BTreeMap<String, BTreeSet<String>>, from: &str, to: &str) -> bool {
    let mut seen = BTreeSet::new();
    let mut stack = vec![from.to_owned()];
    while let Some(m) = stack.pop() {
        for d in g.get(&m).into_iter().flatten() {
            if d == to {
                return true;
            }
            if seen.insert(d.clone()) {
                stack.push(d.clone());
            }
        }
    }
    false
}

#[test]
fn no_module_depends_on_itself_through_others() {
    let g = graph();
    assert!(g.len() > 10, "{g:?}");
    let cycles: Vec<&String> = g.keys().filter(|m| reaches(&g, m, m)).collect();
    assert!(cycles.is_empty(), "modules in a cycle: {cycles:?}\n{g:#?}");
}

#[test]
fn the_layers_point_down() {
    let g = graph();
    // nothing depends on the application
    for (m, deps) in &g {
        assert!(!deps.contains("app"), "{m} depends on the application");
    }
    // the document depends on nothing of the editor
    assert!(g["document"].is_empty(), "{:?}", g["document"]);
    // the session depends on the document, not on views or tools
    for up in [
        "canvas",
        "inspector",
        "tools",
        "plots",
        "domain_view",
        "trim_ui",
        "knots_ui",
        "dispatch",
    ] {
        assert!(!reaches(&g, "session", up), "the session reaches {up}");
    }
}

#[test]
fn the_document_knows_nothing_of_egui() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/document");
    let mut stack = vec![dir];
    let mut files = 0;
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                files += 1;
                let text = std::fs::read_to_string(&path).unwrap();
                assert!(!text.contains("egui"), "{} names egui", path.display());
            }
        }
    }
    assert!(files >= 8);
}
