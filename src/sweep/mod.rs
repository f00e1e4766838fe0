//! Parameter sweeps: one scene run at every speed of a grid (times every value of each
//! `--vary` key), the cases in parallel, then one table of metrics and one waterfall of spectra
//! over the whole sweep (`raceway sweep`, `raceway merge`; docs/cluster.md).
//!
//! A sweep is planned ([`plan`]), run ([`run`]) into `DIR/cases/<index>_<label>/` (each case a
//! [`raceway_core::sim::run`] with its `channels.npy`, `index.json`, `summary.json`, plus
//! `spectrum.csv`), and assembled ([`assemble`]) into `DIR/sweep.csv`, `DIR/sweep.json`,
//! `DIR/waterfall.npy`, `DIR/waterfall_frequencies.npy`, `DIR/waterfall_speeds.npy` and
//! `DIR/waterfall.png`. The assembly reads the cases back from their directories, so a sweep
//! run in shards ([`Shard`]: cases with index % N == K − 1) and joined with [`merge`] writes the
//! same bytes as a sweep run at once, and neither depends on the number of threads or on the
//! order in which cases finish.
//!
//! Setting the speed of a case: every speed the scene declares ([`speeds::speed_keys`]) is set to the
//! case's speed as a constant (ramps become constants) before the scene is read, then `--set`,
//! `--duration` (`simulation.duration`), `--settle` (`output.start`) and the case's `--vary`
//! values apply, in that order (so `--set` can hold one speed fixed).
//!
//! (This file is over 600 lines: planning, running, resuming, assembling and merging share the
//! `Plan`, the case layout and the shard file, and have grown together. Its split into those
//! stages, with the plugin-neutral sweep of issue 13, is still to be done.)

pub mod files;
pub mod grid;
pub mod metrics;
pub mod speeds;
pub mod waterfall;

pub use grid::{Case, Vary, parse_speeds};

use anyhow::{Context as _, Result, bail};
use files::{csv_field, num, write_atomic};
use metrics::{Analysis, ChannelStats, PEAKS, analyse, resample};
use raceway_core::model::ChannelSource;
use raceway_core::record::select_channels;
use raceway_core::scene::{LoadedScene, Override};
use raceway_core::sim::{self, RunError, RunOptions};
use raceway_core::units::Time;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// What to sweep, as the command line gives it.
#[derive(Clone, Debug, Default)]
pub struct SweepSpec {
    /// Scene file.
    pub scene: PathBuf,
    /// Speed grid, `FROM:TO:STEP` with a unit or one speed ([`parse_speeds`]).
    pub speeds: String,
    /// `KEY=V1,V2,...`, each a factor of the product grid ([`Vary::parse`]).
    pub varies: Vec<String>,
    /// `KEY=VALUE` overrides of every case (as `raceway run --set`).
    pub sets: Vec<String>,
    /// Simulated time of every case (`simulation.duration`), e.g. `"0.5 s"`.
    pub duration: Option<String>,
    /// Start of recording (`output.start`): the settle phase left out of every metric.
    pub settle: Option<String>,
    /// Channels measured, exact names or unique prefixes of recorded channels; empty: every
    /// recorded state entry and element signal.
    pub channels: Vec<String>,
    /// Channel of the waterfall; default the first measured channel that is not constant.
    pub waterfall: Option<String>,
}

/// A channel with its unit (SI, as recorded).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ChannelInfo {
    /// Column name, e.g. `disk.position.y`.
    pub name: String,
    /// Unit of the values, e.g. `m`.
    pub unit: String,
}

/// A planned sweep: everything `sweep.json` records about it, and the cases.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Scene file, as given.
    pub scene: String,
    /// The scene's `name`.
    pub scene_name: Option<String>,
    /// The speed grid as given.
    pub speeds: String,
    /// The speeds of the grid (rpm).
    pub speeds_rpm: Vec<f64>,
    /// The `--vary` keys and values.
    pub varies: Vec<Vary>,
    /// The `--set` overrides, as given.
    pub sets: Vec<String>,
    /// `--duration`, as given.
    pub duration: Option<String>,
    /// `--settle`, as given.
    pub settle: Option<String>,
    /// The scene keys every case's speed is written to (`component.0.speed`, ...).
    pub speed_keys: Vec<String>,
    /// The measured channels.
    pub channels: Vec<ChannelInfo>,
    /// The channel of the waterfall; `None`: the first measured channel that is not constant in
    /// the first completed case (chosen when the sweep is assembled).
    pub waterfall: Option<ChannelInfo>,
    /// How cases are numbered.
    pub order: String,
    /// Every case, by index.
    pub cases: Vec<Case>,
}

/// Cases with index % `count` == `index` − 1: one task of a cluster job array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// K, 1-based.
    pub index: usize,
    /// N.
    pub count: usize,
}

impl Shard {
    /// Parses `K/N` (1 ≤ K ≤ N).
    ///
    /// # Errors
    /// Not two whole numbers, or K outside 1..=N.
    pub fn parse(s: &str) -> Result<Self> {
        let parsed =
            s.split_once('/').and_then(|(k, n)| Some((k.trim().parse().ok()?, n.trim().parse().ok()?)));
        match parsed {
            Some((index, count)) if count >= 1 && (1..=count).contains(&index) => Ok(Shard { index, count }),
            Some((index, count)) => {
                bail!("--shard {s}: K must be between 1 and N, got {index}/{count} (K is 1-based)")
            }
            None => bail!(
                "--shard {s}: write K/N with whole numbers, e.g. --shard 2/8 for the second of 8 shards"
            ),
        }
    }

