//! The house rules of the code itself, checked on its source: no function longer than about a
//! screen, and no two modules of one crate that import each other, directly or round a circle.
//!
//! The checker parses the non-test source of each crate (its files found from the crate root by
//! its `mod` declarations; `#[cfg(test)]` items and `#[test]` functions are left out) with syn,
//! and reads what syn leaves unparsed (the tokens of macros) as text. One test per rule and
//! crate, so that `cargo test --release --test structure core` checks one crate.
//!
//! Import circles are drawn between files: a path in file A that starts with `crate::`,
//! `super::`, `self::` or the name of a submodule that A declares, and lands on another file B,
//! is an arrow A -> B. A path that lands on a facade (a file that only declares submodules and
//! re-exports, such as a `lib.rs` or a wing's `mod.rs`) is followed through the facade's
//! re-exports to the file where the name lives; where it cannot be followed, no arrow is drawn.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::path::{Path, PathBuf};

use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::visit::{self, Visit};
use syn::{
    Attribute, Block, ImplItem, Item, ItemMod, ItemUse, Macro, Meta, Signature, Token, TraitItem,
    UseTree, VisRestricted, Visibility,
};

/// The longest function the house allows, in lines from the line of its `fn` (attributes and
/// doc comments excluded) to its closing brace: about a screen.
const MAX_FUNCTION_LINES: usize = 60;

/// How many facades deep a path is followed through re-exports before the checker gives up
/// (re-exports of re-exports are few; this only stops a cycle of them).
const MAX_FACADE_DEPTH: usize = 16;

/// The crate roots of gannet-core.
const CORE: &[&str] = &["core/src/lib.rs"];
/// The crate roots of gannet-fmu.
const FMU: &[&str] = &["fmu/src/lib.rs"];
/// The crate roots of gannet-rapier.
const RAPIER: &[&str] = &["rapier_plugin/src/lib.rs"];
/// The crate roots of gannet-fit.
const FIT: &[&str] = &["fit/src/lib.rs"];
/// The crate roots of the root package: the library the examples share, and the binary.
const CLI: &[&str] = &["src/lib.rs", "src/main.rs"];
/// The crate root of gannet-python, the Python package's extension module.
const PYTHON: &[&str] = &["python/src/lib.rs"];
/// The crate root of gannet-fuzz, the fuzz harnesses.
const FUZZ: &[&str] = &["fuzz/src/lib.rs"];

/// Every crate the checks above read, by the folder of its manifest.
const CHECKED: [(&str, &[&str]); 7] = [
    ("core", CORE),
    ("fmu", FMU),
    ("rapier_plugin", RAPIER),
    ("fit", FIT),
    (".", CLI),
    ("python", PYTHON),
    ("fuzz", FUZZ),
];

/// Every member of the workspace (the root manifest's `members`) is checked: a new crate
/// cannot be forgotten here.
#[test]
fn every_workspace_member_is_checked() {
    let manifest: toml::Table =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
            .expect("the workspace manifest")
            .parse()
            .expect("TOML");
    let members = manifest["workspace"]["members"]
        .as_array()
        .expect("members");
    for m in members {
        let m = m.as_str().expect("a path");
        assert!(
            CHECKED.iter().any(|(dir, _)| *dir == m),
            "workspace member {m} is not in tests/structure.rs's CHECKED"
        );
    }
    for (_, roots) in CHECKED {
        for r in roots {
            assert!(workspace_file(Path::new(r)).is_some(), "no crate root {r}");
        }
    }
}

#[test]
fn fuzz_functions_are_short() {
    assert_functions_are_short(FUZZ);
}

#[test]
fn fuzz_has_no_import_circles() {
    assert_no_import_circles(FUZZ);
}

#[test]
fn core_functions_are_short() {
    assert_functions_are_short(CORE);
}

#[test]
fn core_has_no_import_circles() {
    assert_no_import_circles(CORE);
}

#[test]
fn fmu_functions_are_short() {
    assert_functions_are_short(FMU);
}

#[test]
fn fmu_has_no_import_circles() {
    assert_no_import_circles(FMU);
}

#[test]
fn rapier_functions_are_short() {
    assert_functions_are_short(RAPIER);
}

#[test]
fn rapier_has_no_import_circles() {
    assert_no_import_circles(RAPIER);
}

#[test]
fn fit_functions_are_short() {
    assert_functions_are_short(FIT);
}

#[test]
fn fit_has_no_import_circles() {
    assert_no_import_circles(FIT);
}

#[test]
fn cli_functions_are_short() {
    assert_functions_are_short(CLI);
}

#[test]
fn cli_has_no_import_circles() {
    assert_no_import_circles(CLI);
}

#[test]
fn python_functions_are_short() {
    assert_functions_are_short(PYTHON);
}

#[test]
fn python_has_no_import_circles() {
    assert_no_import_circles(PYTHON);
}

/// Reads a source file by its path from the workspace root; `None` if there is none.
type Reader<'a> = &'a dyn Fn(&Path) -> Option<String>;

/// This workspace's files (the root package's folder is the workspace's).
fn workspace_file(path: &Path) -> Option<String> {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).ok()
}

