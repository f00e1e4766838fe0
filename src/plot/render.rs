//! Drawing a [`Chart`] on a plotters drawing area: layout, grid, axes, series, marker lines,
//! legend and title.
//!
//! Everything is laid out here in pixels (plotters' chart builder is not used): text sizes are
//! measured with the embedded font so that no label is clipped, tick labels are ours
//! (`axis.rs`), and lines are clipped to the plot area before they are drawn (plotters would
//! squash points outside the range onto its edge).
//!
//! (Kept whole at about 1000 lines: one idea, laying out and drawing one chart; plotters' own
//! chart builder is not used for the reasons in ARCHITECTURE.md, "src/plot".)

use anyhow::{Result, anyhow, bail};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{self, Tick, Ticks};
use super::font::{self, FontMetrics};
use super::{Chart, Style};

/// Where a backend puts text relative to the position it is given, in units of the text size.
///
/// plotters' glyph placement differs between its bitmap (ab_glyph) and SVG backends; the
/// renderer positions text by its visual box, so it needs to know each one's offsets.
pub(crate) struct TextMetrics {
    /// Em size of the drawn font per unit of text size.
    em_per_size: f64,
    /// Distance from a top-anchored position down to the baseline, per unit of text size.
    baseline_from_top: f64,
    /// Draw text one glyph at a time at positions from the font's own metrics (see `font.rs`).
    per_glyph: bool,
}

/// The bitmap backend scales glyphs so that ascent + descent (1.164 em for DejaVu Sans) is the
/// size, and puts the baseline half a size below the position.
pub(crate) const BITMAP_TEXT: TextMetrics =
    TextMetrics { em_per_size: 1.0 / 1.164, baseline_from_top: 0.5, per_glyph: true };

/// The SVG backend writes `font-size = size / 1.24` and `dy = 0.76em` for top-anchored text;
/// the viewer lays the string out itself.
pub(crate) const SVG_TEXT: TextMetrics =
    TextMetrics { em_per_size: 1.0 / 1.24, baseline_from_top: 0.76 / 1.24, per_glyph: false };

/// DejaVu Sans metrics, in em: ascender, descender, capital height.
const ASCENT: f64 = 0.76;
const DESCENT: f64 = 0.24;
const CAP: f64 = 0.73;

/// Series colours (Tableau 10, then two darker ones), used in turn.
const PALETTE: [[u8; 3]; 12] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
    [23, 190, 207],
    [0, 0, 128],
    [170, 110, 40],
];

const TEXT: RGBColor = RGBColor(34, 34, 34);
const FRAME: RGBColor = RGBColor(68, 68, 68);
const GRID: RGBColor = RGBColor(222, 222, 222);
const GRID_MINOR: RGBColor = RGBColor(244, 244, 244);
const MARKER: RGBColor = RGBColor(80, 80, 80);
const LEGEND_BORDER: RGBColor = RGBColor(190, 190, 190);

pub(crate) fn drawing_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> anyhow::Error {
    anyhow!("drawing failed: {e}")
}

/// A drawing area with text helpers that place text by its visual extent.
struct Painter<'a, DB: DrawingBackend> {
    area: &'a DrawingArea<DB, Shift>,
    metrics: &'a TextMetrics,
    font: &'static FontMetrics,
}

/// A text size rounded to an even number of pixels: the bitmap backend puts glyphs half a size
/// below the position and truncates, so odd or fractional sizes make the baseline jitter.
fn even(size: f64) -> f64 {
    ((size / 2.0).round() * 2.0).max(6.0)
}