    /// Whether case `index` belongs to this shard.
    pub fn holds(&self, index: usize) -> bool {
        index % self.count == self.index - 1
    }
}

/// How a case ended.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseOutcome {
    /// `completed` or `failed` (the integration stopped; what was recorded is kept).
    pub status: String,
    /// The failure, if any.
    pub message: Option<String>,
    /// Simulated time reached (s).
    pub t_reached: f64,
    /// Wall time of the integration (s).
    pub wall_time_s: f64,
    /// Accepted steps.
    pub steps: u64,
}

/// What a running sweep reports, from its worker threads.
#[derive(Debug)]
pub enum Event<'a> {
    /// Case `case` (its index) has integrated `fraction` (0…1) of its time.
    Progress {
        /// case index
        case: usize,
        /// simulated fraction
        fraction: f64,
    },
    /// A case has finished; `done` of `total` cases (of this run) have.
    Finished {
        /// the case
        case: &'a Case,
        /// how it ended
        outcome: &'a CaseOutcome,
        /// cases finished so far
        done: usize,
        /// cases of this run (of the shard, when sharded)
        total: usize,
    },
}

/// Where and how to run a sweep.
pub struct RunConfig<'a> {
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads; default the number of cores.
    pub jobs: Option<usize>,
    /// Only the cases of this shard (writes `shard.json` instead of the sweep's files).
    pub shard: Option<Shard>,
    /// Continue the sweep in `out` (the same plan): completed cases are kept, interrupted or
    /// killed ones resume from their checkpoints, the others run.
    pub resume: bool,
    /// Stop request (SIGTERM, SIGINT): running cases checkpoint and stop, no new case starts.
    pub stop: Option<&'a AtomicBool>,
    /// Called from the worker threads.
    pub report: &'a (dyn Fn(Event) + Sync),
}

/// The result of a run or a merge.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// Cases run (or merged).
    pub cases: usize,
    /// Index, label and message of each case whose integration failed, by index.
    pub failed: Vec<(usize, String, String)>,
    /// Files written in the output directory (not counting `cases/`).
    pub files: Vec<String>,
    /// Cases a resumed sweep found completed and kept.
    pub kept: usize,
    /// Cases continued from a checkpoint (or from the start of their interrupted run).
    pub resumed: usize,
    /// Cases integrated from t = 0 by this run.
    pub started: usize,
    /// Cases left unfinished by a stop request; the sweep's files are not written.
    pub interrupted: usize,
}

/// The numbering of cases, as `sweep.json` states it.
const ORDER: &str = "index = ((v1 * n2 + v2) * n3 + ...) * n_speeds + speed: the first --vary varies slowest, \
                     the speed fastest";

fn parse_overrides(set: &[String]) -> Result<Vec<Override>> {
    set.iter().map(|s| Override::parse(s).map_err(anyhow::Error::msg)).collect()
}

fn toml_string(s: &str) -> String {
    toml::Value::String(s.trim().to_string()).to_string()
}

/// Checks a time option: positive, or (`zero_ok`) not negative.
fn check_time(option: &str, s: &str, zero_ok: bool) -> Result<()> {
    let t = Time::parse(s).map_err(|e| anyhow::anyhow!("{option} {s:?}: {e}"))?.value();
    if t.is_nan() || t < 0.0 || (!zero_ok && t == 0.0) {
        bail!("{option} {s:?} must be {}", if zero_ok { "zero or positive" } else { "positive" });
    }
    Ok(())
}

/// The overrides of one case, in the order they apply: speeds, `--set`, `--duration`,
/// `--settle`, the `--vary` values.
fn case_overrides(plan: &Plan, case: &Case) -> Result<Vec<Override>> {
    let mut o = speeds::speed_overrides(&plan.speed_keys, case.speed_rpm);
    o.extend(parse_overrides(&plan.sets)?);
    if let Some(d) = &plan.duration {
        o.push(Override { path: "simulation.duration".into(), value: toml_string(d) });
    }
    if let Some(t) = &plan.settle {
        o.push(Override { path: "output.start".into(), value: toml_string(t) });
    }
    for (v, value) in plan.varies.iter().zip(&case.values) {
        o.extend(v.keys().map(|k| Override { path: k.to_string(), value: value.clone() }));
    }
    Ok(o)
}

/// A loaded scene ready to sweep: the plan and the scene text.
#[derive(Debug)]
pub struct Sweep {
    /// The plan (what `sweep.json` records).
    pub plan: Plan,
    /// The scene file's text as read when the sweep was planned: every case runs that, even if
    /// the file changes while the sweep runs.
    text: String,
}

impl Sweep {
    fn load_case(&self, case: &Case) -> Result<LoadedScene> {
        let overrides = case_overrides(&self.plan, case)?;
        let path = Path::new(&self.plan.scene);
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        LoadedScene::from_str(&self.text, &self.plan.scene, dir, &overrides).map_err(|e| {
            let e = e.to_string().replace(
                "(set with --set)",
                "(set by the sweep: --set, --vary, --duration, --settle or the speed)",
            );
            anyhow::anyhow!("case {} ({}): {e}", case.index, case.label)
        })
    }
}

