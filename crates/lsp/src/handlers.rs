//! Hover, go to definition and completion: answered on the request thread from the file's
//! include tree (GL-free), never waiting for the compile worker.

use std::path::PathBuf;

use lsp_server::{ErrorCode, Request};
use lsp_types::request::{Completion, GotoDefinition, HoverRequest, Request as _};
use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionParams, CompletionResponse, Documentation,
    GotoDefinitionParams, GotoDefinitionResponse, Hover, HoverContents, HoverParams, Location,
    MarkupContent, MarkupKind, Position, Range, TextDocumentPositionParams,
};
use marchlab_lab::sdf_table::{self, Func};
use serde_json::Value;

use super::documents::{path_of, uri_of, Documents};
use super::settings::Settings;
use super::symbols::{
    channel_samplers, scope, uniform_words, word_at, Def, DefKind, Scope, SHADERTOY_UNIFORMS,
};
use super::targets::place_of;

type Answer = Result<Value, (ErrorCode, String)>;

/// The answer to `req` (a JSON result, or an error code and message).
pub fn answer(docs: &Documents, _settings: &Settings, req: Request) -> Answer {
    let bad = |e: serde_json::Error| (ErrorCode::InvalidParams, format!("{}: {e}", req.method));
    let json = |v: Result<Value, serde_json::Error>| {
        v.map_err(|e| (ErrorCode::InternalError, e.to_string()))
    };
    match req.method.as_str() {
        HoverRequest::METHOD => {
            let p: HoverParams = serde_json::from_value(req.params.clone()).map_err(bad)?;
            json(serde_json::to_value(
                At::of(docs, &p.text_document_position_params).and_then(|at| at.hover()),
            ))
        }
        GotoDefinition::METHOD => {
            let p: GotoDefinitionParams =
                serde_json::from_value(req.params.clone()).map_err(bad)?;
            let found = At::of(docs, &p.text_document_position_params).map(|at| at.definitions());
            json(serde_json::to_value(
                found.map(GotoDefinitionResponse::Array),
            ))
        }
        Completion::METHOD => {
            let p: CompletionParams = serde_json::from_value(req.params.clone()).map_err(bad)?;
            let items = At::of(docs, &p.text_document_position).map(|at| at.completions());
            json(serde_json::to_value(items.map(CompletionResponse::Array)))
        }
        other => Err((
            ErrorCode::MethodNotFound,
            format!("marchlab lsp does not answer {other}"),
        )),
    }
}

/// A position in a file, with the word there and what the file can see.
struct At {
    word: Option<String>,
    scope: Scope,
    /// Each channel's sampler type, as the project binds it.
    samplers: [&'static str; 4],
}

impl At {
    fn of(docs: &Documents, pos: &TextDocumentPositionParams) -> Option<Self> {
        let path = path_of(&pos.text_document.uri)?;
        let text = match docs.get(&path) {
            Some(d) => d.text.clone(),
            None => std::fs::read_to_string(&path).ok()?,
        };
        let roots = place_of(&path)
            .map(|p| p.project.shader_roots)
            .unwrap_or_default();
        let unsaved = docs.unsaved();
        Some(Self {
            word: word_at(&text, pos.position.line, pos.position.character),
            samplers: channel_samplers(&path, &unsaved),
            scope: scope(&path, &roots, &unsaved),
        })
    }

    fn defs(&self) -> impl Iterator<Item = (&PathBuf, &Def)> {
        self.scope
            .files
            .iter()
            .flat_map(|(p, defs)| defs.iter().map(move |d| (p, d)))
    }

    fn hover(&self) -> Option<Hover> {
        let word = self.word.as_deref()?;
        let text =
            marchlab_scene::dialects::hover(self.scope.dialect.0, &self.scope.dialect.1, word)
                .or_else(|| self.shadertoy_uniform(word))
                .or_else(|| self.annotated_uniform(word))
                .or_else(|| library_words(word))
                .or_else(|| {
                    let (file, def) = self.defs().find(|(_, d)| d.name == word)?;
                    Some(format!(
                        "```glsl\n{}\n```\n{}:{}",
                        def.detail,
                        file.display(),
                        def.line
                    ))
                })?;
        Some(Hover {
            contents: HoverContents::Markup(MarkupContent {
                kind: MarkupKind::Markdown,
                value: text,
            }),
            range: None,
        })
    }

