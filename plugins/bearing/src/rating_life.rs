//! Rating life of the ball bearing at a quasi-static solution (physics-notes-2 §3; the
//! plugin-neutral formulas are `raceway_tribology::life`).
//!
//! From the geometry: ISO 281 C (b_m = 1.3, f_c table at the free contact angle), ISO 76 C0,
//! C_u = C0/22. From the solution: F_a = |reaction_x| and F_r = |reaction_(y,z)| of the balls on
//! the inner ring (the ring moments do not enter P: ISO 281 has no moment term; they do enter
//! the reference life), P = X F_r + Y F_a, L10 = (C/P)³ in Mrev and hours at the shaft speed.
//! Modified life a1 a_ISO L10 with ν = η0/ρ of the scene's lubricant (its `viscosity` is read as
//! the value at the operating temperature), ν1 at the shaft speed, e_C from the `life` table.
//! Reference life (ISO/TS 16281 route): capacities from C at the nominal angle, the inner ring
//! rotating relative to the load (cubic mean of Q_i), the outer stationary (10/3 mean of Q_o),
//! combined with e = 10/9.
//!
//! Along a time run ([`run_reference_life`]): the same reference life from the recorded
//! contact-load histories (`<bearing>.inner_race.ball<j>.load`, `….outer_race.ball<j>.load`):
//! each ball's history reduced to its time-equivalent load with the ring's exponent (the cubic
//! mean for the rotating inner ring, 10/3 for the outer;
//! [`raceway_tribology::life::reference::time_equivalent_load`]), then combined as one
//! distribution. A steady run gives the quasi-static value; what the dynamics add (load
//! fluctuation, cage and ball motion) shortens it through the power means.

use crate::geometry::BearingGeometry;
use crate::quasistatic::QuasiStaticSolution;
use raceway_tribology::life::equivalent::{Arrangement, equivalent_load_ball};
use raceway_tribology::life::modified::{Cleanliness, ModifiedLife, contamination_factor, modified_life};
use raceway_tribology::life::rating::{
    RatingGeometry, dynamic_rating_ball, fatigue_load_limit, static_rating_ball,
};
use raceway_tribology::life::reference::{
    ReferenceLife, RingLoading, capacities_from_rating_ball, reference_rating_life, time_equivalent_load,
};
use raceway_tribology::life::{ContactKind, LifeError, basic_rating_life_mrev, life_hours};
use serde::{Deserialize, Serialize};

fn default_reliability() -> f64 {
    90.0
}

/// The `life` table of a bearing component.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LifeSpec {
    /// Contamination factor e_C (0 … 1). Default: the ISO 281 guidance mid-value for "normal
    /// cleanliness", 0.55 below D_pw = 100 mm and 0.7 above (docs/life-friction.md).
    #[serde(default)]
    pub contamination_factor: Option<f64>,
    /// Or: a cleanliness level for the ISO 281 Annex A continuous e_C ("high", "normal",
    /// "slight_to_typical", "severe", "very_severe").
    #[serde(default)]
    pub cleanliness: Option<Cleanliness>,
    /// Reliability (%) of the modified life, 90 … 99.95 (default 90: a1 = 1).
    #[serde(default = "default_reliability")]
    pub reliability: f64,
    /// The load rotates with the shaft (unbalance): then the outer ring rotates relative to the
    /// load (default false: a fixed-direction load).
    #[serde(default)]
    pub rotating_load: bool,
}

impl Default for LifeSpec {
    fn default() -> Self {
        LifeSpec { contamination_factor: None, cleanliness: None, reliability: 90.0, rotating_load: false }
    }
}

/// An error in the `life` table, naming its key.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("`life.{key}`: {message}")]
pub struct LifeSpecError {
    /// Key inside the table.
    pub key: String,
    /// What is wrong.
    pub message: String,
}

impl LifeSpec {
    /// Check the table.
    pub fn check(&self) -> Result<(), LifeSpecError> {
        let e = |key: &str, m: &str| Err(LifeSpecError { key: key.into(), message: m.into() });
        if self.contamination_factor.is_some() && self.cleanliness.is_some() {
            return e("contamination_factor", "give `contamination_factor` or `cleanliness`, not both");
        }
        if let Some(c) = self.contamination_factor
            && !(0.0..=1.0).contains(&c)
        {
            return e("contamination_factor", "must be in 0 … 1 (ISO 281 e_C)");
        }
        if !(90.0..=99.95).contains(&self.reliability) {
            return e("reliability", "must be 90 … 99.95 (%)");
        }
        Ok(())
    }
}

