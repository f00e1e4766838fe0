//! `raceway report DIR`: one self-contained HTML page of a run directory with its plots.
//!
//! [`write_report`] reads the run (`channels.npy`, `index.json`, `summary.json`), loads the
//! scene it ran (`scene.toml`, after every override) and writes
//! `DIR/report.html` with PNG images in `DIR/report/`, referenced by relative path. The page
//! holds a table of run facts and, for whatever channels the run recorded:
//!
//! - **rotor**: the orbit (u_y, u_z) and time traces (u_y, u_z, u_x) of the disk node of a
//!   `shaft` with `disks` (`rotor.n5`), else of a `rigid_shaft`'s node (`shaft.n0`), else of a
//!   shaft's mid-span node;
//! - **spectra** (Hann, mean removed) of the lateral displacement, of each bearing's outer-race
//!   force `<bearing>.outer_race.force.y` (or a spring bearing's `<bearing>.force.y`) and of the
//!   axial displacement, with the expected lines marked: 1× and 2× the shaft speed, each
//!   bearing's characteristic frequencies at its operating point as its component declares
//!   them (`Component::operating_point`: for the ball bearing f_c, f_VC = Z f_c and BPFI from
//!   the Jones–Harris cage speed, so at the operating contact angles, f_VC marked), and the
//!   first lateral pair (backward and forward whirl) and the first bending mode (its forward
//!   member) of a modal analysis of the scene at the shaft speed when the analysis accepts it;
//! - **balls** of each dynamic bearing: inner and outer contact angles and slip speeds of ball 0
//!   against time, with their envelope (min … max) over the balls;
//! - **cage** of each dynamic bearing: the orbit of its centre and its speed minus the mean.
//!
//! A section whose channels the run did not record is not drawn; the page says so and which
//! channels it needs. A constant shaft speed comes from the scene; for a ramp the lines are
//! marked at the mean speed over the record (from `<shaft>.spin_speed` when recorded, else from
//! the ramp itself), and the page notes it.
//!
//! ```no_run
//! let summary = raceway::report::write_report(std::path::Path::new("out/axial-preload"))?;
//! println!("{}", summary.html.display());
//! # Ok::<(), anyhow::Error>(())
//! ```
//!
//! Why this file is over 600 lines: it still holds every section of the run report (facts,
//! lines, rotor, spectra, balls, cage). Splitting them into section files that return data,
//! drawn from the plugins' declarations, is issue 13's remaining work; until then one file
//! keeps the sections beside the `Report` state they share.

mod html;
pub mod metrics;
pub mod scene;
pub mod sweep;

use crate::plot::channels::{display_unit, orbit_chart, time_trace_chart};
use crate::plot::run_data::{Channel, RunData};
use crate::plot::spectrum_chart::{Marker, SpectrumChart, spectrum_chart};
use crate::plot::{Chart, Series, save_grid_png};
use anyhow::{Context as _, Result};
use html::{esc, text};
use raceway_core::analysis::runup::{self, RunUpOptions, RunUpPoint, run_up};
use raceway_core::analysis::spectrum::peaks;
use raceway_core::joint::SpeedProfile;
use scene::{Bearing, RotorNode, SceneInfo, rotor_modes};
use serde::Serialize;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Where and what to write.
#[derive(Clone, Debug, Default)]
pub struct ReportOptions {
    /// Directory of `report.html` and its `report/` images (default: the run directory).
    pub out_dir: Option<PathBuf>,
    /// Also write every panel as an SVG beside the PNGs (text in the viewer's sans-serif).
    pub svg: bool,
}

/// One section of the report and whether it was drawn.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SectionStatus {
    /// Anchor in the page: `rotor`, `lateral-spectrum`, `bearing-force-spectrum`,
    /// `axial-spectrum`, `balls`, `cage`.
    pub id: String,
    /// Heading.
    pub title: String,
    /// Whether any plot of the section was drawn.
    pub drawn: bool,
    /// Why not (channels absent, too few samples), or what was left out.
    pub note: Option<String>,
}

/// An expected spectral line.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExpectedLine {
    /// Label on the plots: `1×`, `f_VC left`, `1st bending`.
    pub label: String,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// How it was obtained.
    pub what: String,
}

/// What [`write_report`] wrote.
#[derive(Clone, Debug, Serialize)]
pub struct ReportSummary {
    /// The HTML page.
    pub html: PathBuf,
    /// PNG images written.
    pub images: Vec<PathBuf>,
    /// SVG images written (with [`ReportOptions::svg`]).
    pub svgs: Vec<PathBuf>,
    /// The plot sections, in page order.
    pub sections: Vec<SectionStatus>,
    /// Lines marked on the spectra.
    pub lines: Vec<ExpectedLine>,
    /// Shaft speed the lines are marked at (Hz), if known.
    pub shaft_speed_hz: Option<f64>,
    /// For a run whose shaft speed is a ramp: the largest orbit radius of the rotor node and
    /// the speed of its window (the run-up section).
    pub run_up_peak: Option<RunUpPeak>,
    /// What the report could not find out (scene not rebuilt, modal analysis refused, ...).
    pub notes: Vec<String>,
}

/// The peak of a run-up: window of largest amplitude.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunUpPeak {
    /// The rotor node.
    pub node: String,
    /// Mean shaft speed over the window (rpm).
    pub speed_rpm: f64,
    /// Largest distance of the orbit from the window's mean centre (m).
    pub amplitude: f64,
    /// Half peak-to-peak of u_y and of u_z in the windows of their own peaks (m).
    pub amplitude_y: f64,
    /// See `amplitude_y`.
    pub amplitude_z: f64,
}

impl ReportSummary {
    /// The section with anchor `id`.
    pub fn section(&self, id: &str) -> Option<&SectionStatus> {
        self.sections.iter().find(|s| s.id == id)
    }
}

/// Writes `DIR/report.html` and its images in `DIR/report/` for the run directory `dir`.
pub fn write_report(dir: &Path) -> Result<ReportSummary> {
    write_report_with(dir, &ReportOptions::default())
}