impl<DB: DrawingBackend> Painter<'_, DB> {
    fn font(&self, size: f64) -> TextStyle<'static> {
        TextStyle::from(("sans-serif", size).into_font()).color(&TEXT)
    }

    /// Pixels per font unit at this text size.
    fn scale(&self, size: f64) -> f64 {
        size * self.metrics.em_per_size / self.font.units_per_em
    }

    /// Height of a line of text (ascender to descender).
    fn em(&self, size: f64) -> f64 {
        size * self.metrics.em_per_size * (ASCENT + DESCENT)
    }

    fn width(&self, text: &str, size: f64) -> f64 {
        self.font.width(text) * self.scale(size)
    }

    /// The size at most `size` at which `text` is at most `max_width` wide.
    fn fit(&self, text: &str, size: f64, max_width: f64) -> f64 {
        let w = self.width(text, size);
        if w > max_width && w > 0.0 { even((size * max_width / w).floor() - 1.0) } else { size }
    }

    /// Draws `text` with its visual box anchored at (x, y): `v` picks the top (ascender), the
    /// middle of the capitals, or the bottom (descender).
    #[allow(clippy::too_many_arguments)]
    fn text(&self, text: &str, x: f64, y: f64, size: f64, color: &RGBColor, h: HPos, v: VPos) -> Result<()> {
        if text.is_empty() {
            return Ok(());
        }
        let em = size * self.metrics.em_per_size;
        let baseline = match v {
            VPos::Top => y + ASCENT * em,
            VPos::Center => y + 0.5 * CAP * em,
            VPos::Bottom => y - DESCENT * em,
        };
        let top = (baseline - self.metrics.baseline_from_top * size).round() as i32;
        if !self.metrics.per_glyph {
            let style = self.font(size).color(color).pos(Pos::new(h, VPos::Top));
            return self.area.draw_text(text, &style, (x.round() as i32, top)).map_err(drawing_error);
        }
        let style = self.font(size).color(color).pos(Pos::new(HPos::Left, VPos::Top));
        let (glyphs, advance) = self.font.layout(text);
        let k = self.scale(size);
        let start = match h {
            HPos::Left => x,
            HPos::Center => x - advance * k / 2.0,
            HPos::Right => x - advance * k,
        };
        let mut buf = [0u8; 4];
        for g in glyphs.iter().filter(|g| !g.ch.is_whitespace()) {
            let gx = (start + g.pen * k).round() as i32 + (g.lsb * k).floor() as i32;
            self.area.draw_text(g.ch.encode_utf8(&mut buf), &style, (gx, top)).map_err(drawing_error)?;
        }
        Ok(())
    }

    /// Draws `text` reading upwards, centred on `y`, its visual box starting at `x` on the left.
    fn text_up(&self, text: &str, x: f64, y: f64, size: f64) -> Result<()> {
        if text.is_empty() {
            return Ok(());
        }
        let em = size * self.metrics.em_per_size;
        let left = (x + ASCENT * em - self.metrics.baseline_from_top * size).round() as i32;
        let style = self.font(size).transform(FontTransform::Rotate270);
        if !self.metrics.per_glyph {
            let style = style.pos(Pos::new(HPos::Center, VPos::Top));
            return self.area.draw_text(text, &style, (left, y.round() as i32)).map_err(drawing_error);
        }
        let style = style.pos(Pos::new(HPos::Left, VPos::Top));
        let (glyphs, advance) = self.font.layout(text);
        let k = self.scale(size);
        let start = y + advance * k / 2.0;
        let mut buf = [0u8; 4];
        for g in glyphs.iter().filter(|g| !g.ch.is_whitespace()) {
            let gy = (start - g.pen * k).round() as i32 - (g.lsb * k).floor() as i32;
            self.area.draw_text(g.ch.encode_utf8(&mut buf), &style, (left, gy)).map_err(drawing_error)?;
        }
        Ok(())
    }

    fn path(&self, points: Vec<(i32, i32)>, style: ShapeStyle, dashed: Option<(i32, i32)>) -> Result<()> {
        if points.len() < 2 {
            return Ok(());
        }
        match dashed {
            None => self.area.draw(&PathElement::new(points, style)),
            Some((dash, gap)) => self.area.draw(&DashedPathElement::new(points, dash, gap, style)),
        }
        .map_err(drawing_error)
    }

    /// A filled rectangle covering device pixels [x0, x1) × [y0, y1).
    fn fill(&self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), color: RGBAColor) -> Result<()> {
        let r = Rectangle::new(
            [(x0.round() as i32, y0.round() as i32), (x1.round() as i32, y1.round() as i32)],
            color.filled(),
        );
        self.area.draw(&r).map_err(drawing_error)
    }

    /// A horizontal line `t` pixels thick whose top edge is at `y` (snapped by the caller).
    fn hbar(&self, x0: f64, x1: f64, y: f64, t: f64, color: RGBColor) -> Result<()> {
        self.fill((x0, y), (x1, y + t), color.to_rgba())
    }

    /// A vertical line `t` pixels thick whose left edge is at `x`.
    fn vbar(&self, x: f64, y0: f64, y1: f64, t: f64, color: RGBColor) -> Result<()> {
        self.fill((x, y0), (x + t, y1), color.to_rgba())
    }
}

/// Pixel sizes derived from the panel size, in device pixels.
struct Sizes {
    /// Device pixels per image pixel (2 when the bitmap is drawn at twice the size and reduced).
    ss: f64,
    tick: f64,
    label: f64,
    title: f64,
    legend: f64,
    marker: f64,
    pad: f64,
    gap: f64,
    tick_len: f64,
    /// Width of the series lines.
    line_width: u32,
    /// Width of the frame, grid, ticks and marker lines.
    thin: f64,
}

impl Sizes {
    fn for_panel(w: f64, h: f64, ss: f64) -> Self {
        let (w, h) = (w / ss, h / ss);
        let s = w.min(h * 1.6);
        let tick = (s / 62.0).clamp(12.0, 22.0);
        let dev = |v: f64| even(v * ss);
        Sizes {
            ss,
            tick: dev(tick),
            label: dev(tick * 1.1),
            title: dev(tick * 1.3),
            legend: dev(tick),
            marker: dev((tick * 0.9).max(11.0)),
            pad: (0.8 * tick * ss).round(),
            gap: (0.4 * tick * ss).round(),
            tick_len: (0.4 * tick * ss).round(),
            line_width: ((if tick >= 14.0 { 2.0 } else { 1.5 }) * ss).round() as u32,
            thin: ss,
        }
    }

