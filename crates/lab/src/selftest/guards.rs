//! Which catalogue cases and which mutants guard each feature: docs/numerics.md's catalogue
//! table, and the rule that every marcher and lighting feature has at least two cases and
//! three mutants.

use super::mutants::Mutant;
use super::Case;
use marchlab_scene::scene::{Marcher, Named};

/// The features that must be guarded: every marcher feature and the lighting terms.
pub fn required() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Marcher::ALL.iter().map(|m| m.name()).collect();
    out.extend(["normals", "shadows", "soft_shadows", "ao"]);
    out
}

/// Every name a case or mutant may guard.
pub fn known() -> Vec<&'static str> {
    let mut out = required();
    out.extend([
        "marcher",
        "primitives",
        "transforms",
        "library",
        "reflection",
        "refraction",
        "fresnel",
    ]);
    out
}

/// One feature's guards.
pub struct Row {
    /// The feature.
    pub feature: &'static str,
    /// The cases that check it.
    pub cases: Vec<&'static str>,
    /// The mutants of its code.
    pub mutants: Vec<String>,
}

/// A row per known feature, in [`known`]'s order.
pub fn table(cases: &[Case], mutants: &[Mutant]) -> Vec<Row> {
    known()
        .into_iter()
        .map(|feature| Row {
            feature,
            cases: cases
                .iter()
                .filter(|c| c.guards.contains(&feature))
                .map(|c| c.name)
                .collect(),
            mutants: mutants
                .iter()
                .filter(|m| m.guards.iter().any(|g| g == feature))
                .map(|m| m.name.clone())
                .collect(),
        })
        .collect()
}

/// The table as Markdown.
pub fn markdown(rows: &[Row]) -> String {
    let mut out = String::from("| feature | cases | mutants |\n|---|---|---|\n");
    for r in rows {
        out.push_str(&format!(
            "| {} | {} | {} ({}) |\n",
            r.feature,
            r.cases.join(", "),
            r.mutants.len(),
            r.mutants.join(", ")
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_feature_has_two_cases_and_three_mutants_and_every_guard_is_known() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
        let mutants =
            super::super::mutants::full_list(&root.join("probes/mutants.toml")).expect("list");
        let cases = super::super::catalogue();
        let known = known();
        for c in &cases {
            assert!(!c.guards.is_empty(), "case {} guards nothing", c.name);
            for g in c.guards {
                assert!(known.contains(g), "case {}: unknown feature {g}", c.name);
            }
        }
        for m in &mutants {
            assert!(!m.guards.is_empty(), "mutant {} guards nothing", m.name);
            for g in &m.guards {
                assert!(
                    known.contains(&g.as_str()),
                    "mutant {}: unknown feature {g}",
                    m.name
                );
            }
        }
        for row in table(&cases, &mutants) {
            if required().contains(&row.feature) {
                assert!(
                    row.cases.len() >= 2,
                    "{}: cases {:?}",
                    row.feature,
                    row.cases
                );
                assert!(
                    row.mutants.len() >= 3,
                    "{}: mutants {:?}",
                    row.feature,
                    row.mutants
                );
            }
        }
    }
}