/// Sub-directory of the images, beside `report.html`.
const IMAGES: &str = "report";
/// Panel sizes (pixels).
const TRACE: (u32, u32) = (1100, 300);
const SPECTRUM: (u32, u32) = (1100, 440);
const ORBIT: u32 = 620;
/// Peaks listed per spectrum.
const PEAKS: usize = 6;

/// [`write_report`] with options.
pub fn write_report_with(dir: &Path, opts: &ReportOptions) -> Result<ReportSummary> {
    let run = RunData::open(dir)?;
    let summary_path = dir.join("summary.json");
    let summary: Option<serde_json::Value> =
        std::fs::read_to_string(&summary_path).ok().and_then(|t| serde_json::from_str(&t).ok());
    let info = SceneInfo::from_run(dir, summary.as_ref());
    let out = opts.out_dir.clone().unwrap_or_else(|| dir.to_path_buf());
    let img_dir = out.join(IMAGES);
    std::fs::create_dir_all(&img_dir).with_context(|| format!("cannot create {}", img_dir.display()))?;
    let mut r = Report::new(&run, &info, img_dir, opts.svg);
    r.notes.extend(info.problems.iter().cloned());

    let rotor = r.rotor_node();
    let speed = r.shaft_speed(rotor.as_ref());
    r.expected_lines(rotor.as_ref(), speed.as_ref());

    let mut body = String::new();
    body.push_str(&r.facts_html(summary.as_ref(), speed.as_ref()));
    body.push_str(&r.lines_html(speed.as_ref()));
    let sections = [
        ("rotor", "Rotor orbit and time traces"),
        ("run-up", "Run-up: amplitude against speed"),
        ("lateral-spectrum", "Spectrum of the lateral displacement"),
        ("bearing-force-spectrum", "Spectrum of the bearing force"),
        ("axial-spectrum", "Axial spectrum"),
        ("balls", "Ball contact angles and sliding speeds"),
        ("cage", "Cage orbit and speed"),
    ];
    for (id, title) in sections {
        let s = match id {
            "rotor" => r.rotor_section(rotor.as_ref()),
            "run-up" => r.run_up_section(rotor.as_ref()),
            "lateral-spectrum" => r.lateral_spectrum(rotor.as_ref()),
            "bearing-force-spectrum" => r.bearing_force_spectrum(),
            "axial-spectrum" => r.axial_spectrum(rotor.as_ref()),
            "balls" => r.balls_section(),
            _ => r.cage_section(),
        };
        let mut status = SectionStatus { id: id.into(), title: title.into(), drawn: s.drawn, note: None };
        let _ = writeln!(body, "<h2 id=\"{id}\">{}</h2>", esc(title));
        if !s.drawn {
            let why = s.absent.clone().unwrap_or_else(|| "nothing to draw".into());
            let _ = writeln!(body, "<p class=\"absent\"><strong>Absent</strong>: {}</p>", text(&why));
            status.note = Some(why);
        } else if let Some(n) = &s.absent {
            status.note = Some(n.clone());
        }
        body.push_str(&s.html);
        r.sections.push(status);
    }

    let title = summary
        .as_ref()
        .and_then(|s| s.get("scene_name")?.as_str().map(str::to_string))
        .unwrap_or_else(|| dir.display().to_string());
    let mut page = String::new();
    let _ = write!(
        page,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>raceway report: {}</title>\n<style>\n{}</style>\n</head>\n<body>\n<h1>Run report: {}</h1>\n<p class=\"note\">Run directory <code>{}</code>; written by raceway {}.</p>\n",
        esc(&title),
        html::STYLE,
        esc(&title),
        esc(&dir.display().to_string()),
        env!("CARGO_PKG_VERSION"),
    );
    page.push_str(
        "<p class=\"note\">Contents: <a href=\"#facts\">run</a> · <a href=\"#lines\">expected lines</a>",
    );
    for s in &r.sections {
        let _ = write!(
            page,
            " · <a href=\"#{}\">{}</a>{}",
            s.id,
            esc(&s.title.to_lowercase()),
            if s.drawn { "" } else { " (absent)" }
        );
    }
    page.push_str("</p>\n");
    if !r.notes.is_empty() {
        page.push_str("<ul class=\"note\">\n");
        for n in &r.notes {
            let _ = writeln!(page, "<li>{}</li>", text(n));
        }
        page.push_str("</ul>\n");
    }
    page.push_str(&body);
    page.push_str("</body>\n</html>\n");
    let html_path = out.join("report.html");
    std::fs::write(&html_path, page).with_context(|| format!("cannot write {}", html_path.display()))?;
    Ok(ReportSummary {
        html: html_path,
        images: r.images,
        svgs: r.svgs,
        sections: r.sections,
        lines: r.lines,
        shaft_speed_hz: speed.map(|s| s.hz),
        run_up_peak: r.run_up_peak,
        notes: r.notes,
    })
}

/// The shaft speed the lines are marked at.
#[derive(Clone, Debug)]
struct ShaftSpeed {
    /// Body whose speed it is.
    body: String,
    hz: f64,
    /// How it was obtained, when not a constant of the scene.
    note: Option<String>,
}

/// What a section produced.
#[derive(Default)]
struct Section {
    drawn: bool,
    html: String,
    /// Why it is absent, or (when drawn) what was left out.
    absent: Option<String>,
}

impl Section {
    fn absent(why: impl Into<String>) -> Self {
        Section { drawn: false, html: String::new(), absent: Some(why.into()) }
    }

    /// What the run did not record: a note under the plots drawn, or why nothing was.
    fn missing(&mut self, why: String) {
        if self.drawn {
            let _ = writeln!(self.html, "<p class=\"absent\">{}</p>", text(&why));
        }
        self.absent = Some(why);
    }
}

struct Report<'a> {
    run: &'a RunData,
    info: &'a SceneInfo,
    index: BTreeMap<String, usize>,
    time: Vec<f64>,
    /// Sample rate (Hz), from the sample times; `None` below two samples.
    rate: Option<f64>,
    img_dir: PathBuf,
    svg: bool,
    images: Vec<PathBuf>,
    svgs: Vec<PathBuf>,
    sections: Vec<SectionStatus>,
    lines: Vec<ExpectedLine>,
    /// Lines marked on the spectra.
    markers: Vec<Marker>,
    /// Rows of the expected-lines table: label, frequency, marked, how.
    line_rows: Vec<Vec<String>>,
    /// Notes of the expected-lines section.
    line_notes: Vec<String>,
    notes: Vec<String>,
    run_up_peak: Option<RunUpPeak>,
}

