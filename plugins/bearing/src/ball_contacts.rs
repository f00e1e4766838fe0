//! The two contacts of a ball at a Jones–Harris solution (outer ring fixed): spin, rolling and
//! entrainment speeds, and the EHL film. Shared by the quasi-static solution's per-ball report
//! ([`crate::quasistatic`]) and the friction loss ([`crate::friction_loss`]).
//!
//! Harris' frame of notes-2 §4.5, in the ball's (radial, axial) plane: spin axis
//! e_b = (−sin β, cos β), outer normal n_o = (cos α_o, sin α_o), inner n_i = −(cos α_i, sin α_i)
//! (both from the ball centre towards the ring). The ball's angular velocity relative to a ring,
//! ω_rel,o = ω_B e_b + ω_m ẑ and ω_rel,i = ω_B e_b − (ω_i − ω_m) ẑ, splits into the spin
//! ω_s = ω_rel·n (signed: positive along n) and the rolling speed ω_roll = |ω_rel − ω_s n|
//! (the quasi-static ball has no yaw, so ω_rel lies in the plane). The spin-to-roll ratio is
//! ω_s/ω_roll, the definition of the dynamic ball–race element's `spin_to_roll` signal.
//! Entrainment: ũ_i = |ω_i − ω_m|(d_m/2 − (D/2) cos α_i), ũ_o = |ω_m|(d_m/2 + (D/2) cos α_o).
//!
//! Film: Hamrock–Dowson, isothermal and fully flooded (notes §4.1, `raceway_tribology::ehl`), at
//! the contact's load, entrainment and the bearing's lubricant, pure rolling; the ellipticity
//! k = a/b from the solution's semi-axes (no second Hertz solution). This is the law the
//! quasi-static report and the friction loss have always used; a dynamic bearing's
//! `dynamics.film` (with its optional starvation and inlet heating) is not applied here.

use crate::geometry::BearingGeometry;
use raceway_tribology::ehl::{DimensionlessGroups, FilmThicknesses};

/// One ball–race contact's kinematics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactKinematics {
    /// Spin ω_s of the ball relative to the ring about the contact normal (rad/s, signed).
    pub spin: f64,
    /// Rolling speed ω_roll ≥ 0: the rest of the relative angular velocity (rad/s).
    pub roll: f64,
    /// Mean entrainment speed ũ (m/s, ≥ 0).
    pub entrainment: f64,
    /// Equivalent radius in the rolling direction R_x = (D/2)(1 ∓ D cos α/d_m) (m).
    pub rx: f64,
}

impl ContactKinematics {
    /// The spin-to-roll ratio ω_s/ω_roll (0 when the ball does not roll: at rest).
    pub fn spin_to_roll(&self) -> f64 {
        if self.roll > 0.0 { self.spin / self.roll } else { 0.0 }
    }
}

/// The inner and outer contacts of a ball with orbital speed `wm`, spin speed `wb` and pitch
/// `beta` (Jones–Harris, Harris' signs), contact angles `alpha_i`, `alpha_o`, with the shaft at
/// `wi` (rad/s).
pub fn ball_contacts(
    g: &BearingGeometry,
    wi: f64,
    wm: f64,
    wb: f64,
    beta: f64,
    alpha_i: f64,
    alpha_o: f64,
) -> [ContactKinematics; 2] {
    let (d, dm) = (g.ball_diameter, g.pitch_diameter);
    let (sb, cb) = beta.sin_cos();
    let contact = |rel: [f64; 2], n: [f64; 2], entrainment: f64, cos_a: f64, sign: f64| {
        let spin = rel[0] * n[0] + rel[1] * n[1];
        ContactKinematics {
            spin,
            roll: (rel[0] * n[1] - rel[1] * n[0]).abs(),
            entrainment,
            rx: 0.5 * d * (1.0 + sign * d * cos_a / dm),
        }
    };
    let (si, ci) = alpha_i.sin_cos();
    let (so, co) = alpha_o.sin_cos();
    let ball = [-wb * sb, wb * cb];
    let inner = contact(
        [ball[0], ball[1] - (wi - wm)],
        [-ci, -si],
        (wi - wm).abs() * (0.5 * dm - 0.5 * d * ci),
        ci,
        -1.0,
    );
    let outer = contact([ball[0], ball[1] + wm], [co, so], wm.abs() * (0.5 * dm + 0.5 * d * co), co, 1.0);
    [inner, outer]
}