/// Resolves `name` among `recorded`: the exact name, or the only one it is a prefix of.
fn resolve(name: &str, recorded: &[ChannelInfo], all: &[String]) -> Result<ChannelInfo> {
    let name = name.trim();
    if let Some(c) = recorded.iter().find(|c| c.name == name) {
        return Ok(c.clone());
    }
    let matches: Vec<&ChannelInfo> = recorded.iter().filter(|c| c.name.starts_with(name)).collect();
    let list = |v: &[&str]| {
        let mut s: Vec<String> = v.iter().take(8).map(|n| format!("`{n}`")).collect();
        if v.len() > 8 {
            s.push(format!("… ({} more)", v.len() - 8));
        }
        s.join(", ")
    };
    match matches.as_slice() {
        [c] => Ok((*c).clone()),
        [] => {
            let exists = all.iter().any(|n| n == name || n.starts_with(name));
            let names: Vec<&str> = recorded.iter().map(|c| c.name.as_str()).collect();
            if exists {
                bail!(
                    "channel `{name}` is not recorded by the scene's [output] channels; record it with \
                     --set 'output.channels=[...]' (recorded: {})",
                    list(&names)
                )
            }
            bail!("no channel `{name}`; the scene records {}", list(&names))
        }
        many => {
            let names: Vec<&str> = many.iter().map(|c| c.name.as_str()).collect();
            bail!("channel `{name}` is ambiguous: it starts {} channels: {}", many.len(), list(&names))
        }
    }
}

/// Plans a sweep: parses the grid and the `--vary` lists, loads the scene (with `--set`), finds
/// its speeds, loads every case (so a mistake in any value stops the sweep before it runs), and
/// resolves the channels on the first case's model.
///
/// # Errors
/// A bad grid or `--vary`, a scene without speeds, a scene mistake in any case, an unknown or
/// ambiguous channel.
pub fn plan(spec: &SweepSpec) -> Result<Sweep> {
    let speeds_rpm = parse_speeds(&spec.speeds)?;
    let varies: Vec<Vary> = spec.varies.iter().map(|v| Vary::parse(v)).collect::<Result<_>>()?;
    for (i, v) in varies.iter().enumerate() {
        if varies[..i].iter().any(|w| w.key == v.key) {
            bail!("--vary {} is given twice: give all its values in one --vary", v.key);
        }
    }
    if let Some(d) = &spec.duration {
        check_time("--duration", d, false)?;
    }
    if let Some(t) = &spec.settle {
        check_time("--settle", t, true)?;
    }
    let text = std::fs::read_to_string(&spec.scene)
        .with_context(|| format!("cannot read the scene file {}", spec.scene.display()))?;
    let dir = spec.scene.parent().map(Path::to_path_buf).unwrap_or_default();
    let base =
        LoadedScene::from_str(&text, &spec.scene.display().to_string(), dir, &parse_overrides(&spec.sets)?)
            .map_err(|e| anyhow::anyhow!("{e}"))?;
    let speed_keys = speeds::speed_keys(&base).with_context(|| spec.scene.display().to_string())?;
    let cases = grid::cases(&speeds_rpm, &varies)?;
    let mut plan = Plan {
        scene: spec.scene.display().to_string(),
        scene_name: base.scene.name.clone(),
        speeds: spec.speeds.trim().to_string(),
        speeds_rpm,
        varies,
        sets: spec.sets.clone(),
        duration: spec.duration.as_ref().map(|s| s.trim().to_string()),
        settle: spec.settle.as_ref().map(|s| s.trim().to_string()),
        speed_keys,
        channels: Vec::new(),
        waterfall: None,
        order: ORDER.into(),
        cases,
    };
    let sweep = Sweep { plan: plan.clone(), text };
    let first = sweep.load_case(&plan.cases[0])?;
    for case in &plan.cases[1..] {
        sweep.load_case(case)?;
    }
    let model = first.build().map_err(|e| anyhow::anyhow!("case 0 ({}): {e}", plan.cases[0].label))?;
    let all = model.channels();
    let recorded = select_channels(&all, &first.scene.output.channels)
        .map_err(|m| anyhow::anyhow!("{}", first.error("output.channels", m)))?;
    let info: Vec<ChannelInfo> =
        recorded.iter().map(|c| ChannelInfo { name: c.name.clone(), unit: c.unit.clone() }).collect();
    let all_names: Vec<String> = all.iter().map(|c| c.name.clone()).collect();
    plan.channels = if spec.channels.is_empty() {
        recorded
            .iter()
            .filter(|c| matches!(c.source, ChannelSource::State(_) | ChannelSource::Element(..)))
            .map(|c| ChannelInfo { name: c.name.clone(), unit: c.unit.clone() })
            .collect()
    } else {
        let mut v: Vec<ChannelInfo> = Vec::new();
        for name in spec.channels.iter().flat_map(|c| c.split(',')).filter(|c| !c.trim().is_empty()) {
            let c = resolve(name, &info, &all_names).context("--channels")?;
            if !v.contains(&c) {
                v.push(c);
            }
        }
        v
    };
    if plan.channels.is_empty() {
        bail!("the scene records no state entry or element signal to measure: name channels with --channels");
    }
    plan.waterfall = match &spec.waterfall {
        Some(w) => Some(resolve(w, &info, &all_names).context("--waterfall")?),
        None => None,
    };
    Ok(Sweep { plan, text: sweep.text })
}

fn io_err<E: std::fmt::Display>(what: &Path) -> impl Fn(E) -> anyhow::Error + '_ {
    move |e| anyhow::anyhow!("{}: {e}", what.display())
}