    /// Snaps a device coordinate to the image pixel grid.
    fn snap(&self, v: f64) -> f64 {
        (v / self.ss).round() * self.ss
    }
}

/// The plot area in pixels and the axis ranges it shows (axis coordinates).
#[derive(Clone, Copy)]
struct Frame {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    xr: (f64, f64),
    yr: (f64, f64),
}

impl Frame {
    fn px(&self, x: f64) -> f64 {
        self.x0 + (x - self.xr.0) / (self.xr.1 - self.xr.0) * (self.x1 - self.x0)
    }
    fn py(&self, y: f64) -> f64 {
        self.y1 - (y - self.yr.0) / (self.yr.1 - self.yr.0) * (self.y1 - self.y0)
    }
    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (self.px(x), self.py(y))
    }
}

/// A rectangle in pixels: (left, top, right, bottom).
type Rect = (f64, f64, f64, f64);

fn overlaps(a: Rect, b: Rect) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// A series ready to draw: its pieces (clipped, in axis coordinates) and looks.
struct Prepared {
    label: String,
    style: Style,
    color: RGBColor,
    lines: Vec<Vec<(f64, f64)>>,
    points: Vec<(f64, f64)>,
}

/// Draws `chart` filling `area`.
///
/// `ss` is the supersampling factor: the area is `ss` times the size of the image it becomes, and
/// every length is scaled to match (1 for vector output).
pub(crate) fn render<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    metrics: &TextMetrics,
    ss: u32,
) -> Result<()> {
    for s in &chart.series {
        if s.x.len() != s.y.len() {
            bail!("series {:?} has {} x values but {} y values", s.label, s.x.len(), s.y.len());
        }
    }
    let font = font::embedded().ok_or_else(|| anyhow!("the embedded font DejaVuSans.ttf cannot be read"))?;
    let p = Painter { area, metrics, font };
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (w as f64, h as f64);
    let z = Sizes::for_panel(w, h, f64::from(ss.max(1)));
    area.fill(&WHITE).map_err(drawing_error)?;

    // Ranges, in axis coordinates.
    let xr = axis::axis_range(
        chart.series.iter().flat_map(|s| s.x.iter().copied()).chain(chart.vlines.iter().map(|v| v.0)),
        false,
        chart.x_range,
    )
    .map_err(|e| anyhow!("x {e}"))?;
    let x_visible = |x: f64| chart.x_range.is_none() || (x >= xr.0 && x <= xr.1);
    let yr = axis::axis_range(
        chart
            .series
            .iter()
            .flat_map(|s| s.x.iter().zip(&s.y).filter(|(x, _)| x_visible(**x)).map(|(_, y)| *y))
            .chain(chart.hlines.iter().map(|v| v.0)),
        chart.log_y,
        chart.y_range,
    )
    .map_err(|e| anyhow!("y {e}"))?;

    // Lay out; an equal-aspect chart widens one range until a unit takes as many pixels on
    // both axes. The ranges change the tick labels and so the margins; a few rounds settle it.
    let equal = chart.equal_aspect && !chart.log_y;
    let mut l = layout(&p, &z, chart, (w, h), xr, yr)?;
    if equal {
        for _ in 0..4 {
            let (ex, ey) = equal_ranges(xr, yr, &l.frame);
            let next = layout(&p, &z, chart, (w, h), ex, ey)?;
            let settled = ((next.frame.x1 - next.frame.x0) - (l.frame.x1 - l.frame.x0)).abs() < 0.5
                && ((next.frame.y1 - next.frame.y0) - (l.frame.y1 - l.frame.y0)).abs() < 0.5;
            l = next;
            if settled {
                break;
            }
        }
    }
    let Layout {
        mut frame,
        mut xticks,
        mut yticks,
        mut prepared,
        legend,
        legend_at,
        title_size,
        ylabel_size,
    } = l;
    let em_tick = p.em(z.tick);
    // Frame edges on whole image pixels, so that the frame and grid stay sharp.
    frame.x0 = z.snap(frame.x0);
    frame.y0 = z.snap(frame.y0);
    frame.x1 = z.snap(frame.x1);
    frame.y1 = z.snap(frame.y1);
    if equal {
        // Exact equal scaling for the final frame (the ticks of the last round still hold: the
        // ranges move by a fraction of a pixel).
        (frame.xr, frame.yr) = equal_ranges(xr, yr, &frame);
        prepared = prepare(chart, frame.xr, frame.yr);
        let half_px = |r: (f64, f64), px: f64| 0.5 * (r.1 - r.0) / px;
        keep_ticks_inside(&mut xticks, frame.xr, half_px(frame.xr, frame.x1 - frame.x0));
        keep_ticks_inside(&mut yticks, frame.yr, half_px(frame.yr, frame.y1 - frame.y0));
    }
    let frame = frame;

    draw_grid(&p, &z, &frame, &xticks, &yticks)?;
    draw_series(&p, &z, &frame, &prepared)?;
    draw_markers(&p, &z, &frame, chart)?;
    draw_axes(&p, &z, &frame, &xticks, &yticks)?;

    // Axis labels, multipliers, title.
    let label_y = frame.y1 + z.tick_len + z.gap + em_tick + z.gap;
    let xlabel_size = p.fit(&chart.x_label, z.label, frame.x1 - frame.x0);
    p.text(
        &chart.x_label,
        (frame.x0 + frame.x1) / 2.0,
        label_y,
        xlabel_size,
        &TEXT,
        HPos::Center,
        VPos::Top,
    )?;
    if let Some(m) = &xticks.multiplier {
        p.text(m, frame.x1, label_y, z.tick, &TEXT, HPos::Right, VPos::Top)?;
    }
    if let Some(m) = &yticks.multiplier {
        p.text(m, frame.x0, frame.y0 - z.gap, z.tick, &TEXT, HPos::Left, VPos::Bottom)?;
    }
    p.text_up(&chart.y_label, z.pad, (frame.y0 + frame.y1) / 2.0, ylabel_size)?;
    if !chart.title.is_empty() {
        let tw = p.width(&chart.title, title_size);
        let cx = ((frame.x0 + frame.x1) / 2.0)
            .clamp(z.pad + tw / 2.0, (w - z.pad - tw / 2.0).max(z.pad + tw / 2.0));
        p.text(&chart.title, cx, z.pad.max(em_tick * 0.6), title_size, &TEXT, HPos::Center, VPos::Top)?;
    }
    if let (Some(pos), Some(size)) = (legend_at, legend) {
        draw_legend(&p, &z, &prepared, pos, size)?;
    }
    Ok(())
}

