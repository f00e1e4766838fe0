//! The coupled bearing–rotor system (issue 6): the Table-2 rotor on its two dynamic ball bearings
//! (`scenes/paper-table2-asymmetric.toml`). Linearised analyses replace each dynamic bearing by
//! its Jones–Harris equivalent; a run starts from the static equilibrium of that equivalent.
//! Run with `-- --nocapture` for the measured figures.

use crate::common;

use raceway_bearing as _;
use raceway_bearing::component::bearings_in;
use raceway_bearing::quasistatic::{Operating, RingDof};
use raceway_core::analysis::modal::{Whirl, modal};
use raceway_core::analysis::static_equilibrium;
use raceway_core::model::Model;
use raceway_core::scene::{LoadedScene, Override};

const SCENE: &str = "scenes/paper-table2-asymmetric.toml";

fn scene(path: &str, sets: &[&str]) -> LoadedScene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_file(&path, &o).unwrap_or_else(|e| panic!("{e}"))
}

fn channel(model: &Model, name: &str) -> usize {
    model.channels().iter().position(|c| c.name == name).unwrap_or_else(|| panic!("no channel {name}"))
}

/// Built for analysis, each dynamic bearing is its Jones–Harris equivalent: the linearised
/// stiffness the engine takes from it equals the Jones–Harris 5×5 stiffness at the same ring
/// displacement (1 %), and the first bending pair of the rotor lies where the spring-bearing
/// model of the same layout puts it (`scenes/rotor-table2-ball-bearings.toml`, within 3 %: the
/// spring uses one contact constant at 15° and no centrifugal force).
#[test]
fn analyses_linearise_the_dynamic_bearings() {
    let w = 5400.0 * std::f64::consts::PI / 30.0;
    let loaded = scene(SCENE, &[]);
    let mut model = loaded.build_for_analysis().unwrap();
    assert!(model.structure.rigid.is_empty(), "balls and cages must not be built for analysis");
    let y = static_equilibrium(&mut model, w, false).unwrap();
    // the left bearing's ring displacement at the equilibrium, and Jones–Harris's stiffness there
    let b = &bearings_in(&loaded).unwrap()[0].component;
    let o = model.structure.layout.flex_offset[0] + 5;
    let q: [f64; 5] = std::array::from_fn(|i| y[o + i]);
    let sol =
        b.jones_harris().unwrap().solve(&Operating { speed: w, dofs: q.map(RingDof::Displacement) }).unwrap();
    // the engine's central-difference derivative of the element force at the same point
    let h = 1e-9;
    let mut worst: f64 = 0.0;
    for j in [0usize, 1, 2] {
        let mut f = [[0.0; 5]; 2];
        for (s, sign) in [(0, 1.0), (1, -1.0)] {
            let mut yy = y.clone();
            yy[o + j] += sign * h;
            let loads = model.element_forces(0.0, &yy);
            f[s] = std::array::from_fn(|i| loads[0][5 + i]);
        }
        for (i, row) in sol.stiffness.iter().enumerate().take(3) {
            let k_el = -(f[0][i] - f[1][i]) / (2.0 * h);
            let k_jh = row[j];
            if k_jh.abs() > 1e6 {
                worst = worst.max((k_el / k_jh - 1.0).abs());
            }
        }
    }
    eprintln!(
        "measured: element stiffness vs Jones–Harris, worst {worst:.2e} (k_xx {:.4e}, k_yy {:.4e}, k_zz {:.4e} N/m)",
        sol.stiffness[0][0], sol.stiffness[1][1], sol.stiffness[2][2]
    );
    // measured 5.4e-8: the element is the Jones–Harris reaction itself
    assert!(worst < 1e-5);
    let mut model = loaded.build_for_analysis().unwrap();
    let dynamic = modal(&mut model, w).unwrap();
    let mut spring_model = scene("scenes/rotor-table2-ball-bearings.toml", &[]).build_for_analysis().unwrap();
    let spring = modal(&mut spring_model, w).unwrap();
    let first = |m: &raceway_core::analysis::modal::ModalResult| {
        m.modes.iter().find(|x| x.whirl == Whirl::Forward).map(|x| x.frequency_hz).unwrap()
    };
    let (fd, fs) = (first(&dynamic), first(&spring));
    eprintln!("measured: first forward bending at 5400 rpm {fd:.2} Hz (spring-bearing model {fs:.2} Hz)");
    assert!((fd / fs - 1.0).abs() < 0.03);
}

