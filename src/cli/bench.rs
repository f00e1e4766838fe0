//! `raceway bench SCENE`: how fast a scene runs — simulated time per wall time, right-hand-side
//! evaluations, steps, rejected steps, wall time per right-hand side (in the run and timed alone),
//! peak memory.

use super::load_scene;
use anyhow::{Result, bail};
use raceway_core::sim::{self, RunOptions};
use raceway_core::units::Time;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// The arguments of `raceway bench`.
#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// Simulated time to measure, e.g. "10 ms" [default: the scene's duration].
    #[arg(long)]
    pub duration: Option<String>,
    /// Override a scene value (see `run --help`). Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// What `raceway bench` measured.
#[derive(Debug, Serialize)]
pub struct BenchResult {
    /// Simulated time (s).
    pub simulated_s: f64,
    /// Wall time of the run, the start (static equilibrium, initial state) included (s).
    pub wall_s: f64,
    /// Simulated seconds per wall second.
    pub simulated_per_wall: f64,
    /// Wall seconds per simulated second.
    pub wall_per_simulated: f64,
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Mean accepted step (s).
    pub mean_step_s: f64,
    /// Wall time per right-hand side, the whole run divided by the evaluations (µs): an upper
    /// bound of one evaluation's cost (recording and the start are in it).
    pub wall_per_rhs_us: f64,
    /// One right-hand side timed alone at the initial state (µs): the median of 5 rounds of
    /// evaluations lasting about 0.2 s each, after a warm-up.
    pub rhs_alone_us: f64,
    /// Where one right-hand side's time goes: each force element's `apply` (µs), then
    /// "everything else" (the bodies' own terms, the mass solves, assembly).
    pub rhs_breakdown_us: Vec<(String, f64)>,
    /// Length of the state vector.
    pub state_len: usize,
    /// Peak resident memory of the process (MB), where the OS reports it.
    pub peak_rss_mb: Option<f64>,
}

/// Peak resident set size of this process (MB), from getrusage (Linux reports KiB).
fn peak_rss_mb() -> Option<f64> {
    let mut u = std::mem::MaybeUninit::<libc::rusage>::zeroed();
    // SAFETY: getrusage fills the struct it is given; RUSAGE_SELF is always valid.
    let rc = unsafe { libc::getrusage(libc::RUSAGE_SELF, u.as_mut_ptr()) };
    if rc != 0 {
        return None;
    }
    // SAFETY: getrusage returned 0, so it wrote the struct.
    let u = unsafe { u.assume_init() };
    (cfg!(target_os = "linux") && u.ru_maxrss > 0).then(|| u.ru_maxrss as f64 / 1024.0)
}

/// Wall time of one `Model::rhs` at the scene's initial state (µs), the median of 5 rounds, and
/// its breakdown by force element.
fn rhs_alone(loaded: &raceway_core::scene::LoadedScene) -> Result<(f64, Vec<(String, f64)>)> {
    let model = loaded.build().map_err(|e| anyhow::anyhow!("{e}"))?;
    let (mut model, y0) = sim::start(loaded, model).map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut dy = vec![0.0; y0.len()];
    // calibrate the round length to about 0.2 s
    let t0 = Instant::now();
    let mut n = 0u64;
    while t0.elapsed().as_secs_f64() < 0.05 {
        model.rhs(0.0, std::hint::black_box(&y0), &mut dy);
        n += 1;
    }
    let per_round = (n * 4).max(1);
    let mut rounds: Vec<f64> = (0..5)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..per_round {
                model.rhs(0.0, std::hint::black_box(&y0), &mut dy);
            }
            t.elapsed().as_secs_f64() / per_round as f64 * 1e6
        })
        .collect();
    rounds.sort_by(f64::total_cmp);
    let total = rounds[2];
    let mut parts: Vec<(String, f64)> =
        model.time_elements(0.0, &y0, per_round as usize).into_iter().map(|(n, s)| (n, s * 1e6)).collect();
    let elements: f64 = parts.iter().map(|p| p.1).sum();
    parts.push(("everything else".into(), (total - elements).max(0.0)));
    Ok((total, parts))
}

/// Runs `raceway bench`: the scene is run once (recording into a temporary directory that is
/// then removed) and its solver statistics and wall time reported.
pub fn bench(args: &BenchArgs) -> Result<()> {
    let loaded = load_scene(&args.scene, &args.set)?;
    let duration = match &args.duration {
        Some(d) => {
            let t = Time::parse(d).map_err(|e| anyhow::anyhow!("--duration: {e}"))?.value();
            if t <= 0.0 {
                bail!("--duration must be positive");
            }
            Some(t)
        }
        None => None,
    };
    let dir = std::env::temp_dir().join(format!("raceway-bench-{}", std::process::id()));
    let result = sim::run(&loaded, RunOptions { out_dir: dir.clone(), duration, progress: None, stop: None });
    let _ = std::fs::remove_dir_all(&dir);
    let s = match result {
        Ok(s) => s,
        Err(e) => bail!("the run failed: {e}"),
    };
    let (rhs_alone_us, rhs_breakdown_us) = rhs_alone(&loaded)?;
    let st = &s.solver;
    let r = BenchResult {
        simulated_s: s.t_reached,
        wall_s: s.wall_time_s,
        simulated_per_wall: s.t_reached / s.wall_time_s,
        wall_per_simulated: s.wall_time_s / s.t_reached,
        steps: st.steps,
        rejected: st.rejected,
        rhs_evaluations: st.rhs_evaluations,
        mean_step_s: s.t_reached / st.steps.max(1) as f64,
        wall_per_rhs_us: s.wall_time_s / st.rhs_evaluations.max(1) as f64 * 1e6,
        rhs_alone_us,
        rhs_breakdown_us,
        state_len: s.state_len,
        peak_rss_mb: peak_rss_mb(),
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
        return Ok(());
    }
    println!("bench of {} ({} state entries)", args.scene.display(), r.state_len);
    println!("  simulated            {:.6} s in {:.3} s wall", r.simulated_s, r.wall_s);
    println!(
        "  speed                {:.4} simulated s per wall s ({:.1} wall s per simulated s)",
        r.simulated_per_wall, r.wall_per_simulated
    );
    println!(
        "  steps                {} accepted, {} rejected, mean step {:.3e} s",
        r.steps, r.rejected, r.mean_step_s
    );
    println!(
        "  right-hand sides     {} ({:.2} µs wall each, start and recording included)",
        r.rhs_evaluations, r.wall_per_rhs_us
    );
    println!(
        "  one right-hand side  {:.2} µs alone (median of 5 rounds at the initial state)",
        r.rhs_alone_us
    );
    for (name, us) in &r.rhs_breakdown_us {
        println!("    {name:<28} {us:>8.2} µs  {:>5.1} %", 100.0 * us / r.rhs_alone_us);
    }
    match r.peak_rss_mb {
        Some(m) => println!("  peak resident memory {m:.1} MB"),
        None => println!("  peak resident memory not reported by this OS"),
    }
    Ok(())
}
