//! Bearing benchmarks.
//!
//! - Issue 4 targets: one Jones–Harris solve of the paper's 15-ball Table-2 right bearing at
//!   speed (1180 N axial, 10000 rpm, outer control; target < 5 ms) and one evaluation of the
//!   5-DOF spring of notes §3.1 with its analytic stiffness (target < 2 µs).
//! - `broad_phase/{brute_force,bvh}/{12,15}_balls/{contact,film}`: one ball–pocket broad-phase
//!   call (`PocketCandidates::candidates_at`) for the Table-2 left (12 balls, pitch 65.004 mm) and
//!   right (15 balls, pitch 70.004 mm) bearings, balls spread inside their pockets (some within
//!   σ of the wall), the cage displaced and turned; `contact` is the reach σ of a contact-only
//!   pocket, `film` the infinite reach of a pocket film law (every ball a candidate).
//! - `dynamic_bearing/rhs_axial_preload`: one `Model::rhs` of `scenes/bearing-axial-preload.toml`
//!   (12 balls, cage, shaft; throughput counted in balls), and a printed line per bearing and per
//!   ball.
//! - A printed line (not a criterion bench, it takes seconds): simulated ms per wall second of
//!   that scene, integrating its first 1 ms with its own integrator settings.
//!
//! - `laws/*`: one call of each default tribology law as the dynamic bearing makes it: ADORE
//!   traction for the 9 strips of a contact (`coefficients`), the Hamrock–Dowson film of a
//!   contact, the Brewe–Hamrock pocket film, the short-bearing land film.
//! - `coupled/rhs_table2_asymmetric`: one `Model::rhs` of `scenes/paper-table2-asymmetric.toml`
//!   (27 balls, 2 cages, the 11-node rotor, 9 strips) at its static-equilibrium start at 5400 and
//!   at 10000 rpm (issue 7: 25 µs or less), and `coupled/element_10000rpm/<name>` each bearing
//!   element of it alone (`Model::time_element`: one `apply`, the bodies' kinematics prepared
//!   once). `raceway bench SCENE` prints the same figures.
//!
//! Run `cargo bench --bench bearing` (add `-- --quick` for a short run, and a name filter such as
//! `broad_phase` to run a part).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use raceway_bearing as _; // typetag registration of the plugin's components and elements
use raceway_bearing::broad_phase::{BroadPhase, PocketCandidates};
use raceway_bearing::geometry::{BearingGeometry, GeometrySpec};
use raceway_bearing::{JonesHarris, JonesHarrisOptions, Operating, SpringModel};
use raceway_core::math::{Quat, Vec3};
use raceway_core::model::Model;
use raceway_core::scene::Override;
use raceway_core::scene::{InitialState, LoadedScene};
use raceway_core::sim::{self, make_integrator};
use raceway_core::units::{Angle, Length};
use raceway_tribology::ehl::{FilmInput, FilmThickness, HamrockDowson};
use raceway_tribology::hertz::HertzMethod;
use raceway_tribology::hydro::{
    BreweHamrock, LandHydrodynamics, LandInput, PocketHydrodynamics, PocketInput, ShortBearingPiFilm,
};
use raceway_tribology::traction::{Adore, AdoreParams, TractionInput, TractionLaw};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::{Duration, Instant};

fn right_bearing() -> BearingGeometry {
    let spec = GeometrySpec {
        ball_count: 15,
        ball_diameter: Length::si(12.3e-3),
        pitch_diameter: Length::si(70.004e-3),
        contact_angle: Some(Angle::si(15f64.to_radians())),
        diametral_clearance: None,
        radial_clearance: None,
        inner_conformity: 0.52,
        outer_conformity: 0.53,
        inner_race_clearance: None,
        outer_race_clearance: None,
        inner_shoulder_diameter: None,
        outer_shoulder_diameter: None,
    };
    BearingGeometry::new(&spec, None, None, None, None, HertzMethod::Exact).expect("geometry")
}

fn bearing(c: &mut Criterion) {
    let g = right_bearing();
    let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions::default());
    let op = Operating::axial(1180.0, 10000.0 * std::f64::consts::PI / 30.0);
    c.bench_function("jones_harris_15_balls_10000rpm", |b| b.iter(|| jh.solve(black_box(&op)).unwrap()));
    let spring = SpringModel::new(&g, 1.0);
    let q = [30e-6, 8e-6, -5e-6, 2e-4, -1.5e-4];
    c.bench_function("spring_5dof_with_stiffness_15_balls", |b| {
        b.iter(|| spring.evaluate(black_box(&q), black_box(0.3)))
    });
}