/// The life of a bearing at one operating point (the `life` output of `raceway quasistatic`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BearingLife {
    /// ISO 281 C (N).
    pub dynamic_load_rating_n: f64,
    /// ISO 76 C0 (N).
    pub static_load_rating_n: f64,
    /// C_u (N).
    pub fatigue_load_limit_n: f64,
    /// Radial load F_r (N).
    pub radial_load_n: f64,
    /// Axial load F_a (N).
    pub axial_load_n: f64,
    /// P (N).
    pub equivalent_load_n: f64,
    /// L10 (Mrev).
    pub basic_rating_life_mrev: f64,
    /// L10h (h).
    pub basic_rating_life_h: f64,
    /// L_nm = a1 a_ISO L10 (Mrev).
    pub modified_rating_life_mrev: f64,
    /// ISO/TS 16281 reference life L10r (Mrev), from the internal loads.
    pub reference_rating_life_mrev: f64,
    /// L10r in hours.
    pub reference_rating_life_h: f64,
    /// κ = ν/ν1.
    pub viscosity_ratio: f64,
    /// a_ISO.
    pub a_iso: f64,
    /// The modified-life details.
    pub modified: ModifiedLife,
    /// The reference-life details (ring capacities, equivalent loads, ring lives).
    pub reference: ReferenceLife,
}

/// The ISO 281 numbers of the geometry.
pub fn rating_geometry(g: &BearingGeometry) -> RatingGeometry {
    RatingGeometry {
        rows: 1,
        elements: g.ball_count,
        element_diameter: g.ball_diameter,
        pitch_diameter: g.pitch_diameter,
        contact_angle: g.free_contact_angle,
        roller_length: 0.0,
    }
}

/// The life of bearing `g` at solution `s` with the `life` table `spec`.
pub fn bearing_life(
    g: &BearingGeometry,
    s: &QuasiStaticSolution,
    spec: &LifeSpec,
) -> Result<BearingLife, LifeError> {
    let rg = rating_geometry(g);
    let c = dynamic_rating_ball(&rg)?;
    let c0 = static_rating_ball(&rg)?;
    let cu = fatigue_load_limit(ContactKind::Point, c0, g.pitch_diameter);
    let fa = s.reaction[0].abs();
    let fr = s.reaction[1].hypot(s.reaction[2]);
    let p = equivalent_load_ball(
        fr,
        fa,
        g.free_contact_angle,
        1,
        g.ball_count,
        g.ball_diameter,
        Arrangement::Single,
    )?;
    let l10 = basic_rating_life_mrev(ContactKind::Point, c, p);
    let rpm = s.shaft_speed.abs() * 30.0 / std::f64::consts::PI;
    let nu = g.lubricant.viscosity.value() / g.lubricant.density.value() * 1e6;
    let kappa = nu / raceway_tribology::life::modified::rated_viscosity(rpm, g.pitch_diameter);
    let e_c = match (spec.contamination_factor, spec.cleanliness) {
        (Some(e), _) => e,
        (None, Some(level)) => contamination_factor(level, kappa, g.pitch_diameter),
        (None, None) => {
            if g.pitch_diameter < 0.1 {
                0.55
            } else {
                0.7
            }
        }
    };
    let modified =
        modified_life(ContactKind::Point, l10, nu, rpm, g.pitch_diameter, cu, p, e_c, spec.reliability);
    let qi: Vec<f64> = s.balls.iter().map(|b| b.load_inner).collect();
    let qo: Vec<f64> = s.balls.iter().map(|b| b.load_outer).collect();
    let reference = reference_of_loads(g, c, &qi, &qo, spec);
    Ok(BearingLife {
        dynamic_load_rating_n: c,
        static_load_rating_n: c0,
        fatigue_load_limit_n: cu,
        radial_load_n: fr,
        axial_load_n: fa,
        equivalent_load_n: p,
        basic_rating_life_mrev: l10,
        basic_rating_life_h: life_hours(l10, rpm),
        modified_rating_life_mrev: modified.life_mrev,
        reference_rating_life_mrev: reference.life_mrev,
        reference_rating_life_h: life_hours(reference.life_mrev, rpm),
        viscosity_ratio: modified.kappa,
        a_iso: modified.a_iso,
        modified,
        reference,
    })
}

