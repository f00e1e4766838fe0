//! Issue 7: what the speed-ups must not change, and what the right-hand side must not do.
//!
//! - The accuracy check: a 50 ms run of `scenes/paper-table2-asymmetric.toml` at its 5400 rpm
//!   with the scene's own tolerances gives the same disk-displacement spectrum peaks (frequency
//!   and amplitude within 0.5 %) and RMS (within 1 %) as the reference settings, the same scene
//!   with tolerances 100 times tighter (rtol 1e-8, every atol ÷ 100; that reference differs from
//!   one 1000 times tighter by 2e-6 in RMS and 3e-5 in the peak amplitudes). Run with
//!   `-- --nocapture` for the figures.
//! - `Model::rhs` of that scene allocates nothing (a counting global allocator).
//!
//! Speed itself is measured by benchmarks (`raceway bench`, `cargo bench --bench bearing`), never
//! asserted here.

use raceway::plot::run_data::RunData;
use raceway_bearing as _;
use raceway_core::analysis::spectrum::{Window, amplitude_spectrum, peaks, rms};
use raceway_core::scene::{LoadedScene, Override};
use raceway_core::sim::{self, RunOptions};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// Counts the allocations of the threads that turned `COUNTING` on (tests run in parallel, so
/// the others must not count).
struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

fn counting() -> bool {
    COUNTING.with(|c| c.get())
}

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract is the system allocator's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/paper-table2-asymmetric.toml");

fn load(sets: &[&str]) -> LoadedScene {
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_file(Path::new(SCENE), &o).unwrap_or_else(|e| panic!("{e}"))
}

fn run(dir: &Path, sets: &[&str]) -> RunData {
    let scene = load(sets);
    let s = sim::run(
        &scene,
        RunOptions { out_dir: dir.to_path_buf(), duration: Some(0.05), progress: None, stop: None },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    eprintln!("measured: {sets:?}: {} steps, {} rejected", s.solver.steps, s.solver.rejected);
    RunData::open(dir).unwrap()
}

#[test]
fn default_tolerances_match_the_tight_reference_on_the_disk_spectrum() {
    let tmp = tempfile::tempdir().unwrap();
    let ours = run(&tmp.path().join("default"), &[]);
    let reference = run(
        &tmp.path().join("reference"),
        &[
            "simulation.rtol=1e-8",
            "simulation.atol={ length = \"1e-11 m\", velocity = \"1e-7 m/s\", angular_velocity = \"1e-5 rad/s\", spin = \"1e-4 rad/s\" }",
        ],
    );
    let rate = 1.0 / (ours.time()[1] - ours.time()[0]);
    for dof in ["u_y", "u_z"] {
        let name = format!("rotor.n5.{dof}");
        let x = ours.channel(&name).unwrap().values;
        let r = reference.channel(&name).unwrap().values;
        let (rms_ours, rms_ref) = (rms(&x), rms(&r));
        eprintln!("measured: disk {dof} RMS {rms_ours:.6e} m, reference {rms_ref:.6e} m");
        assert!((rms_ours / rms_ref - 1.0).abs() < 0.01, "{dof}: RMS {rms_ours:e} vs reference {rms_ref:e}");
        let spectrum = |v: &[f64]| amplitude_spectrum(v, rate, Window::Hann, true).unwrap();
        let (sp_ours, sp_ref) = (spectrum(&x), spectrum(&r));
        let found = peaks(&sp_ours, 8, 1.0, f64::INFINITY);
        let wanted = peaks(&sp_ref, 8, 1.0, f64::INFINITY);
        // the reference's peaks of at least 5 % of its largest: the 1× line, the bending mode
        // ringing from the start and the lowest whirl (the rest is leakage)
        let largest = wanted[0].amplitude;
        let strong: Vec<_> = wanted.iter().filter(|p| p.amplitude >= 0.05 * largest).collect();
        assert!(strong.len() >= 2, "{dof}: the reference spectrum has {strong:?}");
        for p in strong {
            let q = found
                .iter()
                .min_by(|a, b| {
                    (a.frequency - p.frequency).abs().total_cmp(&(b.frequency - p.frequency).abs())
                })
                .unwrap();
            let (df, da) = (q.frequency / p.frequency - 1.0, q.amplitude / p.amplitude - 1.0);
            eprintln!(
                "measured: disk {dof} peak {:.3} Hz {:.4e} m, reference {:.3} Hz {:.4e} m ({df:+.1e}, {da:+.1e})",
                q.frequency, q.amplitude, p.frequency, p.amplitude
            );
            assert!(df.abs() < 0.005 && da.abs() < 0.005, "{dof}: peak {q:?} against the reference's {p:?}");
        }
    }
}

#[test]
fn the_right_hand_side_allocates_nothing() {
    let scene = load(&[]);
    let model = scene.build().unwrap_or_else(|e| panic!("{e}"));
    let (mut model, y0) = sim::start(&scene, model).unwrap_or_else(|e| panic!("{e}"));
    let mut dy = vec![0.0; y0.len()];
    // a state away from the start, with every contact loaded differently
    let mut y = y0.clone();
    for (i, v) in y.iter_mut().enumerate() {
        *v *= 1.0 + 1e-7 * ((i % 7) as f64 - 3.0);
    }
    model.rhs(0.0, &y0, &mut dy);
    // the counter counts (this thread's allocations)
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    std::hint::black_box(vec![1.0f64; 3]);
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::SeqCst), 1);
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    for k in 0..50 {
        model.rhs(1e-6 * k as f64, if k % 2 == 0 { &y0 } else { &y }, &mut dy);
    }
    COUNTING.with(|c| c.set(false));
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(dy.iter().all(|v| v.is_finite()));
    assert_eq!(n, 0, "Model::rhs allocated {n} times in 50 evaluations");
}