/// Pocket centres (cage frame) as the ball–pocket element lays them out, ball centres (inertial)
/// spread inside their pockets, and the cage pose.
fn pockets(
    z: usize,
    pitch_diameter: f64,
    half_clearance: f64,
    sigma: f64,
) -> (Vec<Vec3>, Vec<Vec3>, Quat, Vec3) {
    let rotation = Quat::from_scaled_axis(Vec3::new(0.7, 2e-4, -1e-4));
    let position = Vec3::new(2e-5, -5e-5, 3e-5);
    let mut centres = Vec::with_capacity(z);
    let mut balls = Vec::with_capacity(z);
    for j in 0..z {
        let (s, c) = (2.0 * PI * j as f64 / z as f64).sin_cos();
        let centre = Vec3::new(0.0, 0.5 * pitch_diameter * c, 0.5 * pitch_diameter * s);
        let (tangent, radial) = (Vec3::new(0.0, -s, c), Vec3::new(0.0, c, s));
        // every third ball within σ of its wall, the others at 10 %…90 % of the clearance
        let h = if j % 3 == 0 { 0.5 * sigma } else { half_clearance * (0.1 + 0.8 * (j as f64 / z as f64)) };
        let (rho, phi) = (half_clearance - h, 1.3 * j as f64);
        let local = centre + Vec3::x() * (rho * phi.cos()) + tangent * (rho * phi.sin()) + radial * 1e-5;
        centres.push(centre);
        balls.push(position + rotation * local);
    }
    (centres, balls, rotation, position)
}

fn broad_phase(c: &mut Criterion) {
    let (d, half_clearance, sigma) = (12.3e-3, 0.1e-3, 0.1414e-6);
    let mut g = c.benchmark_group("broad_phase");
    for (z, pitch) in [(12, 65.004e-3), (15, 70.004e-3)] {
        let (centres, balls, q, r) = pockets(z, pitch, half_clearance, sigma);
        for (kind, label) in [(BroadPhase::BruteForce, "brute_force"), (BroadPhase::Bvh, "bvh")] {
            let mut pc = PocketCandidates::new(kind, &centres, d, half_clearance);
            let mut out = Vec::with_capacity(z);
            for (reach, case) in [(sigma, "contact"), (f64::INFINITY, "film")] {
                pc.set_reach(reach);
                g.bench_function(BenchmarkId::new(label, format!("{z}_balls/{case}")), |b| {
                    b.iter(|| {
                        out.clear();
                        pc.candidates_at(black_box(&balls), black_box(&q), black_box(&r), &mut out);
                        black_box(&out);
                    })
                });
            }
        }
    }
    g.finish();
}

const BALLS: u64 = 12;

fn axial_preload() -> (LoadedScene, Model, Vec<f64>) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/bearing-axial-preload.toml");
    let scene = LoadedScene::from_file(std::path::Path::new(path), &[]).unwrap_or_else(|e| panic!("{e}"));
    let model = scene.build().unwrap_or_else(|e| panic!("{e}"));
    assert!(
        matches!(scene.scene.simulation.initial_state, InitialState::AsGiven),
        "the bench starts from the scene's initial state"
    );
    let y0 = model.initial_state();
    (scene, model, y0)
}

fn dynamic_bearing(c: &mut Criterion) {
    let (scene, mut model, y0) = axial_preload();
    let mut dy = vec![0.0; y0.len()];

    // per bearing and per ball, once, by a plain timed loop
    let n = 2000;
    for _ in 0..100 {
        model.rhs(0.0, &y0, &mut dy);
    }
    let start = Instant::now();
    for _ in 0..n {
        model.rhs(black_box(0.0), black_box(&y0), &mut dy);
        black_box(&dy);
    }
    let per = start.elapsed().as_secs_f64() / n as f64;
    eprintln!(
        "rhs bearing-axial-preload: {:.2} µs per bearing ({BALLS} balls), {:.2} µs per ball",
        per * 1e6,
        per * 1e6 / BALLS as f64
    );

    let mut g = c.benchmark_group("dynamic_bearing");
    g.throughput(Throughput::Elements(BALLS));
    g.bench_function("rhs_axial_preload", |b| {
        b.iter(|| {
            model.rhs(black_box(0.0), black_box(&y0), &mut dy);
            black_box(&dy);
        })
    });
    g.finish();

    // simulated time per wall second over the first millisecond, the scene's own settings
    // (three runs from the initial state; the median is printed)
    let t_end = 1e-3_f64.min(scene.scene.simulation.duration.value());
    let mut walls = Vec::with_capacity(3);
    for _ in 0..3 {
        let (_, mut model, y0) = axial_preload();
        let start = Instant::now();
        let mut integ = make_integrator(&mut model, &scene.scene.simulation, &y0).expect("start");
        while integ.t() < t_end {
            integ.step(&mut model, t_end).unwrap_or_else(|e| panic!("{e}"));
        }
        walls.push((start.elapsed().as_secs_f64(), integ.stats()));
    }
    walls.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (wall, s) = walls[1];
    eprintln!(
        "integrate bearing-axial-preload 0..{:.1} ms: {:.3} s wall (median of 3), {:.1} simulated ms per wall s \
         ({} steps, {} rejected, {} rhs, mean h {:.3e} s, {:.2} µs per rhs incl. integrator)",
        t_end * 1e3,
        wall,
        t_end * 1e3 / wall,
        s.steps,
        s.rejected,
        s.rhs_evaluations,
        t_end / s.steps as f64,
        wall / s.rhs_evaluations as f64 * 1e6
    );
}

