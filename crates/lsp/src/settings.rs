//! What the user chose: the presets to check (all that use a file, when none are named) and
//! whether the numerics check runs, from the client's initialisation options and a
//! workspace's `marchlab-lsp.toml` (the options win where they say something).

use std::path::Path;

use serde::Deserialize;

/// The file a workspace may hold.
pub const FILE: &str = "marchlab-lsp.toml";

/// The server's settings.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Preset names to check; empty: every preset that uses the file.
    pub presets: Vec<String>,
    /// Report a field that is not a distance bound (slope above 1, overshoot) after a build.
    pub numerics: bool,
}

impl Settings {
    /// From the `initializationOptions` of `initialize` (absent: defaults).
    pub fn from_options(options: Option<&serde_json::Value>) -> Result<Self, String> {
        match options {
            None | Some(serde_json::Value::Null) => Ok(Self::default()),
            Some(v) => serde_json::from_value(v.clone()).map_err(|e| {
                format!("initializationOptions: {e}; marchlab lsp takes {{\"presets\": [names], \"numerics\": true|false}}")
            }),
        }
    }

    /// These settings with a workspace's `marchlab-lsp.toml` under them.
    pub fn in_workspace(&self, workspace: &Path) -> Result<Self, String> {
        let file = workspace.join(FILE);
        let Ok(text) = std::fs::read_to_string(&file) else {
            return Ok(self.clone());
        };
        let own: Self = toml::from_str(&text).map_err(|e| {
            let line = e
                .span()
                .map_or(0, |s| text[..s.start.min(text.len())].lines().count().max(1));
            format!("{}:{line}: error: {}; it takes `presets = [\"name\", …]` and `numerics = true|false`", file.display(), e.message())
        })?;
        Ok(Self {
            presets: if self.presets.is_empty() {
                own.presets
            } else {
                self.presets.clone()
            },
            numerics: self.numerics || own.numerics,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_win_over_the_file_and_a_bad_file_names_its_line() {
        let dir = tempfile::tempdir().expect("dir");
        std::fs::write(
            dir.path().join(FILE),
            "presets = [\"demo1\"]\nnumerics = true\n",
        )
        .expect("write");
        let none = Settings::from_options(None).expect("defaults");
        assert_eq!(
            none.in_workspace(dir.path()).expect("file"),
            Settings {
                presets: vec!["demo1".into()],
                numerics: true
            }
        );
        let named = Settings::from_options(Some(&serde_json::json!({"presets": ["fractal"]})))
            .expect("options");
        assert_eq!(
            named.in_workspace(dir.path()).expect("file").presets,
            vec!["fractal".to_string()]
        );
        assert!(Settings::from_options(Some(&serde_json::json!({"preset": 1}))).is_err());
        std::fs::write(dir.path().join(FILE), "\nnumerics = 3\n").expect("write");
        let e = none.in_workspace(dir.path()).expect_err("bad");
        assert!(e.contains("marchlab-lsp.toml:2: error"), "{e}");
    }
}