    fn shadertoy_uniform(&self, word: &str) -> Option<String> {
        if !self.scope.shadertoy {
            return None;
        }
        let (name, ty, what) = SHADERTOY_UNIFORMS.iter().find(|(n, _, _)| *n == word)?;
        let ty = name
            .strip_prefix("iChannel")
            .and_then(|n| n.parse::<usize>().ok())
            .and_then(|n| self.samplers.get(n).copied())
            .unwrap_or(ty);
        Some(format!(
            "```glsl\nuniform {ty} {name};\n```\nShadertoy: {what}"
        ))
    }

    fn annotated_uniform(&self, word: &str) -> Option<String> {
        let u = self.scope.uniforms.iter().find(|u| u.name == word)?;
        let detail = self
            .defs()
            .find(|(_, d)| d.kind == DefKind::Uniform && d.name == word)
            .map_or_else(|| format!("uniform {}", u.name), |(_, d)| d.detail.clone());
        Some(format!(
            "```glsl\n{detail}\n```\n{} — {}:{}",
            uniform_words(u),
            u.file.display(),
            u.line
        ))
    }

    fn definitions(&self) -> Vec<Location> {
        let Some(word) = self.word.as_deref() else {
            return Vec::new();
        };
        self.defs()
            .filter(|(_, d)| d.name == word)
            .filter_map(|(file, d)| {
                let at = Position::new(d.line.saturating_sub(1), d.column);
                let end = Position::new(at.line, at.character + d.name.chars().count() as u32);
                Some(Location::new(uri_of(file)?, Range::new(at, end)))
            })
            .collect()
    }

    fn completions(&self) -> Vec<CompletionItem> {
        let rows = sdf_table::table();
        let mut items: Vec<CompletionItem> = rows
            .iter()
            .map(|f| CompletionItem {
                label: f.name.to_string(),
                kind: Some(CompletionItemKind::FUNCTION),
                detail: Some(f.signature.to_string()),
                documentation: Some(Documentation::String(promise(f))),
                ..Default::default()
            })
            .collect();
        for (_, d) in self.defs() {
            if d.kind == DefKind::Function && rows.iter().any(|f| f.name == d.name) {
                continue;
            }
            let kind = match d.kind {
                DefKind::Function => CompletionItemKind::FUNCTION,
                DefKind::Define | DefKind::Constant => CompletionItemKind::CONSTANT,
                DefKind::Uniform => CompletionItemKind::VARIABLE,
                DefKind::Struct => CompletionItemKind::STRUCT,
            };
            let annotated = self.scope.uniforms.iter().find(|u| u.name == d.name);
            items.push(CompletionItem {
                label: d.name.clone(),
                kind: Some(kind),
                detail: Some(d.detail.clone()),
                documentation: annotated.map(|u| Documentation::String(uniform_words(u))),
                ..Default::default()
            });
        }
        if self.scope.shadertoy {
            items.extend(
                SHADERTOY_UNIFORMS
                    .iter()
                    .map(|(name, ty, what)| CompletionItem {
                        label: name.to_string(),
                        kind: Some(CompletionItemKind::VARIABLE),
                        detail: Some(format!("uniform {ty} {name}")),
                        documentation: Some(Documentation::String(what.to_string())),
                        ..Default::default()
                    }),
            );
        }
        let mut seen = std::collections::BTreeSet::new();
        items.retain(|i| seen.insert((i.label.clone(), i.detail.clone())));
        items
    }
}

/// What the library table says of every overload named `word`.
fn library_words(word: &str) -> Option<String> {
    let rows: Vec<Func> = sdf_table::table()
        .into_iter()
        .filter(|f| f.name == word)
        .collect();
    if rows.is_empty() {
        return None;
    }
    let parts: Vec<String> = rows
        .iter()
        .map(|f| format!("```glsl\n{}\n```\n{}", f.signature, promise(f)))
        .collect();
    Some(parts.join("\n\n"))
}

/// A row's promise in words: exact, bound or its Lipschitz factor, its kind and file.
fn promise(f: &Func) -> String {
    let what = match f.class {
        sdf_table::Class::Exact => "exact: the true distance".to_string(),
        sdf_table::Class::Bound(_) => {
            "bound: never above the true distance (safe to march)".to_string()
        }
        sdf_table::Class::Field { lipschitz, .. } if lipschitz <= 1.0 => {
            format!(
                "{}: a bound of the distance (safe to march)",
                f.class.words()
            )
        }
        sdf_table::Class::Field { .. } => format!(
            "{}: not a distance; march it with a step factor of 1 / the factor",
            f.class.words()
        ),
    };
    let note = match f.note() {
        "" => String::new(),
        n => format!(" ({n})"),
    };
    format!("{what}{note} — {} in shaders/{}", f.kind.name(), f.file)
}