/// Fewest samples a spectrum is drawn from.
const MIN_SPECTRUM_SAMPLES: usize = 16;

impl<'a> Report<'a> {
    fn new(run: &'a RunData, info: &'a SceneInfo, img_dir: PathBuf, svg: bool) -> Self {
        let index = run.columns().iter().enumerate().map(|(i, c)| (c.name.clone(), i)).collect();
        let time = run.time();
        let rate = match (time.first(), time.last()) {
            (Some(a), Some(b)) if time.len() >= 2 && b > a => Some((time.len() - 1) as f64 / (b - a)),
            _ => None,
        };
        Report {
            run,
            info,
            index,
            time,
            rate,
            img_dir,
            svg,
            images: Vec::new(),
            svgs: Vec::new(),
            sections: Vec::new(),
            lines: Vec::new(),
            markers: Vec::new(),
            line_rows: Vec::new(),
            line_notes: Vec::new(),
            notes: Vec::new(),
            run_up_peak: None,
        }
    }

    /// The channel called exactly `name`, if recorded.
    fn channel(&self, name: &str) -> Option<Channel> {
        let &i = self.index.get(name)?;
        let c = &self.run.columns()[i];
        Some(Channel { name: c.name.clone(), unit: c.unit.clone(), values: self.run.column(i) })
    }

    fn has(&self, name: &str) -> bool {
        self.index.contains_key(name)
    }

    /// The first rotor candidate with a recorded displacement, else the best candidate.
    fn rotor_node(&self) -> Option<RotorNode> {
        let c = &self.info.rotor_candidates;
        c.iter()
            .find(|n| ["u_y", "u_z", "u_x"].iter().any(|d| self.has(&format!("{}.{d}", n.node))))
            .or(c.first())
            .cloned()
    }

    /// Speed of `body` (Hz), with a note when it is a ramp.
    fn speed_of(&self, body: &str) -> Option<ShaftSpeed> {
        let profile = self.info.speed_of(body)?;
        let rpm = |w: f64| w * 30.0 / PI;
        match profile {
            SpeedProfile::Constant(w) => {
                Some(ShaftSpeed { body: body.into(), hz: w.value() / (2.0 * PI), note: None })
            }
            SpeedProfile::Ramp { from, to, .. } => {
                let channel = format!("{body}.spin_speed");
                let (mean, source) = match self.channel(&channel) {
                    Some(c) if !c.values.is_empty() => {
                        (mean(&c.values), format!("the mean of the recorded `{channel}`"))
                    }
                    _ if !self.time.is_empty() => (
                        mean(&self.time.iter().map(|&t| profile.at(t).speed).collect::<Vec<_>>()),
                        format!("the ramp averaged over the sample times (`{channel}` was not recorded)"),
                    ),
                    _ => (profile.at(0.0).speed, "the ramp at t = 0 (no samples)".to_string()),
                };
                Some(ShaftSpeed {
                    body: body.into(),
                    hz: mean / (2.0 * PI),
                    note: Some(format!(
                        "the speed of `{body}` is a ramp from {:.0} to {:.0} rpm: the lines are marked at its mean speed over the record, {:.1} rpm, {source}",
                        rpm(from.value()),
                        rpm(to.value()),
                        rpm(mean)
                    )),
                })
            }
        }
    }

    /// The shaft speed: of the rotor node's body, else of a bearing's body, else the first.
    fn shaft_speed(&self, rotor: Option<&RotorNode>) -> Option<ShaftSpeed> {
        let bodies = rotor
            .map(|r| r.body.clone())
            .into_iter()
            .chain(self.info.bearings.iter().filter_map(|b| b.body.clone()))
            .chain(self.info.speeds.iter().map(|(n, _)| n.clone()));
        bodies.into_iter().find_map(|b| self.speed_of(&b))
    }