/// Fails, listing them longest first, if the crates at `roots` have functions over
/// [`MAX_FUNCTION_LINES`].
fn assert_functions_are_short(roots: &[&str]) {
    let long = long_functions(roots, &workspace_file);
    let list: Vec<String> = long.iter().map(ToString::to_string).collect();
    assert!(
        long.is_empty(),
        "{} functions are longer than {MAX_FUNCTION_LINES} lines (split each into functions \
         named after what they do):\n{}",
        long.len(),
        list.join("\n")
    );
}

/// Fails, naming the files and what each takes from the next, if the crates at `roots` have
/// import circles.
fn assert_no_import_circles(roots: &[&str]) {
    let circles = import_circles(roots, &workspace_file);
    let list: Vec<String> = circles.iter().map(ToString::to_string).collect();
    assert!(
        circles.is_empty(),
        "{} import circles (make the arrows point one way: declarations and small shared types \
         at the bottom):\n{}",
        circles.len(),
        list.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// The crate: its files and modules

/// A module's path from its crate root (`[]` is the root, `["solve", "ode"]` is `solve::ode`).
type ModPath = Vec<String>;

/// One module of a crate, file or inline `mod x {}` block (which belongs to its file).
#[derive(Default)]
struct Module {
    /// The file it is written in.
    file: PathBuf,
    /// The submodules it declares.
    children: BTreeSet<String>,
    /// The names its items define (functions, types, constants, submodules, ...).
    names: BTreeSet<String>,
    /// What it re-exports by name (`pub use a::b::Name`): the name, and the path it stands for.
    reexports: BTreeMap<String, ModPath>,
    /// The modules it re-exports whole (`pub use a::*`).
    globs: Vec<ModPath>,
}

/// One file of a crate: the module it holds and its parsed source.
struct Source {
    module: ModPath,
    ast: syn::File,
}

/// A crate's non-test source: its files, its modules, and which files are facades.
#[derive(Default)]
struct Crate {
    files: BTreeMap<PathBuf, Source>,
    modules: BTreeMap<ModPath, Module>,
    facades: BTreeSet<PathBuf>,
    /// The `#[macro_export]` macros, named at the crate root, and the files they are defined in.
    exported_macros: BTreeMap<String, PathBuf>,
}

impl Crate {
    /// The crate whose root file is `root`, read through `read`.
    fn load(root: &str, read: Reader) -> Crate {
        let mut krate = Crate::default();
        let found = krate.add_file(Vec::new(), &[PathBuf::from(root)], read);
        assert!(found, "the crate root {root} cannot be read");
        krate
    }

    /// Adds the module `module` from the first of `candidates` that exists, with its
    /// submodules; false if none exists (a module behind a `cfg` of another platform).
    fn add_file(&mut self, module: ModPath, candidates: &[PathBuf], read: Reader) -> bool {
        let Some((file, text)) = candidates.iter().find_map(|f| Some((f, read(f)?))) else {
            return false;
        };
        let ast = syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        if test_only(&ast.attrs) {
            // A file of tests (`#![cfg(test)]`).
            return true;
        }
        let own_folder = module.is_empty() || file.file_name().is_some_and(|n| n == "mod.rs");
        let folder = if own_folder {
            parent(file)
        } else {
            file.with_extension("")
        };
        if only_declares(&ast.items) {
            self.facades.insert(file.clone());
        }
        self.add_items(&module, file, &folder, &ast.items, read);
        self.files.insert(file.clone(), Source { module, ast });
        true
    }

    /// Adds the module `module` of `file` made of `items`, whose submodule files are in
    /// `folder`, and its submodules.
    fn add_items(
        &mut self,
        module: &ModPath,
        file: &Path,
        folder: &Path,
        items: &[Item],
        read: Reader,
    ) {
        self.modules
            .insert(module.clone(), Module::new(file, module, items));
        for item in live(items) {
            if let Some(name) = exported_macro(item) {
                self.exported_macros.insert(name, file.to_path_buf());
            }
            let Item::Mod(sub) = item else { continue };
            let path = [module.as_slice(), &[sub.ident.to_string()]].concat();
            match &sub.content {
                Some((_, inner)) => {
                    let folder = folder.join(sub.ident.to_string());
                    self.add_items(&path, file, &folder, inner, read);
                }
                None => {
                    let candidates = module_files(file, folder, sub);
                    self.add_file(path, &candidates, read);
                }
            }
        }
    }

    /// The file a path from the crate root lands on, and the name it takes from there: the
    /// longest prefix of the path that is a module, seen through facades. `None` if it lands on
    /// a facade whose re-exports do not say where the name lives.
    fn resolve(&self, path: &[String], depth: usize) -> Option<(&Path, String)> {
        let k = (0..=path.len())
            .rev()
            .find(|&k| self.modules.contains_key(&path[..k]))?;
        if let (0, Some(file)) = (k, path.first().and_then(|n| self.exported_macros.get(n))) {
            return Some((file.as_path(), path[0].clone()));
        }
        let module = &self.modules[&path[..k]];
        if !self.facades.contains(&module.file) {
            let name = path.get(k).or(path[..k].last());
            return Some((
                module.file.as_path(),
                name.cloned().unwrap_or_else(|| "crate".into()),
            ));
        }
        let name = path.get(k)?;
        let depth = depth.checked_sub(1)?;
        if let Some(target) = module.reexports.get(name) {
            return self.resolve(&[target.as_slice(), &path[k + 1..]].concat(), depth);
        }
        module
            .globs
            .iter()
            .filter(|glob| self.modules.get(*glob).is_some_and(|m| m.offers(name)))
            .find_map(|glob| self.resolve(&[glob.as_slice(), &path[k..]].concat(), depth))
    }

    /// The submodules that `module` declares, if it is a module of the crate.
    fn children_of(&self, module: &[String]) -> Option<&BTreeSet<String>> {
        self.modules.get(module).map(|m| &m.children)
    }
}

impl Module {
    /// The module of `file` at `module` made of `items`.
    fn new(file: &Path, module: &[String], items: &[Item]) -> Module {
        let children = live(items)
            .filter_map(|item| match item {
                Item::Mod(m) => Some(m.ident.to_string()),
                _ => None,
            })
            .collect();
        let mut m = Module {
            file: file.to_path_buf(),
            children,
            ..Module::default()
        };
        for item in live(items) {
            m.names.extend(item_name(item));
            if let Item::Use(u) = item {
                m.note_reexports(module, u);
            }
        }
        m
    }

    /// Records what a `pub use` in this module (at `module`) hands on; a private `use` hands
    /// on nothing, and paths into other crates are not followed.
    fn note_reexports(&mut self, module: &[String], u: &ItemUse) {
        if matches!(u.vis, Visibility::Inherited) || u.leading_colon.is_some() {
            return;
        }
        for (segments, name) in flatten(&u.tree) {
            let Some(mut target) = absolute(module, &segments, &self.children) else {
                continue;
            };
            if name == "*" {
                target.pop();
                self.globs.push(target);
            } else {
                self.reexports.insert(name, target);
            }
        }
    }

    /// Whether the module defines or re-exports `name`.
    fn offers(&self, name: &str) -> bool {
        self.names.contains(name) || self.reexports.contains_key(name)
    }
}

/// The folder a file is in.
fn parent(file: &Path) -> PathBuf {
    file.parent().map(Path::to_path_buf).unwrap_or_default()
}

/// The files that may hold the submodule `sub` declared (as `mod sub;`) in `file`, whose
/// submodules live in `folder`: its `#[path]`, else `sub.rs`, else `sub/mod.rs`.
fn module_files(file: &Path, folder: &Path, sub: &ItemMod) -> Vec<PathBuf> {
    let explicit = sub.attrs.iter().find_map(|a| match &a.meta {
        Meta::NameValue(nv) if nv.path.is_ident("path") => match &nv.value {
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) => Some(s.value()),
            _ => None,
        },
        _ => None,
    });
    if let Some(path) = explicit {
        // A `#[path]` outside inline modules is relative to the declaring file's folder.
        let top_level = folder == parent(file) || folder == file.with_extension("");
        let base = if top_level {
            parent(file)
        } else {
            folder.to_path_buf()
        };
        return vec![base.join(path)];
    }
    let name = sub.ident.to_string();
    vec![
        folder.join(format!("{name}.rs")),
        folder.join(name).join("mod.rs"),
    ]
}

/// The name of a `#[macro_export]` macro, which is named at the crate root wherever it is
/// defined.
fn exported_macro(item: &Item) -> Option<String> {
    let Item::Macro(m) = item else { return None };
    let exported = m.attrs.iter().any(|a| a.path().is_ident("macro_export"));
    m.ident
        .as_ref()
        .filter(|_| exported)
        .map(ToString::to_string)
}

/// Whether items only declare submodules and re-export names: a facade, whose paths are
/// followed to where the names live.
fn only_declares(items: &[Item]) -> bool {
    live(items).all(|item| match item {
        Item::Use(_) => true,
        Item::Mod(m) => m
            .content
            .as_ref()
            .is_none_or(|(_, inner)| only_declares(inner)),
        _ => false,
    })
}

/// The items that are not test-only.
fn live(items: &[Item]) -> impl Iterator<Item = &Item> {
    items.iter().filter(|item| !test_only(item_attrs(item)))
}

// ---------------------------------------------------------------------------------------------
// Attributes and names

/// Whether attributes make an item test-only: `#[test]`, `#[bench]`, `#[cfg(test)]` or
/// `#[cfg(all(test, ..))]`.
fn test_only(attrs: &[Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("test")
            || a.path().is_ident("bench")
            || (a.path().is_ident("cfg") && a.parse_args::<Meta>().is_ok_and(|m| cfg_test(&m)))
    })
}