/// The names the assembly analyses: the measured channels, then the waterfall's if it is not
/// one of them.
fn analysed_names(plan: &Plan) -> Vec<String> {
    let mut names: Vec<String> = plan.channels.iter().map(|c| c.name.clone()).collect();
    if let Some(w) = &plan.waterfall
        && !names.contains(&w.name)
    {
        names.push(w.name.clone());
    }
    names
}

/// `spectrum.csv` of a case: frequency, then the amplitude of each measured channel.
fn spectrum_csv(plan: &Plan, a: &Analysis) -> String {
    let mut s = String::from("frequency_hz");
    for c in &plan.channels {
        s.push(',');
        s.push_str(&csv_field(&c.name));
    }
    s.push('\n');
    let f = &a.spectra[0].frequencies;
    for (k, fk) in f.iter().enumerate() {
        s.push_str(&num(*fk));
        for sp in &a.spectra[..plan.channels.len()] {
            s.push(',');
            s.push_str(&num(sp.amplitudes[k]));
        }
        s.push('\n');
    }
    s
}

/// How a case was (or will be) run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Start {
    /// completed earlier: kept
    Kept,
    /// interrupted or killed earlier: resumed
    Resumed,
    /// run from t = 0
    Started,
}

/// How a case ended and how it was run, or the error that stops the sweep.
type CaseResult = Result<(CaseOutcome, Start)>;

/// Whether an earlier run of a case can be kept or resumed (`--resume`).
fn earlier(dir: &Path) -> Option<Start> {
    let summary = sim::read_summary(dir).ok()?;
    match summary.status.as_str() {
        // a case killed between its run and its spectrum is resumed, which only adds that
        "completed" => Some(if dir.join("spectrum.csv").exists() { Start::Kept } else { Start::Resumed }),
        _ if summary.resumable => Some(Start::Resumed),
        _ => None,
    }
}

/// Runs one case into `DIR/cases/<dir>`; a scene or I/O error is an `Err`, a failed integration
/// an outcome. With `resume`, a completed case is kept and an interrupted one continued.
fn run_case(sweep: &Sweep, case: &Case, cases_dir: &Path, config: &RunConfig) -> CaseResult {
    let dir = cases_dir.join(&case.dir);
    let how = if config.resume { earlier(&dir).unwrap_or(Start::Started) } else { Start::Started };
    let mut progress = |p: sim::Progress| {
        (config.report)(Event::Progress {
            case: case.index,
            fraction: if p.t_end > 0.0 { p.t / p.t_end } else { 1.0 },
        })
    };
    let result = match how {
        Start::Kept => Ok(sim::read_summary(&dir).map_err(anyhow::Error::msg)?),
        Start::Resumed => {
            sim::resume(&dir, sim::ResumeOptions { progress: Some(&mut progress), stop: config.stop })
        }
        Start::Started => {
            if dir.exists() {
                std::fs::remove_dir_all(&dir).map_err(io_err(&dir))?; // no stale files of an earlier sweep
            }
            let loaded = sweep.load_case(case)?;
            sim::run(
                &loaded,
                RunOptions {
                    out_dir: dir.clone(),
                    duration: None,
                    progress: Some(&mut progress),
                    stop: config.stop,
                },
            )
        }
    };
    let (summary, message) = match result {
        Ok(s) => (s, None),
        Err(RunError::Solver { message, summary, .. }) => (*summary, Some(message)),
        Err(RunError::Interrupted { summary, .. }) => (*summary, None),
        Err(e) => bail!("case {} ({}): {e}", case.index, case.label),
    };
    if summary.status == "completed" && how != Start::Kept {
        let a = analyse(&dir, &analysed_names(&sweep.plan))
            .with_context(|| format!("case {} ({})", case.index, case.label))?;
        write_atomic(&dir.join("spectrum.csv"), spectrum_csv(&sweep.plan, &a).as_bytes())?;
    }
    let outcome = CaseOutcome {
        status: summary.status,
        message,
        t_reached: summary.t_reached,
        wall_time_s: summary.wall_time_s,
        steps: summary.solver.steps,
    };
    Ok((outcome, how))
}

/// `plan.json`: the plan a sweep folder was started with, written first, so that `--resume`
/// can tell the same sweep from another.
const PLAN_FILE: &str = "plan.json";

/// Check (resume) or write (fresh) the plan of the sweep in `out`. Resuming a folder that holds
/// no sweep yet starts it (so a batch script can always pass `--resume`).
fn claim_folder(out: &Path, plan: &Plan, resume: bool) -> Result<()> {
    let path = out.join(PLAN_FILE);
    if resume && path.exists() {
        let text =
            std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
        let earlier: Plan =
            serde_json::from_str(&text).with_context(|| format!("{} is not a sweep plan", path.display()))?;
        if &earlier != plan {
            bail!(
                "--resume: {} holds another sweep: {}; give the same scene, grid and options, or another --out",
                out.display(),
                first_difference(&earlier, plan)
            );
        }
        return Ok(());
    }
    write_atomic(&path, (serde_json::to_string_pretty(plan)? + "\n").as_bytes())
}

/// `shard.json`: the plan and which shard this is.
#[derive(Serialize, Deserialize)]
struct ShardFile {
    shard: ShardInfo,
    sweep: Plan,
}