/// Where everything goes in a panel of `w` × `h` device pixels for the given axis ranges.
struct Layout {
    frame: Frame,
    xticks: Ticks,
    yticks: Ticks,
    prepared: Vec<Prepared>,
    /// Size of the legend box, and its top-left corner.
    legend: Option<(f64, f64)>,
    legend_at: Option<(f64, f64)>,
    title_size: f64,
    ylabel_size: f64,
}

fn layout<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    chart: &Chart,
    (w, h): (f64, f64),
    xr: (f64, f64),
    yr: (f64, f64),
) -> Result<Layout> {
    // Vertical layout first: the y ticks depend on the plot height only.
    let em_tick = p.em(z.tick);
    let title_size = p.fit(&chart.title, z.title, w - 2.0 * z.pad);
    let title_h = if chart.title.is_empty() { 0.0 } else { p.em(title_size) + z.gap };
    let mut top = z.pad.max(em_tick * 0.6) + title_h;
    let xlabel_h = if chart.x_label.is_empty() { 0.0 } else { p.em(z.label) + z.gap };
    let mut bottom = z.pad + xlabel_h + em_tick + z.gap + z.tick_len;
    let plot_h = h - top - bottom;
    if plot_h < 4.0 * em_tick {
        bail!("image {}×{} is too small for the chart", w / z.ss, h / z.ss);
    }
    let y_min_spacing = 1.7 * em_tick;
    let y_fits =
        |t: &[Tick]| t.windows(2).all(|t| (t[1].pos - t[0].pos) / (yr.1 - yr.0) * plot_h >= y_min_spacing);
    let y_count = (plot_h / (2.6 * em_tick)).floor() as usize + 1;
    let yticks = if chart.log_y {
        axis::log_ticks(yr.0, yr.1, y_count, &y_fits)
    } else {
        axis::linear_ticks(yr.0, yr.1, y_count, &y_fits)
    };
    if yticks.multiplier.is_some() {
        top += em_tick + z.gap;
    }
    let ytick_w = yticks.major.iter().map(|t| p.width(&t.label, z.tick)).fold(0.0f64, f64::max);
    let ylabel_size = p.fit(&chart.y_label, z.label, h - top - bottom);
    let ylabel_w = if chart.y_label.is_empty() { 0.0 } else { p.em(ylabel_size) + z.gap };
    let left = z.pad + ylabel_w + ytick_w + z.gap + z.tick_len;

    // Series, clipped to the ranges.
    let prepared = prepare(chart, xr, yr);
    let legend = legend_size(p, z, &prepared)?;

    // Horizontal layout: x ticks, then whether the legend fits inside the plot.
    let mut right = z.pad;
    let mut frame = Frame { x0: left, y0: top, x1: w - right, y1: h - bottom, xr, yr };
    let mut xticks = x_ticks(p, z, &frame)?;
    right = right.max(z.pad + x_overflow(p, z, &frame, &xticks)?);
    frame.x1 = w - right;
    if xticks.multiplier.is_some() && chart.x_label.is_empty() {
        // The common factor of the x labels needs the row of the (absent) axis label.
        bottom += em_tick + z.gap;
        frame.y1 = h - bottom;
    }
    let mut legend_at = None;
    if let Some((lw, lh)) = legend {
        let (best, score) = legend_corner(p, z, &frame, &prepared, chart, (lw, lh))?;
        let outside_plot_w = w - left - (lw + 2.0 * z.pad + z.gap);
        if score == 0 || outside_plot_w < 0.5 * w || lh > h - top - bottom {
            legend_at = Some(best);
        } else {
            right = w - outside_plot_w;
            frame.x1 = w - right;
            xticks = x_ticks(p, z, &frame)?;
            legend_at = Some((frame.x1 + z.pad + z.gap, frame.y0));
        }
    }
    if frame.x1 - frame.x0 < 4.0 * em_tick || frame.y1 - frame.y0 < 4.0 * em_tick {
        bail!("image {}×{} is too small for the chart", w / z.ss, h / z.ss);
    }
    Ok(Layout { frame, xticks, yticks, prepared, legend, legend_at, title_size, ylabel_size })
}

