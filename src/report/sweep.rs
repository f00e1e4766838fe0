//! The report of a sweep directory (`raceway sweep`, `raceway merge`): amplitude against speed
//! of every measured channel, one line per combination of `--vary` values, the speed of each
//! peak, what the components derive from each case (`sweep_results.rs`), and the waterfall the
//! sweep drew; written to `DIR/report.html` with its images in
//! `DIR/report/`.

use super::html::{esc, table, text};
use crate::plot::channels::display_unit;
use crate::plot::{Chart, save_grid_png};
use anyhow::{Context as _, Result, bail};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The largest amplitude of one channel over the speeds of one combination of `--vary` values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepPeak {
    /// The `--vary` values, `key=value` joined by `, ` (empty without `--vary`).
    pub group: String,
    /// Channel.
    pub channel: String,
    /// Speed of the peak (rpm).
    pub speed_rpm: f64,
    /// Its amplitude (half peak-to-peak, in the channel's unit).
    pub amplitude: f64,
}

/// What [`write_sweep_report`] wrote.
#[derive(Clone, Debug, Serialize)]
pub struct SweepReport {
    /// The page.
    pub html: PathBuf,
    /// Images written.
    pub images: Vec<PathBuf>,
    /// Per group and channel, the peak over the speeds.
    pub peaks: Vec<SweepPeak>,
    /// Per group and expected line, the speed where the waterfall's amplitude at the line peaks.
    pub orders: Vec<OrderPeak>,
    /// Cases that failed (left out of the curves).
    pub failed: usize,
}

/// The peak over the speeds of the waterfall's amplitude at one expected line, for one
/// combination of `--vary` values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OrderPeak {
    /// The `--vary` values (as [`SweepPeak::group`]).
    pub group: String,
    /// `1×`, `2×`, `f_VC left`, ...
    pub label: String,
    /// The line's frequency per shaft revolution (f / f_s).
    pub order: f64,
    /// Speed of the peak (rpm).
    pub speed_rpm: f64,
    /// Largest waterfall amplitude within the line's band there (the waterfall channel's unit).
    pub amplitude: f64,
}

/// (speed in rpm, amplitude) of one line over the cases of one group.
type Track = Vec<(f64, f64)>;

/// Most channels drawn against speed (one panel each).
const MAX_CHARTS: usize = 12;

/// Half-width of the band searched around a line: 2 % of its frequency, at least 1.5 bins.
const ORDER_BAND: f64 = 0.02;

/// The expected lines as orders of the shaft speed: 1×, 2× and the lines each component marks
/// at its operating point (`Component::operating_point`; for a ball bearing the
/// varying-compliance frequency at its operating contact angles), divided by the shaft speed,
/// from the scene of the sweep's first completed case at that case's speed.
fn expected_orders(dir: &Path, json: &serde_json::Value) -> Vec<(String, f64)> {
    let mut out = vec![("1×".to_string(), 1.0), ("2×".to_string(), 2.0)];
    let first = json
        .get("cases")
        .and_then(|c| c.as_array())
        .and_then(|cases| cases.iter().find(|c| str_of(c, "status") == Some("completed")));
    let Some(first) = first else { return out };
    let rpm = first.get("speed_rpm").and_then(serde_json::Value::as_f64).unwrap_or(0.0);
    let case = str_of(first, "dir").map(|d| dir.join("cases").join(d)).unwrap_or_default();
    let summary: Option<serde_json::Value> =
        std::fs::read_to_string(case.join("summary.json")).ok().and_then(|t| serde_json::from_str(&t).ok());
    let info = super::scene::SceneInfo::from_run(&case, summary.as_ref());
    let (Some(loaded), true) = (&info.loaded, rpm != 0.0) else { return out };
    let shaft_hz = rpm / 60.0;
    let mut marked = Vec::new();
    for d in &info.declarations {
        if let Ok(Some(r)) = loaded.operating_point_of(&d.name, Some(2.0 * std::f64::consts::PI * shaft_hz)) {
            marked.extend(r.frequencies.into_iter().filter(|f| f.mark).map(|f| (d.name.clone(), f)));
        }
    }
    let several = marked.len() > 1;
    for (name, f) in marked {
        let label = if several { format!("{} {name}", f.label) } else { f.label.clone() };
        add_line(&mut out, label, f.hz / shaft_hz);
    }
    out
}