/// Whether a `cfg` predicate holds only in tests.
fn cfg_test(predicate: &Meta) -> bool {
    match predicate {
        Meta::Path(p) => p.is_ident("test"),
        Meta::List(l) if l.path.is_ident("all") => l
            .parse_args_with(Punctuated::<Meta, Token![,]>::parse_terminated)
            .is_ok_and(|all| all.iter().any(cfg_test)),
        _ => false,
    }
}

/// The attributes of an item of a kind (`Item`, `ImplItem`, `TraitItem`), by its variants.
macro_rules! attributes_of {
    ($item:expr, $kind:ident: $($variant:ident),*) => {
        match $item {
            $($kind::$variant(i) => &i.attrs,)*
            _ => &[],
        }
    };
}

/// An item's attributes.
fn item_attrs(item: &Item) -> &[Attribute] {
    attributes_of!(item, Item: Const, Enum, ExternCrate, Fn, ForeignMod, Impl, Macro, Mod, Static,
        Struct, Trait, TraitAlias, Type, Union, Use)
}

/// An `impl` block item's attributes.
fn impl_item_attrs(item: &ImplItem) -> &[Attribute] {
    attributes_of!(item, ImplItem: Const, Fn, Type, Macro)
}

/// A trait item's attributes.
fn trait_item_attrs(item: &TraitItem) -> &[Attribute] {
    attributes_of!(item, TraitItem: Const, Fn, Type, Macro)
}

