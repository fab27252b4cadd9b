//! Mutation testing of the shader library: each mutant (a list in the repository,
//! `shaders/probes/mutants.toml`) replaces one exact text of one library file in a private
//! copy of the shader roots, and the hard-case catalogue runs on it. A mutant no case
//! fails SURVIVED: the catalogue cannot see that regression. A mutant whose text is no
//! longer in the library is an error (a stale list is fixed, not skipped).

use std::path::{Path, PathBuf};

use super::{catalogue, Ctx};
use marchlab_render::engine::Engine;
use marchlab_scene::scene::Project;

/// One mutation.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mutant {
    /// Short name.
    pub name: String,
    /// The features whose code it edits (as [`super::Case::guards`] names them).
    pub guards: Vec<String>,
    /// File relative to the shader root (`lib/sdf.glsl`).
    pub file: String,
    /// Exact text to replace (its first occurrence).
    pub find: String,
    /// The replacement.
    pub replace: String,
    /// What it breaks.
    pub breaks: String,
    /// The library function it edits (`name(types)`), for the library cases to check first.
    #[serde(default)]
    pub function: Option<String>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct MutantFile {
    mutant: Vec<Mutant>,
}

/// The shipped list and the two mutants every primitive, 2D shape and polyhedron of the
/// library table gets: its distance made unsigned (`abs`: the inside reads positive;
/// unsigned functions are negated instead) and its dimensions off by 1e-3 (the point scaled
/// by 1.001). Each wraps the function: its definition is renamed and a new one calls it.
pub fn full_list(path: &Path) -> Result<Vec<Mutant>, MutantListError> {
    let mut list = load(path)?;
    list.extend(generated());
    Ok(list)
}

/// The table's generated mutants (see [`full_list`]).
pub fn generated() -> Vec<Mutant> {
    use crate::sdf_table::Kind;
    let mut out = Vec::new();
    for f in crate::sdf_table::table() {
        if !matches!(f.kind, Kind::Primitive | Kind::Shape2d | Kind::Polyhedron) {
            continue;
        }
        let Some((head, params)) = f.signature.split_once('(') else {
            continue;
        };
        let params = params.trim_end_matches(')');
        let names: Vec<&str> = params
            .split(',')
            .filter_map(|p| p.split_whitespace().last())
            .collect();
        let Some((point, rest)) = names.split_first() else {
            continue;
        };
        let renamed = format!("{head}_mutated({params})");
        let call = |first: String| {
            let mut args = vec![first];
            args.extend(rest.iter().map(|s| s.to_string()));
            format!("{}_mutated({})", f.name, args.join(", "))
        };
        let wrap = |body: String| {
            format!(
                "{renamed};\n{} {{ return {body}; }}\n{renamed} {{",
                f.signature
            )
        };
        let sign = if f.name.starts_with("ud") || f.name == "sdSegment" {
            format!("-{}", call(point.to_string()))
        } else {
            format!("abs({})", call(point.to_string()))
        };
        for (what, body, breaks) in [
            ("sign", sign, "the sign of its distance"),
            (
                "size",
                call(format!("{point} * 1.001")),
                "its dimensions, off by 1e-3",
            ),
        ] {
            out.push(Mutant {
                name: format!("{}_{what}", mutant_stem(&f.id())),
                guards: vec!["library".into()],
                file: f.file.into(),
                find: format!("{} {{", f.signature),
                replace: wrap(body),
                breaks: format!("{}: {breaks}", f.id()),
                function: Some(f.id()),
            });
        }
    }
    out
}

/// `sdBox(vec3, vec3)` as `sdBox_vec3_vec3`.
fn mutant_stem(id: &str) -> String {
    id.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join("_")
}

/// The list shipped with the library.
pub fn default_list(project: &Project) -> PathBuf {
    library_root(project).join("probes").join("mutants.toml")
}

/// The library's shader root (the last root: user roots come first).
pub fn library_root(project: &Project) -> PathBuf {
    project
        .shader_roots
        .last()
        .cloned()
        .unwrap_or_else(|| PathBuf::from("shaders"))
}