#[derive(Serialize, Deserialize)]
struct ShardInfo {
    index: usize,
    count: usize,
    cases: Vec<usize>,
    /// Whether every case of the shard has ended (written at the start as false, so a killed
    /// shard says so to `merge`).
    #[serde(default = "finished_default")]
    finished: bool,
    /// How each case stands, by index: `pending`, `completed`, `failed`, `interrupted`.
    #[serde(default)]
    status: BTreeMap<usize, String>,
}

/// shard.json files written before `finished` existed were written at the end.
fn finished_default() -> bool {
    true
}

fn write_shard_file(out: &Path, plan: &Plan, s: Shard, status: &BTreeMap<usize, String>) -> Result<()> {
    let file = ShardFile {
        shard: ShardInfo {
            index: s.index,
            count: s.count,
            cases: status.keys().copied().collect(),
            finished: status.values().all(|v| v == "completed" || v == "failed"),
            status: status.clone(),
        },
        sweep: plan.clone(),
    };
    write_atomic(&out.join("shard.json"), (serde_json::to_string_pretty(&file)? + "\n").as_bytes())
}

/// Runs the cases of a planned sweep (all, or one shard's) in parallel, then assembles the
/// sweep's files (or, for a shard, writes `shard.json`).
///
/// # Errors
/// A scene or I/O error in any case (the first by index is reported; cases not yet started are
/// skipped), a thread pool that cannot start, a failed assembly. A case whose integration fails
/// is not an error: it is listed in [`Outcome::failed`] and its row in `sweep.csv` is NaN.
pub fn run(sweep: &Sweep, config: &RunConfig) -> Result<Outcome> {
    let plan = &sweep.plan;
    let cases_dir = config.out.join("cases");
    let selected: Vec<&Case> =
        plan.cases.iter().filter(|c| config.shard.is_none_or(|s| s.holds(c.index))).collect();
    if selected.is_empty() {
        let s = config.shard.expect("only a shard can be empty");
        let n = plan.cases.len();
        bail!(
            "shard {}/{} holds no case: the sweep has {n} case{}; use at most {n} shard{}",
            s.index,
            s.count,
            if n == 1 { "" } else { "s" },
            if n == 1 { "" } else { "s" },
        );
    }
    let jobs = match config.jobs {
        Some(0) => bail!("--jobs must be at least 1"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    std::fs::create_dir_all(&cases_dir).with_context(|| format!("cannot create {}", cases_dir.display()))?;
    claim_folder(&config.out, plan, config.resume)?;
    let status: std::sync::Mutex<BTreeMap<usize, String>> =
        std::sync::Mutex::new(selected.iter().map(|c| (c.index, "pending".to_string())).collect());
    if let Some(s) = config.shard {
        write_shard_file(&config.out, plan, s, &status.lock().unwrap_or_else(|e| e.into_inner()))?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| anyhow::anyhow!("cannot start {jobs} worker threads: {e}"))?;
    let (abort, done, total) = (AtomicBool::new(false), AtomicUsize::new(0), selected.len());
    let stopped = || config.stop.is_some_and(|s| s.load(Ordering::Relaxed));
    // The workers take the cases from one queue, the fastest speeds first: the cost of a case
    // grows with its speed (more steps per simulated second), and starting the long ones first
    // keeps a short one, not a long one, for the end, when the other workers are idle. Each
    // case's result goes to its own slot, so the order of the files does not depend on it.
    let mut queue: Vec<usize> = (0..selected.len()).collect();
    queue.sort_by(|&a, &b| {
        selected[b].speed_rpm.abs().total_cmp(&selected[a].speed_rpm.abs()).then(a.cmp(&b))
    });
    let next = AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<CaseResult>>> =
        (0..selected.len()).map(|_| std::sync::Mutex::new(None)).collect();
    let shard_file_error: std::sync::Mutex<Option<anyhow::Error>> = std::sync::Mutex::new(None);
    pool.scope(|scope| {
        for _ in 0..jobs.min(selected.len()) {
            scope.spawn(|_| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= queue.len() || abort.load(Ordering::Relaxed) || stopped() {
                        break;
                    }
                    let case = selected[queue[k]];
                    let r = run_case(sweep, case, &cases_dir, config);
                    match &r {
                        Ok((outcome, _)) => {
                            if outcome.status != "interrupted" {
                                let done = done.fetch_add(1, Ordering::Relaxed) + 1;
                                (config.report)(Event::Finished { case, outcome, done, total });
                            }
                            let mut st = status.lock().unwrap_or_else(|e| e.into_inner());
                            st.insert(case.index, outcome.status.clone());
                            if let Some(s) = config.shard
                                && let Err(e) = write_shard_file(&config.out, plan, s, &st)
                            {
                                *shard_file_error.lock().unwrap_or_else(|e| e.into_inner()) = Some(e);
                            }
                        }
                        Err(_) => abort.store(true, Ordering::Relaxed),
                    }
                    *slots[queue[k]].lock().unwrap_or_else(|e| e.into_inner()) = Some(r);
                }
            });
        }
    });
    if let Some(e) = shard_file_error.into_inner().unwrap_or_else(|e| e.into_inner()) {
        return Err(e);
    }
    let results: Vec<Option<CaseResult>> =
        slots.into_iter().map(|m| m.into_inner().unwrap_or_else(|e| e.into_inner())).collect();
    // the first error by index, whatever finished first
    let mut outcome = Outcome { cases: selected.len(), ..Outcome::default() };
    for (case, r) in selected.iter().zip(results) {
        match r {
            Some(Err(e)) => return Err(e),
            Some(Ok((o, how))) => {
                match how {
                    Start::Kept => outcome.kept += 1,
                    Start::Resumed => outcome.resumed += 1,
                    Start::Started => outcome.started += 1,
                }
                match o.status.as_str() {
                    "completed" => {}
                    "interrupted" => outcome.interrupted += 1,
                    _ => outcome.failed.push((case.index, case.label.clone(), o.message.unwrap_or_default())),
                }
            }
            None => outcome.interrupted += 1, // never started: the stop came first
        }
    }
    if outcome.interrupted > 0 {
        return Ok(outcome);
    }
    if abort.load(Ordering::Relaxed) {
        bail!("the sweep stopped early"); // unreachable: an abort always leaves an error above
    }
    outcome.files = match config.shard {
        Some(_) => vec!["shard.json".to_string()],
        None => assemble(&config.out, plan)?.files,
    };
    Ok(outcome)
}

