//! The shaft speed and the expected spectral lines of a run report: 1× and 2× the shaft speed,
//! each declaring component's characteristic frequencies at its operating point
//! (`Component::operating_point`), and the rotor's first lateral pair and first bending mode
//! from a modal analysis of the scene at the shaft speed.

use super::format::mean;
use super::html::{self, esc, text};
use super::scene::{RotorNode, rotor_modes};
use super::{ExpectedLine, Report};
use crate::plot::spectrum_chart::Marker;
use raceway_core::joint::SpeedProfile;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The shaft speed the lines are marked at.
#[derive(Clone, Debug)]
pub(super) struct ShaftSpeed {
    /// Body whose speed it is.
    pub(super) body: String,
    pub(super) hz: f64,
    /// How it was obtained, when not a constant of the scene.
    pub(super) note: Option<String>,
}

impl Report<'_> {
    /// The first rotor candidate with a recorded displacement, else the best candidate.
    pub(super) fn rotor_node(&self) -> Option<RotorNode> {
        let c = &self.info.rotor_candidates;
        c.iter()
            .find(|n| ["u_y", "u_z", "u_x"].iter().any(|d| self.has(&format!("{}.{d}", n.node))))
            .or(c.first())
            .cloned()
    }

    /// Speed of `body` (Hz), with a note when it is a ramp.
    pub(super) fn speed_of(&self, body: &str) -> Option<ShaftSpeed> {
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
    pub(super) fn shaft_speed(&self, rotor: Option<&RotorNode>) -> Option<ShaftSpeed> {
        let bodies = rotor
            .map(|r| r.body.clone())
            .into_iter()
            .chain(self.info.declarations.iter().filter_map(|d| d.body.clone()))
            .chain(self.info.speeds.iter().map(|(n, _)| n.clone()));
        bodies.into_iter().find_map(|b| self.speed_of(&b))
    }

    pub(super) fn expected_lines(&mut self, rotor: Option<&RotorNode>, speed: Option<&ShaftSpeed>) {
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
        // Each declaring component's own characteristic frequencies at its operating point at
        // its shaft's speed (`Component::operating_point`: for a bearing, at the operating
        // contact angles, not the free ones).
        let mut declared = Vec::new();
        for d in &info.declarations {
            let s = d.body.as_deref().and_then(|body| self.speed_of(body)).or_else(|| speed.cloned());
            let Some(loaded) = &info.loaded else { continue };
            match loaded.operating_point_of(&d.name, s.as_ref().map(|s| 2.0 * PI * s.hz)) {
                Ok(Some(_)) if s.is_none() => {
                    self.line_notes.push(format!("`{}`: its shaft speed is unknown", d.name));
                }
                Ok(Some(r)) => declared.push((d.name.clone(), r.frequencies)),
                Ok(None) => {}
                Err(e) => self.line_notes.push(format!("`{}`: no operating point ({e})", d.name)),
            }
        }
        let several = declared.len() > 1;
        for (name, frequencies) in declared {
            let suffix = if several { format!(" {name}") } else { String::new() };
            for f in frequencies {
                push(self, format!("{}{suffix}", f.label), f.hz, format!("`{name}`: {}", f.what), f.mark);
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

    pub(super) fn lines_html(&self, speed: Option<&ShaftSpeed>) -> String {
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
}

/// `bw`, `fw` or the whirl's name, for short labels.
fn whirl_short(w: raceway_core::analysis::Whirl) -> &'static str {
    match w {
        raceway_core::analysis::Whirl::Forward => "fw",
        raceway_core::analysis::Whirl::Backward => "bw",
        other => other.as_str(),
    }
}
