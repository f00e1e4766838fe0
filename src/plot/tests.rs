use std::path::{Path, PathBuf};

use super::*;

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect()
}

/// Fraction of pixels that are not white, and whether some pixel has exactly `rgb`.
fn ink(rgb: &[u8]) -> f64 {
    let px = rgb.chunks_exact(3);
    let n = px.len();
    px.filter(|p| p != &[255, 255, 255]).count() as f64 / n as f64
}

fn has_color(rgb: &[u8], c: [u8; 3]) -> bool {
    rgb.chunks_exact(3).any(|p| p == c)
}

fn check_png(path: &Path, min_bytes: u64) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(bytes[..8], PNG_SIGNATURE, "{} is not a PNG", path.display());
    assert!(bytes.len() as u64 > min_bytes, "{} has only {} bytes", path.display(), bytes.len());
}

fn two_series() -> Chart {
    let x = linspace(0.0, 10.0, 200);
    let sin: Vec<f64> = x.iter().map(|x| x.sin()).collect();
    let cos: Vec<f64> = x.iter().map(|x| 0.5 * x.cos()).collect();
    Chart::new("Two series", "Time [s]", "Displacement [mm]")
        .line("sin", x.clone(), sin)
        .dashed("cos / 2", x, cos)
        .vline(std::f64::consts::PI, "π s")
        .vline(2.0 * std::f64::consts::PI, "2π s")
        .hline(0.75, "limit")
}