/// The methods of a `Visit` that leave test-only items (`#[cfg(test)]`, `#[test]`) out of the
/// visit, for a visitor of lifetime `$ast`.
macro_rules! skip_test_items {
    ($ast:lifetime) => {
        fn visit_item(&mut self, item: &$ast Item) {
            if !test_only(item_attrs(item)) {
                visit::visit_item(self, item);
            }
        }

        fn visit_impl_item(&mut self, item: &$ast ImplItem) {
            if !test_only(impl_item_attrs(item)) {
                visit::visit_impl_item(self, item);
            }
        }

        fn visit_trait_item(&mut self, item: &$ast TraitItem) {
            if !test_only(trait_item_attrs(item)) {
                visit::visit_trait_item(self, item);
            }
        }
    };
}

/// The name an item defines in its module, if it defines one.
fn item_name(item: &Item) -> Option<String> {
    let ident = match item {
        Item::Const(i) => &i.ident,
        Item::Enum(i) => &i.ident,
        Item::Fn(i) => &i.sig.ident,
        Item::Macro(i) => i.ident.as_ref()?,
        Item::Mod(i) => &i.ident,
        Item::Static(i) => &i.ident,
        Item::Struct(i) => &i.ident,
        Item::Trait(i) => &i.ident,
        Item::TraitAlias(i) => &i.ident,
        Item::Type(i) => &i.ident,
        Item::Union(i) => &i.ident,
        _ => return None,
    };
    Some(ident.to_string())
}

// ---------------------------------------------------------------------------------------------
// Paths

/// Every path a use tree names, as segments, with the name it brings into scope (`*` for a
/// glob, whose segments end in `*`).
fn flatten(tree: &UseTree) -> Vec<(Vec<String>, String)> {
    let mut out = Vec::new();
    flatten_into(tree, &mut Vec::new(), &mut out);
    out
}

fn flatten_into(tree: &UseTree, prefix: &mut Vec<String>, out: &mut Vec<(Vec<String>, String)>) {
    let mut named = |ident: &syn::Ident, name: String| {
        let mut path = prefix.clone();
        if ident != "self" {
            path.push(ident.to_string());
        }
        out.push((path, name));
    };
    match tree {
        UseTree::Path(p) => {
            prefix.push(p.ident.to_string());
            flatten_into(&p.tree, prefix, out);
            prefix.pop();
        }
        UseTree::Name(n) if n.ident == "self" => {
            named(&n.ident, prefix.last().cloned().unwrap_or_default())
        }
        UseTree::Name(n) => named(&n.ident, n.ident.to_string()),
        UseTree::Rename(r) => named(&r.ident, r.rename.to_string()),
        UseTree::Glob(_) => out.push(([prefix.as_slice(), &["*".into()]].concat(), "*".into())),
        UseTree::Group(g) => g.items.iter().for_each(|t| flatten_into(t, prefix, out)),
    }
}