    fn expected_lines(&mut self, rotor: Option<&RotorNode>, speed: Option<&ShaftSpeed>) {
        let push = |r: &mut Self, label: String, f: f64, what: String, marked: bool| {
            r.line_rows.push(vec![
                esc(&label),
                format!("{f:.2}"),
                if marked { "yes".into() } else { "no".into() },
                text(&what),
            ]);
            if marked {
                r.markers.push(Marker::new(f, &label));
                r.lines.push(ExpectedLine { label, frequency_hz: f, what });
            }
        };
        match speed {
            Some(s) => {
                let rpm = s.hz * 60.0;
                let src = format!("shaft speed of `{}`, {rpm:.1} rpm", s.body);
                push(self, "1×".into(), s.hz, src.clone(), true);
                push(self, "2×".into(), 2.0 * s.hz, format!("twice the {src}"), true);
                if let Some(n) = &s.note {
                    self.line_notes.push(n.clone());
                }
            }
            None => self.line_notes.push(
                "no shaft speed is known (no `shaft` or `rigid_shaft` with a `speed` in the scene): no lines are marked".into(),
            ),
        }
        let info = self.info;
        let several = info.bearings.len() > 1;
        for b in &info.bearings {
            let s = b.body.as_deref().and_then(|body| self.speed_of(body)).or_else(|| speed.cloned());
            let Some(s) = s else {
                self.line_notes.push(format!("bearing `{}`: its shaft speed is unknown", b.name));
                continue;
            };
            // The bearing's own characteristic frequencies at its operating point at this speed
            // (the component's `operating_point`: operating contact angles, not the free one).
            let declared =
                info.loaded.as_ref().map(|l| l.operating_points(Some(2.0 * PI * s.hz), false, Some(&b.name)));
            let frequencies = match declared {
                Some(Ok(reports)) => reports.into_iter().flat_map(|r| r.frequencies).collect::<Vec<_>>(),
                Some(Err(e)) => {
                    self.line_notes.push(format!("bearing `{}`: no operating point ({e})", b.name));
                    continue;
                }
                None => continue,
            };
            let suffix = if several { format!(" {}", b.name) } else { String::new() };
            for f in frequencies {
                push(
                    self,
                    format!("{}{suffix}", f.label),
                    f.hz,
                    format!("bearing `{}`: {}", b.name, f.what),
                    f.mark,
                );
            }
        }
        match &info.loaded {
            Some(loaded) => {
                let omega = speed.map_or(0.0, |s| 2.0 * PI * s.hz);
                let body = rotor.map(|r| r.body.as_str());
                let rpm = omega * 30.0 / PI;
                match rotor_modes(loaded, omega, body) {
                    Ok(modes) => {
                        let split = modes.lateral.len() > 1;
                        for (i, m) in modes.lateral.iter().enumerate() {
                            let label = if split {
                                format!("1st lateral {}", whirl_short(m.whirl))
                            } else {
                                "1st lateral".into()
                            };
                            let pair = if split {
                                format!(", {} of the pair", if i == 0 { "lower" } else { "upper" })
                            } else {
                                String::new()
                            };
                            push(
                                self,
                                label,
                                m.frequency_hz,
                                format!(
                                    "first lateral mode (mode {}, {} whirl{pair}) of the modal analysis of the scene at {rpm:.1} rpm",
                                    m.rank,
                                    m.whirl.as_str()
                                ),
                                true,
                            );
                        }
                        match modes.bending {
                            Ok(b) => push(
                                self,
                                "1st bending".into(),
                                b.frequency_hz,
                                format!(
                                    "first bending mode (mode {}, {} whirl) of the modal analysis of the scene at {rpm:.1} rpm",
                                    b.rank,
                                    b.whirl.as_str(),
                                ),
                                true,
                            ),
                            Err(why) => self.line_notes.push(format!("no bending line: {why}")),
                        }
                    }
                    Err(why) => self.line_notes.push(format!("no lateral or bending line: {why}")),
                }
            }
            None => self.line_notes.push("no bending line: the scene could not be rebuilt".into()),
        }
    }