/// One case read back for the assembly.
struct Assembled {
    /// `completed`, `failed`, ... (`summary.json`)
    status: String,
    /// the failure
    message: Option<String>,
    /// the analysed record, of a completed case
    analysis: Option<Analysis>,
}

/// `sweep.json`: the plan with how each case ended, and the waterfall's channel as chosen.
#[derive(Serialize)]
struct SweepJson<'a> {
    scene: &'a str,
    scene_name: &'a Option<String>,
    speeds: &'a str,
    speeds_rpm: &'a [f64],
    varies: &'a [Vary],
    sets: &'a [String],
    duration: &'a Option<String>,
    settle: &'a Option<String>,
    speed_keys: &'a [String],
    channels: &'a [ChannelInfo],
    waterfall: &'a ChannelInfo,
    order: &'a str,
    cases: Vec<CaseJson<'a>>,
}

#[derive(Serialize)]
struct CaseJson<'a> {
    #[serde(flatten)]
    case: &'a Case,
    status: &'a str,
    message: &'a Option<String>,
}

/// The status and message of a case from its `summary.json`.
fn case_status(dir: &Path) -> Result<(String, Option<String>)> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{} is not a run summary", path.display()))?;
    let status = v.get("status").and_then(|s| s.as_str()).unwrap_or("unknown").to_string();
    let message = v.get("message").and_then(|s| s.as_str()).map(str::to_string);
    Ok((status, message))
}