/// The ranges `xr` and `yr` (axis coordinates) widened about their centres so that one unit
/// spans as many pixels along x as along y in `frame`.
fn equal_ranges(xr: (f64, f64), yr: (f64, f64), frame: &Frame) -> ((f64, f64), (f64, f64)) {
    let (fw, fh) = (frame.x1 - frame.x0, frame.y1 - frame.y0);
    let per_px = ((xr.1 - xr.0) / fw).max((yr.1 - yr.0) / fh);
    let about = |r: (f64, f64), px: f64| {
        let (c, half) = ((r.0 + r.1) / 2.0, per_px * px / 2.0);
        (c - half, c + half)
    };
    (about(xr, fw), about(yr, fh))
}

/// Drops the ticks more than `tol` outside `r`.
fn keep_ticks_inside(t: &mut Ticks, r: (f64, f64), tol: f64) {
    let inside = |v: f64| v >= r.0 - tol && v <= r.1 + tol;
    t.major.retain(|t| inside(t.pos));
    t.minor.retain(|v| inside(*v));
}

/// Ticks of the x axis for the frame's width.
fn x_ticks<DB: DrawingBackend>(p: &Painter<DB>, z: &Sizes, f: &Frame) -> Result<Ticks> {
    let width = f.x1 - f.x0;
    let span = f.xr.1 - f.xr.0;
    let min_gap = 1.2 * z.tick;
    let fits = |t: &[Tick]| {
        t.windows(2).all(|t| {
            (t[1].pos - t[0].pos) / span * width
                >= (p.width(&t[0].label, z.tick) + p.width(&t[1].label, z.tick)) / 2.0 + min_gap
        })
    };
    let count = (width / (3.5 * z.tick)).floor() as usize + 1;
    Ok(axis::linear_ticks(f.xr.0, f.xr.1, count, &fits))
}

/// How far the x tick labels reach past the right edge of the plot.
fn x_overflow<DB: DrawingBackend>(p: &Painter<DB>, z: &Sizes, f: &Frame, t: &Ticks) -> Result<f64> {
    let mut over = 0.0f64;
    for t in &t.major {
        over = over.max(f.px(t.pos) + p.width(&t.label, z.tick) / 2.0 - f.x1);
    }
    Ok(over)
}

/// Splits and clips each series into drawable pieces (axis coordinates) and gives it a colour.
fn prepare(chart: &Chart, xr: (f64, f64), yr: (f64, f64)) -> Vec<Prepared> {
    let mut next_color = 0;
    chart
        .series
        .iter()
        .map(|s| {
            let color = s.color.unwrap_or_else(|| {
                let c = PALETTE[next_color % PALETTE.len()];
                next_color += 1;
                c
            });
            let pts = s.x.iter().zip(&s.y).map(|(&x, &y)| {
                match (axis::to_axis(x, false), axis::to_axis(y, chart.log_y)) {
                    (Some(x), Some(y)) => Some((x, y)),
                    _ => None,
                }
            });
            let (lines, points) = if s.style == Style::Points {
                let inside = |(x, y): (f64, f64)| x >= xr.0 && x <= xr.1 && y >= yr.0 && y <= yr.1;
                (Vec::new(), pts.flatten().filter(|p| inside(*p)).collect())
            } else {
                (clip_polylines(pts, xr, yr), Vec::new())
            };
            Prepared {
                label: s.label.clone(),
                style: s.style,
                color: RGBColor(color[0], color[1], color[2]),
                lines,
                points,
            }
        })
        .collect()
}

/// Runs of consecutive valid points, each segment clipped to the box (Liang–Barsky).
fn clip_polylines(
    pts: impl Iterator<Item = Option<(f64, f64)>>,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut open = false; // the last run ends at the previous point (not clipped)
    let mut prev: Option<(f64, f64)> = None;
    for p in pts {
        let Some(b) = p else {
            prev = None;
            open = false;
            continue;
        };
        if let Some(a) = prev {
            match clip_segment(a, b, xr, yr) {
                Some((ca, cb, a_clipped, b_clipped)) => {
                    if open && !a_clipped {
                        if let Some(run) = runs.last_mut() {
                            run.push(cb);
                        }
                    } else {
                        runs.push(vec![ca, cb]);
                    }
                    open = !b_clipped;
                }
                None => open = false,
            }
        }
        prev = Some(b);
    }
    runs
}

