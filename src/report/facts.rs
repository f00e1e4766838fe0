//! The run-facts table of a report: scene, status, duration, steps, wall time, samples and the
//! shaft speed, from `summary.json`.

use super::Report;
use super::format::{fmt_rate, fmt_time};
use super::html::{self, esc};
use super::lines::ShaftSpeed;

impl Report<'_> {
    pub(super) fn facts_html(
        &self,
        summary: Option<&serde_json::Value>,
        speed: Option<&ShaftSpeed>,
    ) -> String {
        let mut s = String::from("<h2 id=\"facts\">Run</h2>\n");
        let Some(j) = summary else {
            s.push_str("<p class=\"absent\"><strong>Absent</strong>: no readable <code>summary.json</code> in the run directory.</p>\n");
            return s;
        };
        let get_str = |k: &str| j.get(k).and_then(|v| v.as_str()).map(str::to_string);
        let get_f = |k: &str| j.get(k).and_then(serde_json::Value::as_f64);
        let solver = |k: &str| j.get("solver").and_then(|v| v.get(k)).and_then(serde_json::Value::as_u64);
        let mut rows: Vec<(&str, String)> = Vec::new();
        rows.push(("scene", esc(&get_str("scene_name").unwrap_or_else(|| "(unnamed)".into()))));
        rows.push((
            "scene file",
            format!("<code>{}</code>", esc(&get_str("scene_file").unwrap_or_default())),
        ));
        let status = get_str("status").unwrap_or_else(|| "unknown".into());
        let status_html = if status == "completed" {
            esc(&status)
        } else {
            let msg = get_str("message").map(|m| format!(": {}", esc(&m))).unwrap_or_default();
            format!("<span class=\"failed\">{}</span>{msg}", esc(&status))
        };
        rows.push(("status", status_html));
        if let (Some(end), Some(reached)) = (get_f("t_end"), get_f("t_reached")) {
            let d = if (end - reached).abs() <= 1e-12 * end.abs().max(1.0) {
                fmt_time(end)
            } else {
                format!("{} of {} asked", fmt_time(reached), fmt_time(end))
            };
            rows.push(("simulated duration", d));
        }
        if let Some(n) = solver("steps") {
            rows.push((
                "steps",
                format!(
                    "{n} accepted, {} rejected; {} right-hand sides",
                    solver("rejected").unwrap_or(0),
                    solver("rhs_evaluations").unwrap_or(0)
                ),
            ));
        }
        if let Some(w) = get_f("wall_time_s") {
            rows.push(("wall time", format!("{w:.2} s")));
        }
        rows.push((
            "samples",
            format!(
                "{} of {} channels{}",
                self.run.rows(),
                self.run.columns().len() - 1,
                self.rate.map(|r| format!(" at {}", fmt_rate(r))).unwrap_or_default()
            ),
        ));
        if let Some(sp) = speed {
            rows.push((
                "shaft speed",
                format!(
                    "{:.1} rpm ({:.3} Hz) of <code>{}</code>{}",
                    sp.hz * 60.0,
                    sp.hz,
                    esc(&sp.body),
                    if sp.note.is_some() { ", mean of a ramp" } else { "" }
                ),
            ));
        }
        s.push_str(&html::facts(&rows));
        s
    }
}