/// The ISO/TS 16281 reference life of ball loads `qi`, `qo` (N, one per ball) with the ISO 281
/// rating `c` (N): the inner ring rotating relative to the load unless `spec.rotating_load`.
fn reference_of_loads(g: &BearingGeometry, c: f64, qi: &[f64], qo: &[f64], spec: &LifeSpec) -> ReferenceLife {
    let cap = capacities_from_rating_ball(c, &rating_geometry(g), g.inner_conformity, g.outer_conformity);
    let inner = RingLoading { capacity: cap.inner, loads: qi, laminae: 1, rotating: !spec.rotating_load };
    let outer = RingLoading { capacity: cap.outer, loads: qo, laminae: 1, rotating: spec.rotating_load };
    reference_rating_life(ContactKind::Point, &inner, &outer)
}

/// The names of a dynamic bearing's recorded contact loads, per ball: (inner, outer) race
/// channels `<bearing>.inner_race.ball<j>.load` and `<bearing>.outer_race.ball<j>.load`, the
/// histories [`run_reference_life`] takes, in ball order.
pub fn contact_load_channels(bearing: &str, ball_count: usize) -> (Vec<String>, Vec<String>) {
    let names = |race: &str| (0..ball_count).map(|j| format!("{bearing}.{race}.ball{j}.load")).collect();
    (names("inner_race"), names("outer_race"))
}

/// The ISO/TS 16281 reference life (Mrev, with its ring details) of bearing `g` over a time run,
/// from each ball's recorded contact-load history on the inner and outer race (N, equally spaced
/// samples; `inner[j]` is ball j's, as [`contact_load_channels`] names them). Each history is
/// reduced to its time-equivalent load with its ring's exponent, then the rings combine as at a
/// quasi-static solution (module doc). Errors: one history per ball on each race, and the
/// ISO 281 rating's range.
pub fn run_reference_life(
    g: &BearingGeometry,
    inner: &[&[f64]],
    outer: &[&[f64]],
    spec: &LifeSpec,
) -> Result<ReferenceLife, LifeError> {
    let (c, mi, mo) = run_rating(g, inner, outer, spec)?;
    let qi: Vec<f64> = inner.iter().map(|h| time_equivalent_load(h, mi)).collect();
    let qo: Vec<f64> = outer.iter().map(|h| time_equivalent_load(h, mo)).collect();
    Ok(reference_of_loads(g, c, &qi, &qo, spec))
}

/// The ISO 281 rating and the (inner, outer) time-mean exponents of a run's life, after
/// checking one history per ball on each race.
fn run_rating(
    g: &BearingGeometry,
    inner: &[&[f64]],
    outer: &[&[f64]],
    spec: &LifeSpec,
) -> Result<(f64, f64, f64), LifeError> {
    if inner.len() != g.ball_count || outer.len() != g.ball_count {
        return Err(LifeError::OutOfRange(format!(
            "a run's life needs one load history per ball on each race: {} balls, {} inner and {} outer histories",
            g.ball_count,
            inner.len(),
            outer.len()
        )));
    }
    let c = dynamic_rating_ball(&rating_geometry(g))?;
    let kind = ContactKind::Point;
    let (mi, mo) = if spec.rotating_load {
        (kind.stationary_mean_exponent(), kind.rotating_mean_exponent())
    } else {
        (kind.rotating_mean_exponent(), kind.stationary_mean_exponent())
    };
    Ok((c, mi, mo))
}

