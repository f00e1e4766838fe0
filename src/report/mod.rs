//! `raceway report DIR`: one self-contained HTML page of a run directory with its plots.
//!
//! [`write_report`] reads the run (`channels.npy`, `index.json`, `summary.json`), loads the
//! scene it ran (`scene.toml`, after every override) and what its components declared
//! (`model.json`: signal groups and report sections, [`raceway_core::model::Declarations`]),
//! and writes `DIR/report.html` with PNG images in `DIR/report/`, referenced by relative path.
//! The page holds a table of run facts, the expected spectral lines, and for whatever channels
//! the run recorded:
//!
//! - the report's own sections (`rotor.rs`): the orbit (u_y, u_z) and time traces (u_y, u_z,
//!   u_x) of the disk node of a `shaft` with `disks` (`rotor.n5`), else of a `rigid_shaft`'s
//!   node (`shaft.n0`), else of a shaft's mid-span node; the run-up of a ramp; the spectra
//!   (Hann, mean removed) of its lateral and axial displacement;
//! - every section a component declared (`declared.rs`), drawn from generic kinds (time traces
//!   of a group with its envelope, statistics, an orbit, a deviation from the mean, a spectrum):
//!   for the ball bearing, the spectrum of its force on the shaft, its balls' contact angles and
//!   slip speeds, its cage's orbit and speed. A section several components declare is one
//!   section with a sub-heading per component.
//!
//! Every spectrum marks the expected lines (`lines.rs`): 1× and 2× the shaft speed, each
//! component's characteristic frequencies at its operating point
//! (`Component::operating_point`: for the ball bearing f_c, f_VC = Z f_c and BPFI at the
//! operating contact angles, f_VC marked), and the first lateral pair and first bending mode
//! of a modal analysis of the scene at the shaft speed when the analysis accepts it.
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

mod declared;
mod facts;
mod format;
mod html;
mod lines;
pub mod metrics;
mod results;
mod rotor;
pub mod scene;
pub mod sweep;
mod sweep_results;

use crate::plot::run_data::{Channel, RunData};
use crate::plot::spectrum_chart::Marker;
use crate::plot::{Chart, save_grid_png};
use anyhow::{Context as _, Result};
use html::{Block, Style, esc, text};
use scene::SceneInfo;
use serde::Serialize;
use std::collections::BTreeMap;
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
    // the report's own sections (the rotor), then every section the components declared
    let own = [
        ("rotor", "Rotor orbit and time traces"),
        ("run-up", "Run-up: amplitude against speed"),
        ("lateral-spectrum", "Spectrum of the lateral displacement"),
        ("axial-spectrum", "Axial spectrum"),
    ];
    let mut drawn: Vec<(String, String, Section)> = Vec::new();
    for (id, title) in own {
        let s = match id {
            "rotor" => r.rotor_section(rotor.as_ref()),
            "run-up" => r.run_up_section(rotor.as_ref()),
            "lateral-spectrum" => r.lateral_spectrum(rotor.as_ref()),
            _ => r.axial_spectrum(rotor.as_ref()),
        };
        drawn.push((id.into(), title.into(), s));
    }
    drawn.extend(r.declared_sections());
    for (id, title, s) in drawn {
        let mut status = SectionStatus { id: id.clone(), title: title.clone(), drawn: s.drawn, note: None };
        let _ = writeln!(body, "<h2 id=\"{}\">{}</h2>", esc(&id), esc(&title));
        if !s.drawn {
            let why = s.absent.clone().unwrap_or_else(|| "nothing to draw".into());
            let _ = writeln!(body, "<p class=\"absent\"><strong>Absent</strong>: {}</p>", text(&why));
            status.note = Some(why);
        } else if let Some(n) = &s.absent {
            status.note = Some(n.clone());
        }
        body.push_str(&html::render(&s.blocks));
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

/// What a section produced: its content as data ([`html::Block`]), rendered by the page.
#[derive(Default)]
struct Section {
    drawn: bool,
    blocks: Vec<Block>,
    /// Why it is absent, or (when drawn) what was left out.
    absent: Option<String>,
}

impl Section {
    fn absent(why: impl Into<String>) -> Self {
        Section { drawn: false, blocks: Vec::new(), absent: Some(why.into()) }
    }

    /// What the run did not record: a note under the plots drawn, or why nothing was.
    fn missing(&mut self, why: String) {
        if self.drawn {
            self.blocks.push(Block::Text(Style::Absent, why.clone()));
        }
        self.absent = Some(why);
    }
}

pub(crate) struct Report<'a> {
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
    /// What the components derive from the run, computed when a section first asks.
    results: std::cell::OnceCell<crate::sweep::results::RunResults>,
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
            results: std::cell::OnceCell::new(),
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

    /// Writes `charts` as `report/<stem>.png` (and SVGs) and returns the figure; a chart that
    /// cannot be drawn gives a note instead.
    pub(super) fn figure(
        &mut self,
        stem: &str,
        charts: &[Chart],
        columns: usize,
        size: (u32, u32),
        caption: &str,
    ) -> (bool, Block) {
        let file = format!("{stem}.png");
        let path = self.img_dir.join(&file);
        if let Err(e) = save_grid_png(&path, charts, columns, size.0, size.1) {
            return (false, Block::Text(Style::Absent, format!("Could not draw `{file}`: {e:#}")));
        }
        self.images.push(path);
        let mut svgs = Vec::new();
        if self.svg {
            for (k, c) in charts.iter().enumerate() {
                let name =
                    if charts.len() == 1 { format!("{stem}.svg") } else { format!("{stem}-{}.svg", k + 1) };
                let p = self.img_dir.join(&name);
                match c.save_svg(&p, size.0, size.1) {
                    Ok(()) => {
                        svgs.push(format!("{IMAGES}/{name}"));
                        self.svgs.push(p);
                    }
                    Err(e) => self.notes.push(format!("SVG {name} not written: {e:#}")),
                }
            }
        }
        (true, Block::Figure { src: format!("{IMAGES}/{file}"), caption: caption.to_string(), svgs })
    }
}