type ClippedSegment = ((f64, f64), (f64, f64), bool, bool);

fn clip_segment(a: (f64, f64), b: (f64, f64), xr: (f64, f64), yr: (f64, f64)) -> Option<ClippedSegment> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [(-dx, a.0 - xr.0), (dx, xr.1 - a.0), (-dy, a.1 - yr.0), (dy, yr.1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    Some((if t0 > 0.0 { at(t0) } else { a }, if t1 < 1.0 { at(t1) } else { b }, t0 > 0.0, t1 < 1.0))
}

/// Pixel points of a piece, without consecutive duplicates.
fn to_pixels(f: &Frame, run: &[(f64, f64)]) -> Vec<(i32, i32)> {
    let mut out: Vec<(i32, i32)> = Vec::with_capacity(run.len());
    for &q in run {
        let (x, y) = f.map(q);
        let p = (x.round() as i32, y.round() as i32);
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    out
}

fn dash_pattern(z: &Sizes) -> (i32, i32) {
    let w = z.line_width as f64;
    ((4.0 * w + 3.0 * z.ss).round() as i32, (2.5 * w + 2.0 * z.ss).round() as i32)
}

fn draw_series<DB: DrawingBackend>(p: &Painter<DB>, z: &Sizes, f: &Frame, series: &[Prepared]) -> Result<()> {
    for s in series {
        let style = ShapeStyle::from(&s.color).stroke_width(z.line_width);
        let dashed = (s.style == Style::Dashed).then(|| dash_pattern(z));
        for run in &s.lines {
            p.path(to_pixels(f, run), style, dashed)?;
        }
        let r = marker_radius(z);
        for &q in &s.points {
            let (x, y) = f.map(q);
            p.area
                .draw(&Circle::new((x.round() as i32, y.round() as i32), r, s.color.filled()))
                .map_err(drawing_error)?;
        }
    }
    Ok(())
}

fn marker_radius(z: &Sizes) -> u32 {
    (0.22 * z.tick).round().max(2.0 * z.ss) as u32
}

fn draw_grid<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    f: &Frame,
    xt: &Ticks,
    yt: &Ticks,
) -> Result<()> {
    let t = z.thin;
    let major = |ticks: &Ticks| ticks.major.iter().map(|t| t.pos).collect::<Vec<_>>();
    for (positions, color) in [(yt.minor.clone(), GRID_MINOR), (major(yt), GRID)] {
        for v in positions {
            let y = z.snap(f.py(v));
            if y > f.y0 && y < f.y1 - t {
                p.hbar(f.x0, f.x1, y, t, color)?;
            }
        }
    }
    for (positions, color) in [(xt.minor.clone(), GRID_MINOR), (major(xt), GRID)] {
        for v in positions {
            let x = z.snap(f.px(v));
            if x > f.x0 && x < f.x1 - t {
                p.vbar(x, f.y0, f.y1, t, color)?;
            }
        }
    }
    Ok(())
}

fn draw_axes<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    f: &Frame,
    xt: &Ticks,
    yt: &Ticks,
) -> Result<()> {
    let t = z.thin;
    p.hbar(f.x0, f.x1 + t, f.y0, t, FRAME)?;
    p.hbar(f.x0, f.x1 + t, f.y1, t, FRAME)?;
    p.vbar(f.x0, f.y0, f.y1 + t, t, FRAME)?;
    p.vbar(f.x1, f.y0, f.y1 + t, t, FRAME)?;
    for tick in &xt.major {
        let x = z.snap(f.px(tick.pos)).min(f.x1);
        p.vbar(x, f.y1, f.y1 + t + z.tick_len, t, FRAME)?;
        p.text(&tick.label, x + t / 2.0, f.y1 + z.tick_len + z.gap, z.tick, &TEXT, HPos::Center, VPos::Top)?;
    }
    for tick in &yt.major {
        let y = z.snap(f.py(tick.pos)).min(f.y1);
        p.hbar(f.x0 - z.tick_len, f.x0, y, t, FRAME)?;
        p.text(
            &tick.label,
            f.x0 - z.tick_len - z.gap,
            y + t / 2.0,
            z.tick,
            &TEXT,
            HPos::Right,
            VPos::Center,
        )?;
    }
    Ok(())
}

/// A dashed line of bars from `a` to `b` along one axis, at `at` across it.
fn dashed_bar<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    vertical: bool,
    at: f64,
    a: f64,
    b: f64,
) -> Result<()> {
    let (dash, gap) = (6.0 * z.ss, 4.0 * z.ss);
    let mut s = a;
    while s < b {
        let e = (s + dash).min(b);
        if vertical {
            p.vbar(at, s, e, z.thin, MARKER)?;
        } else {
            p.hbar(s, e, at, z.thin, MARKER)?;
        }
        s = e + gap;
    }
    Ok(())
}

