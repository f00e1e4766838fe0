//! Command-line interface: `raceway run`, and the rotordynamic analyses `modal`, `campbell`,
//! `unbalance`, `static`, plus `info` and `plot` (recorded channels of a run).

pub mod analyses;
pub mod bench;
pub mod plot;
pub mod quasistatic;
pub mod report;
pub mod signals;
pub mod sweep;
pub mod system_states;

use anyhow::{Context as _, Result, bail};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use raceway_core::scene::{LoadedScene, Override};
use raceway_core::sim::{self, Progress, ResumeOptions, RunError, RunOptions, RunSummary};
use raceway_core::units::Time;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

/// raceway — simulate rolling-element machines (ball bearings, cages, elastic rotors) in time.
///
/// A scene file (TOML) describes the machine: bodies, joints, force elements, and what to
/// record. Every dimensional value carries its unit ("12.3 mm", "5400 rpm", "1180 N").
///
/// Start with:   raceway run scenes/quickstart-jeffcott.toml --out out/quickstart
#[derive(Parser, Debug)]
#[command(
    name = "raceway",
    version,
    about,
    long_about,
    after_help = "Run `raceway <COMMAND> --help` for the options of each command."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Integrate a scene in time and record its outputs.
    ///
    /// Writes DIR/channels.npy (rows = samples, column 0 = time; numpy.load reads it),
    /// DIR/index.json (the name and unit of every column), DIR/scene.toml (the scene as it ran,
    /// after every override: `raceway run DIR/scene.toml` repeats the run) and DIR/summary.json
    /// (scene, options, solver statistics, wall time, status: running, completed, failed or
    /// interrupted). The folder is locked for the run; an earlier run's outputs there are
    /// removed. A checkpoint (DIR/checkpoint.bin) is written every `output.checkpoint` of wall
    /// time and on SIGTERM/SIGINT; `raceway resume DIR` continues from it.
    ///
    /// Exit codes: 0 completed; 1 a scene or usage error (nothing run); 2 the run failed
    /// (everything recorded up to the failure is kept); 3 interrupted (resumable).
    Run {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Output directory (created if missing).
        #[arg(long, short)]
        out: PathBuf,
        /// Simulated time, overriding the scene's `simulation.duration`, e.g. "0.2 s".
        #[arg(long, allow_hyphen_values = true)]
        duration: Option<String>,
        /// Override a scene value: `--set simulation.rtol=1e-9`, `--set disk.mass="3 kg"`,
        /// `--set component.0.mass=3kg`. Repeatable.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// No progress bar.
        #[arg(long, short)]
        quiet: bool,
        /// Do not write DIR/report.html (see `raceway report`) after the run.
        #[arg(long)]
        no_report: bool,
    },
    /// Continue a run that was killed, interrupted (SIGTERM, SIGINT) or stopped by a full disk,
    /// from its last checkpoint (or from its start if it wrote none). The records are bit for
    /// bit those of an uninterrupted run. A completed run is left as it is. Exit codes as for
    /// `run`.
    Resume {
        /// Run directory (the --out of `raceway run`).
        dir: PathBuf,
        /// No progress bar.
        #[arg(long, short)]
        quiet: bool,
        /// Do not write DIR/report.html after the run.
        #[arg(long)]
        no_report: bool,
    },
    /// Modal analysis at one speed: damped natural frequencies, damping ratios, whirl, shapes.
    ///
    /// Linearises the scene (every flexible body and force element) about its static
    /// equilibrium at the speed. With --json prints
    /// {"speed_rpm": f, "modes": [{"frequency_hz": f, "damping_ratio": f, "whirl": "forward|backward|axial|mixed"}]}.
    /// With --out also writes modes.json, mode_shapes.csv, mode_shapes.png (the bearings marked)
    /// and rotor_model.png (the rotor to scale).
    Modal {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Spin speed, e.g. 5400rpm.
        #[arg(long)]
        speed: String,
        /// Number of modes to report.
        #[arg(long, default_value_t = 8)]
        modes: usize,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Lateral modes only: leave out axial ones (whirl `axial`).
        #[arg(long)]
        lateral: bool,
        /// Also write files here.
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Override a scene value (see `run --help`).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Campbell diagram over a speed range, with critical speeds.
    ///
    /// Writes DIR/campbell.csv (per speed: frequency, damping ratio and whirl of each mode),
    /// DIR/campbell.png and DIR/criticals.json = {"critical_speeds_rpm": [...], ...} (crossings
    /// of forward-whirl modes with each order line f = k·Ω/2π, damping ratio below the limit;
    /// every crossing is listed with its mode, whirl and damping ratio).
    Campbell {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Speeds START:STOP:STEP with a unit, e.g. 0:10000:100rpm.
        #[arg(long)]
        speeds: String,
        /// Output directory.
        #[arg(long, short)]
        out: PathBuf,
        /// Number of modes to track.
        #[arg(long, default_value_t = 8)]
        modes: usize,
        /// Excitation orders for critical speeds, e.g. 1,2.
        #[arg(long, value_delimiter = ',', default_value = "1")]
        orders: Vec<f64>,
        /// Crossings whose mode has at least this damping ratio are listed apart in
        /// criticals.json as damped, not as critical speeds (amplification 1/(2ζ) ≤ 1 at the
        /// default 0.5); 1 keeps them all.
        #[arg(long, default_value_t = raceway_core::analysis::MAX_CRITICAL_DAMPING_RATIO)]
        max_damping_ratio: f64,
        /// Override a scene value.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Steady unbalance response against speed (frequency domain).
    ///
    /// Uses the scene's unbalance elements as the excitation. Writes DIR/response.csv (speed,
    /// amplitude and phase of u_y and u_z) and DIR/response.png.
    Unbalance {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Speeds START:STOP:STEP with a unit, e.g. 2000:10000:50rpm.
        #[arg(long)]
        speeds: String,
        /// Node: an index into the model's nodes (see `raceway info`) or a name like rotor.n6.
        #[arg(long)]
        node: String,
        /// Output directory.
        #[arg(long, short)]
        out: PathBuf,
        /// Override a scene value.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Static deflection under gravity and constant loads.
    Static {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Spin speed (matters for speed-dependent supports).
        #[arg(long, default_value = "0 rpm")]
        speed: String,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Also write static.csv and static.png here.
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Override a scene value.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Quasi-static operating point of the scene's bearings at speed.
    ///
    /// Solves each component that has one (a bearing: Jones–Harris for the ball bearing) at its
    /// `quasistatic` loads/displacements. With --json prints {"bearings": [...]}, one object per
    /// bearing with its plugin's keys (docs/scenes.md, docs/roller.md).
    Quasistatic {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Only this bearing (its component name).
        #[arg(long)]
        bearing: Option<String>,
        /// Shaft speed, e.g. 5400rpm (default: the bearing's `quasistatic.speed`, else its shaft's).
        #[arg(long)]
        speed: Option<String>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Solve a dynamic bearing under pure axial load with its friction from the traction
        /// law instead of a raceway-control hypothesis (the dynamic bearing's steady state).
        #[arg(long)]
        traction: bool,
        /// Override a scene value (see `run --help`).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Draw recorded channels of a run directory as a PNG: time traces or XY orbits.
    ///
    /// DIR is the output directory of `raceway run` (channels.npy and index.json). A channel is
    /// named as in index.json, or by a prefix that matches exactly one column. Lengths and
    /// angles are shown in µm/mm (µrad/mrad) when small. Examples:
    ///
    ///   raceway plot out/quickstart --y disk.position.y --y disk.position.z --from 0.5
    ///
    ///   raceway plot out/run --orbit rotor.n5.u_y,rotor.n5.u_z -o orbit.png
    #[command(group(clap::ArgGroup::new("what").required(true).args(["y", "orbit"])))]
    Plot {
        /// Run directory (written by `raceway run SCENE --out DIR`).
        dir: PathBuf,
        /// Time trace of this channel, one panel each (x axis: time in ms). Repeatable.
        #[arg(long = "y", value_name = "CHANNEL")]
        y: Vec<String>,
        /// Orbit of two channels drawn against each other, equal axis scaling, start and end
        /// marked. Repeatable.
        #[arg(long, value_name = "XCHANNEL,YCHANNEL")]
        orbit: Vec<String>,
        /// Output PNG [default: DIR/plot.png for --y, DIR/orbit.png for --orbit].
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Start of the time window: seconds (0.02) or with a unit ("20 ms").
        #[arg(long, value_name = "T")]
        from: Option<String>,
        /// End of the time window.
        #[arg(long, value_name = "T")]
        to: Option<String>,
    },
    /// Run a scene over a speed grid (and --vary values), the cases in parallel, and measure.
    ///
    /// Each case runs into DIR/cases/<index>_<label>/ (channels.npy, index.json, summary.json,
    /// spectrum.csv); then DIR/sweep.csv (per case: speed, varied values, and per channel the
    /// mean, half peak-to-peak amplitude, RMS and 3 dominant frequencies), DIR/sweep.json (grid
    /// and settings), DIR/waterfall.npy (+ _frequencies, _speeds) and DIR/waterfall.png. Exit
    /// code 2 if a case fails. Examples:
    ///
    ///   raceway sweep scenes/quickstart-jeffcott.toml --speeds 2000:10000:100rpm --duration "0.5 s" --settle "0.2 s" --out out/sweep
    ///
    ///   raceway sweep SCENE --speeds 5400rpm --vary left.quasistatic.load.axial=250N,590N --out DIR
    ///
    /// On a cluster: --shard K/N per task, then `raceway merge` (docs/cluster.md).
    Sweep(sweep::SweepArgs),
    /// Join the shard directories of one sweep (`raceway sweep --shard K/N`) into the files a
    /// sweep run at once writes.
    Merge(sweep::MergeArgs),
    /// Measure how fast a scene runs: simulated seconds per wall second, steps, rejected steps,
    /// right-hand-side evaluations, wall time per evaluation, peak memory. Nothing is kept.
    ///
    ///   raceway bench scenes/paper-table2-asymmetric.toml --duration "10 ms" --set 'component.0.speed="10000 rpm"'
    Bench(bench::BenchArgs),
    /// Write DIR/report.html: the plots of a run directory (orbit, time traces, spectra with the
    /// expected lines marked, ball angles and slip, cage orbit and speed). `run` writes it itself.
    Report(report::ReportArgs),
    /// List a scene's bodies, nodes (with positions), elements and channels as a run builds
    /// them, and the elements the linearised analyses use where they differ.
    Info {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Override a scene value.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Also draw the rotor model (shaft sections and disks to scale, bearings, housings,
        /// sleeves and supports named) into this PNG.
        #[arg(long)]
        plot: Option<PathBuf>,
    },
}

fn parse_overrides(set: &[String]) -> Result<Vec<Override>> {
    set.iter().map(|s| Override::parse(s).map_err(anyhow::Error::msg)).collect()
}

/// Load a scene, turning its error into one readable line.
pub fn load_scene(path: &std::path::Path, set: &[String]) -> Result<LoadedScene> {
    let overrides = parse_overrides(set)?;
    LoadedScene::from_file(path, &overrides).map_err(|e| anyhow::anyhow!("{e}"))
}

/// A run failed (exit code 2).
const EXIT_FAILED: u8 = 2;
/// A run was interrupted and can be resumed (exit code 3).
const EXIT_INTERRUPTED: u8 = 3;

/// A progress bar on stderr when it is a terminal (hidden otherwise or when `quiet`).
fn run_progress_bar(quiet: bool) -> ProgressBar {
    let show = !quiet && std::io::stderr().is_terminal();
    let bar = ProgressBar::with_draw_target(
        Some(10_000),
        if show { ProgressDrawTarget::stderr() } else { ProgressDrawTarget::hidden() },
    );
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} [{bar:40}] {percent:>3}%  {msg}  wall {elapsed_precise}  ETA {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar
}

fn show_progress(bar: &ProgressBar, p: Progress) {
    bar.set_position((p.t / p.t_end * 10_000.0) as u64);
    bar.set_message(format!("t = {:.4} / {:.4} s  steps {}", p.t, p.t_end, p.stats.steps));
}

/// The message and exit code of a run's ending; the report after a completed run.
fn conclude_run(
    result: Result<RunSummary, RunError>,
    out: &std::path::Path,
    no_report: bool,
) -> Result<ExitCode> {
    match result {
        Ok(s) => {
            eprintln!(
                "completed t = {} s in {:.2} s wall: {} steps ({} rejected), {} right-hand sides; {} samples of {} channels in {}",
                s.t_end,
                s.wall_time_s,
                s.solver.steps,
                s.solver.rejected,
                s.solver.rhs_evaluations,
                s.samples,
                s.channels,
                out.display()
            );
            // the report's numbers as data; as for the report, their failure does not fail the run
            if let Err(e) = crate::report::metrics::write_metrics(out) {
                eprintln!("warning: no metrics.json: {e:#}");
            }
            if !no_report {
                // A report that cannot be drawn does not fail the run: its data are written.
                match crate::report::write_report(out) {
                    Ok(r) => eprintln!("report: {}", r.html.display()),
                    Err(e) => eprintln!("warning: no report: {e:#}"),
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e @ (RunError::Solver { .. } | RunError::Output { .. } | RunError::Io { .. })) => {
            eprintln!("error: the run failed: {e}");
            Ok(ExitCode::from(EXIT_FAILED))
        }
        Err(e @ RunError::Interrupted { .. }) => {
            eprintln!("{e}");
            Ok(ExitCode::from(EXIT_INTERRUPTED))
        }
        Err(e) => bail!("{e}"),
    }
}

/// `--duration` of `raceway run`: a positive time with a unit, in seconds.
pub fn parse_duration(d: &str) -> Result<f64> {
    let t = Time::parse(d).map_err(|e| anyhow::anyhow!("--duration: {e}"))?;
    if !(t.value() > 0.0 && t.value().is_finite()) {
        bail!("--duration {d:?}: the simulated time must be positive, e.g. --duration \"0.2 s\"");
    }
    Ok(t.value())
}

fn run(
    scene: PathBuf,
    out: PathBuf,
    duration: Option<String>,
    set: Vec<String>,
    quiet: bool,
    no_report: bool,
) -> Result<ExitCode> {
    let loaded = load_scene(&scene, &set)?;
    let duration = duration.as_deref().map(parse_duration).transpose()?;
    let bar = run_progress_bar(quiet);
    let mut cb = |p: Progress| show_progress(&bar, p);
    let options = RunOptions {
        out_dir: out.clone(),
        duration,
        progress: Some(&mut cb),
        stop: Some(signals::stop_flag()),
    };
    let result = sim::run(&loaded, options);
    bar.finish_and_clear();
    conclude_run(result, &out, no_report).with_context(|| format!("cannot run {}", scene.display()))
}

fn resume(dir: PathBuf, quiet: bool, no_report: bool) -> Result<ExitCode> {
    let bar = run_progress_bar(quiet);
    let mut cb = |p: Progress| show_progress(&bar, p);
    let result =
        sim::resume(&dir, ResumeOptions { progress: Some(&mut cb), stop: Some(signals::stop_flag()) });
    bar.finish_and_clear();
    conclude_run(result, &dir, no_report).with_context(|| format!("cannot resume {}", dir.display()))
}

/// Entry point of the binary. Exit codes: 0 success; 1 a scene or usage error; 2 a failed
/// run; 3 an interrupted run (see `raceway run --help`).
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            // help and version are answers, not mistakes; usage errors are 1 (2 is a failed run)
            return if e.use_stderr() { ExitCode::FAILURE } else { ExitCode::SUCCESS };
        }
    };
    let r = match cli.command {
        Command::Run { scene, out, duration, set, quiet, no_report } => {
            run(scene, out, duration, set, quiet, no_report)
        }
        Command::Resume { dir, quiet, no_report } => resume(dir, quiet, no_report),
        Command::Modal { scene, speed, modes, json, lateral, out, set } => {
            analyses::modal(&scene, &speed, modes, json, lateral, out.as_deref(), &set)
                .map(|_| ExitCode::SUCCESS)
        }
        Command::Campbell { scene, speeds, out, modes, orders, max_damping_ratio, set } => {
            analyses::campbell(&scene, &speeds, modes, &orders, max_damping_ratio, &out, &set)
                .map(|_| ExitCode::SUCCESS)
        }
        Command::Unbalance { scene, speeds, node, out, set } => {
            analyses::unbalance(&scene, &speeds, &node, &out, &set).map(|_| ExitCode::SUCCESS)
        }
        Command::Static { scene, speed, json, out, set } => {
            analyses::statics(&scene, &speed, json, out.as_deref(), &set).map(|_| ExitCode::SUCCESS)
        }
        Command::Quasistatic { scene, bearing, speed, json, traction, set } => {
            quasistatic::quasistatic(&scene, bearing.as_deref(), speed.as_deref(), json, traction, &set)
                .map(|_| ExitCode::SUCCESS)
        }
        Command::Info { scene, set, plot } => {
            analyses::info(&scene, &set, plot.as_deref()).map(|_| ExitCode::SUCCESS)
        }
        Command::Sweep(args) => sweep::sweep(&args),
        Command::Merge(args) => sweep::merge(&args),
        Command::Report(args) => report::run(args).map(|_| ExitCode::SUCCESS),
        Command::Bench(args) => bench::bench(&args).map(|_| ExitCode::SUCCESS),
        Command::Plot { dir, y, orbit, out, from, to } => plot::plot(&plot::PlotArgs {
            dir: &dir,
            y: &y,
            orbit: &orbit,
            out: out.as_deref(),
            from: from.as_deref(),
            to: to.as_deref(),
        })
        .map(|_| ExitCode::SUCCESS),
    };
    match r {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