/// The reference life of the run's first samples, at `points` ends spread evenly over the run
/// (the last is the whole run, [`run_reference_life`]): (samples up to there, L10r in Mrev).
/// How the life settles as the run goes on. Each history is cut into `points` chunks whose
/// power sums accumulate, so this costs one pass over the samples. Errors as
/// [`run_reference_life`]; histories of different lengths are an error too.
pub fn run_reference_life_along(
    g: &BearingGeometry,
    inner: &[&[f64]],
    outer: &[&[f64]],
    spec: &LifeSpec,
    points: usize,
) -> Result<Vec<(usize, f64)>, LifeError> {
    let (c, mi, mo) = run_rating(g, inner, outer, spec)?;
    let n = inner.first().map_or(0, |h| h.len());
    if inner.iter().chain(outer).any(|h| h.len() != n) {
        return Err(LifeError::OutOfRange("a run's load histories differ in length".into()));
    }
    let points = points.clamp(1, n.max(1));
    let ends: Vec<usize> = (1..=points).map(|k| k * n / points).collect();
    // per history, the running sum of Q^m over its chunks (the chunk's power mean^m × length)
    let mut si = vec![0.0; inner.len()];
    let mut so = vec![0.0; outer.len()];
    let mut out = Vec::with_capacity(points);
    let mut from = 0;
    for &to in &ends {
        let add = |sums: &mut [f64], hs: &[&[f64]], m: f64| {
            for (s, h) in sums.iter_mut().zip(hs) {
                *s += time_equivalent_load(&h[from..to], m).powf(m) * (to - from) as f64;
            }
        };
        add(&mut si, inner, mi);
        add(&mut so, outer, mo);
        let mean = |s: f64, m: f64| if to == 0 { 0.0 } else { (s / to as f64).powf(1.0 / m) };
        let qi: Vec<f64> = si.iter().map(|&s| mean(s, mi)).collect();
        let qo: Vec<f64> = so.iter().map(|&s| mean(s, mo)).collect();
        out.push((to, reference_of_loads(g, c, &qi, &qo, spec).life_mrev));
        from = to;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::table2;
    use crate::quasistatic::{JonesHarris, JonesHarrisOptions, Operating, RingDof};

    const RPM: f64 = std::f64::consts::PI / 30.0;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn solve(dofs: [RingDof; 5], rpm: f64) -> (BearingGeometry, QuasiStaticSolution) {
        let g = table2(12, 65.004);
        let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions::default());
        let s = jh.solve(&Operating { speed: rpm * RPM, dofs }).unwrap();
        (g, s)
    }

    #[test]
    fn table2_axial_life_matches_the_worked_example() {
        // notes-2 §3.8 at 1180 N, 5400 rpm: C 36 502, P 1547.6, L10 13 121 Mrev = 40 498 h,
        // κ 4.43 → a_ISO 50, L10m = 656 070 Mrev; ISO/TS L10r = 15 790 Mrev (P_ref 1455 N)
        let (g, s) = solve(Operating::axial(1180.0, 0.0).dofs, 5400.0);
        let l = bearing_life(&g, &s, &LifeSpec::default()).unwrap();
        assert!(rel(l.dynamic_load_rating_n, 36_502.0) < 3e-5);
        assert!(rel(l.equivalent_load_n, 1547.6) < 1e-4 && l.radial_load_n < 1e-6, "{l:?}");
        assert!(
            rel(l.basic_rating_life_mrev, 13_121.0) < 5e-4 && rel(l.basic_rating_life_h, 40_498.0) < 5e-4
        );
        assert!((l.viscosity_ratio - 4.43).abs() < 0.005 && l.a_iso == 50.0);
        assert!(rel(l.modified_rating_life_mrev, 656_070.0) < 1e-3);
        // our Jones–Harris loads equal the notes' (308.71 / 321.35 N) to their printed digits
        assert!(rel(l.reference_rating_life_mrev, 15_790.0) < 2e-3, "{}", l.reference_rating_life_mrev);
        // pure axial load: the reference life is the basic life within the ISO 281 Y table's
        // margin (P_ref/P = 0.94; both the ISO 281 and the ISO/TS numbers are the standards')
        let ratio = l.reference_rating_life_mrev / l.basic_rating_life_mrev;
        assert!((ratio - 1.203).abs() < 0.005, "{ratio}");
    }

    #[test]
    fn static_axial_reference_life_matches_the_notes() {
        // notes-2 §3.8, static: α 17.977°, Q 318.61 N → L10r 14 674 Mrev
        let (g, s) = solve(Operating::axial(1180.0, 0.0).dofs, 0.0);
        let l = bearing_life(&g, &s, &LifeSpec::default()).unwrap();
        assert!(rel(l.reference_rating_life_mrev, 14_674.0) < 2e-3, "{}", l.reference_rating_life_mrev);
        assert_eq!(l.basic_rating_life_h, f64::INFINITY);
    }

    #[test]
    fn tilt_lowers_the_reference_life() {
        // a misaligned ring (radial position held, 1 mrad about y) under the same 1180 N axial
        let mut dofs = Operating::axial(1180.0, 0.0).dofs;
        let (g, s0) = solve(dofs, 5400.0);
        dofs[1] = RingDof::Displacement(0.0);
        dofs[2] = RingDof::Displacement(0.0);
        dofs[3] = RingDof::Displacement(1e-3);
        let (_, s1) = solve(dofs, 5400.0);
        let (l0, l1) = (
            bearing_life(&g, &s0, &LifeSpec::default()).unwrap(),
            bearing_life(&g, &s1, &LifeSpec::default()).unwrap(),
        );
        assert!(rel(l1.axial_load_n, 1180.0) < 1e-6);
        let ratio = l1.reference_rating_life_mrev / l0.reference_rating_life_mrev;
        // regression: 0.280 (held radially, the tilt also brings a radial reaction)
        assert!((ratio - 0.2800).abs() < 1e-3, "{ratio}");
    }

    #[test]
    fn life_against_axial_preload_of_a_radially_loaded_pair() {
        // a back-to-back pair under 4 kN radial load at rest shares it equally; each bearing's
        // axial position is held at the interference δ (δ < 0: axial play, each bearing's half
        // of the pair's play). The pair's life (L^−e summed over two equal bearings) is
        // L·2^(−9/10): the same optimum in δ. Found (regression, not the expectation):
        // the optimum is at ≈ 40 µm axial play, not at a light preload — see VALIDATION.md.
        let life = |delta: f64| {
            let dofs = [
                RingDof::Displacement(delta),
                RingDof::Force(2000.0),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
            ];
            let (g, s) = solve(dofs, 0.0);
            bearing_life(&g, &s, &LifeSpec::default()).unwrap().reference_rating_life_mrev
        };
        let deltas = [-60e-6, -40e-6, -20e-6, 0.0, 5e-6, 10e-6, 20e-6, 40e-6];
        let lives: Vec<f64> = deltas.iter().map(|&d| life(d)).collect();
        let best = (0..lives.len()).max_by(|&i, &j| lives[i].total_cmp(&lives[j])).unwrap();
        assert_eq!(deltas[best], -40e-6, "{lives:?}");
        // heavy preload is much worse than zero clearance, which is worse than the optimum
        assert!(lives[7] < 0.4 * lives[3] && lives[3] < 0.8 * lives[1], "{lives:?}");
        // regression values (Mrev) at 40 µm play, 0 and 40 µm preload
        for (k, want) in [(1, 4323.3), (3, 3381.5), (7, 1134.9)] {
            assert!(rel(lives[k], want) < 1e-3, "{k}: {}", lives[k]);
        }
    }

    fn view(h: &[Vec<f64>]) -> Vec<&[f64]> {
        h.iter().map(Vec::as_slice).collect()
    }

    #[test]
    fn the_life_along_a_run_ends_at_the_runs_life() {
        // ±20 % fluctuation over the second half only: the first half's life is the
        // quasi-static one, the whole run's is the fluctuating run's, and the running life
        // falls between them
        let (g, s) = solve(Operating::axial(1180.0, 0.0).dofs, 5400.0);
        let spec = LifeSpec::default();
        let quasi = bearing_life(&g, &s, &spec).unwrap().reference.life_mrev;
        let h = |q: f64| -> Vec<f64> {
            (0..200).map(|k| if k < 100 { q } else { q * (1.0 + 0.2 * (0.3 * k as f64).sin()) }).collect()
        };
        let hi: Vec<Vec<f64>> = s.balls.iter().map(|b| h(b.load_inner)).collect();
        let ho: Vec<Vec<f64>> = s.balls.iter().map(|b| h(b.load_outer)).collect();
        let along = run_reference_life_along(&g, &view(&hi), &view(&ho), &spec, 4).unwrap();
        let whole = run_reference_life(&g, &view(&hi), &view(&ho), &spec).unwrap().life_mrev;
        assert_eq!(along.iter().map(|a| a.0).collect::<Vec<_>>(), [50, 100, 150, 200]);
        assert!(rel(along[0].1, quasi) < 1e-12 && rel(along[1].1, quasi) < 1e-12, "{along:?}");
        assert!(rel(along[3].1, whole) < 1e-12, "{along:?} {whole}");
        assert!(along[2].1 < quasi && along[2].1 > whole, "{along:?}");
        // the running life of the first 150 samples is that run's own life
        let cut = |v: &[Vec<f64>]| -> Vec<Vec<f64>> { v.iter().map(|x| x[..150].to_vec()).collect() };
        let part = run_reference_life(&g, &view(&cut(&hi)), &view(&cut(&ho)), &spec).unwrap().life_mrev;
        assert!(rel(along[2].1, part) < 1e-12);
        // histories of unequal length are refused
        let mut short = ho.clone();
        short[0].pop();
        assert!(run_reference_life_along(&g, &view(&hi), &view(&short), &spec, 4).is_err());
    }

    #[test]
    fn a_steady_run_has_the_quasi_static_reference_life() {
        // constant histories at the Jones–Harris loads: the quasi-static value
        let (g, s) = solve(Operating::axial(1180.0, 0.0).dofs, 5400.0);
        let spec = LifeSpec::default();
        let quasi = bearing_life(&g, &s, &spec).unwrap().reference;
        let hi: Vec<Vec<f64>> = s.balls.iter().map(|b| vec![b.load_inner; 50]).collect();
        let ho: Vec<Vec<f64>> = s.balls.iter().map(|b| vec![b.load_outer; 50]).collect();
        let run = run_reference_life(&g, &view(&hi), &view(&ho), &spec).unwrap();
        assert!(rel(run.life_mrev, quasi.life_mrev) < 1e-12, "{run:?} {quasi:?}");
        // a radial load: every ball passes through every loaded azimuth in turn (ball j sits at
        // ball (j + k) mod Z's position in sample k), so each history's power mean is the
        // distribution's and the run's life is the quasi-static one, for both rings' exponents
        let mut dofs = Operating::axial(1180.0, 0.0).dofs;
        dofs[2] = RingDof::Force(-3000.0);
        let (g, s) = solve(dofs, 5400.0);
        let quasi = bearing_life(&g, &s, &spec).unwrap().reference;
        let z = s.balls.len();
        let pass = |f: &dyn Fn(usize) -> f64| -> Vec<Vec<f64>> {
            (0..z).map(|j| (0..3 * z).map(|k| f((j + k) % z)).collect()).collect()
        };
        let (hi, ho) = (pass(&|i| s.balls[i].load_inner), pass(&|i| s.balls[i].load_outer));
        let run = run_reference_life(&g, &view(&hi), &view(&ho), &spec).unwrap();
        assert!(rel(run.life_mrev, quasi.life_mrev) < 1e-12, "{} {}", run.life_mrev, quasi.life_mrev);
        // not the same as averaging the loads first: the 10/3 outer mean of a varying history
        assert!(run.outer.equivalent_load_n > quasi.outer.equivalent_load_n * (1.0 - 1e-12));
        // a ±20 % fluctuation of every contact load (sampled sinusoid) shortens the life;
        // by hand: the inner ring's damage grows by (mean (1 + 0.2 sin)³)^(10/9) = 1.06^(10/9),
        // the outer's by ≈ mean (1 + 0.2 sin)^(10/3) ≈ 1.078; the life, dominated by the inner
        // ring, by their combination^(−9/10) ≈ 0.942 (regression to the fourth digit)
        let wobble = |h: &[Vec<f64>]| -> Vec<Vec<f64>> {
            h.iter()
                .map(|v| {
                    let n = v.len();
                    v.iter()
                        .enumerate()
                        .map(|(k, q)| {
                            q * (1.0 + 0.2 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin())
                        })
                        .collect()
                })
                .collect()
        };
        let shaken = run_reference_life(&g, &view(&wobble(&hi)), &view(&wobble(&ho)), &spec).unwrap();
        let ratio = shaken.life_mrev / run.life_mrev;
        assert!((ratio - 0.9417).abs() < 1e-4, "{ratio}");
        // one history per ball on each race
        assert!(run_reference_life(&g, &view(&hi[1..]), &view(&ho), &spec).is_err());
    }

    #[test]
    fn contact_load_channels_are_the_race_signals() {
        let (i, o) = contact_load_channels("left", 2);
        assert_eq!(i, ["left.inner_race.ball0.load", "left.inner_race.ball1.load"]);
        assert_eq!(o[1], "left.outer_race.ball1.load");
    }

    #[test]
    fn bad_life_tables_name_their_key() {
        let s = LifeSpec { contamination_factor: Some(1.5), ..Default::default() };
        assert_eq!(s.check().unwrap_err().key, "contamination_factor");
        let s = LifeSpec { reliability: 80.0, ..Default::default() };
        assert_eq!(s.check().unwrap_err().key, "reliability");
        let s = LifeSpec {
            contamination_factor: Some(0.5),
            cleanliness: Some(Cleanliness::High),
            ..Default::default()
        };
        assert!(s.check().is_err());
        let t: LifeSpec = toml::from_str("cleanliness = \"normal\"").unwrap();
        assert_eq!(t.cleanliness, Some(Cleanliness::Normal));
        assert!(toml::from_str::<LifeSpec>("contamination = 0.5").is_err());
    }
}
