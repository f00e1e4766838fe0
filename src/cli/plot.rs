//! `raceway plot DIR`: time traces and orbits of the channels a run recorded, as one PNG.

use crate::plot::channels::{orbit_chart, time_trace_chart};
use crate::plot::run_data::{Channel, RunData};
use crate::plot::save_grid_png;
use anyhow::{Context as _, Result, bail};
use raceway_core::units::Time;
use std::path::{Path, PathBuf};

/// What to draw and where: the arguments of `raceway plot`.
#[derive(Debug)]
pub struct PlotArgs<'a> {
    pub dir: &'a Path,
    /// Channels of the time traces, one panel each.
    pub y: &'a [String],
    /// Orbits, each `XCHANNEL,YCHANNEL`.
    pub orbit: &'a [String],
    /// Output file (or a directory for the default name); `DIR/plot.png` (traces) or
    /// `DIR/orbit.png` (orbits) by default.
    pub out: Option<&'a Path>,
    /// Time window, in seconds or with a unit.
    pub from: Option<&'a str>,
    pub to: Option<&'a str>,
}

/// Panel sizes, in pixels.
const TRACE_PANEL: (u32, u32) = (1100, 340);
const ORBIT_PANEL: u32 = 640;

/// Draws the plot and returns the file written.
pub fn plot(args: &PlotArgs) -> Result<PathBuf> {
    if args.y.is_empty() && args.orbit.is_empty() {
        bail!("nothing to plot: give --y CHANNEL (time traces) or --orbit X,Y (orbits)");
    }
    if !args.y.is_empty() && !args.orbit.is_empty() {
        bail!("give either --y (time traces) or --orbit (orbits), not both: they go in different images");
    }
    let from = args.from.map(|s| parse_time("--from", s)).transpose()?;
    let to = args.to.map(|s| parse_time("--to", s)).transpose()?;
    let run = RunData::open(args.dir)?;
    // Names first, so that a typo is reported before anything else.
    let traces: Vec<usize> = args.y.iter().map(|n| run.find(n)).collect::<Result<_>>()?;
    let orbits: Vec<(usize, usize)> = args
        .orbit
        .iter()
        .map(|o| {
            let (x, y) = split_pair(o)?;
            Ok((run.find(x)?, run.find(y)?))
        })
        .collect::<Result<_>>()?;
    let window = run.window(from, to)?;
    let time = run.time()[window.clone()].to_vec();
    let channel = |i: usize| -> Channel {
        let c = &run.columns()[i];
        Channel { name: c.name.clone(), unit: c.unit.clone(), values: run.column(i)[window.clone()].to_vec() }
    };
    let (charts, default_name, columns, (w, h)) = if orbits.is_empty() {
        let charts: Vec<_> = traces.iter().map(|&i| time_trace_chart(&time, &channel(i))).collect();
        (charts, "plot.png", 1, TRACE_PANEL)
    } else {
        let title = format!("orbit, t = {}", span_ms(&time));
        let charts: Vec<_> =
            orbits.iter().map(|&(x, y)| orbit_chart(&title, &channel(x), &channel(y))).collect();
        let columns = if charts.len() == 1 { 1 } else { 2 };
        (charts, "orbit.png", columns, (ORBIT_PANEL, ORBIT_PANEL))
    };
    let out = match args.out {
        None => run.dir().join(default_name),
        Some(o) if o.is_dir() => o.join(default_name),
        Some(o) => o.to_path_buf(),
    };
    check_png_name(&out)?;
    save_grid_png(&out, &charts, columns, w, h)?;
    eprintln!(
        "wrote {}: {} {}, {} samples, t = {}",
        out.display(),
        charts.len(),
        match (orbits.is_empty(), charts.len()) {
            (true, 1) => "time trace",
            (true, _) => "time traces",
            (false, 1) => "orbit",
            (false, _) => "orbits",
        },
        time.len(),
        span_ms(&time)
    );
    Ok(out)
}

/// `X,Y` into its two channel names.
fn split_pair(s: &str) -> Result<(&str, &str)> {
    match s.split(',').map(str::trim).collect::<Vec<_>>()[..] {
        [x, y] if !x.is_empty() && !y.is_empty() => Ok((x, y)),
        _ => bail!("--orbit takes two channels separated by a comma, X,Y; got {s:?}"),
    }
}

/// A time in seconds (`0.02`) or with a unit (`20 ms`).
fn parse_time(option: &str, s: &str) -> Result<f64> {
    let t = match s.trim().parse::<f64>() {
        Ok(t) => t,
        Err(_) => Time::parse(s)
            .map_err(|e| anyhow::anyhow!("{e}"))
            .with_context(|| {
                format!("{option} {s:?}: give seconds (0.02) or a time with its unit (\"20 ms\")")
            })?
            .value(),
    };
    if !t.is_finite() {
        bail!("{option} {s:?} is not a finite time");
    }
    Ok(t)
}

/// `a … b ms` of the first and last sample time.
fn span_ms(time: &[f64]) -> String {
    match (time.first(), time.last()) {
        (Some(a), Some(b)) => format!("{} … {} ms", fmt_ms(*a), fmt_ms(*b)),
        _ => "(no samples)".into(),
    }
}

fn fmt_ms(t: f64) -> String {
    let ms = t * 1e3;
    let s = format!("{ms:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Only PNG is written: refuse a name that promises another format.
fn check_png_name(out: &Path) -> Result<()> {
    match out.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("png") => Ok(()),
        None => Ok(()),
        Some(e) => bail!("{}: only PNG is written; name the file .png (not .{e})", out.display()),
    }
}
