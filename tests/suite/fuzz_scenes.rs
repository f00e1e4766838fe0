//! A property test over mutated shipped scenes (issue 12): with a fixed seed, values of every
//! `scenes/*.toml` are mutated (scaled by powers of ten, negated, zeroed, made huge, their units
//! swapped, keys removed, arrays grown), then loaded, built and run for a few milliseconds. The
//! property: no panic, no run over 10 s (a watchdog raises the stop flag; a run it had to stop
//! counts as a hang), no abort (an abort would end this process and fail the test). Scene
//! errors and failed runs are fine: they are the clear answers the caps and checks give.
//!
//! Each input's work is bounded as a short test run's: its duration is cut to 2 ms, its records
//! capped at 50 MB (`output.max_size`) and its steps at 1000 per output interval
//! (`simulation.max_steps`), so what is left slow is a hang, not a long or stiff scene the caps
//! would stop. The step cap is set well below what the 10 s watchdog allows on a quiet machine:
//! a crawling dynamic bearing system (a 1 m unbalance on the Table-2 rotor) spends ~1.7 ms of
//! debug-build CPU per step, so 5000 steps (8.7 s) passed or failed with the machine's load.
//!
//! In CI it runs for `RACEWAY_FUZZ_SECONDS` (default 20) seconds; the longer documented run is
//! `RACEWAY_FUZZ_SECONDS=600 cargo test --workspace --release --test suite fuzz_scenes:: -- --nocapture`
//! (VALIDATION.md, "Reliability").

use raceway_bearing as _;
use raceway_core::scene::{LoadedScene, Override};
use raceway_core::sim::{self, RunError, RunOptions};
use std::panic::AssertUnwindSafe;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// xorshift64*: a small seeded generator, the same sequence on every machine.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
}

/// Paths to every leaf value of a table (tables and arrays walked).
fn leaves(v: &toml::Value, path: Vec<String>, out: &mut Vec<Vec<String>>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                let mut p = path.clone();
                p.push(k.clone());
                out.push(p.clone());
                leaves(x, p, out);
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                let mut p = path.clone();
                p.push(format!("#{i}"));
                out.push(p.clone());
                leaves(x, p, out);
            }
        }
        _ => {}
    }
}

fn at<'a>(v: &'a mut toml::Value, path: &[String]) -> Option<&'a mut toml::Value> {
    let mut cur = v;
    for seg in path {
        cur = match (seg.strip_prefix('#'), cur) {
            (Some(i), toml::Value::Array(a)) => a.get_mut(i.parse::<usize>().ok()?)?,
            (None, toml::Value::Table(t)) => t.get_mut(seg)?,
            _ => return None,
        };
    }
    Some(cur)
}

const UNITS: &[&str] = &["mm", "m", "rpm", "Hz", "N", "kg", "s", "ms", "GPa", "rad/s", "N/m", "deg", ""];

fn mutate_number(x: f64, rng: &mut Rng) -> f64 {
    match rng.below(7) {
        0 => -x,
        1 => 0.0,
        2 => x * 10f64.powi(rng.below(25) as i32 - 12),
        3 => 1e308,
        4 => 1e6,
        5 => x + 1.0,
        _ => f64::from_bits(rng.next() >> 2), // any finite-ish value
    }
}

fn mutate_leaf(v: &mut toml::Value, rng: &mut Rng) {
    *v = match v.clone() {
        toml::Value::Integer(i) => match rng.below(4) {
            0 => toml::Value::Integer(-i),
            1 => toml::Value::Integer(1_000_000),
            2 => toml::Value::Integer(0),
            _ => toml::Value::Float(i as f64 + 0.5),
        },
        toml::Value::Float(x) => toml::Value::Float(mutate_number(x, rng)),
        toml::Value::Boolean(b) => toml::Value::Boolean(!b),
        toml::Value::String(s) => {
            let split = s.find(|c: char| c.is_ascii_alphabetic() || c == ' ').unwrap_or(s.len());
            match (s[..split].trim().parse::<f64>(), rng.below(3)) {
                (Ok(x), 0 | 1) => {
                    toml::Value::String(format!("{} {}", mutate_number(x, rng), s[split..].trim()))
                }
                (Ok(x), _) => toml::Value::String(format!("{x} {}", UNITS[rng.below(UNITS.len())])),
                (Err(_), 0) => toml::Value::String(String::new()),
                (Err(_), _) => toml::Value::String(format!("{s}x")),
            }
        }
        toml::Value::Array(mut a) if !a.is_empty() => {
            let i = rng.below(a.len());
            let copy = a[i].clone();
            if rng.chance(0.5) {
                a.push(copy)
            } else {
                a.remove(i);
            }
            toml::Value::Array(a)
        }
        other => other,
    };
}

fn remove_leaf(v: &mut toml::Value, path: &[String]) {
    if let Some((last, parent)) = path.split_last()
        && let Some(toml::Value::Table(t)) = at(v, parent)
    {
        t.remove(last);
    }
}

/// One mutated scene's text.
fn mutated(base: &toml::Value, rng: &mut Rng) -> String {
    let mut v = base.clone();
    let mut paths = Vec::new();
    leaves(&v, Vec::new(), &mut paths);
    for _ in 0..1 + rng.below(3) {
        let p = &paths[rng.below(paths.len())];
        if rng.chance(0.15) {
            remove_leaf(&mut v, p);
        } else if let Some(leaf) = at(&mut v, p) {
            mutate_leaf(leaf, rng);
        }
    }
    let text = toml::to_string(&v).unwrap_or_default();
    if rng.chance(0.1) {
        // a text-level cut: a file truncated mid-line
        let cut = rng.below(text.len());
        return text.chars().take(cut).collect();
    }
    text
}