#[test]
fn png_and_svg_with_two_series_vlines_and_legend() {
    let dir = tempfile::tempdir().unwrap();
    let chart = two_series();
    let png = dir.path().join("two.png");
    chart.save_png(&png, 900, 600).unwrap();
    check_png(&png, 10_000);
    let svg = dir.path().join("two.svg");
    chart.save_svg(&svg, 900, 600).unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"), "{}", &text[..100.min(text.len())]);
    for s in ["Two series", "Time [s]", "Displacement [mm]", "cos / 2", "π s", "limit"] {
        assert!(text.contains(s), "SVG lacks {s:?}");
    }
    // No temporary file is left behind.
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn rendered_image_has_data_text_and_palette_colours() {
    let rgb = two_series().render_rgb(900, 600).unwrap();
    assert_eq!(rgb.len(), 900 * 600 * 3);
    let f = ink(&rgb);
    assert!(f > 0.02 && f < 0.5, "ink fraction {f}");
    assert!(has_color(&rgb, [31, 119, 180]), "first palette colour missing");
    assert!(has_color(&rgb, [255, 127, 14]), "second palette colour missing");
    // Text is drawn with the embedded font: the title row is not blank.
    let title_rows = &rgb[..900 * 3 * 30];
    assert!(ink(title_rows) > 0.005, "no title text");
}

#[test]
fn grid_of_panels() {
    let dir = tempfile::tempdir().unwrap();
    let z = linspace(0.0, 1.0, 41);
    let charts: Vec<Chart> = (1..=5)
        .map(|k| {
            let y: Vec<f64> = z.iter().map(|z| (k as f64 * std::f64::consts::PI * z).sin()).collect();
            Chart::new(&format!("Mode {k}"), "Position [m]", "Shape [-]").line("", z.clone(), y)
        })
        .collect();
    let path = dir.path().join("grid.png");
    save_grid_png(&path, &charts, 3, 400, 300).unwrap();
    check_png(&path, 10_000);
    let rgb = render_panels_rgb(&charts, 3, 400, 300).unwrap();
    assert_eq!(rgb.len(), 1200 * 600 * 3);
    // The sixth panel is empty, the fifth is not.
    let panel_ink = |row: usize, col: usize| {
        let mut px = Vec::new();
        for y in row * 300..(row + 1) * 300 {
            let start = (y * 1200 + col * 400) * 3;
            px.extend_from_slice(&rgb[start..start + 400 * 3]);
        }
        ink(&px)
    };
    assert!(panel_ink(1, 1) > 0.01);
    assert_eq!(panel_ink(1, 2), 0.0);
    assert!(save_grid_png(&path, &[], 3, 400, 300).is_err());
    assert!(save_grid_png(&path, &charts, 0, 400, 300).is_err());
}

#[test]
fn degenerate_inputs_draw_without_panicking() {
    let cases = degenerate_cases();
    let dir = tempfile::tempdir().unwrap();
    for (i, chart) in cases.iter().enumerate() {
        let rgb = chart.render_rgb(640, 480).unwrap_or_else(|e| panic!("{:?}: {e:#}", chart.title));
        assert!(ink(&rgb) > 0.005, "{:?} is blank", chart.title);
        chart.render_svg(640, 480).unwrap_or_else(|e| panic!("{:?}: {e:#}", chart.title));
        chart.save_png(&dir.path().join(format!("{i}.png")), 320, 240).unwrap();
    }
}

fn degenerate_cases() -> Vec<Chart> {
    let nan = f64::NAN;
    vec![
        Chart::new("constant", "x [-]", "y [-]").line("c", vec![1.0, 2.0, 3.0], vec![5.0, 5.0, 5.0]),
        Chart::new("one point", "x [-]", "y [-]").points("p", vec![2.0], vec![3.0]),
        Chart::new("zero", "x [-]", "y [-]").line("z", vec![0.0, 0.0], vec![0.0, 0.0]),
        Chart::new("gaps", "x [-]", "y [-]").line(
            "g",
            vec![0.0, 1.0, 2.0, nan, 4.0, 5.0, f64::INFINITY, 7.0],
            vec![0.0, 1.0, nan, 3.0, 4.0, 5.0, 6.0, f64::NEG_INFINITY],
        ),
        Chart::new("all NaN", "x [-]", "y [-]").line("n", vec![nan, nan], vec![nan, nan]),
        Chart::new("empty", "x [-]", "y [-]"),
        Chart::new("empty series", "x [-]", "y [-]").line("e", Vec::<f64>::new(), Vec::<f64>::new()),
        Chart::new("", "", ""),
        Chart::new("log with zeros", "f [Hz]", "A [m]").log_y(true).line(
            "a",
            vec![0.0, 1.0, 2.0, 3.0, 4.0],
            vec![0.0, 1e-6, -1.0, 1e-4, 0.0],
        ),
        Chart::new("log, nothing positive", "f [Hz]", "A [m]").log_y(true).line(
            "a",
            vec![0.0, 1.0],
            vec![0.0, -1.0],
        ),
        Chart::new("log, constant", "f [Hz]", "A [m]").log_y(true).line("a", vec![0.0, 1.0], vec![3.0, 3.0]),
        Chart::new("log, narrow", "f [Hz]", "A [m]").log_y(true).line("a", vec![0.0, 1.0], vec![3.0, 3.3]),
        Chart::new("log, user range with zero", "f [Hz]", "A [m]").log_y(true).y_range(0.0, 10.0).line(
            "a",
            vec![0.0, 1.0],
            vec![0.1, 3.0],
        ),
        Chart::new("clipped", "x [-]", "y [-]")
            .x_range(0.5, 1.5)
            .y_range(2.0, 1.0)
            .line("l", vec![0.0, 1.0, 2.0], vec![0.0, 3.0, 0.0])
            .points("p", vec![0.0, 1.0, 1.2], vec![1.5, 1.5, 1.5])
            .vline(-3.0, "outside")
            .hline(99.0, "outside"),
        Chart::new("huge and tiny", "x [-]", "y [-]").line("h", vec![1e300, -1e300], vec![1e-300, 2e-300]),
        Chart::new("markers only", "x [-]", "y [-]").vline(1.0, "a").vline(1.0, "b").hline(2.0, ""),
        Chart::new("scientific", "Time [s]", "Displacement [m]").line(
            "d",
            linspace(1e6, 3e6, 50),
            linspace(0.0, 3e-6, 50).iter().map(|v| v.sin()).collect::<Vec<_>>(),
        ),
        Chart::new("no axis labels, scientific x", "", "").points(
            "p",
            linspace(0.0, 2e7, 10),
            linspace(-1.0, 1.0, 10),
        ),
    ]
}

#[test]
fn many_series_get_distinct_colours() {
    let x = linspace(0.0, 1.0, 20);
    let mut chart = Chart::new("many", "x [-]", "y [-]");
    for k in 0..12 {
        chart = chart.line(&format!("s{k}"), x.clone(), x.iter().map(|x| x + k as f64).collect::<Vec<_>>());
    }
    let rgb = chart.render_rgb(1000, 700).unwrap();
    for c in render::PALETTE_FOR_TESTS {
        assert!(has_color(&rgb, c), "colour {c:?} missing");
    }
}

#[test]
fn errors_name_the_path_and_never_panic() {
    let chart = two_series();
    let missing: PathBuf = ["/nonexistent-dir-for-raceway-test", "x.png"].iter().collect();
    let e = chart.save_png(&missing, 400, 300).unwrap_err();
    assert!(format!("{e:#}").contains("nonexistent-dir-for-raceway-test"), "{e:#}");
    let e = chart.save_svg(&missing.with_extension("svg"), 400, 300).unwrap_err();
    assert!(format!("{e:#}").contains("x.svg"), "{e:#}");

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.png");
    let e = chart.save_png(&path, 0, 300).unwrap_err();
    assert!(format!("{e:#}").contains("bad.png"), "{e:#}");
    let e = chart.save_png(&path, 40, 30).unwrap_err();
    assert!(format!("{e:#}").contains("too small"), "{e:#}");
    let bad = Chart::new("bad", "x", "y").line("l", vec![1.0, 2.0], vec![1.0]);
    let e = bad.save_png(&path, 400, 300).unwrap_err();
    assert!(format!("{e:#}").contains("2 x values but 1 y values"), "{e:#}");
    let e = Chart::new("bad", "x", "y").x_range(f64::NAN, 1.0).save_png(&path, 400, 300).unwrap_err();
    assert!(format!("{e:#}").contains("bad.png"), "{e:#}");
    assert!(!path.exists());

    // A path without the .png extension still gets a PNG.
    let plain = dir.path().join("plot");
    chart.save_png(&plain, 400, 300).unwrap();
    check_png(&plain, 1000);
}

/// Renders the example images (into a temporary directory, or into `RACEWAY_PLOT_EXAMPLES` to
/// look at them: `RACEWAY_PLOT_EXAMPLES=/tmp/plot-examples cargo test --lib plot::tests::examples`).
#[test]
fn examples() {
    let tmp = tempfile::tempdir().unwrap();
    let dir =
        std::env::var_os("RACEWAY_PLOT_EXAMPLES").map_or_else(|| tmp.path().to_path_buf(), PathBuf::from);
    std::fs::create_dir_all(&dir).unwrap();
    let (campbell, response, modes) = example_charts();
    campbell.save_png(&dir.join("campbell.png"), 1200, 800).unwrap();
    campbell.save_svg(&dir.join("campbell.svg"), 1200, 800).unwrap();
    response.save_png(&dir.join("unbalance-response.png"), 1200, 800).unwrap();
    save_grid_png(&dir.join("mode-shapes.png"), &modes, 3, 500, 360).unwrap();
    two_series().save_svg(&dir.join("two-series.svg"), 900, 600).unwrap();
    two_series().save_png(&dir.join("two-series.png"), 900, 600).unwrap();
    modes[2].save_png(&dir.join("mode-3.png"), 500, 360).unwrap();
    save_grid_png(&dir.join("degenerate.png"), &degenerate_cases(), 3, 480, 340).unwrap();
    // Amplitude and phase, one above the other, as the unbalance-response command draws them.
    let speeds = linspace(0.0, 25000.0, 201);
    let phase: Vec<f64> = speeds.iter().map(|n| -180.0 * (n / 5380.0).min(1.0)).collect();
    let phase = Chart::new("Phase (relative to the unbalance)", "Rotor speed [rpm]", "Phase [deg]")
        .line("u_y", speeds.clone(), phase)
        .y_range(-180.0, 180.0);
    save_grid_png(&dir.join("response-grid.png"), &[response.clone(), phase], 1, 1000, 420).unwrap();
    for f in
        ["campbell.png", "unbalance-response.png", "mode-shapes.png", "degenerate.png", "response-grid.png"]
    {
        check_png(&dir.join(f), 5000);
    }
    println!("examples written to {}", dir.display());
}

/// A Campbell diagram, an unbalance response and six mode shapes, with made-up but plausible data.
fn example_charts() -> (Chart, Chart, Vec<Chart>) {
    let rpm = linspace(0.0, 30000.0, 61);
    let omega: Vec<f64> = rpm.iter().map(|n| n / 60.0).collect(); // Hz
    let mut campbell = Chart::new("Campbell diagram", "Rotor speed [rpm]", "Natural frequency [Hz]");
    let base = [85.0, 160.0, 310.0, 520.0];
    for (k, f0) in base.iter().enumerate() {
        let g = 0.06 * (k + 1) as f64;
        let fw: Vec<f64> = omega.iter().map(|w| f0 + g * w + 0.5 * g * g * w * w / f0).collect();
        let bw: Vec<f64> = omega.iter().map(|w| f0 * f0 / (f0 + g * w)).collect();
        campbell = campbell.line(&format!("mode {} FW", k + 1), rpm.clone(), fw);
        campbell = campbell.line(&format!("mode {} BW", k + 1), rpm.clone(), bw);
    }
    campbell = campbell.series(Series::dashed("1× rotor speed", rpm.clone(), omega.clone()).color([0, 0, 0]));
    for (n, label) in
        [(5380.0, "5380 rpm"), (9020.0, "9020 rpm"), (17450.0, "17450 rpm"), (19100.0, "19100 rpm")]
    {
        campbell = campbell.vline(n, label);
    }
    campbell = campbell.y_range(0.0, 700.0);

    let crit = [5380.0, 17450.0];
    let amp = |n: f64, e: f64, zeta: f64| -> f64 {
        crit.iter()
            .map(|c| {
                let r = n / c;
                e * r * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt()
            })
            .sum()
    };
    let speeds = linspace(0.0, 25000.0, 501);
    let a_de: Vec<f64> = speeds.iter().map(|&n| amp(n, 12e-6, 0.04)).collect();
    let a_nde: Vec<f64> = speeds.iter().map(|&n| amp(n, 5e-6, 0.06)).collect();
    let response = Chart::new("Unbalance response", "Rotor speed [rpm]", "Amplitude [m]")
        .log_y(true)
        .line("drive-end bearing", speeds.clone(), a_de)
        .line("non-drive-end bearing", speeds.clone(), a_nde)
        .vline(5380.0, "1st critical 5380 rpm")
        .vline(17450.0, "2nd critical 17450 rpm")
        .hline(2.5e-4, "clearance 250 µm");

    let z = linspace(0.0, 1.2, 49);
    let freqs = [85.2, 91.7, 310.4, 333.0, 612.9, 655.1];
    let modes = freqs
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let k = (i / 2 + 1) as f64;
            let shape: Vec<f64> =
                z.iter().map(|z| (k * std::f64::consts::PI * (z + 0.1) / 1.4).sin()).collect();
            let tilt: Vec<f64> =
                z.iter().map(|z| 0.6 * (k * std::f64::consts::PI * (z + 0.1) / 1.4).cos()).collect();
            Chart::new(
                &format!("Mode {} — {f:.1} Hz ({})", i + 1, if i % 2 == 0 { "BW" } else { "FW" }),
                "Axial position [m]",
                "Relative amplitude [-]",
            )
            .line("u_y", z.clone(), shape)
            .dashed("u_z", z.clone(), tilt)
            .points("", vec![0.15, 1.05], vec![0.0, 0.0])
            .vline(0.15, "DE")
            .vline(1.05, "NDE")
        })
        .collect();
    (campbell, response, modes)
}

