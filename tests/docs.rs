//! The documentation a clone carries stands on its own: no reference to files outside the
//! repository, and every relative link of README.md, ARCHITECTURE.md and docs/*.md names a file
//! that exists.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The markdown files a reader follows: README.md, ARCHITECTURE.md and docs/*.md.
fn markdown_files() -> Vec<PathBuf> {
    let mut files = vec![root().join("README.md"), root().join("ARCHITECTURE.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    files
}

/// The targets of the inline links `[text](target)` and images `![alt](target)` of a markdown
/// text, outside code blocks and code spans, with the line each is on.
fn links(markdown: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fenced = false;
    for (i, line) in markdown.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        // Drop code spans: every other piece between backticks.
        let text: String = line
            .split('`')
            .enumerate()
            .filter(|(k, _)| k % 2 == 0)
            .map(|(_, s)| s)
            .collect::<Vec<_>>()
            .join(" ");
        let mut rest = text.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(end) = after.find(')') else { break };
            // `[text](target "title")`: the target is the first word.
            let target = after[..end].split_whitespace().next().unwrap_or("");
            out.push((i + 1, target.to_string()));
            rest = &after[end..];
        }
    }
    out
}

/// The relative links of `file` whose target does not exist, as `file:line: target`.
fn broken_links(file: &Path, markdown: &str) -> Vec<String> {
    let dir = file.parent().unwrap();
    links(markdown)
        .into_iter()
        .filter(|(_, t)| !t.contains("://") && !t.starts_with("mailto:") && !t.starts_with('#'))
        .filter_map(|(line, t)| {
            let path = t.split('#').next().unwrap();
            (path.is_empty() || !dir.join(path).exists())
                .then(|| format!("{}:{line}: {t}", file.display()))
        })
        .collect()
}

#[test]
fn the_link_checker_finds_links_and_reports_broken_ones() {
    let md = "See [the model](docs/model.md#signs), ![a plot](out/none.png) and\n\
              [the web](https://example.invalid/x) or [here](#top).\n\
              `[not a link](nowhere.md)`\n```\n[nor this](nowhere.md)\n```\n\
              [a title](README.md \"the readme\") [missing](docs/nowhere.md)\n";
    let found: Vec<String> = links(md).into_iter().map(|(_, t)| t).collect();
    assert_eq!(
        found,
        [
            "docs/model.md#signs",
            "out/none.png",
            "https://example.invalid/x",
            "#top",
            "README.md",
            "docs/nowhere.md"
        ]
    );
    let broken = broken_links(&root().join("README.md"), md);
    assert_eq!(broken.len(), 2, "{broken:?}");
    assert!(broken[0].ends_with(":1: out/none.png") && broken[1].ends_with(":7: docs/nowhere.md"));
}

#[test]
fn every_relative_link_of_the_docs_points_to_a_file() {
    let mut broken = Vec::new();
    let mut relative = 0;
    for f in markdown_files() {
        let md = std::fs::read_to_string(&f).unwrap();
        relative += links(&md)
            .iter()
            .filter(|(_, t)| !t.contains("://"))
            .count();
        broken.extend(broken_links(&f, &md));
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
    // README links ARCHITECTURE.md, docs/model.md and docs/quantities.md; docs/model.md links
    // the code: a checker that found nothing would have checked nothing.
    assert!(relative >= 10, "only {relative} relative links found");
}

#[test]
fn readme_points_to_the_model_in_the_repository() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    assert!(
        readme.contains("](docs/model.md)"),
        "README links docs/model.md"
    );
    let arch = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    for (name, text) in [("README.md", &readme), ("ARCHITECTURE.md", &arch)] {
        for outside in ["../shared", "SPEC.md"] {
            assert!(
                !text.contains(outside),
                "{name} refers to {outside}, which a clone lacks"
            );
        }
    }
}

#[test]
fn fmu_documentation_cites_the_paper_and_the_repository_file_only() {
    for n in [1, 2, 5] {
        for p in gannet_fmu::models::packages(n).unwrap() {
            let html = p.documentation();
            for outside in ["../shared", "SPEC.md"] {
                assert!(
                    !html.contains(outside),
                    "{} (N = {n}): index.html refers to {outside}",
                    p.identifier()
                );
            }
            assert!(
                html.contains("<code>docs/model.md</code>"),
                "{}: names docs/model.md",
                p.identifier()
            );
            assert!(root().join("docs/model.md").exists());
        }
    }
}

/// The repository stands alone: no source, script or document cites a section of a
/// specification a clone does not have (the word SPEC and a section number); it cites the
/// paper's equations or docs/model.md instead.
#[test]
fn nothing_cites_a_specification_outside_the_repository() {
    fn walk(dir: &std::path::Path, found: &mut Vec<String>, files: &mut usize) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            if p.is_dir() {
                if !name.starts_with('.') && name != "target" {
                    walk(&p, found, files);
                }
                continue;
            }
            let ext = p.extension().map(|x| x.to_string_lossy().into_owned());
            if !matches!(
                ext.as_deref(),
                Some("rs" | "md" | "py" | "sh" | "toml" | "html")
            ) {
                continue;
            }
            *files += 1;
            let text = std::fs::read_to_string(&p).unwrap_or_default();
            for (i, line) in text.lines().enumerate() {
                let cites = line
                    .match_indices("SPEC ")
                    .any(|(at, _)| line[at + 5..].starts_with(|c: char| c.is_ascii_digit()));
                if cites {
                    found.push(format!("{}:{}: {}", p.display(), i + 1, line.trim()));
                }
            }
        }
    }
    let (mut found, mut files) = (vec![], 0);
    walk(&root(), &mut found, &mut files);
    assert!(files > 100, "only {files} files read");
    assert!(found.is_empty(), "cites SPEC:\n{}", found.join("\n"));
}