/// Writes the sweep's files in `out` from its case directories `out/cases/<dir>`: `sweep.csv`,
/// `sweep.json`, `waterfall.npy`, `waterfall_frequencies.npy`, `waterfall_speeds.npy`,
/// `waterfall.png`. Everything is computed from the files, in case order, so the result does not
/// depend on how (or where) the cases were run.
///
/// # Errors
/// A missing or unreadable case directory, a channel a case did not record, a record too short
/// for a spectrum, a file that cannot be written.
pub fn assemble(out: &Path, plan: &Plan) -> Result<Outcome> {
    let names = analysed_names(plan);
    let analysed: Vec<Result<Assembled>> = plan
        .cases
        .par_iter()
        .map(|case| {
            let dir = out.join("cases").join(&case.dir);
            let (status, message) =
                case_status(&dir).with_context(|| format!("case {} ({})", case.index, case.label))?;
            let a = if status == "completed" {
                Some(analyse(&dir, &names).with_context(|| format!("case {} ({})", case.index, case.label))?)
            } else {
                None
            };
            Ok(Assembled { status, message, analysis: a })
        })
        .collect();
    let analysed: Vec<Assembled> = analysed.into_iter().collect::<Result<_>>()?;
    let mut files = Vec::new();

    // sweep.csv
    let mut csv = String::from("case,label,speed_rpm");
    for v in &plan.varies {
        csv.push(',');
        csv.push_str(&csv_field(&v.key));
    }
    csv.push_str(",status");
    for c in &plan.channels {
        let n = &c.name;
        for stat in ["mean", "amplitude", "rms"] {
            csv.push_str(&format!(",{}", csv_field(&format!("{n}.{stat}"))));
        }
        for k in 1..=PEAKS {
            csv.push_str(&format!(
                ",{},{}",
                csv_field(&format!("{n}.peak{k}_hz")),
                csv_field(&format!("{n}.peak{k}_amplitude"))
            ));
        }
    }
    csv.push('\n');
    let missing = ChannelStats::missing();
    for (case, Assembled { status, analysis: a, .. }) in plan.cases.iter().zip(&analysed) {
        let _ = write!(csv, "{},{},{}", case.index, csv_field(&case.label), num(case.speed_rpm));
        for v in &case.values {
            csv.push(',');
            csv.push_str(&csv_field(v));
        }
        csv.push(',');
        csv.push_str(&csv_field(status));
        for i in 0..plan.channels.len() {
            let s = a.as_ref().map_or(&missing, |a| &a.stats[i]);
            let _ = write!(csv, ",{},{},{}", num(s.mean), num(s.amplitude), num(s.rms));
            for k in 0..PEAKS {
                let (f, amp) = s.peaks.get(k).map_or((f64::NAN, f64::NAN), |p| (p.frequency, p.amplitude));
                let _ = write!(csv, ",{},{}", num(f), num(amp));
            }
        }
        csv.push('\n');
    }
    write_atomic(&out.join("sweep.csv"), csv.as_bytes())?;
    files.push("sweep.csv".to_string());

    // the waterfall's channel: as asked, else the first measured one that moves
    let first = analysed.iter().find_map(|c| c.analysis.as_ref());
    let wf = plan.waterfall.clone().unwrap_or_else(|| {
        let moving = first.and_then(|a| a.stats[..plan.channels.len()].iter().position(|s| s.rms > 0.0));
        plan.channels[moving.unwrap_or(0)].clone()
    });
    let cases_json: Vec<CaseJson> = plan
        .cases
        .iter()
        .zip(&analysed)
        .map(|(case, c)| CaseJson { case, status: &c.status, message: &c.message })
        .collect();
    let json = SweepJson {
        scene: &plan.scene,
        scene_name: &plan.scene_name,
        speeds: &plan.speeds,
        speeds_rpm: &plan.speeds_rpm,
        varies: &plan.varies,
        sets: &plan.sets,
        duration: &plan.duration,
        settle: &plan.settle,
        speed_keys: &plan.speed_keys,
        channels: &plan.channels,
        waterfall: &wf,
        order: &plan.order,
        cases: cases_json,
    };
    write_atomic(&out.join("sweep.json"), (serde_json::to_string_pretty(&json)? + "\n").as_bytes())?;
    files.push("sweep.json".to_string());

    // waterfall: the grid of the shortest record (fewest seconds; the first such case)
    let w = names.iter().position(|n| *n == wf.name).expect("analysed");
    let shortest = analysed
        .iter()
        .filter_map(|c| c.analysis.as_ref())
        .min_by(|x, y| (x.samples as f64 / x.rate).total_cmp(&(y.samples as f64 / y.rate)));
    let Some(shortest) = shortest else {
        eprintln!("warning: no case completed, so there is no waterfall");
        return Ok(Outcome {
            cases: plan.cases.len(),
            failed: failures(plan, &analysed),
            files,
            ..Outcome::default()
        });
    };
    let grid = shortest.spectra[w].frequencies.clone();
    let rows: Vec<Vec<f64>> = analysed
        .iter()
        .map(|c| match &c.analysis {
            Some(a) => resample(&a.spectra[w].frequencies, &a.spectra[w].amplitudes, &grid),
            None => vec![f64::NAN; grid.len()],
        })
        .collect();
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    let speeds: Vec<f64> = plan.cases.iter().map(|c| c.speed_rpm).collect();
    for (name, bytes) in [
        ("waterfall.npy", files::npy_bytes(&[rows.len(), grid.len()], &flat)),
        ("waterfall_frequencies.npy", files::npy_bytes(&[grid.len()], &grid)),
        ("waterfall_speeds.npy", files::npy_bytes(&[speeds.len()], &speeds)),
    ] {
        write_atomic(&out.join(name), &bytes)?;
        files.push(name.to_string());
    }
    // one panel per combination of the varied values: consecutive runs of the speed grid
    let n = plan.speeds_rpm.len();
    let panels: Vec<waterfall::Panel> = plan
        .cases
        .chunks(n)
        .zip(rows.chunks(n))
        .map(|(cs, rs)| waterfall::Panel {
            title: plan
                .varies
                .iter()
                .zip(&cs[0].values)
                .map(|(v, x)| format!("{}={x}", v.key))
                .collect::<Vec<_>>()
                .join(", "),
            speeds_rpm: cs.iter().map(|c| c.speed_rpm).collect(),
            rows: rs.to_vec(),
        })
        .collect();
    waterfall::save(&out.join("waterfall.png"), &wf.name, &wf.unit, &grid, &panels)?;
    files.push("waterfall.png".to_string());
    Ok(Outcome { cases: plan.cases.len(), failed: failures(plan, &analysed), files, ..Outcome::default() })
}

fn failures(plan: &Plan, analysed: &[Assembled]) -> Vec<(usize, String, String)> {
    plan.cases
        .iter()
        .zip(analysed)
        .filter(|(_, a)| a.status != "completed")
        .map(|(c, a)| (c.index, c.label.clone(), a.message.clone().unwrap_or_else(|| a.status.clone())))
        .collect()
}

/// The first field in which two plans differ, for the message of a mismatch.
fn first_difference(a: &Plan, b: &Plan) -> String {
    let (a, b) = (serde_json::to_value(a).unwrap_or_default(), serde_json::to_value(b).unwrap_or_default());
    if let (Some(a), Some(b)) = (a.as_object(), b.as_object()) {
        for (k, v) in a {
            if b.get(k) != Some(v) {
                return format!("`{k}`: {} against {}", v, b.get(k).cloned().unwrap_or_default());
            }
        }
    }
    "the plans differ".into()
}

/// Copies a directory's files (recursively) into `to`.
fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    if to.exists() {
        std::fs::remove_dir_all(to).map_err(io_err(to))?;
    }
    std::fs::create_dir_all(to).map_err(io_err(to))?;
    for entry in std::fs::read_dir(from).map_err(io_err(from))? {
        let entry = entry.map_err(io_err(from))?;
        let (src, dst) = (entry.path(), to.join(entry.file_name()));
        if entry.file_name().to_string_lossy().starts_with(".raceway.") {
            continue; // a run folder's lock belongs to that folder
        }
        if entry.file_type().map_err(io_err(&src))?.is_dir() {
            copy_dir(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst)
                .map_err(|e| anyhow::anyhow!("cannot copy {} to {}: {e}", src.display(), dst.display()))?;
        }
    }
    Ok(())
}

