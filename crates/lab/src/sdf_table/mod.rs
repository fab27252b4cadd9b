//! The shader library's table: one row per function (primitives, 2D shapes, operators,
//! transforms, domain operators, combinators, polyhedra) with its GLSL signature, a probe
//! body that calls it on a small fixed scene, an f64 reference, and what it promises (exact,
//! a bound of a true distance, or a field with a stated Lipschitz factor). `marchlab
//! library` prints it, docs/library.md's table is generated from it, the selftest's
//! library cases probe every row on the driver (`probes/library.glsl`), and
//! [`checks`] proves each reference's promise in f64.

pub mod checks;
mod combinators;
mod domain;
pub mod glsl;
mod ops;
mod prim3d;
mod truth;

use glsl::V3;
use serde_json::{Map, Value};

/// What a function is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A 3D primitive (sdf.glsl).
    Primitive,
    /// A 2D shape (sdf2d.glsl).
    Shape2d,
    /// iq's operators on distances (ops.glsl).
    Operator,
    /// Point transforms (transforms.glsl).
    Transform,
    /// hg_sdf's domain operators (domain.glsl).
    Domain,
    /// hg_sdf's combinators (combinators.glsl).
    Combinator,
    /// hg_sdf's GDF polyhedra (polyhedra.glsl).
    Polyhedron,
}

impl Kind {
    /// Its name in the table.
    pub fn name(self) -> &'static str {
        match self {
            Self::Primitive => "primitive",
            Self::Shape2d => "2D shape",
            Self::Operator => "operator",
            Self::Transform => "transform",
            Self::Domain => "domain operator",
            Self::Combinator => "combinator",
            Self::Polyhedron => "polyhedron",
        }
    }
}

/// What a row promises about its probe's field.
#[derive(Clone, Copy, Debug)]
pub enum Class {
    /// The exact signed (or, ud*, unsigned) distance.
    Exact,
    /// Never above this true distance, never 0 off the surface.
    Bound(fn(V3) -> f64),
    /// A field whose Lipschitz constant is at most `lipschitz` (1: a bound of the distance).
    Field {
        /// The factor (infinite: discontinuous).
        lipschitz: f64,
        /// Why, when it is not 1.
        note: &'static str,
    },
}

impl Class {
    /// In words, as the table prints it.
    pub fn words(&self) -> String {
        match self {
            Self::Exact => "exact".into(),
            Self::Bound(_) => "bound".into(),
            Self::Field { lipschitz, .. } if *lipschitz == 1.0 => "Lipschitz 1".into(),
            Self::Field { lipschitz, .. } if lipschitz.is_infinite() => "discontinuous".into(),
            Self::Field { lipschitz, .. } => format!("Lipschitz {lipschitz}"),
        }
    }
}

/// One library function.
#[derive(Clone, Debug)]
pub struct Func {
    /// Its GLSL name.
    pub name: &'static str,
    /// What it is.
    pub kind: Kind,
    /// The file defining it, relative to the shader root.
    pub file: &'static str,
    /// Its GLSL signature, exactly as the file declares it.
    pub signature: &'static str,
    /// The body of `float libraryFunction(vec3 p)` that calls it on the row's scene.
    pub probe: &'static str,
    /// That body in f64.
    pub reference: fn(V3) -> f64,
    /// What it promises.
    pub class: Class,
    /// The scene's size: points are sampled within 2 size of the origin; tolerances scale.
    pub size: f64,
}

impl Func {
    /// `name(types)`: unique across the table (overloads differ in their parameters).
    pub fn id(&self) -> String {
        let params = self
            .signature
            .split_once('(')
            .map_or("", |(_, rest)| rest.trim_end_matches(')'));
        let types: Vec<&str> = params
            .split(',')
            .filter_map(|p| p.split_whitespace().rev().nth(1))
            .collect();
        format!("{}({})", self.name, types.join(", "))
    }

    /// The row's note, when it has one.
    pub fn note(&self) -> &'static str {
        match self.class {
            Class::Field { note, .. } => note,
            _ => "",
        }
    }
}

/// Every row, in the library's file order.
pub fn table() -> Vec<Func> {
    let mut rows = prim3d::rows();
    rows.extend(ops::rows());
    rows.extend(domain::rows());
    rows.extend(combinators::rows());
    rows.extend(combinators::polyhedra());
    rows
}

/// The table as Markdown (docs/library.md's table).
pub fn markdown(rows: &[Func]) -> String {
    let mut out =
        String::from("| function | kind | promise | signature | file |\n|---|---|---|---|---|\n");
    for f in rows {
        let note = if f.note().is_empty() {
            String::new()
        } else {
            format!(" ({})", f.note())
        };
        out.push_str(&format!(
            "| `{}` | {} | {}{} | `{}` | {} |\n",
            f.name,
            f.kind.name(),
            f.class.words(),
            note,
            f.signature,
            f.file.trim_start_matches("lib/")
        ));
    }
    out
}

/// The table as JSON rows.
pub fn json(rows: &[Func]) -> Value {
    Value::Array(
        rows.iter()
            .map(|f| {
                let mut m = Map::new();
                m.insert("name".into(), f.name.into());
                m.insert("kind".into(), f.kind.name().into());
                m.insert("promise".into(), f.class.words().into());
                m.insert("note".into(), f.note().into());
                m.insert("signature".into(), f.signature.into());
                m.insert("file".into(), f.file.into());
                Value::Object(m)
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_library_page_is_the_table() {
        let readme = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/library.md"),
        )
        .expect("docs/library.md");
        let (begin, end) = (
            "<!-- library table: marchlab library -->\n",
            "<!-- end of the library table -->",
        );
        let start = readme
            .find(begin)
            .expect("docs/library.md's library table marker")
            + begin.len();
        let stop = readme[start..].find(end).expect("its end marker") + start;
        assert_eq!(
            &readme[start..stop],
            super::markdown(&super::table()),
            "regenerate docs/library.md's table with `marchlab library`"
        );
    }
}