/// A path written in `module` as the path from the crate root it stands for, if it stays in
/// the crate: it starts with `crate`, `self`, `super` or (Rust 2018's uniform paths) the name of
/// a submodule that `module` declares, followed by more.
fn absolute(
    module: &[String],
    segments: &[String],
    children: &BTreeSet<String>,
) -> Option<ModPath> {
    let (mut base, mut rest) = match segments.first()?.as_str() {
        "crate" => (Vec::new(), &segments[1..]),
        "self" => (module.to_vec(), &segments[1..]),
        "super" => (module.to_vec(), segments),
        child if children.contains(child) && segments.len() > 1 => (module.to_vec(), segments),
        _ => return None,
    };
    while rest.first().is_some_and(|s| s == "super") {
        base.pop()?;
        rest = &rest[1..];
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

/// Whether `tokens[i]` and `tokens[i + 1]` are the path separator `::`.
fn is_path_separator(tokens: &[TokenTree], i: usize) -> bool {
    let colon = |t: Option<&TokenTree>, spacing: Option<Spacing>| match t {
        Some(TokenTree::Punct(p)) => p.as_char() == ':' && spacing.is_none_or(|s| p.spacing() == s),
        _ => false,
    };
    colon(tokens.get(i), Some(Spacing::Joint)) && colon(tokens.get(i + 1), None)
}

/// The paths written in a macro's tokens (which syn leaves unparsed) that start with a word
/// for which `starts` holds and not in the middle of another path, with the groups inside.
/// `$crate::a::b` is read as `crate::a::b`; `a::{b, c}` and `a::*` as in a `use`.
fn macro_paths(tokens: TokenStream, starts: &dyn Fn(&str) -> bool, out: &mut Vec<Vec<String>>) {
    let tokens: Vec<TokenTree> = tokens.into_iter().collect();
    let mut i = 0;
    while i < tokens.len() {
        match &tokens[i] {
            TokenTree::Group(g) => macro_paths(g.stream(), starts, out),
            TokenTree::Ident(word)
                if starts(&word.to_string())
                    && is_path_separator(&tokens, i + 1)
                    && !(i >= 2 && is_path_separator(&tokens, i - 2)) =>
            {
                i = read_macro_path(&tokens, i, out);
                continue;
            }
            _ => {}
        }
        i += 1;
    }
}

/// Reads the path that starts at `tokens[i]` into `out`; the index after it.
fn read_macro_path(tokens: &[TokenTree], mut i: usize, out: &mut Vec<Vec<String>>) -> usize {
    let mut path = vec![tokens[i].to_string()];
    i += 1;
    while is_path_separator(tokens, i) {
        match tokens.get(i + 2) {
            Some(TokenTree::Ident(segment)) => path.push(segment.to_string()),
            Some(TokenTree::Punct(p)) if p.as_char() == '*' => path.push("*".into()),
            Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Brace => {
                let parser = Punctuated::<UseTree, Token![,]>::parse_terminated;
                for tree in syn::parse::Parser::parse2(parser, g.stream())
                    .into_iter()
                    .flatten()
                {
                    out.extend(
                        flatten(&tree)
                            .into_iter()
                            .map(|(p, _)| [path.clone(), p].concat()),
                    );
                }
                return i + 3;
            }
            _ => break,
        }
        i += 3;
    }
    out.push(path);
    i
}

// ---------------------------------------------------------------------------------------------
// Rule 1: short functions

/// One function of the source, and its length.
#[derive(Debug, Clone, PartialEq)]
struct Function {
    file: PathBuf,
    line: usize,
    name: String,
    lines: usize,
}

impl fmt::Display for Function {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let (file, line, name, lines) = (self.file.display(), self.line, &self.name, self.lines);
        write!(f, "{file}:{line} fn {name}: {lines} lines")
    }
}

/// The functions of the crates at `roots` longer than [`MAX_FUNCTION_LINES`], longest first.
fn long_functions(roots: &[&str], read: Reader) -> Vec<Function> {
    let mut long: Vec<Function> = roots
        .iter()
        .flat_map(|root| functions(&Crate::load(root, read)))
        .filter(|f| f.lines > MAX_FUNCTION_LINES)
        .collect();
    long.sort_by(|a, b| (b.lines, &a.file, a.line).cmp(&(a.lines, &b.file, b.line)));
    long
}

/// Every function of a crate's non-test source: free functions, methods, nested functions
/// and the functions written inside macros.
fn functions(krate: &Crate) -> Vec<Function> {
    let mut found = Vec::new();
    for (file, source) in &krate.files {
        let mut measure = FunctionLengths {
            file,
            found: Vec::new(),
        };
        measure.visit_file(&source.ast);
        found.append(&mut measure.found);
    }
    found
}

/// Measures the functions of one file.
struct FunctionLengths<'a> {
    file: &'a Path,
    found: Vec<Function>,
}

impl FunctionLengths<'_> {
    fn note(&mut self, vis: Option<&Visibility>, sig: &Signature, body: &Block) {
        let sig_line = sig.span().start().line;
        let line = match vis {
            Some(Visibility::Inherited) | None => sig_line,
            Some(v) => v.span().start().line.min(sig_line),
        };
        self.push(
            line,
            sig.ident.to_string(),
            body.brace_token.span.close().end().line,
        );
    }

    fn push(&mut self, line: usize, name: String, last_line: usize) {
        let file = self.file.to_path_buf();
        let lines = last_line + 1 - line;
        self.found.push(Function {
            file,
            line,
            name,
            lines,
        });
    }

    /// The functions in a macro's tokens: `fn name`, then its body, the first brace block
    /// before a `;` (a `fn $name` of a `macro_rules!` pattern is no function yet).
    fn note_macro_functions(&mut self, tokens: TokenStream) {
        let tokens: Vec<TokenTree> = tokens.into_iter().collect();
        for (i, token) in tokens.iter().enumerate() {
            if let TokenTree::Group(g) = token {
                self.note_macro_functions(g.stream());
            }
            let (TokenTree::Ident(word), Some(TokenTree::Ident(name))) = (token, tokens.get(i + 1))
            else {
                continue;
            };
            if word != "fn" {
                continue;
            }
            let body = tokens[i + 2..].iter().find_map(|t| match t {
                TokenTree::Group(g) if g.delimiter() == Delimiter::Brace => Some(Some(g)),
                TokenTree::Punct(p) if p.as_char() == ';' => Some(None),
                _ => None,
            });
            if let Some(Some(body)) = body {
                let line = word.span().start().line;
                self.push(line, name.to_string(), body.span_close().end().line);
            }
        }
    }
}

