//! The sweep report's section of what the components derive from each case's run (the ball
//! bearing's rating life along the run, [`crate::sweep::results`]): every value a component
//! declares in a result table ([`SectionItem::Results`], read from the first completed case's
//! `model.json`) that `sweep.csv` holds as the column `<component>.<pointer with dots>`, drawn
//! against the speed (one line per combination of the varied values) or, for a sweep at one
//! speed, against the first varied value (its last `|` part's leading number), one panel per
//! unit; and the table of every case. Nothing here names a plugin's key.

use super::html::{esc, table, text};
use crate::plot::{Chart, save_grid_png};
use raceway_core::model::SectionItem;
use std::path::{Path, PathBuf};

/// A derived column: its `sweep.csv` name, label and unit.
struct Derived {
    column: String,
    label: String,
    unit: String,
}

/// The leading number of the last `|` part of a typed value (`["300 N",…]|300N` → 300).
fn leading_number(v: &str) -> Option<f64> {
    let last = v.rsplit('|').next()?.trim().trim_start_matches(['[', '"']);
    (1..=last.len()).rev().filter(|&n| last.is_char_boundary(n)).find_map(|n| last[..n].parse().ok())
}

/// The values the components declared in result tables, as `sweep.csv` columns.
fn declared_columns(dir: &Path, json: &serde_json::Value) -> Vec<Derived> {
    let cases = json.get("cases").and_then(|c| c.as_array()).cloned().unwrap_or_default();
    let first = cases.iter().find(|c| c.get("status").and_then(|s| s.as_str()) == Some("completed"));
    let Some(case_dir) = first.and_then(|c| c.get("dir")).and_then(|d| d.as_str()) else { return Vec::new() };
    let Some(Ok(declared)) = super::scene::declared(&dir.join("cases").join(case_dir)) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for d in &declared.components {
        for item in d.sections.iter().flat_map(|s| &s.items) {
            if let SectionItem::Results { rows, .. } = item {
                for r in rows {
                    out.push(Derived {
                        column: format!("{}{}", d.name, r.pointer.replace('/', ".")),
                        label: r.label.clone(),
                        unit: r.unit.clone(),
                    });
                }
            }
        }
    }
    out
}

/// The section's HTML and the image it wrote (`report/derived.png`), or `None` when no
/// component derived anything.
///
/// `header` and `rows` are `sweep.csv` split into cells; `keys` the varied keys.
pub(super) fn derived_section(
    dir: &Path,
    json: &serde_json::Value,
    header: &[&str],
    rows: &[Vec<String>],
    keys: &[String],
    img_dir: &Path,
) -> Option<(String, Option<PathBuf>)> {
    let col = |name: &str| header.iter().position(|h| *h == name);
    let derived: Vec<(usize, Derived)> =
        declared_columns(dir, json).into_iter().filter_map(|d| Some((col(&d.column)?, d))).collect();
    if derived.is_empty() {
        return None;
    }
    let (speed_col, status_col) = (col("speed_rpm")?, col("status")?);
    let key_cols: Vec<usize> = keys.iter().filter_map(|k| col(k)).collect();
    let done: Vec<&Vec<String>> =
        rows.iter().filter(|r| r.get(status_col).map(String::as_str) == Some("completed")).collect();
    let num = |r: &Vec<String>, c: usize| r.get(c).and_then(|s| s.parse::<f64>().ok()).unwrap_or(f64::NAN);
    let mut speeds: Vec<f64> = done.iter().map(|r| num(r, speed_col)).collect();
    speeds.dedup();
    let by_speed = speeds.len() > 1 || key_cols.is_empty();
    // x of each case and its line's group
    let point = |r: &Vec<String>| -> (f64, String) {
        if by_speed {
            let group = keys
                .iter()
                .zip(&key_cols)
                .map(|(k, &c)| format!("{k}={}", r.get(c).map_or("", String::as_str)))
                .collect::<Vec<_>>()
                .join(", ");
            (num(r, speed_col), group)
        } else {
            (r.get(key_cols[0]).and_then(|v| leading_number(v)).unwrap_or(f64::NAN), String::new())
        }
    };
    let x_label = if by_speed { "speed (rpm)".to_string() } else { format!("{} (its number)", keys[0]) };
    let mut units: Vec<&str> = Vec::new();
    for (_, d) in &derived {
        if !units.contains(&d.unit.as_str()) {
            units.push(&d.unit);
        }
    }
    let mut charts = Vec::new();
    for unit in units {
        let mut chart = Chart::new(&format!("derived results ({unit}) against {x_label}"), &x_label, unit);
        let mut lo_hi = (f64::INFINITY, 0.0f64);
        let mut any = false;
        for (c, d) in derived.iter().filter(|(_, d)| d.unit == unit) {
            let mut groups: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
            for r in &done {
                let (x, g) = point(r);
                let y = num(r, *c);
                if !(x.is_finite() && y.is_finite()) {
                    continue;
                }
                lo_hi = (lo_hi.0.min(y.abs()), lo_hi.1.max(y.abs()));
                match groups.iter_mut().find(|(n, _)| *n == g) {
                    Some((_, p)) => p.push((x, y)),
                    None => groups.push((g, vec![(x, y)])),
                }
            }
            for (g, mut p) in groups {
                p.sort_by(|a, b| a.0.total_cmp(&b.0));
                let label = if g.is_empty() { d.label.clone() } else { format!("{}, {g}", d.label) };
                chart = chart.line(
                    &label,
                    p.iter().map(|q| q.0).collect::<Vec<_>>(),
                    p.iter().map(|q| q.1).collect::<Vec<_>>(),
                );
                any = true;
            }
        }
        if any {
            charts.push(chart.log_y(lo_hi.0 > 0.0 && lo_hi.1 > 10.0 * lo_hi.0));
        }
    }
    let mut html = String::from("<h2 id=\"derived\">What the components derive from each case</h2>\n");
    let mut image = None;
    if !charts.is_empty() {
        let path = img_dir.join("derived.png");
        match save_grid_png(&path, &charts, 1, 1100, 420) {
            Ok(()) => {
                html.push_str("<figure><img src=\"report/derived.png\" alt=\"derived results\"><figcaption>The values the components declare in their result tables (each case's <code>metrics.json</code> <code>components</code>, the <code>sweep.csv</code> columns), one panel per unit; a logarithmic axis where the values span more than a decade.</figcaption></figure>\n");
                image = Some(path);
            }
            Err(e) => html.push_str(&format!(
                "<p class=\"absent\">{}</p>\n",
                text(&format!("derived.png not drawn: {e:#}"))
            )),
        }
    }
    let mut head: Vec<&str> = vec!["case"];
    head.extend(derived.iter().map(|(_, d)| d.label.as_str()));
    let body: Vec<Vec<String>> = done
        .iter()
        .map(|r| {
            let mut cells = vec![esc(r.get(1).map_or("", String::as_str))];
            cells.extend(
                derived
                    .iter()
                    .map(|(c, d)| format!("{} {}", esc(r.get(*c).map_or("", String::as_str)), esc(&d.unit))),
            );
            cells
        })
        .collect();
    html.push_str(&table(&head, &body));
    Some((html, image))
}

#[cfg(test)]
mod tests {
    use super::leading_number;

    #[test]
    fn the_number_of_a_typed_value() {
        assert_eq!(leading_number(r#"["300 N","0 N","0 N"]|300N"#), Some(300.0));
        assert_eq!(leading_number("2.5e-6 m"), Some(2.5e-6));
        assert_eq!(leading_number("-5um"), Some(-5.0));
        assert_eq!(leading_number("abc"), None);
    }
}