/// Where the labels of the vertical marker lines go: greedy rows from the top of the plot.
fn vline_labels<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    f: &Frame,
    chart: &Chart,
) -> Result<Vec<(String, Rect)>> {
    let em = p.em(z.marker);
    let (padx, pady) = (0.3 * z.marker, 0.15 * z.marker);
    let row_h = em + 2.0 * pady;
    let (off, sep) = (3.0 * z.ss, 2.0 * z.ss);
    let max_rows = (((f.y1 - f.y0) / 2.0 / (row_h + sep)).floor() as usize).max(1);
    let mut placed: Vec<(String, Rect)> = Vec::new();
    let mut visible: Vec<&(f64, String)> = chart
        .vlines
        .iter()
        .filter(|(x, l)| !l.is_empty() && x.is_finite() && *x >= f.xr.0 && *x <= f.xr.1)
        .collect();
    visible.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (x, label) in visible {
        let bw = p.width(label, z.marker) + 2.0 * padx;
        let px = f.px(*x);
        let mut bx = px + off;
        if bx + bw > f.x1 - sep {
            bx = (px - off - bw).max(f.x0 + sep);
        }
        let mut rect = (bx, f.y0 + off, bx + bw, f.y0 + off + row_h);
        for row in 0..max_rows {
            let y = f.y0 + off + row as f64 * (row_h + sep);
            rect = (bx, y, bx + bw, y + row_h);
            let grown = (rect.0 - off, rect.1, rect.2 + off, rect.3);
            if !placed.iter().any(|(_, r)| overlaps(*r, grown)) {
                break;
            }
        }
        placed.push((label.clone(), rect));
    }
    Ok(placed)
}

/// The visible horizontal marker lines: pixel row, label and, if labelled, the label's box
/// (at the right end, above the line, or below it when there is no room above).
fn hline_labels<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    f: &Frame,
    chart: &Chart,
) -> Vec<(f64, String, Option<Rect>)> {
    let em = p.em(z.marker);
    let off = 3.0 * z.ss;
    let mut out = Vec::new();
    for (y, label) in &chart.hlines {
        let Some(a) = axis::to_axis(*y, chart.log_y) else { continue };
        if a < f.yr.0 || a > f.yr.1 {
            continue;
        }
        let py = z.snap(f.py(a)).min(f.y1);
        let rect = (!label.is_empty()).then(|| {
            let lw = p.width(label, z.marker);
            let (x, mut y) = (f.x1 - 0.5 * z.marker, py - off);
            if y - em < f.y0 + off {
                y = py + z.thin + off + em;
            }
            (x - lw - 0.3 * z.marker, y - em, x + 0.3 * z.marker, y)
        });
        out.push((py, label.clone(), rect));
    }
    out
}

fn draw_markers<DB: DrawingBackend>(p: &Painter<DB>, z: &Sizes, f: &Frame, chart: &Chart) -> Result<()> {
    for (x, _) in &chart.vlines {
        if x.is_finite() && *x >= f.xr.0 && *x <= f.xr.1 {
            dashed_bar(p, z, true, z.snap(f.px(*x)).min(f.x1), f.y0, f.y1)?;
        }
    }
    for (py, label, rect) in hline_labels(p, z, f, chart) {
        dashed_bar(p, z, false, py, f.x0, f.x1)?;
        if let Some(r) = rect {
            label_box(p, r)?;
            p.text(&label, r.2 - 0.3 * z.marker, r.3, z.marker, &MARKER, HPos::Right, VPos::Bottom)?;
        }
    }
    for (label, r) in vline_labels(p, z, f, chart)? {
        label_box(p, r)?;
        p.text(
            label.as_str(),
            r.0 + 0.3 * z.marker,
            r.1 + 0.15 * z.marker,
            z.marker,
            &MARKER,
            HPos::Left,
            VPos::Top,
        )?;
    }
    Ok(())
}

/// A white, mostly opaque box behind a label.
fn label_box<DB: DrawingBackend>(p: &Painter<DB>, r: Rect) -> Result<()> {
    p.fill((r.0, r.1), (r.2, r.3), WHITE.mix(0.85))
}

/// Legend layout: the size of its box, if any series has a label.
fn legend_size<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    series: &[Prepared],
) -> Result<Option<(f64, f64)>> {
    let labels: Vec<&str> = series.iter().map(|s| s.label.as_str()).filter(|l| !l.is_empty()).collect();
    if labels.is_empty() {
        return Ok(None);
    }
    let mut tw = 0.0f64;
    for l in &labels {
        tw = tw.max(p.width(l, z.legend));
    }
    let (pad, sample, row) = legend_metrics(p, z);
    Ok(Some((
        2.0 * pad + sample + 0.5 * z.legend + tw,
        2.0 * pad + labels.len() as f64 * row - (row - p.em(z.legend)),
    )))
}

/// Inner padding, sample line length and row height of the legend.
fn legend_metrics<DB: DrawingBackend>(p: &Painter<DB>, z: &Sizes) -> (f64, f64, f64) {
    (0.55 * z.legend, 2.4 * z.legend, 1.35 * p.em(z.legend))
}

