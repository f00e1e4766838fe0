//! `raceway sweep` (a scene over a speed grid and `--vary` values, cases in parallel) and
//! `raceway merge` (shard directories of one sweep joined); see [`crate::sweep`] and
//! docs/cluster.md.

use crate::sweep::{self, Event, Outcome, RunConfig, Shard, SweepSpec};
use anyhow::Result;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::Instant;

/// The arguments of `raceway sweep`.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// Speed grid FROM:TO:STEP with a unit (rpm, Hz = rev/s, rad/s), TO included when on the
    /// grid, e.g. 2000:10000:100rpm; or one speed, e.g. 5400rpm. Every `speed` of the scene's
    /// components and elements (and every `quasistatic.speed`) is set to it, ramps included.
    #[arg(long)]
    pub speeds: String,
    /// Also vary a scene key over values (a product grid with the speeds), e.g.
    /// `--vary left.quasistatic.load.axial=250N,590N,1180N`; keys joined by `+` take each value
    /// together (`--vary left.dynamics.preload+right.dynamics.preload=250N,1180N`). Repeatable.
    #[arg(long = "vary", value_name = "KEY=V1,V2,...")]
    pub vary: Vec<String>,
    /// Override a scene value in every case (see `run --help`). Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Simulated time of every case (simulation.duration), e.g. "0.5 s".
    #[arg(long, value_name = "T")]
    pub duration: Option<String>,
    /// Settle phase: recording starts at T0 (output.start), and the metrics cover what follows.
    #[arg(long, value_name = "T0")]
    pub settle: Option<String>,
    /// Cases run at once [default: the number of cores].
    #[arg(long, short)]
    pub jobs: Option<usize>,
    /// Channels to measure, exact names or unique prefixes of recorded channels
    /// [default: every recorded state entry and element signal].
    #[arg(long, value_delimiter = ',', value_name = "C1,C2,...")]
    pub channels: Vec<String>,
    /// Channel of the waterfall [default: the first measured channel that is not constant].
    #[arg(long, value_name = "CHANNEL")]
    pub waterfall: Option<String>,
    /// Run only the cases with index % N == K-1 (K from 1), into a shard directory to join with
    /// `raceway merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output directory (created if missing).
    #[arg(long, short)]
    pub out: PathBuf,
    /// Continue the sweep already in --out (same scene, grid and options): completed cases are
    /// kept, interrupted or killed ones resume from their checkpoints, the rest run.
    #[arg(long)]
    pub resume: bool,
    /// No progress bar and no line per case.
    #[arg(long, short)]
    pub quiet: bool,
    /// Do not write DIR/report.html (amplitude against speed, peaks, waterfall) afterwards.
    #[arg(long)]
    pub no_report: bool,
}

/// The arguments of `raceway merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// Output directory of the joined sweep (created if missing).
    pub out: PathBuf,
    /// Shard directories (each the --out of `raceway sweep --shard K/N`).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
}

/// Per-mille of progress shown per case.
const STEPS: u64 = 1000;

/// Reports progress on a terminal (one bar: cases done of total, ETA) or as one line per case.
struct Reporter {
    bar: Option<ProgressBar>,
    lines: bool,
    shown: Mutex<Vec<u64>>,
}

impl Reporter {
    fn new(cases: usize, quiet: bool) -> Self {
        let terminal = std::io::stderr().is_terminal();
        let bar = (!quiet && terminal).then(|| {
            let bar = ProgressBar::with_draw_target(Some(cases as u64 * STEPS), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template("{spinner} [{bar:40}] {msg}  wall {elapsed_precise}  ETA {eta}")
                    .expect("valid template")
                    .progress_chars("=> "),
            );
            bar.set_message(format!("0/{cases} cases"));
            bar
        });
        Reporter { bar, lines: !quiet && !terminal, shown: Mutex::new(Vec::new()) }
    }

    fn advance(&self, case: usize, per_mille: u64) {
        let Some(bar) = &self.bar else { return };
        let mut shown = self.shown.lock().unwrap_or_else(|e| e.into_inner());
        if shown.len() <= case {
            shown.resize(case + 1, 0);
        }
        if per_mille > shown[case] {
            bar.inc(per_mille - shown[case]);
            shown[case] = per_mille;
        }
    }