    fn facts_html(&self, summary: Option<&serde_json::Value>, speed: Option<&ShaftSpeed>) -> String {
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

    fn lines_html(&self, speed: Option<&ShaftSpeed>) -> String {
        let mut s = String::from("<h2 id=\"lines\">Expected spectral lines</h2>\n");
        if self.line_rows.is_empty() {
            s.push_str("<p class=\"absent\"><strong>Absent</strong>: no expected line is known.</p>\n");
        } else {
            s.push_str(&html::table(&["line", "frequency (Hz)", "marked", "how"], &self.line_rows));
        }
        let _ = speed;
        for n in &self.line_notes {
            let _ = writeln!(s, "<p class=\"note\">{}</p>", text(n));
        }
        s
    }

    /// Writes `charts` as `report/<stem>.png` (and SVGs) and returns the figure's HTML; a chart
    /// that cannot be drawn gives a note instead.
    fn figure(
        &mut self,
        stem: &str,
        charts: &[Chart],
        columns: usize,
        size: (u32, u32),
        caption: &str,
    ) -> (bool, String) {
        let file = format!("{stem}.png");
        let path = self.img_dir.join(&file);
        if let Err(e) = save_grid_png(&path, charts, columns, size.0, size.1) {
            return (
                false,
                format!(
                    "<p class=\"absent\">Could not draw {}: {}</p>\n",
                    esc(&file),
                    esc(&format!("{e:#}"))
                ),
            );
        }
        self.images.push(path);
        let mut svg_links = Vec::new();
        if self.svg {
            for (k, c) in charts.iter().enumerate() {
                let name =
                    if charts.len() == 1 { format!("{stem}.svg") } else { format!("{stem}-{}.svg", k + 1) };
                let p = self.img_dir.join(&name);
                match c.save_svg(&p, size.0, size.1) {
                    Ok(()) => {
                        svg_links.push(format!("<a href=\"{IMAGES}/{}\">{}</a>", esc(&name), esc(&name)));
                        self.svgs.push(p);
                    }
                    Err(e) => self.notes.push(format!("SVG {name} not written: {e:#}")),
                }
            }
        }
        let svg =
            if svg_links.is_empty() { String::new() } else { format!(" (SVG: {})", svg_links.join(", ")) };
        (
            true,
            format!(
                "<figure><img src=\"{IMAGES}/{}\" alt=\"{}\"><figcaption>{}{svg}</figcaption></figure>\n",
                esc(&file),
                esc(caption),
                text(caption)
            ),
        )
    }

    fn rotor_section(&mut self, rotor: Option<&RotorNode>) -> Section {
        let Some(node) = rotor else {
            return Section::absent(self.no_rotor());
        };
        let names = ["u_y", "u_z", "u_x"].map(|d| format!("{}.{d}", node.node));
        let ch: Vec<Option<Channel>> = names.iter().map(|n| self.channel(n)).collect();
        if ch.iter().all(Option::is_none) {
            return Section::absent(format!(
                "the run recorded none of `{}`, `{}`, `{}` ({}); add `{}` to `output.channels`",
                names[0], names[1], names[2], node.what, node.node
            ));
        }
        if self.time.len() < 2 {
            return Section::absent("the run holds fewer than two samples");
        }
        let mut s = Section { drawn: false, ..Section::default() };
        let _ =
            writeln!(s.html, "<p>{}: <code>{}</code>.</p>", text(&capitalise(&node.what)), esc(&node.node));
        s.html.push_str(&stats_table(&ch.iter().flatten().collect::<Vec<_>>()));
        if let (Some(y), Some(z)) = (&ch[0], &ch[1]) {
            let title = format!("orbit of {}, t = {}", node.node, span(&self.time));
            let (ok, h) = self.figure(
                "rotor_orbit",
                &[orbit_chart(&title, y, z)],
                1,
                (ORBIT, ORBIT),
                &format!("Orbit of `{}` (u_y, u_z), start and end marked.", node.node),
            );
            s.drawn |= ok;
            s.html.push_str(&h);
        } else {
            s.absent = Some("no orbit: u_y and u_z are not both recorded".into());
        }
        let traces: Vec<Chart> = ch.iter().flatten().map(|c| time_trace_chart(&self.time, c)).collect();
        let (ok, h) =
            self.figure("rotor_traces", &traces, 1, TRACE, &format!("Time traces of `{}`.", node.node));
        s.drawn |= ok;
        s.html.push_str(&h);
        s
    }

    /// Amplitude of the rotor node against the instantaneous speed, when the speed is a ramp
    /// (windows of 4 revolutions, [`raceway_core::analysis::runup`]); also `report/runup.csv`.
    fn run_up_section(&mut self, rotor: Option<&RotorNode>) -> Section {
        let Some(node) = rotor else {
            return Section::absent(self.no_rotor());
        };
        let profile = match self.info.speed_of(&node.body) {
            Some(p @ SpeedProfile::Ramp { .. }) => p,
            _ => {
                return Section::absent(format!(
                    "the speed of `{}` is not a ramp: give it `speed = {{ from = \"…\", to = \"…\", duration = \"…\" }}` for a run-up",
                    node.body
                ));
            }
        };
        let (Some(y), Some(z)) =
            (self.channel(&format!("{}.u_y", node.node)), self.channel(&format!("{}.u_z", node.node)))
        else {
            return Section::absent(format!("the run did not record `{0}.u_y` and `{0}.u_z`", node.node));
        };
        let speed = |t: f64| profile.at(t).speed;
        let opts = RunUpOptions::default();
        let orbit = run_up(&self.time, &[&y.values, &z.values], speed, opts);
        let py = run_up(&self.time, &[&y.values], speed, opts);
        let pz = run_up(&self.time, &[&z.values], speed, opts);
        let (Some(top), Some(ty), Some(tz)) = (runup::peak(&orbit), runup::peak(&py), runup::peak(&pz))
        else {
            return Section::absent("the record is shorter than one window of 4 revolutions");
        };
        let rpm = |w: f64| w * 30.0 / PI;
        let (scale, unit) = display_unit(&y.unit, orbit.iter().map(|p| &p.amplitude));
        let xs = |p: &[RunUpPoint]| p.iter().map(|q| rpm(q.speed)).collect::<Vec<_>>();
        let ys = |p: &[RunUpPoint]| p.iter().map(|q| q.amplitude * scale).collect::<Vec<_>>();
        let chart = Chart::new(
            &format!("run-up of {}: amplitude against shaft speed", node.node),
            "shaft speed (rpm)",
            &format!("amplitude ({unit})"),
        )
        .line("orbit radius", xs(&orbit), ys(&orbit))
        .dashed("u_y half peak-to-peak", xs(&py), ys(&py))
        .dashed("u_z half peak-to-peak", xs(&pz), ys(&pz))
        .vline(rpm(top.speed), &format!("peak {:.0} rpm", rpm(top.speed)));
        let mut s = Section::default();
        let _ = writeln!(
            s.html,
            "<p>Peak orbit radius <strong>{:.4} {unit}</strong> at <strong>{:.0} rpm</strong>; u_y peaks at {:.4} {unit} ({:.0} rpm), u_z at {:.4} {unit} ({:.0} rpm). Windows of {} revolutions; in a run-up the peak lags the steady critical speed by more the faster the ramp.</p>",
            top.amplitude * scale,
            rpm(top.speed),
            ty.amplitude * scale,
            rpm(ty.speed),
            tz.amplitude * scale,
            rpm(tz.speed),
            opts.revolutions
        );
        let (ok, h) = self.figure(
            "runup",
            &[chart],
            1,
            SPECTRUM,
            &format!("Amplitude of `{}` against the instantaneous shaft speed of the ramp.", node.node),
        );
        s.drawn = ok;
        s.html.push_str(&h);
        let mut csv = String::from("speed_rpm,time_s,orbit_radius_m,u_y_amplitude_m,u_z_amplitude_m\n");
        for ((o, a), b) in orbit.iter().zip(&py).zip(&pz) {
            let _ =
                writeln!(csv, "{},{},{},{},{}", rpm(o.speed), o.time, o.amplitude, a.amplitude, b.amplitude);
        }
        let path = self.img_dir.join("runup.csv");
        match std::fs::write(&path, csv) {
            Ok(()) => {
                let _ = writeln!(
                    s.html,
                    "<p class=\"note\">Data: <a href=\"{IMAGES}/runup.csv\">runup.csv</a>.</p>"
                );
            }
            Err(e) => self.notes.push(format!("cannot write {}: {e}", path.display())),
        }
        self.run_up_peak = Some(RunUpPeak {
            node: node.node.clone(),
            speed_rpm: rpm(top.speed),
            amplitude: top.amplitude,
            amplitude_y: ty.amplitude,
            amplitude_z: tz.amplitude,
        });
        s
    }

    fn no_rotor(&self) -> String {
        if self.info.loaded.is_none() {
            "the scene is unknown, so is its rotor node".into()
        } else {
            "the scene has no `shaft` or `rigid_shaft` component".into()
        }
    }

    /// A spectrum figure of `channels` with the expected lines and a table of peaks.
    fn spectrum_figure(&mut self, stem: &str, title: &str, channels: &[&Channel], caption: &str) -> Section {
        let Some(rate) = self.rate else {
            return Section::absent("the run holds fewer than two samples");
        };
        if self.time.len() < MIN_SPECTRUM_SAMPLES {
            return Section::absent(format!(
                "the run holds {} samples, too few for a spectrum (at least {MIN_SPECTRUM_SAMPLES})",
                self.time.len()
            ));
        }
        let top = self.markers.iter().map(|m| m.frequency).filter(|f| f.is_finite()).fold(0.0, f64::max);
        let df = rate / self.time.len() as f64;
        let f_max = (top > 0.0).then(|| (2.5 * top).max(20.0 * df));
        let sc: SpectrumChart = match spectrum_chart(title, rate, channels, &self.markers, f_max) {
            Ok(c) => c,
            Err(e) => return Section::absent(format!("no spectrum: {e}")),
        };
        let (ok, mut h) = self.figure(stem, std::slice::from_ref(&sc.chart), 1, SPECTRUM, caption);
        let _ = writeln!(
            h,
            "<p class=\"note\">Hann window, mean removed, {} samples at {}: bins of {:.2} Hz; lines closer than about 3 bins are not resolved.</p>",
            self.time.len(),
            fmt_rate(rate),
            sc.resolution
        );
        h.push_str(&self.peaks_table(channels, &sc));
        Section { drawn: ok, html: h, absent: None }
    }

    fn peaks_table(&self, channels: &[&Channel], sc: &SpectrumChart) -> String {
        let mut rows = Vec::new();
        for (c, s) in channels.iter().zip(&sc.spectra) {
            let (k, unit) = display_unit(&c.unit, &s.amplitudes);
            for p in peaks(s, PEAKS, sc.resolution, sc.f_max) {
                let near = self
                    .markers
                    .iter()
                    .min_by(|a, b| {
                        (a.frequency - p.frequency).abs().total_cmp(&(b.frequency - p.frequency).abs())
                    })
                    .map(|m| {
                        format!(
                            "{} ({:+.2} bins)",
                            esc(&m.label),
                            (p.frequency - m.frequency) / sc.resolution
                        )
                    })
                    .unwrap_or_default();
                rows.push(vec![
                    format!("<code>{}</code>", esc(&c.name)),
                    format!("{:.2}", p.frequency),
                    format!("{:.4} {}", p.amplitude * k, esc(&unit)),
                    near,
                ]);
            }
        }
        if rows.is_empty() {
            return String::new();
        }
        format!(
            "<details><summary>Largest peaks</summary>\n{}</details>\n",
            html::table(&["channel", "frequency (Hz)", "amplitude", "nearest marked line"], &rows)
        )
    }

    fn lateral_spectrum(&mut self, rotor: Option<&RotorNode>) -> Section {
        let Some(node) = rotor else {
            return Section::absent(self.no_rotor());
        };
        let ch: Vec<Channel> =
            ["u_y", "u_z"].iter().filter_map(|d| self.channel(&format!("{}.{d}", node.node))).collect();
        if ch.is_empty() {
            return Section::absent(format!("the run recorded neither `{0}.u_y` nor `{0}.u_z`", node.node));
        }
        let refs: Vec<&Channel> = ch.iter().collect();
        let title = format!("spectrum of the lateral displacement of {}", node.node);
        self.spectrum_figure(
            "spectrum_lateral",
            &title,
            &refs,
            &format!(
                "Amplitude spectrum of the lateral displacement of `{}`, expected lines marked.",
                node.node
            ),
        )
    }

    fn axial_spectrum(&mut self, rotor: Option<&RotorNode>) -> Section {
        let Some(node) = rotor else {
            return Section::absent(self.no_rotor());
        };
        let name = format!("{}.u_x", node.node);
        let Some(c) = self.channel(&name) else {
            return Section::absent(format!("the run did not record `{name}`"));
        };
        let title = format!("spectrum of the axial displacement of {}", node.node);
        self.spectrum_figure(
            "spectrum_axial",
            &title,
            &[&c],
            &format!("Amplitude spectrum of `{name}`, expected lines marked."),
        )
    }

    /// Names of the bearings: the scene's, then any whose channels the run recorded.
    fn bearing_names(&self) -> Vec<String> {
        let mut names: Vec<String> = self.info.bearings.iter().map(|b| b.name.clone()).collect();
        for c in self.run.columns() {
            for tail in [
                ".inner_race.ball0.contact_angle",
                ".outer_race.ball0.contact_angle",
                ".land.cage_speed",
                ".outer_race.force.y",
            ] {
                if let Some(b) = c.name.strip_suffix(tail)
                    && !names.iter().any(|n| n == b)
                {
                    names.push(b.to_string());
                }
            }
        }
        names
    }

    fn bearing(&self, name: &str) -> Option<&Bearing> {
        self.info.bearings.iter().find(|b| b.name == name)
    }

    fn bearing_force_spectrum(&mut self) -> Section {
        let names = self.bearing_names();
        if names.is_empty() {
            return Section::absent("the scene has no ball bearing");
        }
        let mut s = Section::default();
        let mut missing = Vec::new();
        for b in &names {
            let (name, what) = if self.has(&format!("{b}.outer_race.force.y")) {
                (format!("{b}.outer_race.force.y"), "outer-race force")
            } else if self.has(&format!("{b}.force.y")) {
                (format!("{b}.force.y"), "force of the spring bearing on its node")
            } else {
                let dynamic = self.bearing(b).is_none_or(|g| g.dynamic);
                missing.push(if dynamic {
                    format!("`{b}.outer_race.force.y`")
                } else {
                    format!("`{b}.force.y`")
                });
                continue;
            };
            let c = self.channel(&name).expect("recorded");
            let title = format!("spectrum of {name}");
            let sub = self.spectrum_figure(&format!("spectrum_force_{}", file_stem(b)), &title, &[&c], &format!("Amplitude spectrum of `{name}` ({what} of bearing `{b}`, y component), expected lines marked."));
            let _ = writeln!(s.html, "<h3>Bearing <code>{}</code></h3>", esc(b));
            if !sub.drawn {
                let _ = writeln!(
                    s.html,
                    "<p class=\"absent\">{}</p>",
                    text(sub.absent.as_deref().unwrap_or("not drawn"))
                );
            }
            s.html.push_str(&sub.html);
            s.drawn |= sub.drawn;
        }
        if !missing.is_empty() {
            let why = format!("the run did not record {}", missing.join(", "));
            s.missing(why);
        }
        s
    }

    /// The scene's dynamic bearings, or the absent section saying why there are none to draw
    /// (`what` says what "dynamic" means for the section).
    fn dynamic_bearings(&self, what: &str) -> Result<Vec<String>, Section> {
        let names = self.bearing_names();
        let dynamic: Vec<String> =
            names.iter().filter(|b| self.bearing(b).is_none_or(|g| g.dynamic)).cloned().collect();
        if dynamic.is_empty() {
            return Err(Section::absent(if names.is_empty() {
                "the scene has no ball bearing".to_string()
            } else {
                format!("no dynamic bearing ({what}): {} modelled as springs", quoted(&names))
            }));
        }
        if self.time.len() < 2 {
            return Err(Section::absent("the run holds fewer than two samples"));
        }
        Ok(dynamic)
    }

    fn balls_section(&mut self) -> Section {
        let dynamic = match self.dynamic_bearings("balls and cage as bodies") {
            Ok(d) => d,
            Err(absent) => return absent,
        };
        let mut s = Section::default();
        let mut missing = Vec::new();
        for b in &dynamic {
            let races: Vec<(&str, Vec<Channel>, Vec<Channel>)> = ["inner", "outer"]
                .iter()
                .map(|race| {
                    let balls = |sig: &str| -> Vec<Channel> {
                        (0..).map_while(|j| self.channel(&format!("{b}.{race}_race.ball{j}.{sig}"))).collect()
                    };
                    (*race, balls("contact_angle"), balls("slip_speed"))
                })
                .collect();
            if races.iter().all(|(_, a, v)| a.is_empty() && v.is_empty()) {
                missing.push(format!("`{b}.inner_race`, `{b}.outer_race`"));
                continue;
            }
            let t_ms: Vec<f64> = self.time.iter().map(|t| t * 1e3).collect();
            let colours = [[31, 119, 180], [255, 127, 14]];
            let mut angle = Chart::new(&format!("{b}: contact angles"), "time (ms)", "contact angle (deg)");
            let mut mean_angles = Vec::new();
            for ((race, a, _), col) in races.iter().zip(colours) {
                if a.is_empty() {
                    continue;
                }
                let deg = |c: &Channel| c.values.iter().map(|v| v.to_degrees()).collect::<Vec<_>>();
                angle = angle
                    .series(Series::line(&format!("{race}, ball 0"), t_ms.clone(), deg(&a[0])).color(col));
                if a.len() > 1 {
                    let (lo, hi) = envelope(a);
                    let lo: Vec<f64> = lo.iter().map(|v| v.to_degrees()).collect();
                    let hi: Vec<f64> = hi.iter().map(|v| v.to_degrees()).collect();
                    angle = angle
                        .series(
                            Series::dashed(
                                &format!("{race}, min…max of {} balls", a.len()),
                                t_ms.clone(),
                                lo,
                            )
                            .color(col),
                        )
                        .series(Series::dashed("", t_ms.clone(), hi).color(col));
                }
                let all: Vec<f64> = a.iter().flat_map(|c| c.values.iter().copied()).collect();
                mean_angles.push(format!("{race} {:.2}°", mean(&all).to_degrees()));
            }
            let mut slip_all: Vec<f64> = Vec::new();
            for (_, _, v) in &races {
                slip_all.extend(v.iter().flat_map(|c| c.values.iter().copied()));
            }
            let (k, unit) = display_unit("m/s", &slip_all);
            let mut slip = Chart::new(
                &format!("{b}: sliding (slip) speed at the contact centre"),
                "time (ms)",
                &format!("slip speed ({unit})"),
            );
            for ((race, _, v), col) in races.iter().zip(colours) {
                if v.is_empty() {
                    continue;
                }
                let scale = |x: &[f64]| x.iter().map(|a| a * k).collect::<Vec<_>>();
                slip = slip.series(
                    Series::line(&format!("{race}, ball 0"), t_ms.clone(), scale(&v[0].values)).color(col),
                );
                if v.len() > 1 {
                    let (lo, hi) = envelope(v);
                    slip = slip
                        .series(
                            Series::dashed(
                                &format!("{race}, min…max of {} balls", v.len()),
                                t_ms.clone(),
                                scale(&lo),
                            )
                            .color(col),
                        )
                        .series(Series::dashed("", t_ms.clone(), scale(&hi)).color(col));
                }
            }
            let charts: Vec<Chart> = [angle, slip].into_iter().filter(|c| !c.series.is_empty()).collect();
            let alpha0 = self
                .bearing(b)
                .map(|g| {
                    format!(" Free contact angle α0 = {:.2}°.", g.geometry.free_contact_angle.to_degrees())
                })
                .unwrap_or_default();
            let caption = format!(
                "Bearing `{b}`: contact angles (inner and outer race) and slip speeds of ball 0, dashed: the envelope over the balls. Mean contact angle over balls and time: {}.{alpha0}",
                mean_angles.join(", ")
            );
            let _ = writeln!(s.html, "<h3>Bearing <code>{}</code></h3>", esc(b));
            let (ok, h) = self.figure(&format!("balls_{}", file_stem(b)), &charts, 1, (1100, 380), &caption);
            s.drawn |= ok;
            s.html.push_str(&h);
            let ball0: Vec<&Channel> =
                races.iter().flat_map(|(_, a, v)| a.first().into_iter().chain(v.first())).collect();
            s.html.push_str(&stats_table(&ball0));
        }
        if !missing.is_empty() {
            let why = format!(
                "the run did not record the race signals {} (`…ball<j>.contact_angle`, `…slip_speed`)",
                missing.join("; ")
            );
            s.missing(why);
        }
        s
    }

    fn cage_section(&mut self) -> Section {
        let dynamic = match self.dynamic_bearings("with a cage body") {
            Ok(d) => d,
            Err(absent) => return absent,
        };
        let mut s = Section::default();
        let mut missing = Vec::new();
        for b in &dynamic {
            let cy = self.channel(&format!("{b}.land.cage_centre.y"));
            let cz = self.channel(&format!("{b}.land.cage_centre.z"));
            let speed = self.channel(&format!("{b}.land.cage_speed"));
            if cy.is_none() && cz.is_none() && speed.is_none() {
                missing.push(format!("`{b}.land`"));
                continue;
            }
            let mut charts = Vec::new();
            let mut notes = Vec::new();
            if let (Some(y), Some(z)) = (&cy, &cz) {
                charts.push(orbit_chart(&format!("{b}: cage centre, t = {}", span(&self.time)), y, z));
                if let Some(c) = self.bearing(b).and_then(|g| g.geometry.cage) {
                    let r_max = y.values.iter().zip(&z.values).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
                    notes.push(format!(
                        "largest excursion of the cage centre {:.1} µm; radial guide clearance {:.1} µm",
                        r_max * 1e6,
                        c.guide_clearance * 0.5e6
                    ));
                }
            }
            if let Some(w) = &speed {
                let (m, rms) = metrics::cage_speed_stats(&w.values);
                let t_ms: Vec<f64> = self.time.iter().map(|t| t * 1e3).collect();
                let dev: Vec<f64> = w.values.iter().map(|v| v - m).collect();
                charts.push(
                    Chart::new(
                        &format!("{b}: cage speed − mean ({m:.1} rad/s)"),
                        "time (ms)",
                        "cage speed − mean (rad/s)",
                    )
                    .series(Series::line("", t_ms, dev.clone()))
                    .hline(0.0, ""),
                );
                let mut n = format!("mean cage speed {m:.2} rad/s, RMS fluctuation {rms:.3} rad/s");
                let expected = self.bearing(b).and_then(|g| {
                    let sp = g.body.as_deref().and_then(|body| self.speed_of(body))?;
                    Some(2.0 * PI * g.geometry.frequencies(sp.hz, g.geometry.free_contact_angle).cage)
                });
                if let Some(e) = expected {
                    let _ = write!(n, "; kinematic at α0: {e:.2} rad/s (the mean is {:.4} of it)", m / e);
                }
                notes.push(n);
            }
            if let Some(e) = self.channel(&format!("{b}.land.eccentricity_ratio")) {
                let max = e.values.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
                notes.push(format!("largest land eccentricity ratio {max:.3}"));
            }
            let _ = writeln!(s.html, "<h3>Bearing <code>{}</code></h3>", esc(b));
            let caption = format!(
                "Bearing `{b}`: orbit of the cage centre and cage speed minus its mean. {}.",
                capitalise(&notes.join("; "))
            );
            let (ok, h) = self.figure(
                &format!("cage_{}", file_stem(b)),
                &charts,
                charts.len().max(1),
                (ORBIT, ORBIT),
                &caption,
            );
            s.drawn |= ok;
            s.html.push_str(&h);
        }
        if !missing.is_empty() {
            let why = format!(
                "the run did not record the cage-land signals {} (`cage_centre.y`, `cage_centre.z`, `cage_speed`)",
                missing.join(", ")
            );
            s.missing(why);
        }
        s
    }
}

/// Min and max over channels, sample by sample (NaN samples skipped).
/// `bw`, `fw` or the whirl's name, for short labels.
fn whirl_short(w: raceway_core::analysis::Whirl) -> &'static str {
    match w {
        raceway_core::analysis::Whirl::Forward => "fw",
        raceway_core::analysis::Whirl::Backward => "bw",
        other => other.as_str(),
    }
}