/// Joins the shard directories `dirs` (each the `--out` of `raceway sweep --shard K/N`) into
/// `out`: copies every case directory into `out/cases/` and [`assemble`]s the sweep, so `out`
/// holds exactly the files a sweep run at once writes.
///
/// # Errors
/// A directory without `shard.json`; shards of different sweeps (their plans differ) or of a
/// different N; a shard given twice; a case in two directories or in none (the message names
/// the shards to run); a case directory that is missing or has no `summary.json`; `out` being
/// one of the shard directories.
pub fn merge(out: &Path, dirs: &[PathBuf]) -> Result<Outcome> {
    if dirs.is_empty() {
        bail!("give the shard directories to merge: raceway merge OUT DIR1 DIR2 ...");
    }
    let mut shards: Vec<(PathBuf, ShardFile)> = Vec::new();
    for d in dirs {
        let path = d.join("shard.json");
        if !path.exists() {
            bail!(
                "{} has no shard.json: is it the --out of `raceway sweep --shard K/N`?{}",
                d.display(),
                if d.join("sweep.json").exists() { " (it holds a whole sweep already)" } else { "" }
            );
        }
        let text =
            std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
        let file: ShardFile = serde_json::from_str(&text)
            .with_context(|| format!("{} is not a shard file of raceway sweep", path.display()))?;
        shards.push((d.clone(), file));
    }
    let out_canon = std::fs::canonicalize(out).ok();
    for (d, _) in &shards {
        if out_canon.is_some() && std::fs::canonicalize(d).ok() == out_canon {
            bail!(
                "the output directory {} is one of the shard directories: merge into a new directory",
                out.display()
            );
        }
    }
    let (first_dir, first) = (&shards[0].0, &shards[0].1);
    let plan = first.sweep.clone();
    let mut holder: BTreeMap<usize, &Path> = BTreeMap::new();
    let mut seen_shards: BTreeMap<usize, &Path> = BTreeMap::new();
    for (d, s) in &shards {
        if s.sweep != plan {
            bail!(
                "{} and {} are shards of different sweeps: {}",
                first_dir.display(),
                d.display(),
                first_difference(&plan, &s.sweep)
            );
        }
        if s.shard.count != first.shard.count {
            bail!(
                "{} is shard {}/{} but {} is shard {}/{}: merge the shards of one split",
                d.display(),
                s.shard.index,
                s.shard.count,
                first_dir.display(),
                first.shard.index,
                first.shard.count
            );
        }
        if let Some(other) = seen_shards.insert(s.shard.index, d) {
            bail!(
                "shard {}/{} is given twice: {} and {}",
                s.shard.index,
                s.shard.count,
                other.display(),
                d.display()
            );
        }
        for &i in &s.shard.cases {
            let Some(case) = plan.cases.get(i) else {
                bail!("{}: case {i} is not in the sweep of {} cases", d.display(), plan.cases.len());
            };
            if let Some(other) = holder.insert(i, d) {
                bail!(
                    "case {i} ({}) is in two shard directories: {} and {}",
                    case.label,
                    other.display(),
                    d.display()
                );
            }
        }
    }
    let missing: Vec<usize> = (0..plan.cases.len()).filter(|i| !holder.contains_key(i)).collect();
    if !missing.is_empty() {
        let n = first.shard.count;
        let mut to_run: Vec<usize> = missing.iter().map(|i| i % n + 1).collect();
        to_run.sort_unstable();
        to_run.dedup();
        let listed: Vec<String> = missing.iter().take(10).map(|i| i.to_string()).collect();
        bail!(
            "{} of the {} cases are in no shard directory (cases {}{}): run and merge shard{} {}",
            missing.len(),
            plan.cases.len(),
            listed.join(", "),
            if missing.len() > 10 { ", …" } else { "" },
            if to_run.len() > 1 { "s" } else { "" },
            to_run.iter().map(|k| format!("{k}/{n}")).collect::<Vec<_>>().join(", ")
        );
    }
    for (d, s) in &shards {
        if !s.shard.finished {
            let open: Vec<String> = s
                .shard
                .status
                .iter()
                .filter(|(_, st)| *st != "completed" && *st != "failed")
                .take(10)
                .map(|(i, st)| format!("{i} ({st})"))
                .collect();
            bail!(
                "shard {}/{} in {} did not finish (cases {}): run its `raceway sweep ... --shard {}/{}` again \
                 with --resume and the same --out, then merge",
                s.shard.index,
                s.shard.count,
                d.display(),
                open.join(", "),
                s.shard.index,
                s.shard.count
            );
        }
    }
    for (&i, d) in &holder {
        let dir = d.join("cases").join(&plan.cases[i].dir);
        if !dir.join("summary.json").exists() {
            bail!(
                "case {i} ({}): {} is missing: did that shard finish?",
                plan.cases[i].label,
                dir.join("summary.json").display()
            );
        }
    }
    let cases_dir = out.join("cases");
    std::fs::create_dir_all(&cases_dir).with_context(|| format!("cannot create {}", cases_dir.display()))?;
    for (&i, d) in &holder {
        let dir = &plan.cases[i].dir;
        copy_dir(&d.join("cases").join(dir), &cases_dir.join(dir))?;
    }
    let _ = std::fs::remove_file(out.join("shard.json"));
    claim_folder(out, &plan, false)?;
    assemble(out, &plan)
}