/// The candidate legend position (top left corner) that covers the least data, and how much
/// it covers (samples of the lines and markers, plus a large weight for marker labels).
fn legend_corner<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    f: &Frame,
    series: &[Prepared],
    chart: &Chart,
    (lw, lh): (f64, f64),
) -> Result<((f64, f64), usize)> {
    let m = z.gap;
    let (l, r) = (f.x0 + m, f.x1 - m - lw);
    let (t, b) = (f.y0 + m, f.y1 - m - lh);
    let (cx, cy) = ((f.x0 + f.x1 - lw) / 2.0, (f.y0 + f.y1 - lh) / 2.0);
    let candidates = [(r, t), (l, t), (r, b), (l, b), (cx, t), (cx, b), (r, cy), (l, cy)];
    // Samples of what is drawn, in pixels, at most a few pixels apart.
    let mut samples: Vec<(f64, f64)> = Vec::new();
    for s in series {
        for run in &s.lines {
            for w in run.windows(2) {
                let (a, b) = (f.map(w[0]), f.map(w[1]));
                let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / (3.0 * z.ss)).ceil().clamp(1.0, 1000.0)
                    as usize;
                samples.extend((0..n).map(|k| {
                    let t = k as f64 / n as f64;
                    (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
                }));
            }
            if let Some(&q) = run.last() {
                samples.push(f.map(q));
            }
        }
        samples.extend(s.points.iter().map(|&q| f.map(q)));
    }
    // Marker lines count as data, their labels as much as everything else together.
    let step = 3.0 * z.ss;
    let mut labels: Vec<Rect> = vline_labels(p, z, f, chart)?.into_iter().map(|(_, r)| r).collect();
    for (py, _, rect) in hline_labels(p, z, f, chart) {
        let n = ((f.x1 - f.x0) / step).ceil() as usize;
        samples.extend((0..=n).map(|k| (f.x0 + k as f64 * step, py)));
        labels.extend(rect);
    }
    for (x, _) in chart.vlines.iter().filter(|(x, _)| x.is_finite() && *x >= f.xr.0 && *x <= f.xr.1) {
        let n = ((f.y1 - f.y0) / step).ceil() as usize;
        samples.extend((0..=n).map(|k| (f.px(*x), f.y0 + k as f64 * step)));
    }
    let score = |(x, y): (f64, f64)| {
        let g = 4.0 * z.ss;
        let rect = (x - g, y - g, x + lw + g, y + lh + g);
        let covered = samples
            .iter()
            .filter(|(sx, sy)| *sx >= rect.0 && *sx <= rect.2 && *sy >= rect.1 && *sy <= rect.3)
            .count();
        covered + 1000 * labels.iter().filter(|r| overlaps(**r, rect)).count()
    };
    let mut best = (candidates[0], usize::MAX);
    for c in candidates {
        if lw > f.x1 - f.x0 - 2.0 * m || lh > f.y1 - f.y0 - 2.0 * m {
            break;
        }
        let s = score(c);
        if s < best.1 {
            best = (c, s);
        }
    }
    if best.1 == usize::MAX {
        best = ((l.max(f.x0), t), usize::MAX);
    }
    Ok(best)
}

fn draw_legend<DB: DrawingBackend>(
    p: &Painter<DB>,
    z: &Sizes,
    series: &[Prepared],
    (x, y): (f64, f64),
    (lw, lh): (f64, f64),
) -> Result<()> {
    let (pad, sample, row) = legend_metrics(p, z);
    let (x, y) = (z.snap(x), z.snap(y));
    let (x1, y1) = (z.snap(x + lw), z.snap(y + lh));
    p.fill((x, y), (x1, y1), WHITE.mix(0.9))?;
    let t = z.thin;
    p.hbar(x, x1 + t, y, t, LEGEND_BORDER)?;
    p.hbar(x, x1 + t, y1, t, LEGEND_BORDER)?;
    p.vbar(x, y, y1, t, LEGEND_BORDER)?;
    p.vbar(x1, y, y1, t, LEGEND_BORDER)?;
    let em = p.em(z.legend);
    let mut ty = y + pad;
    for s in series.iter().filter(|s| !s.label.is_empty()) {
        let cy = ty + em / 2.0;
        let (sx0, sx1) = (x + pad, x + pad + sample);
        match s.style {
            Style::Points => {
                let c = (((sx0 + sx1) / 2.0).round() as i32, cy.round() as i32);
                p.area.draw(&Circle::new(c, marker_radius(z), s.color.filled())).map_err(drawing_error)?;
            }
            style => {
                let line =
                    vec![(sx0.round() as i32, cy.round() as i32), (sx1.round() as i32, cy.round() as i32)];
                let dashed = (style == Style::Dashed).then(|| dash_pattern(z));
                p.path(line, ShapeStyle::from(&s.color).stroke_width(z.line_width), dashed)?;
            }
        }
        p.text(&s.label, sx1 + 0.5 * z.legend, cy, z.legend, &TEXT, HPos::Left, VPos::Center)?;
        ty += row;
    }
    Ok(())
}

#[cfg(test)]
pub(crate) const PALETTE_FOR_TESTS: [[u8; 3]; 12] = PALETTE;