fn envelope(ch: &[Channel]) -> (Vec<f64>, Vec<f64>) {
    let n = ch.iter().map(|c| c.values.len()).min().unwrap_or(0);
    let mut lo = vec![f64::NAN; n];
    let mut hi = vec![f64::NAN; n];
    for c in ch {
        for (i, &v) in c.values.iter().take(n).enumerate() {
            if v.is_finite() {
                lo[i] = if lo[i].is_nan() { v } else { lo[i].min(v) };
                hi[i] = if hi[i].is_nan() { v } else { hi[i].max(v) };
            }
        }
    }
    (lo, hi)
}

/// Mean of the finite values (NaN if none).
fn mean(v: &[f64]) -> f64 {
    let f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    f.iter().sum::<f64>() / f.len() as f64
}

/// Mean, min, max and peak-to-peak of channels, in units that suit them.
fn stats_table(ch: &[&Channel]) -> String {
    let rows: Vec<Vec<String>> = ch
        .iter()
        .map(|c| {
            let (k, unit) = display_unit(&c.unit, &c.values);
            let finite: Vec<f64> = c.values.iter().copied().filter(|v| v.is_finite()).collect();
            let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            vec![
                format!("<code>{}</code>", esc(&c.name)),
                format!("{:.4}", mean(&finite) * k),
                format!("{:.4}", lo * k),
                format!("{:.4}", hi * k),
                format!("{:.4}", (hi - lo) * k),
                esc(&unit),
            ]
        })
        .collect();
    html::table(&["channel", "mean", "min", "max", "peak to peak", "unit"], &rows)
}

