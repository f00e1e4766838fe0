//! The report sections the components declared ([`raceway_core::model::SectionDecl`]), drawn
//! from their generic kinds: nothing here names a plugin or a channel. A section several
//! components declare is one section, in the order of its first declaration, with a
//! sub-heading per component; each component's panels make one figure (square panels side by
//! side when the section holds an orbit, wide ones stacked otherwise), spectra their own.

use super::format::{capitalise, envelope, file_stem, mean, span, stats_table};
use super::html::{Block, Style};
use super::{ORBIT, Report, Section};
use crate::plot::channels::{display_unit, orbit_chart};
use crate::plot::run_data::Channel;
use crate::plot::{Chart, Series};
use raceway_core::model::{Declarations, SectionDecl, SectionItem, SignalGroup};
use std::f64::consts::PI;
use std::fmt::Write as _;

/// Size of a wide panel (pixels).
const WIDE: (u32, u32) = (1100, 380);
/// Colours of the groups of one panel, in order.
const COLOURS: [[u8; 3]; 4] = [[31, 119, 180], [255, 127, 14], [44, 160, 44], [214, 39, 40]];

/// What a component's part of a section drew and measured.
#[derive(Default)]
struct Part {
    charts: Vec<Chart>,
    notes: Vec<String>,
    /// Channels (first members) for the statistics table.
    stats: Vec<Channel>,
    /// Groups the run recorded no member of.
    missing: Vec<String>,
    /// Tables of the component's run results, under the figure.
    tables: Vec<Block>,
    has_orbit: bool,
}

