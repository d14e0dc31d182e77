//! The benchmark's tables, written from what they hold rather than by hand: Markdown from a list
//! of columns and rows of cells, CSV from any `Serialize` row (every field, nested ones by dotted
//! name, in declaration order), so a column added to a result shows up in the CSV by itself.

use serde::Serialize;
use serde_json::Value;

/// How a column's cells line up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    /// Names and labels.
    Left,
    /// Numbers.
    Right,
}

/// A Markdown table: a header and alignment per column, then rows of cells.
pub struct Markdown {
    columns: Vec<(String, Align)>,
    rows: Vec<Vec<String>>,
}

impl Markdown {
    /// A table of these columns and no rows.
    pub fn new<S: Into<String>>(columns: impl IntoIterator<Item = (S, Align)>) -> Markdown {
        Markdown { columns: columns.into_iter().map(|(h, a)| (h.into(), a)).collect(), rows: Vec::new() }
    }

    /// Adds a row; it must have a cell per column.
    pub fn row<S: ToString>(&mut self, cells: impl IntoIterator<Item = S>) {
        let cells: Vec<String> = cells.into_iter().map(|c| c.to_string()).collect();
        assert_eq!(cells.len(), self.columns.len(), "a row has a cell per column");
        self.rows.push(cells);
    }

    /// The table, each line ending in a line break.
    pub fn render(&self) -> String {
        let line = |cells: &mut dyn Iterator<Item = String>| {
            format!("| {} |\n", cells.collect::<Vec<_>>().join(" | ").replace('\n', " "))
        };
        let mut out = line(&mut self.columns.iter().map(|(h, _)| h.clone()));
        let rule: Vec<&str> =
            self.columns.iter().map(|(_, a)| if *a == Align::Right { "---:" } else { "---" }).collect();
        out += &format!("|{}|\n", rule.join("|"));
        for row in &self.rows {
            out += &line(&mut row.iter().map(|c| c.replace('|', "\\|")));
        }
        out
    }
}

/// The scalar fields of `value`, nested objects flattened to dotted names, in order.
fn flatten(prefix: &str, value: &Value, out: &mut Vec<(String, Value)>) {
    match value {
        Value::Object(fields) => {
            for (name, inner) in fields {
                let name = if prefix.is_empty() { name.clone() } else { format!("{prefix}.{name}") };
                flatten(&name, inner, out);
            }
        }
        scalar => out.push((prefix.to_string(), scalar.clone())),
    }
}

/// One CSV field: quoted where it holds a comma, a quote or a line break; nothing for none.
fn csv_field(value: &Value) -> String {
    let text = match value {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text
    }
}

/// The rows as CSV: a header of every field's dotted name (from the first row), then a line each.
/// Rows whose fields differ (an absent struct flattens to one empty field) are an error, not
/// columns that slip.
pub fn csv<T: Serialize>(rows: &[T]) -> Result<String, String> {
    let mut out = String::new();
    let mut header: Option<Vec<String>> = None;
    for row in rows {
        let mut fields = Vec::new();
        flatten("", &serde_json::to_value(row).map_err(|e| e.to_string())?, &mut fields);
        let names: Vec<String> = fields.iter().map(|(name, _)| name.clone()).collect();
        match &header {
            None => {
                out += &names.join(",");
                out.push('\n');
                header = Some(names);
            }
            Some(first) if *first != names => {
                return Err(format!(
                    "CSV rows differ in their fields: {} against {}",
                    names.join(","),
                    first.join(",")
                ))
            }
            Some(_) => {}
        }
        out += &fields.iter().map(|(_, v)| csv_field(v)).collect::<Vec<_>>().join(",");
        out.push('\n');
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Inner {
        median_ms: f64,
        frames: usize,
    }

    #[derive(Serialize)]
    struct Row {
        case: String,
        full: Inner,
        paper_fps: Option<f32>,
    }

    #[test]
    fn csv_has_every_field_by_its_dotted_name_in_order() {
        let rows = [
            Row {
                case: "Torus, 16L".into(),
                full: Inner { median_ms: 1.5, frames: 7 },
                paper_fps: Some(64.0),
            },
            Row { case: "say \"hi\"".into(), full: Inner { median_ms: 2.0, frames: 3 }, paper_fps: None },
        ];
        assert_eq!(
            csv(&rows).unwrap(),
            "case,full.median_ms,full.frames,paper_fps\n\"Torus, 16L\",1.5,7,64.0\n\"say \"\"hi\"\"\",2.0,3,\n"
        );
    }

    #[test]
    fn rows_whose_fields_differ_are_refused() {
        #[derive(Serialize)]
        struct Maybe {
            full: Option<Inner>,
        }
        let rows = [Maybe { full: Some(Inner { median_ms: 1.0, frames: 1 }) }, Maybe { full: None }];
        assert!(csv(&rows).unwrap_err().contains("differ in their fields"));
    }

    #[test]
    fn markdown_lines_up_its_columns_and_escapes_bars() {
        let mut table = Markdown::new([("case", Align::Left), ("ms", Align::Right)]);
        table.row(["a|b", "1.5"]);
        assert_eq!(table.render(), "| case | ms |\n|---|---:|\n| a\\|b | 1.5 |\n");
    }
}