impl<'ast> Visit<'ast> for FunctionLengths<'_> {
    skip_test_items!('ast);

    fn visit_item_fn(&mut self, f: &'ast syn::ItemFn) {
        self.note(Some(&f.vis), &f.sig, &f.block);
        visit::visit_item_fn(self, f);
    }

    fn visit_impl_item_fn(&mut self, f: &'ast syn::ImplItemFn) {
        self.note(Some(&f.vis), &f.sig, &f.block);
        visit::visit_impl_item_fn(self, f);
    }

    fn visit_trait_item_fn(&mut self, f: &'ast syn::TraitItemFn) {
        if let Some(body) = &f.default {
            self.note(None, &f.sig, body);
        }
        visit::visit_trait_item_fn(self, f);
    }

    fn visit_macro(&mut self, m: &'ast Macro) {
        self.note_macro_functions(m.tokens.clone());
        visit::visit_macro(self, m);
    }
}

// ---------------------------------------------------------------------------------------------
// Rule 2: no import circles

/// A crate's imports: for each file, the files it takes names from, and the names.
type Graph = BTreeMap<PathBuf, BTreeMap<PathBuf, BTreeSet<String>>>;

/// Files that import each other round a circle: a strongly connected component of the import
/// graph, with the arrows between its files.
struct Circle {
    files: BTreeSet<PathBuf>,
    arrows: Vec<(PathBuf, PathBuf, BTreeSet<String>)>,
}

impl fmt::Display for Circle {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let files: Vec<String> = self.files.iter().map(|p| p.display().to_string()).collect();
        write!(f, "circle of {} files: {}", files.len(), files.join(", "))?;
        for (from, to, names) in &self.arrows {
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            let (from, to, names) = (from.display(), to.display(), names.join(", "));
            write!(f, "\n  {from} -> {to}: {names}")?;
        }
        Ok(())
    }
}

/// The import circles of each crate at `roots`.
fn import_circles(roots: &[&str], read: Reader) -> Vec<Circle> {
    roots
        .iter()
        .flat_map(|root| circles(&import_graph(&Crate::load(root, read))))
        .collect()
}

/// The files of a crate and the files each takes names from.
fn import_graph(krate: &Crate) -> Graph {
    krate
        .files
        .iter()
        .map(|(file, source)| {
            let mut imports = Imports {
                krate,
                file,
                module: source.module.clone(),
                taken: BTreeMap::new(),
            };
            imports.visit_file(&source.ast);
            (file.clone(), imports.taken)
        })
        .collect()
}

/// The circles of a graph: each file's component is the files it reaches that reach it back.
fn circles(graph: &Graph) -> Vec<Circle> {
    let reach: BTreeMap<&PathBuf, BTreeSet<&PathBuf>> = graph
        .keys()
        .map(|file| (file, reachable(graph, file)))
        .collect();
    let mut placed = BTreeSet::new();
    let mut found = Vec::new();
    for (file, reached) in &reach {
        let component: BTreeSet<PathBuf> = reached
            .iter()
            .filter(|other| reach.get(*other).is_some_and(|back| back.contains(file)))
            .map(|other| (*other).clone())
            .collect();
        if component.len() > 1 && !placed.contains(*file) {
            placed.extend(component.iter().cloned());
            found.push(circle_of(graph, component));
        }
    }
    found
}

/// The files reached from `from` by one or more arrows (`from` itself only round a circle).
fn reachable<'g>(graph: &'g Graph, from: &Path) -> BTreeSet<&'g PathBuf> {
    let mut reached = BTreeSet::new();
    let mut next: Vec<&PathBuf> = graph.get(from).into_iter().flat_map(|t| t.keys()).collect();
    while let Some(file) = next.pop() {
        if reached.insert(file) {
            next.extend(graph.get(file).into_iter().flat_map(|t| t.keys()));
        }
    }
    reached
}

/// The circle of `files`, with the arrows between them.
fn circle_of(graph: &Graph, files: BTreeSet<PathBuf>) -> Circle {
    let mut arrows = Vec::new();
    for from in &files {
        for (to, names) in &graph[from] {
            if files.contains(to) {
                arrows.push((from.clone(), to.clone(), names.clone()));
            }
        }
    }
    Circle { files, arrows }
}

/// Collects the names one file takes from the other files of its crate.
struct Imports<'a> {
    krate: &'a Crate,
    file: &'a Path,
    /// The module the visit is in (an inline `mod x {}` adds to the file's).
    module: ModPath,
    taken: BTreeMap<PathBuf, BTreeSet<String>>,
}