impl Report<'_> {
    /// Every declared section: (anchor, heading, what was drawn).
    pub(super) fn declared_sections(&mut self) -> Vec<(String, String, Section)> {
        let declarations = self.info.declarations.clone();
        let mut order: Vec<(String, String)> = Vec::new();
        for d in &declarations {
            for s in &d.sections {
                if !order.iter().any(|(id, _)| *id == s.id) {
                    order.push((s.id.clone(), s.title.clone()));
                }
            }
        }
        let mut out = Vec::new();
        for (id, title) in order {
            let mut section = Section::default();
            let mut missing = Vec::new();
            for d in &declarations {
                for decl in d.sections.iter().filter(|s| s.id == id) {
                    if self.time.len() < 2 {
                        section.absent = Some("the run holds fewer than two samples".into());
                        continue;
                    }
                    section.blocks.push(Block::Heading(format!(
                        "`{}` ({})",
                        d.name,
                        d.kind.replace('_', " ")
                    )));
                    let (drawn, blocks, absent) = self.declared_part(d, decl);
                    section.drawn |= drawn;
                    section.blocks.extend(blocks);
                    missing.extend(absent);
                }
            }
            if !missing.is_empty() {
                section.missing(format!("the run did not record {}", missing.join(", ")));
            }
            out.push((id, title, section));
        }
        out
    }

    /// The channels of `group` the run recorded, in member order.
    fn members(&self, group: &SignalGroup) -> Vec<Channel> {
        group.channels.iter().filter_map(|c| self.channel(c)).collect()
    }

    /// One component's part of a section: whether anything was drawn, its content, and the
    /// groups it lacked (`` `left.guide.speed` ``, ...).
    fn declared_part(&mut self, d: &Declarations, decl: &SectionDecl) -> (bool, Vec<Block>, Vec<String>) {
        let mut part = Part::default();
        let mut blocks = Vec::new();
        let mut drawn = false;
        let group = |id: &str| d.group(id);
        for item in &decl.items {
            match item {
                SectionItem::Traces { title, y_label, groups, envelope, mean_in_caption } => {
                    let gs: Vec<&SignalGroup> = groups.iter().filter_map(|g| group(g)).collect();
                    self.traces(&mut part, d, title, y_label, &gs, *envelope, *mean_in_caption);
                }
                SectionItem::Orbit { title, y, z, limit } => {
                    let (Some(gy), Some(gz)) = (group(y), group(z)) else { continue };
                    let (cy, cz) = (self.members(gy).into_iter().next(), self.members(gz).into_iter().next());
                    let (Some(cy), Some(cz)) = (cy, cz) else {
                        part.missing.extend([gy, gz].iter().map(|g| missing_of(g)));
                        continue;
                    };
                    part.charts.push(orbit_chart(
                        &format!("{}: {title}, t = {}", d.name, span(&self.time)),
                        &cy,
                        &cz,
                    ));
                    part.has_orbit = true;
                    let r_max =
                        cy.values.iter().zip(&cz.values).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
                    let mut n = format!("largest excursion of the {title} {:.1} µm", r_max * 1e6);
                    if let Some(l) = limit {
                        let _ = write!(n, "; {} {:.1} µm", l.label, l.radius * 1e6);
                    }
                    part.notes.push(n);
                }
                SectionItem::Deviation { title, group: g, reference } => {
                    let Some(g) = group(g) else { continue };
                    let Some(c) = self.members(g).into_iter().next() else {
                        part.missing.push(missing_of(g));
                        continue;
                    };
                    let (m, rms) = super::metrics::mean_and_fluctuation(&c.values);
                    let t_ms: Vec<f64> = self.time.iter().map(|t| t * 1e3).collect();
                    let dev: Vec<f64> = c.values.iter().map(|v| v - m).collect();
                    let unit = &g.unit;
                    part.charts.push(
                        Chart::new(
                            &format!("{}: {title} − mean ({m:.1} {unit})", d.name),
                            "time (ms)",
                            &format!("{title} − mean ({unit})"),
                        )
                        .series(Series::line("", t_ms, dev))
                        .hline(0.0, ""),
                    );
                    let mut n = format!("mean {} {m:.2} {unit}, RMS fluctuation {rms:.3} {unit}", g.label);
                    if let Some(r) = reference
                        && let Some(sp) = d.body.as_deref().and_then(|b| self.speed_of(b))
                    {
                        let e = r.per_shaft_speed * 2.0 * PI * sp.hz;
                        let _ = write!(n, "; {}: {e:.2} {unit} (the mean is {:.4} of it)", r.label, m / e);
                    }
                    part.notes.push(n);
                }
                SectionItem::Largest { group: g } => {
                    let Some(g) = group(g) else { continue };
                    let all: Vec<f64> = self.members(g).iter().flat_map(|c| c.values.clone()).collect();
                    if !all.is_empty() {
                        let max = all.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
                        part.notes.push(format!("largest {} {max:.3}", g.label));
                    }
                }
                SectionItem::Stats { groups } => {
                    for g in groups.iter().filter_map(|g| group(g)) {
                        part.stats.extend(self.members(g).into_iter().next());
                    }
                }
                SectionItem::Results { .. } | SectionItem::ResultCurve { .. } => {
                    match self.result_item(d, item) {
                        Ok(super::results::Drawn::Chart(c)) => part.charts.push(c),
                        Ok(super::results::Drawn::Block(b)) => part.tables.push(b),
                        Err(why) => blocks.push(Block::Text(Style::Absent, why)),
                    }
                }
                SectionItem::Spectrum { group: g } => {
                    let Some(g) = group(g) else { continue };
                    let members = self.members(g);
                    if members.is_empty() {
                        part.missing.push(missing_of(g));
                        continue;
                    }
                    for c in &members {
                        let stem = format!("spectrum_{}", file_stem(&c.name));
                        let caption = format!(
                            "Amplitude spectrum of `{}` ({} of `{}`), expected lines marked.",
                            c.name, decl.caption, d.name
                        );
                        let sub =
                            self.spectrum_figure(&stem, &format!("spectrum of {}", c.name), &[c], &caption);
                        if !sub.drawn {
                            let why = sub.absent.as_deref().unwrap_or("not drawn");
                            blocks.push(Block::Text(Style::Absent, why.to_string()));
                        }
                        drawn |= sub.drawn;
                        blocks.extend(sub.blocks);
                    }
                }
            }
        }
        if !part.charts.is_empty() {
            let mut caption = format!("`{}`: {}", d.name, decl.caption);
            if !part.notes.is_empty() {
                let _ = write!(caption, " {}.", capitalise(&part.notes.join("; ")));
            }
            let (columns, size) =
                if part.has_orbit { (part.charts.len(), (ORBIT, ORBIT)) } else { (1, WIDE) };
            let stem = format!("{}_{}", file_stem(&decl.id), file_stem(&d.name));
            let (ok, h) = self.figure(&stem, &part.charts, columns, size, &caption);
            drawn |= ok;
            blocks.push(h);
        } else if !part.notes.is_empty() {
            blocks.push(Block::Text(Style::Plain, format!("{}.", capitalise(&part.notes.join("; ")))));
        }
        if !part.stats.is_empty() {
            blocks.push(stats_table(&part.stats.iter().collect::<Vec<_>>()));
        }
        blocks.append(&mut part.tables);
        (drawn, blocks, part.missing)
    }

    /// A panel of the first member of each group against time, with the envelope over the
    /// members; angles in degrees.
    #[allow(clippy::too_many_arguments)]
    fn traces(
        &self,
        part: &mut Part,
        d: &Declarations,
        title: &str,
        y_label: &str,
        groups: &[&SignalGroup],
        with_envelope: bool,
        mean_in_caption: bool,
    ) {
        let recorded: Vec<(&SignalGroup, Vec<Channel>)> =
            groups.iter().map(|g| (*g, self.members(g))).collect();
        let mut all: Vec<f64> = Vec::new();
        for (g, m) in &recorded {
            if m.is_empty() {
                part.missing.push(missing_of(g));
            }
            all.extend(m.iter().flat_map(|c| c.values.iter().copied()));
        }
        if all.is_empty() {
            return;
        }
        let unit = groups.first().map_or("", |g| g.unit.as_str());
        let (k, shown) =
            if unit == "rad" { (180.0 / PI, "deg".to_string()) } else { display_unit(unit, &all) };
        let t_ms: Vec<f64> = self.time.iter().map(|t| t * 1e3).collect();
        let scale = |x: &[f64]| x.iter().map(|a| a * k).collect::<Vec<_>>();
        let mut chart =
            Chart::new(&format!("{}: {title}", d.name), "time (ms)", &format!("{y_label} ({shown})"));
        let mut means = Vec::new();
        for ((g, m), col) in recorded.iter().zip(COLOURS.iter().cycle()) {
            let Some(first) = m.first() else { continue };
            let legend =
                if g.channels.len() > 1 { format!("{}, {} 0", g.legend, g.member) } else { g.legend.clone() };
            chart = chart.series(Series::line(&legend, t_ms.clone(), scale(&first.values)).color(*col));
            if with_envelope && m.len() > 1 {
                let (lo, hi) = envelope(m);
                chart = chart
                    .series(
                        Series::dashed(
                            &format!("{}, min…max of {} {}s", g.legend, m.len(), g.member),
                            t_ms.clone(),
                            scale(&lo),
                        )
                        .color(*col),
                    )
                    .series(Series::dashed("", t_ms.clone(), scale(&hi)).color(*col));
            }
            if mean_in_caption {
                let v: Vec<f64> = m.iter().flat_map(|c| c.values.iter().copied()).collect();
                means.push(if unit == "rad" {
                    format!("{} {:.2}°", g.legend, mean(&v).to_degrees())
                } else {
                    format!("{} {:.4} {shown}", g.legend, mean(&v) * k)
                });
            }
        }
        if !means.is_empty() {
            let over = match groups.first().map_or("", |g| g.member.as_str()) {
                "" => "time".to_string(),
                member => format!("the {member}s and time"),
            };
            part.notes.push(format!("mean {y_label} over {over}: {}", means.join(", ")));
        }
        part.charts.push(chart);
    }
}

/// How a group the run did not record is named in the page.
fn missing_of(g: &SignalGroup) -> String {
    match g.channels.as_slice() {
        [] => format!("{} (no channel)", g.label),
        [one] => format!("`{one}`"),
        [first, .., last] => format!("`{first}` … `{last}`"),
    }
}
