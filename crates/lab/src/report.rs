//! Tables for reports: rows of named JSON values rendered as Markdown, CSV or a JSON array.
//! Every report's header names the GL vendor / renderer / version and the size.

use serde_json::{Map, Value};

/// Output format of a report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Markdown table.
    Md,
    /// Comma-separated values (header comments start with `#`).
    Csv,
    /// A JSON array, one object per row.
    Json,
}

/// A report: header lines and rows with the same keys in the same order.
#[derive(Clone, Debug, Default)]
pub struct Table {
    /// Lines printed before the table (GL strings, size, notes).
    pub header: Vec<String>,
    /// The rows.
    pub rows: Vec<Map<String, Value>>,
}

/// A number rounded to `digits` decimals for display; NaN/Inf become strings.
pub fn num(v: f64, digits: i32) -> Value {
    if v.is_finite() {
        let p = 10f64.powi(digits);
        serde_json::Number::from_f64((v * p).round() / p)
            .map(Value::Number)
            .unwrap_or(Value::Null)
    } else if v.is_infinite() && v > 0.0 {
        Value::String("inf".into())
    } else {
        Value::Null
    }
}

/// `v` rounded to `digits` decimals as a JSON number, or null when it is not finite (for
/// figures where NaN and Inf mean "no value", never a string).
pub fn finite(v: f64, digits: i32) -> Value {
    if v.is_finite() {
        num(v, digits)
    } else {
        Value::Null
    }
}

fn cell(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Null => "-".into(),
        other => other.to_string(),
    }
}

impl Table {
    /// Column names (union over rows, first-seen order).
    pub fn columns(&self) -> Vec<String> {
        let mut cols: Vec<String> = Vec::new();
        for r in &self.rows {
            for k in r.keys() {
                if !cols.contains(k) {
                    cols.push(k.clone());
                }
            }
        }
        cols
    }

    /// The preamble and the rows as one JSON object: `{"header": [...], "rows": [...]}`.
    pub fn to_json_document(&self) -> String {
        let doc = serde_json::json!({
            "header": self.header,
            "rows": self.rows.iter().cloned().map(Value::Object).collect::<Vec<_>>(),
        });
        serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n"
    }

    /// Render in `format`.
    pub fn render(&self, format: Format) -> String {
        let cols = self.columns();
        let get = |r: &Map<String, Value>, c: &str| r.get(c).map(cell).unwrap_or_default();
        match format {
            Format::Json => {
                serde_json::to_string_pretty(&Value::Array(
                    self.rows.iter().cloned().map(Value::Object).collect(),
                ))
                .unwrap_or_default()
                    + "\n"
            }
            Format::Csv => {
                // RFC 4180: the header line first (the preamble lives in the JSON and
                // Markdown forms), fields quoted where they hold a comma, quote or newline.
                let mut out = cols
                    .iter()
                    .map(|c| csv_field(c))
                    .collect::<Vec<_>>()
                    .join(",");
                out.push_str("\r\n");
                for r in &self.rows {
                    let line: Vec<String> = cols.iter().map(|c| csv_field(&get(r, c))).collect();
                    out.push_str(&line.join(","));
                    out.push_str("\r\n");
                }
                out
            }
            Format::Md => {
                let mut out: String = self.header.iter().map(|h| format!("{h}  \n")).collect();
                out.push('\n');
                out.push_str(&format!("| {} |\n", cols.join(" | ")));
                out.push_str(&format!("|{}\n", "---|".repeat(cols.len())));
                for r in &self.rows {
                    let line: Vec<String> = cols.iter().map(|c| get(r, c)).collect();
                    out.push_str(&format!("| {} |\n", line.join(" | ")));
                }
                out
            }
        }
    }
}

/// The standard first header line.
pub fn gl_header(info: &marchlab_gpu::GlInfo) -> String {
    let timer = if info.timer_queries_real() {
        "GL timer queries reported beside CPU times"
    } else {
        "GL timer queries not real on this driver: CPU wall clock around glFinish only"
    };
    format!(
        "GL: {} / {} / {} ({timer})",
        info.vendor, info.renderer, info.version
    )
}

/// One CSV field, quoted when it must be (RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_agree_on_columns() {
        let mut t = Table {
            header: vec!["GL: x".into()],
            rows: vec![],
        };
        let mut r = Map::new();
        r.insert("preset".into(), Value::String("a".into()));
        r.insert("median_ms".into(), num(1.23456, 2));
        t.rows.push(r);
        assert_eq!(t.render(Format::Csv), "preset,median_ms\r\na,1.23\r\n");
        assert!(t
            .render(Format::Md)
            .contains("| preset | median_ms |\n|---|---|\n| a | 1.23 |"));
        let v: Value = serde_json::from_str(&t.render(Format::Json)).expect("json");
        assert_eq!(v[0]["median_ms"], serde_json::json!(1.23));
        assert_eq!(num(f64::INFINITY, 2), Value::String("inf".into()));
    }
}
