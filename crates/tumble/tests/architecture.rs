//! `ARCHITECTURE.md`'s module table is the rule of the data flow: this test reads it and every
//! source file of the library, and fails when a module uses another that its row does not allow,
//! when a module of `src/` has no row (or a row names no module), or when the rows allow a cycle.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const BEGIN: &str = "<!-- architecture-table: begin -->";
const END: &str = "<!-- architecture-table: end -->";

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Names between backticks.
fn ticked(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// module -> the modules it may use, from the table.
fn allowed() -> BTreeMap<String, BTreeSet<String>> {
    let path = manifest_dir().join("../../ARCHITECTURE.md");
    let text = fs::read_to_string(&path).expect("ARCHITECTURE.md beside the workspace root");
    let start = text.find(BEGIN).expect("table begin marker") + BEGIN.len();
    let end = text.find(END).expect("table end marker");
    let mut rules = BTreeMap::new();
    for line in text[start..end].lines() {
        let cells: Vec<&str> = line.split('|').collect();
        // | `module` | job | may use |  ->  ["", module, job, uses, ""]
        if cells.len() != 5 || !cells[1].contains('`') {
            continue;
        }
        let module = ticked(cells[1]);
        assert_eq!(module.len(), 1, "one module per row: {line}");
        let uses: BTreeSet<String> = ticked(cells[3]).into_iter().collect();
        assert!(
            rules.insert(module[0].clone(), uses).is_none(),
            "module {} has two rows",
            module[0]
        );
    }
    rules
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a line: nothing of a line comment (doc comments included), nor of a trailing one.
fn code_of(line: &str) -> &str {
    let t = line.trim_start();
    if t.starts_with("//") {
        return "";
    }
    match line.find(" //") {
        Some(i) => &line[..i],
        None => line,
    }
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The first path segments after every `crate::` (and in `crate::{a::x, b}` each of a, b).
fn crate_uses(code: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        let before = rest[..i].chars().next_back();
        let after = &rest[i + "crate::".len()..];
        rest = after;
        if before.is_some_and(is_ident) {
            continue; // e.g. `my_crate::`
        }
        if let Some(list) = after.strip_prefix('{') {
            let mut depth = 0usize;
            let mut item_start = true;
            for (j, c) in list.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => item_start = true,
                    c if item_start && is_ident(c) => {
                        let name: String = list[j..].chars().take_while(|&c| is_ident(c)).collect();
                        found.push(name);
                        item_start = false;
                    }
                    _ => {}
                }
            }
        } else {
            let name: String = after.chars().take_while(|&c| is_ident(c)).collect();
            if !name.is_empty() {
                found.push(name);
            }
        }
    }
    found
}

/// module -> the modules its code uses, from `src/`.
fn actual() -> BTreeMap<String, BTreeSet<String>> {
    let src = manifest_dir().join("src");
    let mut uses: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    for file in files {
        let rel = file.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" {
            continue;
        }
        let set = uses.entry(module.clone()).or_default();
        for line in fs::read_to_string(&file).unwrap().lines() {
            for used in crate_uses(code_of(line)) {
                if used != module {
                    set.insert(used);
                }
            }
        }
    }
    uses
}

#[test]
fn the_parser_finds_plain_grouped_and_macro_paths() {
    assert_eq!(crate_uses("use crate::spectra::FreqGrid;"), ["spectra"]);
    assert_eq!(
        crate_uses("use crate::{dynamics::{Body, Mode}, vec3};"),
        ["dynamics", "vec3"]
    );
    assert_eq!(crate_uses("$crate::simd::isa()"), ["simd"]);
    assert!(crate_uses("other_crate::x").is_empty());
    assert_eq!(code_of("    /// see [`crate::analysis`]"), "");
    assert_eq!(code_of("let a = 1; // crate::x"), "let a = 1;");
}

#[test]
fn every_module_uses_only_what_architecture_md_allows() {
    let rules = allowed();
    let uses = actual();
    let mut problems = Vec::new();
    for (module, used) in &uses {
        match rules.get(module) {
            None => problems.push(format!("src/{module} has no row in ARCHITECTURE.md")),
            Some(ok) => {
                for u in used.difference(ok) {
                    problems.push(format!("{module} uses {u}, which its row does not allow"));
                }
            }
        }
    }
    for module in rules.keys() {
        if !uses.contains_key(module) {
            problems.push(format!(
                "ARCHITECTURE.md has a row for {module}, not in src/"
            ));
        }
    }
    for (module, ok) in &rules {
        for u in ok {
            if !rules.contains_key(u) {
                problems.push(format!("{module}'s row allows {u}, which has no row"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_allowed_uses_have_no_cycle() {
    let rules = allowed();
    // Kahn's algorithm: repeatedly remove modules whose allowed uses are all removed.
    let mut left: BTreeMap<&str, BTreeSet<&str>> = rules
        .iter()
        .map(|(m, u)| (m.as_str(), u.iter().map(String::as_str).collect()))
        .collect();
    loop {
        let free: Vec<&str> = left
            .iter()
            .filter(|(_, u)| u.iter().all(|x| !left.contains_key(x)))
            .map(|(m, _)| *m)
            .collect();
        if free.is_empty() {
            break;
        }
        for m in free {
            left.remove(m);
        }
    }
    assert!(left.is_empty(), "a cycle among {:?}", left.keys());
}