fn laws(c: &mut Criterion) {
    let mut g = c.benchmark_group("laws");
    let adore = Adore::new(AdoreParams::default()).unwrap();
    // the 9 strips of an inner contact at 10000 rpm: slips through zero across the ellipse
    let inputs: Vec<TractionInput> = (0..9)
        .map(|k| TractionInput {
            slip_velocity: [-0.4 + 0.1 * k as f64, 0.05 - 0.01 * k as f64],
            entrainment_speed: 17.0,
            pressure: 1.2e9,
            film_thickness: 0.0,
        })
        .collect();
    let mut mu = vec![[0.0; 2]; 9];
    g.throughput(Throughput::Elements(9));
    g.bench_function("adore_9_strips", |b| {
        b.iter(|| {
            adore.coefficients(black_box(&inputs), &mut mu);
            black_box(&mu);
        })
    });
    g.throughput(Throughput::Elements(1));
    let contact = right_bearing().contact(true, 15f64.to_radians().cos()).unwrap();
    let film = FilmInput {
        contact,
        load: 400.0,
        entrainment_speed: 17.0,
        slide_roll_ratio: 0.01,
        viscosity: 0.0125,
        pressure_viscosity: 1.28e-8,
    };
    let hd = HamrockDowson::default();
    g.bench_function("hamrock_dowson_film", |b| b.iter(|| hd.thickness(black_box(&film))));
    let pocket = PocketInput {
        rx: 6.2e-3,
        ry: 1.2,
        viscosity: 0.0125,
        film_thickness: 20e-6,
        entrainment_speed: 3.0,
        film_rate: -1e-3,
    };
    let bh = BreweHamrock::default();
    g.bench_function("brewe_hamrock_pocket", |b| b.iter(|| bh.force(black_box(&pocket))));
    let land = LandInput {
        radius: 36e-3,
        width: 17e-3,
        clearance: 0.2e-3,
        viscosity: 0.0125,
        eccentricity_ratio: 0.4,
        eccentricity_rate: 1.0,
        whirl_speed: 300.0,
        journal_speed: 430.0,
        bearing_speed: 0.0,
    };
    let sb = ShortBearingPiFilm { max_eccentricity_ratio: 0.995 };
    g.bench_function("short_bearing_land", |b| b.iter(|| sb.force(black_box(&land))));
    g.finish();
}

fn coupled(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/paper-table2-asymmetric.toml");
    let mut g = c.benchmark_group("coupled");
    for rpm in [5400, 10000] {
        let set = Override::parse(&format!("component.0.speed=\"{rpm} rpm\"")).unwrap();
        let scene =
            LoadedScene::from_file(std::path::Path::new(path), &[set]).unwrap_or_else(|e| panic!("{e}"));
        let model = scene.build().unwrap_or_else(|e| panic!("{e}"));
        let (mut model, y0) = sim::start(&scene, model).unwrap_or_else(|e| panic!("{e}"));
        let mut dy = vec![0.0; y0.len()];
        g.bench_function(BenchmarkId::new("rhs_table2_asymmetric", format!("{rpm}rpm")), |b| {
            b.iter(|| {
                model.rhs(black_box(0.0), black_box(&y0), &mut dy);
                black_box(&dy);
            })
        });
        // each bearing element of the scene alone (the bodies' kinematics prepared once)
        if rpm == 10000 {
            let names: Vec<(usize, String)> = model
                .time_elements(0.0, &y0, 1)
                .into_iter()
                .enumerate()
                .filter(|(_, (n, _))| n.starts_with("left.") || n.starts_with("right."))
                .map(|(i, (n, _))| (i, n))
                .collect();
            for (i, name) in names {
                g.bench_function(BenchmarkId::new("element_10000rpm", &name), |b| {
                    b.iter_custom(|iters| {
                        Duration::from_secs_f64(
                            model.time_element(i, 0.0, &y0, iters as usize) * iters as f64,
                        )
                    })
                });
            }
        }
    }
    g.finish();
}

criterion_group!(benches, bearing);
criterion_group! {
    name = dynamic;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    targets = broad_phase, dynamic_bearing, laws, coupled
}
criterion_main!(benches, dynamic);