/// A run of the coupled system from the static equilibrium of the Jones–Harris equivalent: the
/// disk stays at its static deflection (within 1 µm over 3 ms, against ~101 µm of sag) and the
/// bearings' vertical reactions carry the radial load plus the rotor's weight (1 %).
#[test]
fn coupled_run_starts_at_the_static_equilibrium() {
    let loaded = scene(SCENE, &["simulation.duration=\"3 ms\""]);
    let w = 5400.0 * std::f64::consts::PI / 30.0;
    let mut quasi = loaded.build_for_analysis().unwrap();
    let y_static = static_equilibrium(&mut quasi, w, false).unwrap();
    let uz_static = y_static[quasi.structure.layout.flex_offset[0] + 5 * 5 + 2];
    let model = loaded.build().unwrap();
    let names = ["rotor.n5.u_z", "left.outer_race.force.z", "right.outer_race.force.z"];
    let sel: Vec<_> = names.iter().map(|n| model.channels()[channel(&model, n)].clone()).collect();
    // the rotor's weight: the z entries of its consistent gravity load
    let rotor = &model.structure.flex[0];
    let g_load = rotor.uniform_acceleration_load(&raceway_core::math::Vec3::new(0.0, 0.0, -9.80665));
    let weight: f64 = -(0..rotor.nodes.len()).map(|n| g_load[5 * n + 2]).sum::<f64>();
    drop(model);
    // the two passes of `simulation.initial_state = "static_equilibrium"` (core/src/sim.rs)
    let hints = quasi.flex_displacements(&y_static);
    let model = loaded.build_for(raceway_core::model::BuildPurpose::Simulation, &hints).unwrap();
    let mut worst: f64 = 0.0;
    let (mut fz, mut n) = (0.0, 0.0);
    let (mut out, mut buf) = (vec![0.0; 3], Vec::new());
    common::integrate_model(&loaded, model, 5e-5, |t, y, m| {
        m.read_channels(t, y, &sel, &mut out, &mut buf);
        worst = worst.max((out[0] - uz_static).abs());
        fz += out[1] + out[2];
        n += 1.0;
    });
    let load = 5000.0 + weight;
    eprintln!(
        "measured: disk within {:.3} µm of its static sag {:.2} µm; vertical bearing loads {:.1} N for {load:.1} N",
        worst * 1e6,
        uz_static * 1e6,
        fz / n
    );
    assert!(worst < 1e-6);
    assert!(((fz / n).abs() / load - 1.0).abs() < 0.01);
}

/// `dynamics.preload = F` is the shift under which the bearing alone carries F axially at rest:
/// Jones–Harris at zero speed and zero ring displacement with that shift gives F back (1e-6),
/// for both bearings of the asymmetric pair (12 and 15 balls, opposite thrust directions); and a
/// shift together with a preload is refused.
#[test]
fn a_force_preload_is_the_shift_that_carries_it() {
    let loaded = scene(SCENE, &[]);
    for b in bearings_in(&loaded).unwrap() {
        let c = &b.component;
        let shift = c.preload_shift().unwrap();
        let jh = c.jones_harris().unwrap();
        let sol = jh.solve(&Operating { speed: 0.0, dofs: [RingDof::Displacement(0.0); 5] }).unwrap();
        let sense = c.thrust_direction.sense();
        eprintln!(
            "measured: {} shift {:.3} µm carries {:.3} N",
            c.name,
            shift * 1e6,
            -sense * sol.reaction[0]
        );
        assert!(shift > 20e-6 && shift < 40e-6, "{shift}");
        assert!((-sense * sol.reaction[0] / 1180.0 - 1.0).abs() < 1e-6, "{:?}", sol.reaction);
    }
    let both = LoadedScene::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE),
        &[Override::parse("left.dynamics.preload_shift=\"30 um\"").unwrap()],
    )
    .unwrap()
    .build();
    let Err(e) = both else { panic!("shift and preload together were accepted") };
    let e = e.to_string();
    assert!(e.contains("dynamics.preload") && e.contains("not both"), "{e}");
}