/// Bounding box (x0, y0, x1, y1) of the pixels of exactly colour `c` in a `w`-wide RGB image.
fn color_bbox(rgb: &[u8], w: usize, c: [u8; 3]) -> Option<(usize, usize, usize, usize)> {
    let mut b: Option<(usize, usize, usize, usize)> = None;
    for (i, p) in rgb.chunks_exact(3).enumerate() {
        if p == c {
            let (x, y) = (i % w, i / w);
            b = Some(b.map_or((x, y, x, y), |b| (b.0.min(x), b.1.min(y), b.2.max(x), b.3.max(y))));
        }
    }
    b
}

#[test]
fn equal_aspect_draws_a_circle_round_in_any_panel() {
    let th = linspace(0.0, 2.0 * std::f64::consts::PI, 400);
    // An ellipse 2 wide and 1 high, offset from the origin.
    let x: Vec<f64> = th.iter().map(|t| 5.0 + 2.0 * t.cos()).collect();
    let y: Vec<f64> = th.iter().map(|t| -3.0 + t.sin()).collect();
    for (w, h) in [(900usize, 400usize), (400, 900), (600, 600)] {
        let chart = Chart::new("orbit", "y [µm]", "z [µm]").line("", x.clone(), y.clone()).equal_aspect(true);
        let rgb = chart.render_rgb(w as u32, h as u32).unwrap();
        let (x0, y0, x1, y1) = color_bbox(&rgb, w, [31, 119, 180]).expect("the orbit is drawn");
        let ratio = (x1 - x0) as f64 / (y1 - y0) as f64;
        assert!((ratio - 2.0).abs() < 0.06, "{w}×{h}: width/height of the ellipse {ratio}");
    }
    // Without it the ellipse fills the wide panel.
    let rgb = Chart::new("orbit", "y", "z").line("", x.clone(), y.clone()).render_rgb(900, 400).unwrap();
    let (x0, y0, x1, y1) = color_bbox(&rgb, 900, [31, 119, 180]).unwrap();
    assert!((x1 - x0) as f64 / ((y1 - y0) as f64) > 2.5);
    // Degenerate data still draw.
    for c in degenerate_cases() {
        let c = c.log_y(false).equal_aspect(true);
        c.render_rgb(480, 360).unwrap_or_else(|e| panic!("{:?}: {e:#}", c.title));
    }
}

