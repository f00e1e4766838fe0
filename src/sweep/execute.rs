//! Running the cases of a sweep: the output folder claimed against another plan, each case run
//! (or resumed, or kept) into `cases/<dir>/` by rayon workers on one queue, per-case spectra, and
//! a shard's `shard.json` instead of the assembly.

use super::*;

pub(super) fn io_err<E: std::fmt::Display>(what: &Path) -> impl Fn(E) -> anyhow::Error + '_ {
    move |e| anyhow::anyhow!("{}: {e}", what.display())
}

/// The names the assembly analyses: the measured channels, then the waterfall's if it is not
/// one of them.
pub(super) fn analysed_names(plan: &Plan) -> Vec<String> {
    let mut names: Vec<String> = plan.channels.iter().map(|c| c.name.clone()).collect();
    if let Some(w) = &plan.waterfall
        && !names.contains(&w.name)
    {
        names.push(w.name.clone());
    }
    names
}

/// `spectrum.csv` of a case: frequency, then the amplitude of each measured channel.
pub(super) fn spectrum_csv(plan: &Plan, a: &Analysis) -> String {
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
pub(super) enum Start {
    /// completed earlier: kept
    Kept,
    /// interrupted or killed earlier: resumed
    Resumed,
    /// run from t = 0
    Started,
}

/// How a case ended and how it was run, or the error that stops the sweep.
pub(super) type CaseResult = Result<(CaseOutcome, Start)>;

/// Whether an earlier run of a case can be kept or resumed (`--resume`).
pub(super) fn earlier(dir: &Path) -> Option<Start> {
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
pub(super) fn run_case(sweep: &Sweep, case: &Case, cases_dir: &Path, config: &RunConfig) -> CaseResult {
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
pub(super) const PLAN_FILE: &str = "plan.json";

/// Check (resume) or write (fresh) the plan of the sweep in `out`. Resuming a folder that holds
/// no sweep yet starts it (so a batch script can always pass `--resume`).
pub(super) fn claim_folder(out: &Path, plan: &Plan, resume: bool) -> Result<()> {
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
pub(super) struct ShardFile {
    pub(super) shard: ShardInfo,
    pub(super) sweep: Plan,
}

#[derive(Serialize, Deserialize)]
pub(super) struct ShardInfo {
    pub(super) index: usize,
    pub(super) count: usize,
    pub(super) cases: Vec<usize>,
    /// Whether every case of the shard has ended (written at the start as false, so a killed
    /// shard says so to `merge`).
    #[serde(default = "finished_default")]
    pub(super) finished: bool,
    /// How each case stands, by index: `pending`, `completed`, `failed`, `interrupted`.
    #[serde(default)]
    pub(super) status: BTreeMap<usize, String>,
}

/// shard.json files written before `finished` existed were written at the end.
pub(super) fn finished_default() -> bool {
    true
}

pub(super) fn write_shard_file(
    out: &Path,
    plan: &Plan,
    s: Shard,
    status: &BTreeMap<usize, String>,
) -> Result<()> {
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
