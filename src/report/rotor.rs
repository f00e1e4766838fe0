//! The report's rotor sections: the orbit and traces of the rotor node, the run-up, and the
//! spectra of the lateral and axial displacement with the expected lines.

use super::format::{capitalise, fmt_rate, span, stats_table};
use super::html::{Block, Style};
use super::scene::RotorNode;
use super::{IMAGES, MIN_SPECTRUM_SAMPLES, ORBIT, PEAKS, Report, RunUpPeak, SPECTRUM, Section, TRACE};
use crate::plot::Chart;
use crate::plot::channels::{display_unit, orbit_chart, time_trace_chart};
use crate::plot::results::mode_shape_charts;
use crate::plot::rotor_model::{RotorModel, mark_bearings};
use crate::plot::run_data::Channel;
use crate::plot::spectrum_chart::{SpectrumChart, spectrum_chart};
use raceway_core::analysis::runup::{self, RunUpOptions, RunUpPoint, run_up};
use raceway_core::analysis::spectrum::peaks;
use raceway_core::joint::SpeedProfile;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// A mode-shape panel's size (pixels), as `raceway modal --out` draws them.
const MODE_SHAPE: (u32, u32) = (640, 380);

impl Report<'_> {
    pub(super) fn rotor_section(&mut self, rotor: Option<&RotorNode>) -> Section {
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
        s.blocks.push(Block::Text(Style::Plain, format!("{}: `{}`.", capitalise(&node.what), node.node)));
        self.rotor_model_figures(&mut s, node);
        s.blocks.push(stats_table(&ch.iter().flatten().collect::<Vec<_>>()));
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
            s.blocks.push(h);
        } else {
            s.absent = Some("no orbit: u_y and u_z are not both recorded".into());
        }
        let traces: Vec<Chart> = ch.iter().flatten().map(|c| time_trace_chart(&self.time, c)).collect();
        let (ok, h) =
            self.figure("rotor_traces", &traces, 1, TRACE, &format!("Time traces of `{}`.", node.node));
        s.drawn |= ok;
        s.blocks.push(h);
        s
    }

    /// The rotor model to scale ([`RotorModel`]: shaft sections, disks, bearings, housings,
    /// supports) at the head of the rotor section; a note where it cannot be drawn.
    /// Then the first six mode shapes at the run's start speed with the bearings marked.
    fn rotor_model_figures(&mut self, s: &mut Section, node: &RotorNode) {
        let Some(loaded) = self.info.loaded.as_ref() else { return };
        let model = match RotorModel::of(loaded) {
            Ok(m) => m,
            Err(e) => {
                s.blocks.push(Block::Text(Style::Absent, format!("No rotor model: {e:#}")));
                return;
            }
        };
        let omega = self.info.speed_of(&node.body).map_or(0.0, |p| p.at(0.0).speed);
        let shapes = loaded
            .build_for_analysis()
            .map_err(|e| e.to_string())
            .and_then(|mut m| raceway_core::analysis::modal(&mut m, omega).map_err(|e| e.to_string()));
        let (ok, h) = self.figure(
            "rotor_model",
            &[model.chart()],
            1,
            crate::plot::rotor_model::SIZE,
            "The rotor model to scale: shaft sections (bore dashed) and disks; bearings, housings and sleeves, \
             springs to ground and supports marked with their names (symbols schematic).",
        );
        s.drawn |= ok;
        s.blocks.push(h);
        match shapes {
            Ok(r) => {
                let charts = mark_bearings(mode_shape_charts(&r, 6), &model.bearings());
                let caption = format!(
                    "Mode shapes of the modal analysis of the scene at {:.1} rpm (the run's start speed; dynamic \
                     bearings as their Jones–Harris equivalents), the bearings' axial positions marked.",
                    omega * 30.0 / PI
                );
                let (ok, h) = self.figure("mode_shapes", &charts, 2, MODE_SHAPE, &caption);
                s.drawn |= ok;
                s.blocks.push(h);
            }
            Err(e) => s.blocks.push(Block::Text(Style::Absent, format!("No mode shapes: {e}"))),
        }
    }

    /// Amplitude of the rotor node against the instantaneous speed, when the speed is a ramp
    /// (windows of 4 revolutions, [`raceway_core::analysis::runup`]); also `report/runup.csv`.
    pub(super) fn run_up_section(&mut self, rotor: Option<&RotorNode>) -> Section {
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
        s.blocks.push(Block::Text(Style::Plain, format!(
            "Peak orbit radius **{:.4} {unit}** at **{:.0} rpm**; u_y peaks at {:.4} {unit} ({:.0} rpm), u_z at {:.4} {unit} ({:.0} rpm). Windows of {} revolutions; in a run-up the peak lags the steady critical speed by more the faster the ramp.",
            top.amplitude * scale,
            rpm(top.speed),
            ty.amplitude * scale,
            rpm(ty.speed),
            tz.amplitude * scale,
            rpm(tz.speed),
            opts.revolutions
        )));
        let (ok, h) = self.figure(
            "runup",
            &[chart],
            1,
            SPECTRUM,
            &format!("Amplitude of `{}` against the instantaneous shaft speed of the ramp.", node.node),
        );
        s.drawn = ok;
        s.blocks.push(h);
        let mut csv = String::from("speed_rpm,time_s,orbit_radius_m,u_y_amplitude_m,u_z_amplitude_m\n");
        for ((o, a), b) in orbit.iter().zip(&py).zip(&pz) {
            let _ =
                writeln!(csv, "{},{},{},{},{}", rpm(o.speed), o.time, o.amplitude, a.amplitude, b.amplitude);
        }
        let path = self.img_dir.join("runup.csv");
        match std::fs::write(&path, csv) {
            Ok(()) => s.blocks.push(Block::Data(format!("{IMAGES}/runup.csv"))),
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

    pub(super) fn no_rotor(&self) -> String {
        if self.info.loaded.is_none() {
            "the scene is unknown, so is its rotor node".into()
        } else {
            "the scene has no `shaft` or `rigid_shaft` component".into()
        }
    }

    /// A spectrum figure of `channels` with the expected lines and a table of peaks.
    pub(super) fn spectrum_figure(
        &mut self,
        stem: &str,
        title: &str,
        channels: &[&Channel],
        caption: &str,
    ) -> Section {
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
        let (ok, h) = self.figure(stem, std::slice::from_ref(&sc.chart), 1, SPECTRUM, caption);
        let mut blocks = vec![h];
        blocks.push(Block::Text(Style::Note, format!(
            "Hann window, mean removed, {} samples at {}: bins of {:.2} Hz; lines closer than about 3 bins are not resolved.",
            self.time.len(),
            fmt_rate(rate),
            sc.resolution
        )));
        blocks.extend(self.peaks_table(channels, &sc));
        Section { drawn: ok, blocks, absent: None }
    }

    pub(super) fn peaks_table(&self, channels: &[&Channel], sc: &SpectrumChart) -> Option<Block> {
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
                        format!("{} ({:+.2} bins)", m.label, (p.frequency - m.frequency) / sc.resolution)
                    })
                    .unwrap_or_default();
                rows.push(vec![
                    format!("`{}`", c.name),
                    format!("{:.2}", p.frequency),
                    format!("{:.4} {unit}", p.amplitude * k),
                    near,
                ]);
            }
        }
        if rows.is_empty() {
            return None;
        }
        let header =
            ["channel", "frequency (Hz)", "amplitude", "nearest marked line"].map(String::from).to_vec();
        Some(Block::Details("Largest peaks".into(), vec![Block::Table(header, rows)]))
    }

    pub(super) fn lateral_spectrum(&mut self, rotor: Option<&RotorNode>) -> Section {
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

    pub(super) fn axial_spectrum(&mut self, rotor: Option<&RotorNode>) -> Section {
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
}