#[test]
fn coinciding_vlines_are_drawn_once_with_both_labels() {
    let c = Chart::new("spectrum", "frequency (Hz)", "amplitude")
        .vline(477.3, "f_VC left")
        .vline(90.0, "1×")
        .vline(477.3, "f_VC right")
        .vline(477.3, "f_VC right")
        .vline(477.3 * (1.0 + 1e-12), "")
        .vline(477.4, "other");
    assert_eq!(
        c.vlines,
        vec![
            (477.3, "f_VC left = f_VC right".to_string()),
            (90.0, "1×".to_string()),
            (477.4, "other".to_string())
        ]
    );
}

/// A modal result with one mode of the given whirl and per-node shape (the u_x or u_y entry).
fn one_mode(whirl: raceway_core::analysis::Whirl, values: &[f64]) -> raceway_core::analysis::ModalResult {
    use nalgebra::Complex;
    let zero = Complex::new(0.0, 0.0);
    let dof = if whirl == raceway_core::analysis::Whirl::Axial { 0 } else { 1 };
    let shape = values
        .iter()
        .map(|v| {
            let mut s = [zero; 5];
            s[dof] = Complex::new(*v, 0.0);
            s
        })
        .collect();
    raceway_core::analysis::ModalResult {
        speed_rpm: 0.0,
        modes: vec![raceway_core::analysis::Mode {
            frequency_hz: 1234.5,
            damping_ratio: 0.0,
            whirl,
            eigenvalue: Complex::new(0.0, 1.0),
            shape,
        }],
        nodes: (0..values.len()).map(|i| format!("rotor.n{i}")).collect(),
        node_x: (0..values.len()).map(|i| 0.05 * i as f64).collect(),
        rigid_body_roots: 0,
        divergent_roots: Vec::new(),
    }
}