/// A file-name-safe version of a component name.
fn file_stem(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect()
}

fn quoted(names: &[String]) -> String {
    names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
}

fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().collect::<String>() + c.as_str()).unwrap_or_default()
}

/// A time in s or ms.
fn fmt_time(t: f64) -> String {
    if t.abs() < 1.0 { format!("{} ms", trim(t * 1e3)) } else { format!("{} s", trim(t)) }
}

fn fmt_rate(r: f64) -> String {
    if r >= 1e3 { format!("{} kHz", trim(r / 1e3)) } else { format!("{} Hz", trim(r)) }
}

/// Up to 4 decimals, trailing zeros dropped.
fn trim(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// `a … b ms` of the sample times.
fn span(time: &[f64]) -> String {
    match (time.first(), time.last()) {
        (Some(a), Some(b)) => format!("{} … {} ms", trim(a * 1e3), trim(b * 1e3)),
        _ => "(no samples)".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn helpers() {
        assert_eq!(fmt_time(0.002), "2 ms");
        assert_eq!(fmt_time(1.5), "1.5 s");
        assert_eq!(fmt_rate(20_000.0), "20 kHz");
        assert_eq!(file_stem("left/1"), "left_1");
        let c = |v: Vec<f64>| Channel { name: "a".into(), unit: "m".into(), values: v };
        let (lo, hi) = envelope(&[c(vec![1.0, f64::NAN, 3.0]), c(vec![2.0, 5.0, -1.0])]);
        assert_eq!(lo, vec![1.0, 5.0, -1.0]);
        assert_eq!(hi, vec![2.0, 5.0, 3.0]);
        assert_eq!(html::text("a `b<c` d"), "a <code>b&lt;c</code> d");
    }
}