/// A mutant list that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum MutantListError {
    /// Not readable.
    #[error("{}: error: cannot read the mutant list: {source}", file.display())]
    Read {
        /// The list.
        file: PathBuf,
        /// The OS's reason.
        source: std::io::Error,
    },
    /// Not a list of `[[mutant]]` tables.
    #[error("{}:{line}: error: {message}", file.display())]
    Syntax {
        /// The list.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// toml's message.
        message: String,
    },
}

/// Read a mutant list.
pub fn load(path: &Path) -> Result<Vec<Mutant>, MutantListError> {
    let text = std::fs::read_to_string(path).map_err(|source| MutantListError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    let file: MutantFile = toml::from_str(&text).map_err(|e| MutantListError::Syntax {
        file: path.to_path_buf(),
        line: e.span().map_or(1, |s| {
            text[..s.start.min(text.len())].matches('\n').count() + 1
        }),
        message: e.message().trim().to_string(),
    })?;
    Ok(file.mutant)
}

/// What became of a mutant.
#[derive(Clone, Debug, PartialEq)]
pub enum Fate {
    /// The first case that failed on it.
    Killed(String),
    /// Every case passed.
    Survived,
    /// Its text is not in the library (or the copy failed).
    Stale(String),
}

/// Copy a folder tree (a private copy of the shader roots).
pub fn copy_dir(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)?.flatten() {
        let (p, dest) = (e.path(), to.join(e.file_name()));
        if p.is_dir() {
            copy_dir(&p, &dest)?;
        } else {
            std::fs::copy(&p, &dest)?;
        }
    }
    Ok(())
}

/// Apply `m` to a copy of the library under `scratch` and run the catalogue on it, stopping
/// at the first failing case.
pub fn run_one(engine: &mut Engine, project: &Project, m: &Mutant, scratch: &Path) -> Fate {
    let root = scratch.join("shaders");
    let _ = std::fs::remove_dir_all(&root);
    if let Err(e) = copy_dir(&library_root(project), &root) {
        return Fate::Stale(format!("cannot copy the library: {e}"));
    }
    let file = root.join(&m.file);
    let Ok(text) = std::fs::read_to_string(&file) else {
        return Fate::Stale(format!("{}: no such library file", m.file));
    };
    if !text.contains(&m.find) {
        return Fate::Stale(format!(
            "{}: the text `{}` is not there any more; update the mutant",
            m.file, m.find
        ));
    }
    if let Err(e) = std::fs::write(&file, text.replacen(&m.find, &m.replace, 1)) {
        return Fate::Stale(format!("{}: cannot write: {e}", file.display()));
    }
    let mutated = Project {
        shader_roots: vec![root.canonicalize().unwrap_or(root.clone())],
        presets_dir: project.presets_dir.clone(),
        fallback_presets: project.fallback_presets.clone(),
    };
    let mut ctx = Ctx {
        engine,
        project: &mutated,
        focus: m.function.clone(),
    };
    // The cases guarding the mutant's features first: the same verdict, sooner.
    let mut cases = catalogue();
    cases.sort_by_key(|c| !c.guards.iter().any(|g| m.guards.iter().any(|f| f == g)));
    for case in cases {
        let killed = match (case.run)(&mut ctx) {
            Ok(o) => !o.pass(),
            Err(_) => true,
        };
        if killed {
            return Fate::Killed(case.name.to_string());
        }
    }
    Fate::Survived
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_list_parses_and_every_text_is_in_the_library() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
        let list = load(&root.join("probes/mutants.toml")).expect("mutants.toml");
        assert!(list.len() >= 30, "{} mutants", list.len());
        for m in &list {
            let text = std::fs::read_to_string(root.join(&m.file)).expect("library file");
            assert!(
                text.contains(&m.find),
                "{}: `{}` not in {}",
                m.name,
                m.find,
                m.file
            );
            assert_ne!(m.find, m.replace, "{}", m.name);
        }
        let mut names: Vec<&str> = list.iter().map(|m| m.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), list.len(), "names are unique");
    }
}