#[test]
fn near_constant_mode_shapes_are_drawn_from_zero() {
    use raceway_core::analysis::Whirl;
    // the first axial mode of a stiff shaft on a soft axial spring: u_x from 0.984 to 1
    let axial = one_mode(Whirl::Axial, &[1.0, 0.998, 0.994, 0.99, 0.984]);
    let c = &crate::plot::results::mode_shape_charts(&axial, 1)[0];
    let (lo, hi) = c.y_range.expect("a y range");
    assert!(lo < 0.0 && lo > -0.1 && hi > 1.0 && hi < 1.1, "{lo} {hi}");
    // a bending shape with both signs keeps both in view, zero included
    let bent = one_mode(Whirl::Forward, &[0.0, 1.0, 0.0, -0.6, 0.0]);
    let (lo, hi) = crate::plot::results::mode_shape_charts(&bent, 1)[0].y_range.unwrap();
    assert!(lo < -0.6 && hi > 1.0 && hi - lo < 1.8, "{lo} {hi}");
    let dir = std::env::var_os("RACEWAY_PLOT_EXAMPLES").map(PathBuf::from);
    if let Some(dir) = dir {
        std::fs::create_dir_all(&dir).unwrap();
        axial.save_png(&dir.join("axial-mode.png")).unwrap();
    }
}
