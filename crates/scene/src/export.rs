//! A scene written out for another home: Shadertoy (`export-shadertoy`) or ISF
//! (`export-isf`). A Shadertoy project folder goes as its passes; any other scene is
//! assembled here, as an export builds it, and handed to the dialect's writer. Above the
//! dialects and [`crate::assemble`], so that the writers never assemble.

use crate::dialects::isf::export::IsfExport;
use crate::dialects::shadertoy::export::{for_export, ExportError, ExportOptions, Exported, Host};
use crate::project::Project;
use crate::scene::{SceneConfig, Source};

/// What `config` renders, as Shadertoy runs it.
pub fn shadertoy(
    config: &SceneConfig,
    project: &Project,
    opts: ExportOptions,
) -> Result<Exported, ExportError> {
    if let Source::Project { dir } = &config.source {
        return crate::dialects::shadertoy::export::export_project(dir, project);
    }
    let (config, notes) = for_export(config, Host::Shadertoy);
    let assembly = config.assemble(project)?;
    crate::dialects::shadertoy::export::export_assembly(&config, &assembly, notes, opts)
}

/// What `config` renders, as one ISF generator (a project: its buffers as `PASSES`).
pub fn isf(config: &SceneConfig, project: &Project) -> Result<IsfExport, ExportError> {
    if let Source::Project { dir } = &config.source {
        return crate::dialects::isf::export::project::export_project(dir);
    }
    let (config, notes) = for_export(config, Host::Isf);
    let assembly = config.assemble(project)?;
    crate::dialects::isf::export::export_assembly(&config, &assembly, notes)
}