    fn event(&self, e: Event) {
        match e {
            Event::Progress { case, fraction } => {
                self.advance(case, ((fraction.clamp(0.0, 1.0)) * STEPS as f64) as u64);
            }
            Event::Finished { case, outcome, done, total } => {
                self.advance(case.index, STEPS);
                if let Some(bar) = &self.bar {
                    bar.set_message(format!("{done}/{total} cases"));
                    if let Some(m) = &outcome.message {
                        bar.println(format!(
                            "case {} ({}) failed: {}",
                            case.index,
                            case.label,
                            first_line(m)
                        ));
                    }
                }
                if self.lines {
                    let how = match &outcome.message {
                        Some(m) => format!("failed at t = {} s: {}", outcome.t_reached, first_line(m)),
                        None => format!("{} t = {} s", outcome.status, outcome.t_reached),
                    };
                    eprintln!(
                        "[{done}/{total}] case {} ({}): {how}, {:.2} s wall, {} steps",
                        case.index, case.label, outcome.wall_time_s, outcome.steps
                    );
                }
            }
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or(s)
}

/// Exit code 2 and a message when cases failed (as `raceway run` when its run fails).
fn failures(o: &Outcome) -> ExitCode {
    if o.failed.is_empty() {
        return ExitCode::SUCCESS;
    }
    eprintln!("error: {} of {} cases failed (their rows in sweep.csv are NaN):", o.failed.len(), o.cases);
    for (i, label, m) in o.failed.iter().take(10) {
        eprintln!("  case {i} ({label}): {}", first_line(m));
    }
    if o.failed.len() > 10 {
        eprintln!("  … and {} more (see sweep.json)", o.failed.len() - 10);
    }
    ExitCode::from(2)
}

/// `raceway sweep`.
pub fn sweep(args: &SweepArgs) -> Result<ExitCode> {
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let spec = SweepSpec {
        scene: args.scene.clone(),
        speeds: args.speeds.clone(),
        varies: args.vary.clone(),
        sets: args.set.clone(),
        duration: args.duration.clone(),
        settle: args.settle.clone(),
        channels: args.channels.clone(),
        waterfall: args.waterfall.clone(),
    };
    let started = Instant::now();
    let planned = sweep::plan(&spec)?;
    let plan = &planned.plan;
    let cases = plan.cases.iter().filter(|c| shard.is_none_or(|s| s.holds(c.index))).count();
    let reporter = Reporter::new(cases, args.quiet);
    let report = |e: Event| reporter.event(e);
    let jobs = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let threads = if jobs == 1 { "1 thread".to_string() } else { format!("{jobs} threads") };
    let config = RunConfig {
        out: args.out.clone(),
        jobs: Some(jobs),
        shard,
        resume: args.resume,
        stop: Some(super::signals::stop_flag()),
        report: &report,
    };
    let result = sweep::run(&planned, &config);
    reporter.finish();
    let outcome = result?;
    let wall = started.elapsed().as_secs_f64();
    if args.resume {
        eprintln!(
            "resumed the sweep in {}: {} cases kept as completed, {} continued from their checkpoints, {} run from the start",
            args.out.display(),
            outcome.kept,
            outcome.resumed,
            outcome.started
        );
    }
    if outcome.interrupted > 0 {
        eprintln!(
            "interrupted: {} of the {} cases are unfinished (their checkpoints are kept); continue with the same command and --resume",
            outcome.interrupted, outcome.cases
        );
        return Ok(ExitCode::from(3));
    }
    let grid = std::iter::once(format!("{} speeds", plan.speeds_rpm.len()))
        .chain(plan.varies.iter().map(|v| format!("{} {}", v.values.len(), v.key)))
        .collect::<Vec<_>>()
        .join(" × ");
    match shard {
        Some(s) => eprintln!(
            "shard {}/{}: {} of the {} cases ({grid}) in {wall:.2} s wall with {threads}, in {}; join the \
             shards with `raceway merge OUT DIR1 DIR2 ...`",
            s.index,
            s.count,
            outcome.cases,
            plan.cases.len(),
            args.out.display()
        ),
        None => {
            eprintln!(
                "sweep of {} cases ({grid}) in {wall:.2} s wall with {threads}: wrote {} and cases/ in {}",
                outcome.cases,
                outcome.files.join(", "),
                args.out.display()
            );
            if !args.no_report {
                write_report(&args.out);
            }
        }
    }
    Ok(failures(&outcome))
}

/// `raceway merge`.
pub fn merge(args: &MergeArgs) -> Result<ExitCode> {
    let started = Instant::now();
    let outcome = sweep::merge(&args.out, &args.dirs)?;
    eprintln!(
        "merged {} shard directories, {} cases, in {:.2} s: wrote {} and cases/ in {}",
        args.dirs.len(),
        outcome.cases,
        started.elapsed().as_secs_f64(),
        outcome.files.join(", "),
        args.out.display()
    );
    write_report(&args.out);
    Ok(failures(&outcome))
}

/// The sweep's report.html; a report that cannot be drawn does not fail the sweep.
fn write_report(dir: &std::path::Path) {
    match crate::report::sweep::write_sweep_report(dir, None) {
        Ok(r) => eprintln!("report: {}", r.html.display()),
        Err(e) => eprintln!("warning: no report: {e:#}"),
    }
}
