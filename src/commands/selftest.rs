//! `marchlab selftest`: run the hard-case catalogue on the current GL driver.

use std::process::ExitCode;

use anyhow::Result;
use marchlab_lab::report::{gl_header, Format, Table};
use marchlab_lab::selftest::{run as run_cases, Ctx};
use marchlab_render::engine::Engine;
use marchlab_scene::scene::Project;
use serde_json::{Map, Value};

/// `selftest --guards`: the catalogue table (feature, cases, mutants of the shipped list).
pub fn guards(project: &Project) -> Result<ExitCode> {
    use marchlab_lab::selftest::{catalogue, guards, mutants};
    let list = mutants::full_list(&mutants::default_list(project))?;
    print!("{}", guards::markdown(&guards::table(&catalogue(), &list)));
    Ok(ExitCode::SUCCESS)
}

pub fn run(project: &Project, case: Option<&str>, format: Format) -> Result<ExitCode> {
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let header = gl_header(&engine.info);
    let results = run_cases(
        &mut Ctx {
            engine: &mut engine,
            project,
            focus: None,
        },
        case,
    );
    if results.is_empty() {
        anyhow::bail!(
            "no case matches `{}`; run `marchlab selftest` to list them all",
            case.unwrap_or("")
        );
    }
    let number = |v: f64| {
        if v.is_finite() {
            serde_json::Number::from_f64(v)
                .map(Value::Number)
                .unwrap_or(Value::Null)
        } else if v.is_infinite() {
            Value::String("inf".into())
        } else {
            Value::Null
        }
    };
    let mut table = Table {
        header: vec![header],
        rows: Vec::new(),
    };
    for r in &results {
        let mut row = Map::new();
        row.insert("name".into(), Value::String(r.name.clone()));
        row.insert("status".into(), Value::String(r.status.clone()));
        row.insert("error".into(), number(r.error));
        row.insert("tolerance".into(), number(r.tolerance));
        row.insert("description".into(), Value::String(r.description.clone()));
        row.insert("detail".into(), Value::String(r.detail.clone()));
        table.rows.push(row);
    }
    print!("{}", table.render(format));
    let failed = results.iter().filter(|r| r.status != "PASS").count();
    if format != Format::Json {
        println!("\n{} passed, {failed} failed", results.len() - failed);
    }
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// `marchlab selftest --mutants [FILE]`: the mutation table.
pub fn run_mutants(project: &Project, list: &std::path::Path) -> Result<ExitCode> {
    use marchlab_lab::selftest::mutants::{self, Fate};
    // The shipped list comes with the library table's generated mutants.
    let (list, all) = if list.as_os_str() == "@library" {
        let list = mutants::default_list(project);
        let all = mutants::full_list(&list)?;
        (list, all)
    } else {
        (list.to_path_buf(), mutants::load(list)?)
    };
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let scratch = std::env::temp_dir().join(format!("marchlab-mutants-{}", std::process::id()));
    println!(
        "{}  \nmutants: {} ({} listed)\n",
        gl_header(&engine.info),
        list.display(),
        all.len()
    );
    println!("| mutant | file | breaks | killed by |\n|---|---|---|---|");
    let (mut killed, mut bad) = (0, 0);
    for m in &all {
        let fate = mutants::run_one(&mut engine, project, m, &scratch);
        let verdict = match &fate {
            Fate::Killed(case) => {
                killed += 1;
                case.clone()
            }
            Fate::Survived => {
                bad += 1;
                "**SURVIVED**".into()
            }
            Fate::Stale(why) => {
                bad += 1;
                format!("**STALE**: {why}")
            }
        };
        println!("| {} | {} | {} | {verdict} |", m.name, m.file, m.breaks);
    }
    let _ = std::fs::remove_dir_all(&scratch);
    println!(
        "\n{killed} killed, {bad} survived or stale, of {}",
        all.len()
    );
    Ok(if bad == 0 && !all.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