impl Imports<'_> {
    /// Follows a path written in the current module; an arrow if it lands on another file.
    fn take(&mut self, segments: &[String]) {
        let none = BTreeSet::new();
        let children = self.krate.children_of(&self.module).unwrap_or(&none);
        let Some(path) = absolute(&self.module, segments, children) else {
            return;
        };
        if let Some((file, name)) = self.krate.resolve(&path, MAX_FACADE_DEPTH)
            && file != self.file
        {
            self.taken
                .entry(file.to_path_buf())
                .or_default()
                .insert(name);
        }
    }

    /// Whether a word may start a path that stays in the crate.
    fn starts_path(&self, word: &str) -> bool {
        matches!(word, "crate" | "self" | "super")
            || self
                .krate
                .children_of(&self.module)
                .is_some_and(|c| c.contains(word))
    }
}

impl<'ast> Visit<'ast> for Imports<'_> {
    skip_test_items!('ast);

    fn visit_item_mod(&mut self, m: &'ast ItemMod) {
        // `mod x;` declares a module; it takes no names from it.
        if m.content.is_some() {
            self.module.push(m.ident.to_string());
            visit::visit_item_mod(self, m);
            self.module.pop();
        }
    }

    fn visit_item_use(&mut self, u: &'ast ItemUse) {
        if u.leading_colon.is_none() {
            for (segments, _) in flatten(&u.tree) {
                self.take(&segments);
            }
        }
    }

    fn visit_path(&mut self, path: &'ast syn::Path) {
        if path.leading_colon.is_none() {
            let segments: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
            self.take(&segments);
        }
        visit::visit_path(self, path);
    }

    /// `pub(super)` and `pub(in crate::x)` name who may see an item, not what it uses.
    fn visit_vis_restricted(&mut self, _: &'ast VisRestricted) {}

    fn visit_macro(&mut self, m: &'ast Macro) {
        let mut paths = Vec::new();
        macro_paths(m.tokens.clone(), &|word| self.starts_path(word), &mut paths);
        for path in paths {
            self.take(&path);
        }
        visit::visit_macro(self, m);
    }
}

// ---------------------------------------------------------------------------------------------
// The checker's own tests, on small sources

mod checker {
    use super::*;

    /// A reader of the given files, by path.
    fn sources(files: &[(&str, &str)]) -> impl Fn(&Path) -> Option<String> {
        let files: BTreeMap<PathBuf, String> = files
            .iter()
            .map(|(p, s)| (PathBuf::from(p), s.to_string()))
            .collect();
        move |path: &Path| files.get(path).cloned()
    }

    /// A function `name` of `lines` lines, after a doc comment and an attribute (which do not
    /// count).
    fn function_of(name: &str, lines: usize) -> String {
        let body = "    let _x = 0;\n".repeat(lines - 2);
        format!("/// Docs.\n#[inline]\npub fn {name}() {{\n{body}}}\n")
    }

    fn long(files: &[(&str, &str)]) -> Vec<(String, usize)> {
        let long = long_functions(&["x/src/lib.rs"], &sources(files));
        long.into_iter().map(|f| (f.name, f.lines)).collect()
    }

    fn circles_of(files: &[(&str, &str)]) -> Vec<String> {
        let circles = import_circles(&["x/src/lib.rs"], &sources(files));
        circles.iter().map(ToString::to_string).collect()
    }

    #[test]
    fn its_own_functions_are_short() {
        let long = long_functions(&["tests/structure.rs"], &workspace_file);
        assert_eq!(long, Vec::<Function>::new());
    }

    #[test]
    fn a_function_of_61_lines_is_caught_and_one_of_60_passes() {
        let lib = function_of("sixty_one", 61) + &function_of("sixty", 60);
        assert_eq!(
            long(&[("x/src/lib.rs", &lib)]),
            [("sixty_one".to_string(), 61)]
        );
    }

    #[test]
    fn the_message_names_file_line_and_length_longest_first() {
        let lib = format!("mod a;\n{}", function_of("shorter", 70));
        let a = function_of("longer", 80);
        let long = long_functions(
            &["x/src/lib.rs"],
            &sources(&[("x/src/lib.rs", &lib), ("x/src/a.rs", &a)]),
        );
        let lines: Vec<String> = long.iter().map(ToString::to_string).collect();
        assert_eq!(
            lines,
            [
                "x/src/a.rs:3 fn longer: 80 lines",
                "x/src/lib.rs:4 fn shorter: 70 lines"
            ]
        );
    }

    #[test]
    fn methods_nested_and_macro_functions_are_measured() {
        let method = format!("impl S {{\n{}}}\n", function_of("method", 61));
        let trait_default = format!(
            "trait T {{\n{}}}\n",
            function_of("provided", 62).replace("pub ", "")
        );
        let nested = format!("fn outer() {{\n{}}}\n", function_of("inner", 63));
        let in_macro = format!("export! {{\n{}}}\n", function_of("exported", 64));
        let lib = format!("struct S;\n{method}{trait_default}{nested}{in_macro}");
        let mut found = long(&[("x/src/lib.rs", &lib)]);
        found.sort();
        let expected = [
            ("exported", 64),
            ("inner", 63),
            ("method", 61),
            ("outer", 67),
            ("provided", 62),
        ];
        assert_eq!(found, expected.map(|(n, l)| (n.to_string(), l)));
    }

    #[test]
    fn tests_are_not_measured() {
        let lib = format!(
            "mod tests_file;\n#[cfg(test)]\nmod tests {{\n{}}}\n#[test]\n{}",
            function_of("in_test_module", 70),
            function_of("a_test", 70)
        );
        let tests_file = format!("#![cfg(test)]\n{}", function_of("in_test_file", 70));
        let files = [
            ("x/src/lib.rs", lib.as_str()),
            ("x/src/tests_file.rs", &tests_file),
        ];
        assert_eq!(long(&files), Vec::<(String, usize)>::new());
        let gated = function_of("in_gated_file", 70);
        let files = [
            ("x/src/lib.rs", "#[cfg(test)]\nmod gated;\n"),
            ("x/src/gated.rs", &gated),
        ];
        assert_eq!(long(&files), Vec::<(String, usize)>::new());
    }

    #[test]
    fn a_two_file_circle_through_super_is_caught() {
        let files = [
            ("x/src/lib.rs", "pub mod wing;\n"),
            ("x/src/wing/mod.rs", "pub mod a;\npub mod b;\n"),
            (
                "x/src/wing/a.rs",
                "use super::b::Bee;\npub struct Ant(Bee);\n",
            ),
            (
                "x/src/wing/b.rs",
                "pub struct Bee;\npub fn f(_: &super::a::Ant) {}\n",
            ),
        ];
        assert_eq!(
            circles_of(&files),
            ["circle of 2 files: x/src/wing/a.rs, x/src/wing/b.rs\n  \
              x/src/wing/a.rs -> x/src/wing/b.rs: Bee\n  \
              x/src/wing/b.rs -> x/src/wing/a.rs: Ant"]
        );
    }

    #[test]
    fn a_facade_reexport_makes_no_circle() {
        let files = [
            (
                "x/src/lib.rs",
                "//! Docs.\nmod a;\nmod b;\npub use a::Ant;\npub use b::*;\n",
            ),
            (
                "x/src/a.rs",
                "pub struct Ant(crate::Bee, crate::Missing);\n",
            ),
            ("x/src/b.rs", "pub struct Bee;\n"),
        ];
        assert_eq!(circles_of(&files), Vec::<String>::new());
        let krate = Crate::load("x/src/lib.rs", &sources(&files));
        let graph = import_graph(&krate);
        let a_takes: Vec<_> = graph[Path::new("x/src/a.rs")].iter().collect();
        let bee = BTreeSet::from(["Bee".to_string()]);
        assert_eq!(a_takes, [(&PathBuf::from("x/src/b.rs"), &bee)]);
    }

    #[test]
    fn a_root_with_code_and_its_submodule_make_a_circle() {
        let files = [
            (
                "x/src/lib.rs",
                "mod a;\npub struct Root;\npub fn f() { a::g() }\n",
            ),
            ("x/src/a.rs", "pub fn g() { let _ = crate::Root; }\n"),
        ];
        assert_eq!(circles_of(&files).len(), 1);
    }

    #[test]
    fn paths_in_macros_and_inline_modules_are_followed() {
        let files = [
            ("x/src/lib.rs", "pub mod a;\npub mod b;\n"),
            (
                "x/src/a.rs",
                "pub mod inner { pub fn g() { println!(\"{}\", super::super::b::N); } }\n",
            ),
            (
                "x/src/b.rs",
                "pub const N: u8 = 1;\nmacro_rules! m { () => { $crate::a::{inner::g}() } }\n",
            ),
        ];
        assert_eq!(circles_of(&files).len(), 1);
    }

    #[test]
    fn an_exported_macro_is_taken_from_its_file() {
        let files = [
            ("x/src/lib.rs", "mod a;\nmod b;\npub fn f() { b::g() }\n"),
            (
                "x/src/a.rs",
                "#[macro_export]\nmacro_rules! say { () => {} }\n",
            ),
            ("x/src/b.rs", "use crate::say;\npub fn g() { say!() }\n"),
        ];
        assert_eq!(circles_of(&files), Vec::<String>::new());
        let krate = Crate::load("x/src/lib.rs", &sources(&files));
        let graph = import_graph(&krate);
        let b_takes: Vec<&PathBuf> = graph[Path::new("x/src/b.rs")].keys().collect();
        assert_eq!(b_takes, [Path::new("x/src/a.rs")]);
    }

    #[test]
    fn visibility_and_test_modules_are_no_imports() {
        let files = [
            ("x/src/lib.rs", "pub mod a;\npub mod b;\n"),
            ("x/src/a.rs", "pub(crate) fn f() { crate::b::g() }\n"),
            (
                "x/src/b.rs",
                "pub(super) fn g() {}\n#[cfg(test)]\nmod tests { use crate::a::f; }\n",
            ),
        ];
        assert_eq!(circles_of(&files), Vec::<String>::new());
    }
}