/// The Hamrock–Dowson central and minimum films (m) of a contact of radius `rx` with Hertz
/// semi-axes `ab` = (a, b) under `load` at entrainment `u`; None when it carries no load, and
/// zero films without entrainment (at rest).
pub fn film(g: &BearingGeometry, rx: f64, ab: (f64, f64), load: f64, u: f64) -> Option<FilmThicknesses> {
    if load <= 0.0 || ab.1 <= 0.0 {
        return None;
    }
    if u <= 0.0 {
        return Some(FilmThicknesses { central: 0.0, minimum: 0.0 });
    }
    let (l, ep) = (&g.lubricant, g.e_prime);
    let groups = DimensionlessGroups {
        speed: l.viscosity.value() * u / (ep * rx),
        material: l.pressure_viscosity.value() * ep,
        load: load / (ep * rx * rx),
        ellipticity: ab.0 / ab.1,
    };
    Some(FilmThicknesses { central: groups.central_film() * rx, minimum: groups.minimum_film() * rx })
}

#[cfg(test)]
mod tests {
    use crate::geometry::tests::table2;
    use crate::quasistatic::{
        JonesHarris, JonesHarrisOptions, Operating, QuasiStaticSolution, RacewayControl,
    };
    use raceway_tribology::ehl::{FilmInput, FilmThickness, HamrockDowson};
    use raceway_tribology::hertz::{HertzMethod, PointContact};

    const RPM: f64 = std::f64::consts::PI / 30.0;

