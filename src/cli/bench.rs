//! `raceway bench SCENE`: how fast a scene runs — simulated time per wall time, right-hand-side
//! evaluations, steps, rejected steps, wall time per right-hand side, peak memory.

use super::load_scene;
use anyhow::{Result, bail};
use raceway_core::sim::{self, RunOptions};
use raceway_core::units::Time;
use serde::Serialize;
use std::path::PathBuf;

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
    let result = sim::run(&loaded, RunOptions { out_dir: dir.clone(), duration, progress: None });
    let _ = std::fs::remove_dir_all(&dir);
    let s = match result {
        Ok(s) => s,
        Err(e) => bail!("the run failed: {e}"),
    };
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
    match r.peak_rss_mb {
        Some(m) => println!("  peak resident memory {m:.1} MB"),
        None => println!("  peak resident memory not reported by this OS"),
    }
    Ok(())
}
