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
//! The stages live in their own files: `plan.rs` (the grid, each case's overrides, loading and
//! checking every case), `execute.rs` (running, resuming, shards), `assemble.rs` (the sweep's
//! files from the cases on disk) and `merge.rs` (joining shards); this file holds the types they
//! share.

pub mod files;
pub mod grid;
pub mod metrics;
pub mod results;
pub mod speeds;
pub mod waterfall;

pub use grid::{Case, Vary, parse_speeds};

mod assemble;
mod execute;
mod merge;
mod plan;

pub use assemble::assemble;
pub use execute::run;
pub use merge::merge;
pub use plan::{Sweep, plan};
#[allow(unused_imports)]
use {assemble::*, execute::*, merge::*, plan::*};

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