/// Add an expected line; one at the order of an earlier line (two identical bearings) is
/// tracked once, named for both (`f_VC left = f_VC right`), rather than drawn twice on top.
fn add_line(lines: &mut Vec<(String, f64)>, label: String, order: f64) {
    match lines.iter_mut().find(|(_, o)| (*o - order).abs() <= 1e-9 * order.abs()) {
        Some((l, _)) => *l = format!("{l} = {label}"),
        None => lines.push((label, order)),
    }
}

/// The order-tracking chart: for each group of cases, the waterfall's amplitude within each
/// expected line's band against speed; and the table of where each peaks.
fn order_tracking(
    dir: &Path,
    json: &serde_json::Value,
    img_dir: &Path,
) -> Result<(String, Option<PathBuf>, Vec<OrderPeak>)> {
    use crate::sweep::files::read_npy;
    let (shape, w) = read_npy(&dir.join("waterfall.npy"))?;
    let (_, f) = read_npy(&dir.join("waterfall_frequencies.npy"))?;
    let (_, speeds) = read_npy(&dir.join("waterfall_speeds.npy"))?;
    if shape.len() != 2 || shape[1] != f.len() || shape[0] != speeds.len() || f.len() < 2 {
        bail!("the waterfall files do not match each other");
    }
    let cases: Vec<&serde_json::Value> =
        json.get("cases").and_then(|c| c.as_array()).map(|a| a.iter().collect()).unwrap_or_default();
    if cases.len() != shape[0] {
        bail!("waterfall.npy has {} rows for {} cases", shape[0], cases.len());
    }
    let keys = vary_keys(json);
    let group_of = |c: &serde_json::Value| {
        let values: Vec<&str> = c
            .get("values")
            .and_then(|v| v.as_array())
            .map(|a| a.iter().filter_map(|x| x.as_str()).collect())
            .unwrap_or_default();
        keys.iter().zip(values).map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(", ")
    };
    let df = f[1] - f[0];
    let orders = expected_orders(dir, json);
    let (unit, name) = json
        .get("waterfall")
        .map(|w| (str_of(w, "unit").unwrap_or("").to_string(), str_of(w, "name").unwrap_or("?").to_string()))
        .unwrap_or_default();
    // amplitude[group][order] = [(speed, amplitude)]
    let mut groups: Vec<(String, Vec<Track>)> = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        if str_of(c, "status") != Some("completed") {
            continue;
        }
        let g = group_of(c);
        let gi = groups.iter().position(|x| x.0 == g).unwrap_or_else(|| {
            groups.push((g.clone(), vec![Vec::new(); orders.len()]));
            groups.len() - 1
        });
        let row = &w[i * f.len()..(i + 1) * f.len()];
        let fs = speeds[i] / 60.0;
        for (k, (_, order)) in orders.iter().enumerate() {
            let centre = order * fs;
            let half = (ORDER_BAND * centre).max(1.5 * df);
            let a = f
                .iter()
                .zip(row)
                .filter(|(x, a)| (*x - centre).abs() <= half && a.is_finite())
                .map(|(_, a)| *a)
                .fold(f64::NAN, f64::max);
            if a.is_finite() {
                groups[gi].1[k].push((speeds[i], a));
            }
        }
    }
    let all = groups.iter().flat_map(|g| g.1.iter().flatten().map(|p| &p.1));
    let (scale, shown) = display_unit(&unit, all);
    let mut charts = Vec::new();
    let mut tracked = Vec::new();
    for (g, per_order) in &groups {
        let title = if g.is_empty() {
            format!("{name}: amplitude at the expected lines")
        } else {
            format!("{name} at {g}")
        };
        let mut chart = Chart::new(&title, "speed (rpm)", &format!("amplitude ({shown})")).log_y(true);
        for ((label, order), pts) in orders.iter().zip(per_order) {
            if pts.is_empty() {
                continue;
            }
            chart = chart.line(
                &format!("{label} ({order:.3}×)"),
                pts.iter().map(|p| p.0).collect::<Vec<_>>(),
                pts.iter().map(|p| p.1 * scale).collect::<Vec<_>>(),
            );
            let top = pts.iter().max_by(|a, b| a.1.total_cmp(&b.1)).expect("not empty");
            tracked.push(OrderPeak {
                group: g.clone(),
                label: label.clone(),
                order: *order,
                speed_rpm: top.0,
                amplitude: top.1,
            });
        }
        charts.push(chart);
    }
    if charts.is_empty() {
        bail!("no completed case in the waterfall");
    }
    let path = img_dir.join("orders.png");
    save_grid_png(&path, &charts, 1, 1100, 420)?;
    let mut html = format!(
        "<figure><img src=\"report/orders.png\" alt=\"order tracking\"><figcaption>Largest amplitude of the waterfall of <code>{}</code> within ±{:.0} % (at least 1.5 bins, {:.2} Hz) of each expected line, against speed: 1×, 2× and each bearing's varying-compliance order Z(1 − D cos α0/d_m)/2 at its free contact angle. A line meeting a natural frequency shows as a peak.</figcaption></figure>\n",
        esc(&name),
        ORDER_BAND * 100.0,
        df
    );
    let rows: Vec<Vec<String>> = tracked
        .iter()
        .map(|p| {
            vec![
                esc(&p.label),
                format!("{:.4}", p.order),
                esc(if p.group.is_empty() { "—" } else { &p.group }),
                format!("{:.0}", p.speed_rpm),
                format!("{:.1}", p.order * p.speed_rpm / 60.0),
                format!("{:.4} {}", p.amplitude * scale, esc(&shown)),
            ]
        })
        .collect();
    html.push_str(&table(
        &["line", "order", "values", "peak speed (rpm)", "line there (Hz)", "amplitude"],
        &rows,
    ));
    Ok((html, Some(path), tracked))
}