#[derive(Default, Debug)]
struct Tally {
    inputs: usize,
    scene_errors: usize,
    completed: usize,
    failed: usize,
    panics: Vec<String>,
    hangs: Vec<String>,
}

#[test]
fn mutated_shipped_scenes_never_panic_hang_or_abort() {
    let seconds: f64 =
        std::env::var("RACEWAY_FUZZ_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(20.0);
    let dir = format!("{}/scenes", env!("CARGO_MANIFEST_DIR"));
    let mut bases: Vec<(String, toml::Value)> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.path().extension().is_some_and(|x| x == "toml"))
        .map(|e| {
            let text = std::fs::read_to_string(e.path()).unwrap();
            (e.file_name().to_string_lossy().into_owned(), toml::from_str(&text).unwrap())
        })
        .collect();
    bases.sort_by(|a, b| a.0.cmp(&b.0));
    let tmp = tempfile::tempdir().unwrap();
    let mut rng = Rng(0x5eed_1234_abcd_ef01);
    let mut tally = Tally::default();
    let t0 = Instant::now();
    // quiet the default hook: a panic is counted (and its message kept) below
    std::panic::set_hook(Box::new(|_| {}));
    // RACEWAY_FUZZ_ONLY=N runs input N alone (the same seed makes the same inputs), to reproduce
    let only: Option<usize> = std::env::var("RACEWAY_FUZZ_ONLY").ok().and_then(|s| s.parse().ok());
    while t0.elapsed().as_secs_f64() < seconds {
        let (name, base) = &bases[tally.inputs % bases.len()];
        let text = mutated(base, &mut rng);
        tally.inputs += 1;
        if only.is_some_and(|n| n != tally.inputs) {
            if only.is_some_and(|n| n < tally.inputs) {
                break;
            }
            continue;
        }
        let out = tmp.path().join(format!("case{}", tally.inputs % 8));
        let started = Instant::now();
        let stop = Arc::new(AtomicBool::new(false));
        let done = Arc::new(AtomicBool::new(false));
        let watchdog = {
            let (stop, done) = (stop.clone(), done.clone());
            std::thread::spawn(move || {
                let t = Instant::now();
                while !done.load(Ordering::Relaxed) && t.elapsed() < Duration::from_secs(10) {
                    std::thread::sleep(Duration::from_millis(10));
                }
                stop.store(!done.load(Ordering::Relaxed), Ordering::Relaxed);
            })
        };
        let result = std::panic::catch_unwind(AssertUnwindSafe(|| {
            // the scene as mutated, its work bounded as a short test run's: duration cut to 2 ms
            // when longer (shipped scenes run for seconds; a mutated shorter duration stays),
            // records capped at 50 MB (a mutated rate of 1 GHz is then refused by the cap, as a
            // 1e12 Hz one is by the default cap), at most 1000 steps per output interval
            let fixed = [
                Override { path: "output.checkpoint".into(), value: "\"1000 s\"".into() },
                Override { path: "output.max_size".into(), value: "\"50 MB\"".into() },
                Override { path: "simulation.max_steps".into(), value: "1000".into() },
            ];
            let dir = tmp.path().to_path_buf();
            let scene = LoadedScene::from_str(&text, name, dir.clone(), &fixed).map(|s| {
                if s.scene.simulation.duration.value() <= 2e-3 {
                    return s;
                }
                let mut short = fixed.to_vec();
                short.push(Override { path: "simulation.duration".into(), value: "\"2 ms\"".into() });
                LoadedScene::from_str(&text, name, dir.clone(), &short).unwrap_or(s)
            });
            if only.is_some() {
                eprintln!(
                    "{:?}",
                    scene.as_ref().map(|s| (s.scene.simulation.duration, s.scene.output.max_size))
                );
            }
            match scene {
                Err(_) => 0,
                Ok(s) => match sim::run(&s, RunOptions { stop: Some(&stop), ..RunOptions::new(&out) }) {
                    Ok(_) => 1,
                    Err(RunError::Interrupted { .. }) => 3,
                    Err(RunError::Scene(_)) => 0,
                    Err(_) => 2,
                },
            }
        }));
        done.store(true, Ordering::Relaxed);
        watchdog.join().unwrap();
        let took = started.elapsed();
        let label = || format!("{name} (input {}):\n{text}", tally.inputs);
        let hung = matches!(result, Ok(3));
        match result {
            Ok(0) => tally.scene_errors += 1,
            Ok(1) => tally.completed += 1,
            Ok(3) => tally.hangs.push(label()),
            Ok(_) => tally.failed += 1,
            Err(p) => {
                let msg = p
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()));
                tally.panics.push(format!("{}: {}", msg.unwrap_or_default(), label()));
            }
        }
        if took > Duration::from_secs(10) && !hung {
            tally.hangs.push(format!("{:.1} s outside the integration: {}", took.as_secs_f64(), label()));
        }
    }
    let _ = std::panic::take_hook();
    let wall = t0.elapsed().as_secs_f64();
    eprintln!(
        "fuzz: {} inputs in {wall:.1} s ({:.1}/s): {} scene errors, {} completed, {} failed runs, {} panics, {} hangs",
        tally.inputs,
        tally.inputs as f64 / wall,
        tally.scene_errors,
        tally.completed,
        tally.failed,
        tally.panics.len(),
        tally.hangs.len()
    );
    assert!(only.is_some() || tally.inputs >= 10, "too few inputs tried: {tally:?}");
    assert!(tally.panics.is_empty(), "panics:\n{}", tally.panics.join("\n---\n"));
    assert!(tally.hangs.is_empty(), "hangs:\n{}", tally.hangs.join("\n---\n"));
}