    fn solve(control: RacewayControl, fa: f64, rpm: f64) -> QuasiStaticSolution {
        let jh =
            JonesHarris::new(table2(12, 65.004), 1.0, JonesHarrisOptions { control, ..Default::default() });
        jh.solve(&Operating::axial(fa, rpm * RPM)).unwrap()
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a / b - 1.0).abs()
    }

    /// notes §4.1 test vector (ehl_pocket_line.py, Table-2 left bearing at the §3.2 solution
    /// 1180 N, 5400 rpm): h_c 0.673 / 0.787 µm and h_min 0.560 / 0.650 µm at the inner / outer
    /// contact (1 %, as the inner film's test in `quasistatic`). Regression values (1e-4):
    /// inner 0.67255 / 0.56030 µm, outer 0.78808 / 0.65063 µm.
    #[test]
    fn films_of_both_contacts_match_the_notes() {
        let s = solve(RacewayControl::Outer, 1180.0, 5400.0);
        for b in &s.balls {
            let f = |h: Option<f64>| h.unwrap();
            for (got, notes, reg) in [
                (f(b.film_central_inner), 0.673e-6, 0.67255e-6),
                (f(b.film_minimum_inner), 0.560e-6, 0.56030e-6),
                (f(b.film_central_outer), 0.787e-6, 0.78808e-6),
                (f(b.film_minimum_outer), 0.650e-6, 0.65063e-6),
            ] {
                assert!(rel(got, notes) < 0.01, "{got} vs the notes' {notes}");
                assert!(rel(got, reg) < 1e-4, "{got} vs the regression {reg}");
            }
        }
    }

    /// The outer film against a direct call of the Hamrock–Dowson law with inputs worked by
    /// hand from the solution's load and angle: R_x = (D/2)(1 + D cos α_o/d_m),
    /// R_y = f_o D/(2 f_o − 1), E′ of two steels (208 GPa, ν 0.3), ũ_o = ω_m (d_m + D cos α_o)/2,
    /// the lubricant of the geometry (0.033 Pa s, 1.28e-8 1/Pa); exact Hertz k. The two
    /// ellipticities (the exact solution's k here, a/b of the semi-axes there) agree to 1e-6.
    #[test]
    fn outer_film_equals_the_law_called_directly() {
        let s = solve(RacewayControl::Outer, 1180.0, 10000.0);
        let b = &s.balls[0];
        let (d, dm, fo) = (12.3e-3, 65.004e-3, 0.53);
        let co = b.contact_angle_outer.cos();
        let rx = 0.5 * d * (1.0 + d * co / dm);
        let ry = fo * d / (2.0 * fo - 1.0);
        let ep = 208e9 / (1.0 - 0.3 * 0.3);
        let input = FilmInput {
            contact: PointContact::new(rx, ry, ep, HertzMethod::Exact).unwrap(),
            load: b.load_outer,
            entrainment_speed: b.orbital_speed * 0.5 * (dm + d * co),
            slide_roll_ratio: 0.0,
            viscosity: 0.033,
            pressure_viscosity: 1.28e-8,
        };
        let h = HamrockDowson::default().thickness(&input);
        assert!(rel(b.film_central_outer.unwrap(), h.central) < 1e-6, "{b:?} vs {h:?}");
        assert!(rel(b.film_minimum_outer.unwrap(), h.minimum) < 1e-6, "{b:?} vs {h:?}");
    }

    /// The spin-to-roll ratios against closed forms derived by hand from the §3.2 kinematics
    /// (ε = D/d_m, Δ = α_i − α_o). Outer control (tan β = sin α_o/(cos α_o + ε), ω_B = −ω_m
    /// √(1 + 2ε cos α_o + ε²)/ε, ω_m/ω_i = r = (1 − ε cos α_i)/(1 + cos Δ)): the outer contact
    /// rolls without spin, and (ω_s/ω_roll)_i = (r sin Δ + ε sin α_i)/(r cos Δ + ε cos α_i)
    /// (1e-9). Inner control: the inner contact spins not. At rest: 0. Regression (1e-4): the
    /// 1180 N ball at 5400 / 10000 rpm 0.114861 / 0.154084, 250 N at 10000 rpm 0.277496.
    #[test]
    fn spin_to_roll_matches_the_closed_forms() {
        let eps = 12.3 / 65.004;
        for (fa, rpm, reg) in
            [(1180.0, 5400.0, 0.114861), (1180.0, 10000.0, 0.154084), (250.0, 10000.0, 0.277496)]
        {
            let s = solve(RacewayControl::Outer, fa, rpm);
            for b in &s.balls {
                let (ai, ao) = (b.contact_angle_inner, b.contact_angle_outer);
                let dl = ai - ao;
                let r = (1.0 - eps * ai.cos()) / (1.0 + dl.cos());
                let closed = (r * dl.sin() + eps * ai.sin()) / (r * dl.cos() + eps * ai.cos());
                assert!(
                    rel(b.spin_to_roll_inner, closed) < 1e-9,
                    "{fa} N {rpm} rpm: {} vs {closed}",
                    b.spin_to_roll_inner
                );
                assert!(b.spin_to_roll_outer.abs() < 1e-12, "{}", b.spin_to_roll_outer);
                assert!(rel(b.spin_to_roll_inner, reg) < 1e-4, "regression {}", b.spin_to_roll_inner);
            }
        }
        let s = solve(RacewayControl::Inner, 590.0, 10000.0);
        for b in &s.balls {
            assert!(b.spin_to_roll_inner.abs() < 1e-12, "{}", b.spin_to_roll_inner);
            assert!(b.spin_to_roll_outer.abs() > 0.05, "{}", b.spin_to_roll_outer);
        }
        let s = solve(RacewayControl::Outer, 1180.0, 0.0);
        let b = &s.balls[0];
        assert_eq!((b.spin_to_roll_inner, b.spin_to_roll_outer), (0.0, 0.0));
        assert_eq!(b.film_central_outer, Some(0.0));
    }
}