/// Whether `dir` holds a sweep (its `sweep.json`).
pub fn is_sweep(dir: &Path) -> bool {
    dir.join("sweep.json").is_file()
}

/// One completed case: its speed (rpm) and the amplitude of each channel.
type Row = (f64, Vec<f64>);

/// The `--vary` keys of a sweep, from its sweep.json.
fn vary_keys(json: &serde_json::Value) -> Vec<String> {
    json.get("varies")
        .and_then(|v| v.as_array())
        .map(|a| a.iter().filter_map(|v| str_of(v, "key").map(str::to_string)).collect())
        .unwrap_or_default()
}

fn str_of<'a>(v: &'a serde_json::Value, key: &str) -> Option<&'a str> {
    v.get(key)?.as_str()
}

/// Writes `dir/report.html` for the sweep in `dir` (with `out` instead of `dir` when given).
pub fn write_sweep_report(dir: &Path, out: Option<&Path>) -> Result<SweepReport> {
    let json_path = dir.join("sweep.json");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(&json_path)
            .with_context(|| format!("cannot read {}", json_path.display()))?,
    )
    .with_context(|| format!("{} is not a sweep's JSON", json_path.display()))?;
    let csv_path = dir.join("sweep.csv");
    let csv =
        std::fs::read_to_string(&csv_path).with_context(|| format!("cannot read {}", csv_path.display()))?;
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().map(|h| h.split(',').collect()).unwrap_or_default();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(speed_col), Some(status_col)) = (col("speed_rpm"), col("status")) else {
        bail!("{} has no `speed_rpm` and `status` columns", csv_path.display());
    };
    let keys = vary_keys(&json);
    let channels: Vec<(String, String)> = json
        .get("channels")
        .and_then(|v| v.as_array())
        .map(|a| {
            a.iter()
                .filter_map(|c| {
                    Some((str_of(c, "name")?.to_string(), str_of(c, "unit").unwrap_or("").to_string()))
                })
                .collect()
        })
        .unwrap_or_default();
    // rows: (group, speed, status, amplitude per channel); the key columns follow speed_rpm
    let key_cols: Vec<usize> = keys.iter().filter_map(|k| col(k)).collect();
    let mut groups: BTreeMap<usize, (String, Vec<Row>)> = BTreeMap::new();
    let mut order: Vec<String> = Vec::new();
    let mut failed = 0;
    for line in lines {
        // a `--vary` value may hold commas inside quotes: split as the sweep wrote it
        let cells = split_csv(line);
        if cells.get(status_col).map(String::as_str) != Some("completed") {
            failed += 1;
            continue;
        }
        let group = keys
            .iter()
            .zip(&key_cols)
            .map(|(k, &c)| format!("{k}={}", cells.get(c).map_or("", String::as_str)))
            .collect::<Vec<_>>()
            .join(", ");
        let gi = order.iter().position(|g| *g == group).unwrap_or_else(|| {
            order.push(group.clone());
            order.len() - 1
        });
        let speed: f64 = cells.get(speed_col).and_then(|s| s.parse().ok()).unwrap_or(f64::NAN);
        let amps = channels
            .iter()
            .map(|(n, _)| {
                col(&format!("{n}.amplitude"))
                    .and_then(|c| cells.get(c))
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(f64::NAN)
            })
            .collect();
        groups.entry(gi).or_insert_with(|| (group, Vec::new())).1.push((speed, amps));
    }
    let out = out.unwrap_or(dir);
    let img_dir = out.join("report");
    std::fs::create_dir_all(&img_dir).with_context(|| format!("cannot create {}", img_dir.display()))?;
    let mut charts = Vec::new();
    let mut peaks = Vec::new();
    for (ci, (name, unit)) in channels.iter().enumerate() {
        let all = groups.values().flat_map(|(_, rows)| rows.iter().map(move |r| &r.1[ci]));
        let (scale, shown) = display_unit(unit, all);
        let mut chart = Chart::new(
            &format!("{name}: amplitude against speed"),
            "speed (rpm)",
            &format!("half peak-to-peak ({shown})"),
        );
        for (group, rows) in groups.values() {
            let mut rows: Vec<&Row> = rows.iter().filter(|r| r.1[ci].is_finite()).collect();
            rows.sort_by(|a, b| a.0.total_cmp(&b.0));
            if rows.is_empty() {
                continue;
            }
            let label = if group.is_empty() { name.as_str() } else { group.as_str() };
            chart = chart.line(
                label,
                rows.iter().map(|r| r.0).collect::<Vec<_>>(),
                rows.iter().map(|r| r.1[ci] * scale).collect::<Vec<_>>(),
            );
            let top = rows.iter().max_by(|a, b| a.1[ci].total_cmp(&b.1[ci])).expect("not empty");
            peaks.push(SweepPeak {
                group: group.clone(),
                channel: name.clone(),
                speed_rpm: top.0,
                amplitude: top.1[ci],
            });
        }
        charts.push(chart);
    }
    let mut images = Vec::new();
    let mut orders = Vec::new();
    let mut body = String::new();
    let title = str_of(&json, "scene_name").unwrap_or("sweep").to_string();
    let _ = writeln!(
        body,
        "<h1>Sweep report: {}</h1>\n<p class=\"note\">Scene <code>{}</code>, speeds <code>{}</code>{}; each case {} simulated{}; {} cases{}.</p>",
        esc(&title),
        esc(str_of(&json, "scene").unwrap_or("?")),
        esc(str_of(&json, "speeds").unwrap_or("?")),
        keys.iter().map(|k| format!(", varied <code>{}</code>", esc(k))).collect::<String>(),
        esc(str_of(&json, "duration").unwrap_or("the scene's duration")),
        str_of(&json, "settle").map(|s| format!(", measured after {}", esc(s))).unwrap_or_default(),
        groups.values().map(|g| g.1.len()).sum::<usize>() + failed,
        if failed > 0 { format!(", <strong>{failed} failed</strong> (left out)") } else { String::new() },
    );
    body.push_str("<h2 id=\"amplitude\">Amplitude against speed</h2>\n");
    if charts.is_empty() {
        body.push_str("<p class=\"absent\"><strong>Absent</strong>: the sweep measured no channel.</p>\n");
    } else {
        if charts.len() > MAX_CHARTS {
            let _ = writeln!(
                body,
                "<p class=\"note\">{} channels were measured: the plot shows the first {MAX_CHARTS} (choose them with <code>--channels</code>); the table lists every one.</p>",
                charts.len()
            );
            charts.truncate(MAX_CHARTS);
        }
        let path = img_dir.join("amplitude.png");
        save_grid_png(&path, &charts, 1, 1100, 420)?;
        images.push(path);
        body.push_str("<figure><img src=\"report/amplitude.png\" alt=\"amplitude against speed\"><figcaption>Half peak-to-peak amplitude of each measured channel over the recorded part of each case, one line per combination of the varied values.</figcaption></figure>\n");
        let rows: Vec<Vec<String>> = peaks
            .iter()
            .map(|p| {
                let unit = channels.iter().find(|c| c.0 == p.channel).map_or("", |c| c.1.as_str());
                let (scale, shown) = display_unit(unit, [&p.amplitude]);
                vec![
                    text(&format!("`{}`", p.channel)),
                    esc(if p.group.is_empty() { "—" } else { &p.group }),
                    format!("{:.0}", p.speed_rpm),
                    format!("{:.4} {}", p.amplitude * scale, esc(&shown)),
                ]
            })
            .collect();
        body.push_str(&table(&["channel", "values", "peak speed (rpm)", "peak amplitude"], &rows));
    }
    let cells: Vec<Vec<String>> = csv.lines().skip(1).map(split_csv).collect();
    if let Some((html, image)) =
        super::sweep_results::derived_section(dir, &json, &header, &cells, &keys, &img_dir)
    {
        body.push_str(&html);
        images.extend(image);
    }
    body.push_str("<h2 id=\"orders\">Order tracking: the expected lines against speed</h2>\n");
    match order_tracking(dir, &json, &img_dir) {
        Ok((html, image, tracked)) => {
            body.push_str(&html);
            images.extend(image);
            orders = tracked;
        }
        Err(e) => {
            let _ = writeln!(
                body,
                "<p class=\"absent\"><strong>Absent</strong>: {}</p>",
                text(&format!("{e:#}"))
            );
        }
    }
    body.push_str("<h2 id=\"waterfall\">Waterfall</h2>\n");
    if dir.join("waterfall.png").is_file() {
        let rel = if out == dir {
            "waterfall.png".to_string()
        } else {
            dir.join("waterfall.png").display().to_string()
        };
        let _ = writeln!(
            body,
            "<figure><img src=\"{}\" alt=\"waterfall\"><figcaption>Spectra of <code>{}</code> stacked by speed, 1× and 2× order lines (the sweep's <code>waterfall.png</code>).</figcaption></figure>",
            esc(&rel),
            esc(json.get("waterfall").and_then(|w| str_of(w, "name")).unwrap_or("?"))
        );
    } else {
        body.push_str(
            "<p class=\"absent\"><strong>Absent</strong>: no waterfall.png in the sweep directory.</p>\n",
        );
    }
    body.push_str("<p class=\"note\">Each case's own run report: <code>raceway report DIR/cases/&lt;case&gt;</code>.</p>\n");
    let page = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>raceway sweep: {}</title>\n<style>\n{}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        esc(&title),
        super::html::STYLE
    );
    let html = out.join("report.html");
    std::fs::write(&html, page).with_context(|| format!("cannot write {}", html.display()))?;
    Ok(SweepReport { html, images, peaks, orders, failed })
}

/// Splits one CSV line at commas outside double quotes, unquoting quoted fields.
fn split_csv(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            c => cur.push(c),
        }
    }
    out.push(cur);
    out
}

#[cfg(test)]
mod tests {
    use super::{add_line, split_csv};

    #[test]
    fn coinciding_lines_are_tracked_once_under_both_names() {
        let mut lines = vec![("1×".to_string(), 1.0), ("2×".to_string(), 2.0)];
        add_line(&mut lines, "f_VC left".into(), 4.77);
        add_line(&mut lines, "f_VC right".into(), 4.77);
        add_line(&mut lines, "f_VC third".into(), 5.1);
        assert_eq!(
            lines,
            [
                ("1×".into(), 1.0),
                ("2×".into(), 2.0),
                ("f_VC left = f_VC right".into(), 4.77),
                ("f_VC third".into(), 5.1)
            ]
        );
    }

    #[test]
    fn csv_fields_with_quotes() {
        assert_eq!(split_csv(r#"1,"a,b",c"#), ["1", "a,b", "c"]);
        assert_eq!(split_csv(r#""x""y",2"#), [r#"x"y"#, "2"]);
    }
}
