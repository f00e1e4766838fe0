//! Friction torque, power loss and heat of the ball bearing at a quasi-static solution
//! (physics-notes-2 §4, §6.1; the plugin-neutral laws are `raceway_tribology::friction`).
//!
//! Per ball, from the Jones–Harris kinematics of [`crate::quasistatic`] (outer ring fixed):
//! - spin of the ball relative to each ring about the contact normal and the entrainment
//!   speeds of [`crate::ball_contacts`] (Harris' frame of notes-2 §4.5); the
//!   raceway-control kinematics roll without slip at both contact centres, so the contact
//!   loss is the spin loss: the scene's traction law integrated over the Hertz ellipse
//!   (`friction::slip`), with the Hamrock–Dowson central film at each contact;
//! - EHL rolling resistance F_R ũ per contact (Goksem–Hargreaves / Zhou–Hoeprich on a strip
//!   2a, `friction::rolling`);
//! - drag of the ball in the oil–air mixture at its orbital speed (`friction::drag`, oil fraction
//!   `friction.oil_fraction`).
//!
//! Cage: the guide land's Petroff shear with the cage centred (`hydro::LandInput::petroff_torque`,
//! land radius the cage's outside or bore, width the cage width, half the guide clearance);
//! the ball–pocket loss is the Couette shear of the flooded pocket film with the ball centred
//! (`friction::pocket`): the ball turns relative to the cage at its Jones–Harris spin ω_B about
//! the pitched axis (the orbital speed equals the cage's, so nothing else moves in the pocket),
//! the wall spans the cage's bore to its outside diameter. Centred for the same reason as the
//! land: the force the balls need to drive the cage against the land (M_land/(Z d_m/2)) is
//! carried by the film at a small eccentricity, whose factor ≈ 1/√(1 − ε²) is left out. The
//! dynamic model's pocket has no film shear (its film gives a normal force only), so this loss
//! is, like the rolling resistance, a quasi-static estimate beside what a time run dissipates.
//!
//! Heat: each contact's spin and rolling loss goes `friction.ring_heat_share` (default 0.5, the
//! usual 50/50 split) to its ring and the rest to the ball; drag and land shear to the oil. The
//! bearing's friction torque is the total power over the shaft speed (the torque a drive must
//! supply with the outer ring held); at rest it is zero (no slip, no viscous loss).
//!
//! Independent estimates (never added to the above): Palmgren's M0 + M1 with f0 for
//! `friction.lubrication`, and the SKF-model structure with the notes' unconfirmed 72 B
//! constants when `friction.bore` and `friction.outside_diameter` are given.

use crate::ball_contacts::{ContactKinematics, ball_contacts, film};
use crate::dynamics::Guide;
use crate::geometry::BearingGeometry;
use crate::quasistatic::QuasiStaticSolution;
use raceway_core::units::Length;
use raceway_tribology::friction::HeatSplit;
use raceway_tribology::friction::drag::{Mixture, ball_drag};
use raceway_tribology::friction::palmgren::{Lubrication, PalmgrenTorque, PalmgrenType, palmgren_torque};
use raceway_tribology::friction::pocket::PocketShear;
use raceway_tribology::friction::rolling::rolling_resistance;
use raceway_tribology::friction::skf::{SkfConstants, SkfTorque, skf_torque};
use raceway_tribology::friction::slip::{SlipContact, SlipIntegrator, SlipQuadrature};
use raceway_tribology::hydro::LandInput;
use raceway_tribology::life::LifeError;
use raceway_tribology::life::equivalent::equivalent_static_load_ball;
use raceway_tribology::life::rating::static_rating_ball;
use raceway_tribology::traction::TractionLaw;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

fn default_oil_fraction() -> f64 {
    0.03
}
fn default_ring_share() -> f64 {
    0.5
}

/// The `friction` table of a bearing component.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionSpec {
    /// Oil volume fraction X of the oil–air mixture around the balls (default 0.03, the notes'
    /// pick for oil–air or jet lubrication; typical 0.01–0.1).
    #[serde(default = "default_oil_fraction")]
    pub oil_fraction: f64,
    /// Lubrication method for Palmgren's f0 (default "oil_air", consistent with X = 0.03).
    #[serde(default = "default_lubrication")]
    pub lubrication: Lubrication,
    /// Share of a contact's heat that goes into the ring (default 0.5).
    #[serde(default = "default_ring_share")]
    pub ring_heat_share: f64,
    /// Ball–race traction law for the spin loss (default: the `dynamics.traction` of a dynamic
    /// bearing, else `adore` with the notes' coefficients).
    #[serde(default)]
    pub traction: Option<Arc<dyn TractionLaw>>,
    /// Bearing bore d, for the SKF-model estimate (optional).
    #[serde(default)]
    pub bore: Option<Length>,
    /// Bearing outside diameter D, for the SKF-model estimate (optional).
    #[serde(default)]
    pub outside_diameter: Option<Length>,
}

fn default_lubrication() -> Lubrication {
    Lubrication::OilAir
}

impl Default for FrictionSpec {
    fn default() -> Self {
        FrictionSpec {
            oil_fraction: default_oil_fraction(),
            lubrication: default_lubrication(),
            ring_heat_share: default_ring_share(),
            traction: None,
            bore: None,
            outside_diameter: None,
        }
    }
}

/// An error in the `friction` table, naming its key.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("`friction.{key}`: {message}")]
pub struct FrictionSpecError {
    /// Key inside the table.
    pub key: String,
    /// What is wrong.
    pub message: String,
}

impl FrictionSpec {
    /// Check the table against the bearing's pitch diameter (m).
    pub fn check(&self, pitch_diameter: f64) -> Result<(), FrictionSpecError> {
        let e = |key: &str, m: String| Err(FrictionSpecError { key: key.into(), message: m });
        if !(0.0..=1.0).contains(&self.oil_fraction) {
            return e("oil_fraction", "must be in 0 … 1 (volume fraction)".into());
        }
        if !(0.0..=1.0).contains(&self.ring_heat_share) {
            return e("ring_heat_share", "must be in 0 … 1".into());
        }
        match (self.bore, self.outside_diameter) {
            (None, None) => Ok(()),
            (Some(d), Some(o))
                if d.value() > 0.0 && d.value() < pitch_diameter && o.value() > pitch_diameter =>
            {
                Ok(())
            }
            (Some(_), Some(_)) => e("bore", "needs 0 < bore < pitch diameter < outside_diameter".into()),
            (Some(_), None) => {
                e("outside_diameter", "the SKF estimate needs both `bore` and `outside_diameter`".into())
            }
            (None, Some(_)) => e("bore", "the SKF estimate needs both `bore` and `outside_diameter`".into()),
        }
    }
}

/// The losses of one ball–race contact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ContactFriction {
    /// Spin rate of the ball relative to the ring about the normal (rad/s).
    pub spin_rad_s: f64,
    /// Entrainment speed (m/s).
    pub entrainment_m_s: f64,
    /// Traction × slip power (W).
    pub slip_power_w: f64,
    /// Rolling-resistance force (N).
    pub rolling_resistance_n: f64,
    /// Rolling-resistance power (W).
    pub rolling_power_w: f64,
}

impl ContactFriction {
    /// Total power of the contact (W).
    pub fn power_w(&self) -> f64 {
        self.slip_power_w + self.rolling_power_w
    }
}

/// The losses of one ball.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct BallFriction {
    /// Inner contact.
    pub inner: ContactFriction,
    /// Outer contact.
    pub outer: ContactFriction,
    /// Drag power in the oil–air mixture (W).
    pub drag_w: f64,
    /// Shear of its pocket film (W; 0 without a cage).
    pub pocket_w: f64,
    /// Sum (W).
    pub power_w: f64,
}

/// The bearing's power loss by mechanism (W).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct LossParts {
    /// Traction × slip (spin and sliding) at the ball–race contacts.
    pub spin_sliding_w: f64,
    /// EHL rolling resistance.
    pub rolling_resistance_w: f64,
    /// Ball drag in the oil–air mixture.
    pub drag_w: f64,
    /// Cage guide-land shear.
    pub cage_land_w: f64,
    /// Ball–pocket film shear (the module doc).
    pub ball_pocket_w: f64,
}

/// Friction of the bearing at one operating point (the `friction` output of
/// `raceway quasistatic`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BearingFriction {
    /// Friction torque on the shaft (N m): power / shaft speed.
    pub torque_n_m: f64,
    /// Total power loss (W).
    pub power_w: f64,
    /// By mechanism.
    pub parts: LossParts,
    /// Where the heat goes.
    pub heat: HeatSplit,
    /// Per ball, in the solution's ball order.
    pub balls: Vec<BallFriction>,
    /// Palmgren's M0 + M1 (independent estimate).
    pub palmgren: PalmgrenTorque,
    /// The SKF-model estimate (when bore and outside diameter are given).
    pub skf: Option<SkfTorque>,
}

/// Friction of bearing `g` at solution `s` with the table `spec`, the traction law `law` and
/// the cage's guiding ring `guide`.
pub fn bearing_friction(
    g: &BearingGeometry,
    s: &QuasiStaticSolution,
    spec: &FrictionSpec,
    law: &dyn TractionLaw,
    guide: Guide,
) -> Result<BearingFriction, LifeError> {
    let (wi, d, dm) = (s.shaft_speed, g.ball_diameter, g.pitch_diameter);
    let lub = &g.lubricant;
    let (eta, alpha_p, rho) = (lub.viscosity.value(), lub.pressure_viscosity.value(), lub.density.value());
    let mix = Mixture::of(spec.oil_fraction, rho, eta);
    let mut parts = LossParts::default();
    let mut heat = HeatSplit::default();
    let mut balls = Vec::with_capacity(s.balls.len());
    let mut slip_rule = SlipIntegrator::new(SlipQuadrature::default());
    let pocket = g.cage.as_ref().and_then(|c| {
        PocketShear::new(
            d,
            c.pocket_clearance,
            (0.5 * (c.inner_diameter - dm), 0.5 * (c.outer_diameter - dm)),
        )
    });
    for b in &s.balls {
        let [ki, ko] = ball_contacts(
            g,
            wi,
            b.orbital_speed,
            b.spin_speed,
            b.pitch_angle,
            b.contact_angle_inner,
            b.contact_angle_outer,
        );
        let wm = b.orbital_speed;
        let mut contact = |inner: bool, q: f64, ab: (f64, f64), k: ContactKinematics| -> ContactFriction {
            let (spin, u, rx) = (k.spin, k.entrainment, k.rx);
            if q <= 0.0 {
                return ContactFriction { spin_rad_s: spin, entrainment_m_s: u, ..Default::default() };
            }
            let h = film(g, rx, ab, q, u).map_or(0.0, |f| f.central);
            let c = SlipContact {
                load: q,
                a: ab.0,
                b: ab.1,
                centre_slip: [0.0; 2],
                spin,
                entrainment: u,
                film: h,
            };
            let slip = slip_rule.loss(law, &c).power_w;
            let fr = rolling_resistance(q, rx, 2.0 * ab.0, u, eta, alpha_p, g.e_prime);
            let out = ContactFriction {
                spin_rad_s: spin,
                entrainment_m_s: u,
                slip_power_w: slip,
                rolling_resistance_n: fr,
                rolling_power_w: fr * u,
            };
            parts.spin_sliding_w += out.slip_power_w;
            parts.rolling_resistance_w += out.rolling_power_w;
            heat += HeatSplit::contact(out.power_w(), inner, spec.ring_heat_share);
            out
        };
        let inner = contact(true, b.load_inner, b.semi_axes_inner, ki);
        let outer = contact(false, b.load_outer, b.semi_axes_outer, ko);
        let drag = ball_drag(d, wm * 0.5 * dm, &mix).power_w;
        parts.drag_w += drag;
        heat += HeatSplit::oil(drag);
        // the spin relative to the cage, ω_B (−sin β, cos β) in (radial, axial)
        let (sb, cb) = b.pitch_angle.sin_cos();
        let pocket_w = pocket.map_or(0.0, |p| p.power(eta, b.spin_speed * cb, -b.spin_speed * sb));
        parts.ball_pocket_w += pocket_w;
        heat += HeatSplit::oil(pocket_w);
        balls.push(BallFriction {
            inner,
            outer,
            drag_w: drag,
            pocket_w,
            power_w: inner.power_w() + outer.power_w() + drag + pocket_w,
        });
    }
    if let Some(cage) = &g.cage {
        let (radius, ring) = match guide {
            Guide::Outer => (0.5 * cage.outer_diameter, 0.0),
            Guide::Inner => (0.5 * cage.inner_diameter, wi),
        };
        let land = LandInput {
            radius,
            width: cage.width,
            clearance: 0.5 * cage.guide_clearance,
            viscosity: eta,
            journal_speed: s.cage_speed,
            bearing_speed: ring,
            ..Default::default()
        };
        let p = -land.petroff_torque(0.0) * (s.cage_speed - ring);
        parts.cage_land_w = p;
        heat += HeatSplit::oil(p);
    }
    let power = parts.spin_sliding_w
        + parts.rolling_resistance_w
        + parts.drag_w
        + parts.cage_land_w
        + parts.ball_pocket_w;
    let (fa, fr) = (s.reaction[0].abs(), s.reaction[1].hypot(s.reaction[2]));
    let rg = crate::rating_life::rating_geometry(g);
    let c0 = static_rating_ball(&rg)?;
    let p0 = equivalent_static_load_ball(fr, fa, g.free_contact_angle)?;
    let nu = eta / rho * 1e6;
    let rpm = wi.abs() * 30.0 / std::f64::consts::PI;
    let kind = if g.free_contact_angle.abs() < 1e-9 {
        PalmgrenType::DeepGroove
    } else {
        PalmgrenType::AngularContact
    };
    let palmgren = palmgren_torque(kind, spec.lubrication, nu, rpm, dm, fr, fa, p0, c0);
    let skf = match (spec.bore, spec.outside_diameter) {
        (Some(bore), Some(od)) => {
            let k_rs = match spec.lubrication {
                Lubrication::Grease | Lubrication::OilAir => 6e-8,
                Lubrication::OilBath | Lubrication::OilJet => 3e-8,
            };
            Some(skf_torque(&SkfConstants::SERIES_72B, bore.value(), od.value(), dm, fr, fa, nu, rpm, k_rs))
        }
        _ => None,
    };
    Ok(BearingFriction {
        torque_n_m: if wi.abs() > 0.0 { power / wi.abs() } else { 0.0 },
        power_w: power,
        parts,
        heat,
        balls,
        palmgren,
        skf,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::table2;
    use crate::quasistatic::{JonesHarris, JonesHarrisOptions, Operating};
    use raceway_tribology::friction::slip::slip_loss;
    use raceway_tribology::traction::{Adore, AdoreParams};

    const RPM: f64 = std::f64::consts::PI / 30.0;

    fn run(fa: f64, rpm: f64, spec: &FrictionSpec) -> BearingFriction {
        let g = table2(12, 65.004);
        let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions::default());
        let s = jh.solve(&Operating::axial(fa, rpm * RPM)).unwrap();
        let law = Adore::new(AdoreParams::default()).unwrap();
        bearing_friction(&g, &s, spec, &law, Guide::Outer).unwrap()
    }

    #[test]
    fn table2_losses_match_the_worked_example() {
        // notes-2 §4.6 at 1180 N, 5400 rpm: inner spin 202.40 rad/s, outer ≈ 0; u 8.894/8.903 m/s;
        // F_R 0.290/0.275 N, 60.3 W in all; drag 4.1 W at X = 0.03; spin 0.361 W per ball
        let spec = FrictionSpec {
            bore: Some(Length::si(45e-3)),
            outside_diameter: Some(Length::si(85e-3)),
            lubrication: Lubrication::OilBath,
            ..Default::default()
        };
        let f = run(1180.0, 5400.0, &spec);
        let b = &f.balls[0];
        assert!((b.inner.spin_rad_s.abs() - 202.40).abs() < 0.05, "{b:?}");
        assert!(b.outer.spin_rad_s.abs() < 1e-6, "{b:?}");
        assert!(
            (b.inner.entrainment_m_s - 8.894).abs() < 0.002
                && (b.outer.entrainment_m_s - 8.903).abs() < 0.002
        );
        assert!((b.inner.rolling_resistance_n - 0.290).abs() < 0.0015);
        assert!((b.outer.rolling_resistance_n - 0.275).abs() < 0.0015);
        assert!((f.parts.rolling_resistance_w - 60.3).abs() < 0.3, "{:?}", f.parts);
        assert!((f.parts.drag_w - 4.1).abs() < 0.06, "{:?}", f.parts);
        assert!((b.inner.slip_power_w - 0.361).abs() < 0.002, "{b:?}");
        // the sum, the torque and the heat balance
        let sum =
            f.parts.spin_sliding_w + f.parts.rolling_resistance_w + f.parts.drag_w + f.parts.cage_land_w;
        assert!((f.power_w - sum).abs() < 1e-9 && (f.heat.total() - f.power_w).abs() < 1e-9 * f.power_w);
        assert!((f.torque_n_m * 5400.0 * RPM - f.power_w).abs() < 1e-9);
        // independent estimates as in the notes: Palmgren oil bath 312.6 N mm, SKF 183.9 N mm
        assert!((f.palmgren.torque_n_m * 1e3 - 312.6).abs() < 0.1, "{:?}", f.palmgren);
        assert!((f.skf.unwrap().torque_n_m * 1e3 - 183.9).abs() < 0.2);
        // regression (no cage in this geometry): ≈ 68.7 W, 0.121 N m
        assert!((f.power_w - 68.7).abs() < 0.3, "{}", f.power_w);
        assert_eq!((f.parts.cage_land_w, f.parts.ball_pocket_w), (0.0, 0.0));
    }

    /// The quasi-static ball–pocket loss of the Table-2 bearing with its scene cage (bore 61,
    /// outside 72 mm, pocket clearance 0.2 mm; `scenes/bearing-table2-left.toml`), 1180 N: the
    /// flooded pocket's Couette shear, beside the flooded land's Petroff shear (both upper
    /// bounds for oil–air). Regression values; zero at rest; ∝ ω_B², so ×(10000/5400)² ≈ 3.4
    /// between 5400 and 10000 rpm to the spin's change.
    #[test]
    fn pocket_loss_of_the_table2_cage() {
        let cage: crate::geometry::CageSpec = toml::from_str(
            "inner_diameter = \"61 mm\"\nouter_diameter = \"72 mm\"\nwidth = \"17 mm\"\n\
             guide_clearance = \"0.4 mm\"\npocket_clearance = \"0.2 mm\"",
        )
        .unwrap();
        let spec: crate::geometry::GeometrySpec = toml::from_str(
            "ball_count = 12\nball_diameter = \"12.3 mm\"\npitch_diameter = \"65.004 mm\"\n\
             contact_angle = \"15 deg\"\ninner_conformity = 0.52\nouter_conformity = 0.53\n",
        )
        .unwrap();
        let g = BearingGeometry::new(
            &spec,
            Some(&cage),
            None,
            None,
            None,
            raceway_tribology::hertz::HertzMethod::Exact,
        )
        .unwrap();
        let law = Adore::new(AdoreParams::default()).unwrap();
        let at = |rpm: f64| {
            let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions::default());
            let s = jh.solve(&Operating::axial(1180.0, rpm * RPM)).unwrap();
            (
                bearing_friction(&g, &s, &FrictionSpec::default(), &law, Guide::Outer).unwrap(),
                s.balls[0].spin_speed,
            )
        };
        let (f, wb) = at(5400.0);
        println!(
            "5400 rpm: pocket {:.3} W, land {:.3} W, total {:.3} W, ω_B {wb:.2}",
            f.parts.ball_pocket_w, f.parts.cage_land_w, f.power_w
        );
        assert!((f.parts.ball_pocket_w - 16.803).abs() < 0.005, "{:?}", f.parts);
        assert!((f.balls[0].pocket_w * 12.0 - f.parts.ball_pocket_w).abs() < 1e-9 * f.power_w);
        assert!((f.heat.total() - f.power_w).abs() < 1e-9 * f.power_w);
        let (f10, wb10) = at(10000.0);
        println!("10000 rpm: pocket {:.3} W, ω_B {wb10:.2}", f10.parts.ball_pocket_w);
        let ratio = f10.parts.ball_pocket_w / f.parts.ball_pocket_w;
        assert!((ratio / (wb10 / wb).powi(2) - 1.0).abs() < 0.01, "{ratio}");
        let (f0, _) = at(0.0);
        assert_eq!(f0.parts.ball_pocket_w, 0.0);
    }

    #[test]
    fn no_speed_no_loss_and_losses_grow_with_speed() {
        let spec = FrictionSpec::default();
        let f0 = run(1180.0, 0.0, &spec);
        assert_eq!((f0.power_w, f0.torque_n_m), (0.0, 0.0));
        let (a, b) = (run(1180.0, 2000.0, &spec), run(1180.0, 8000.0, &spec));
        assert!(b.power_w > 2.0 * a.power_w && b.torque_n_m > a.torque_n_m, "{} {}", a.power_w, b.power_w);
    }

    #[test]
    fn physics_against_palmgren_and_skf_across_speed_and_load() {
        // VALIDATION.md: the physics terms (no cage in this geometry) against Palmgren (oil–air
        // f0 = 1.65) and the SKF structure (unconfirmed 72 B constants, d 45 / D 85 mm), torques
        // in N mm; regression values (refreshed with the clustered 6 × 12 spin quadrature: within
        // 0.01 N mm of the uniform 6 × 24 rule's)
        let spec = FrictionSpec {
            bore: Some(Length::si(45e-3)),
            outside_diameter: Some(Length::si(85e-3)),
            ..Default::default()
        };
        for (rpm, fa, physics, palmgren, skf) in [
            (2000.0, 1180.0, 59.254, 96.651, 101.192),
            (5400.0, 1180.0, 121.607, 167.095, 161.139),
            (10000.0, 1180.0, 201.515, 240.992, 266.456),
            (5400.0, 300.0, 77.054, 148.965, 106.012),
            (5400.0, 3000.0, 180.781, 220.285, 262.521),
        ] {
            let f = run(fa, rpm, &spec);
            let got = [f.torque_n_m, f.palmgren.torque_n_m, f.skf.unwrap().torque_n_m].map(|t| t * 1e3);
            println!(
                "{rpm} rpm, {fa} N: physics, Palmgren, SKF {got:.3?} N mm; spin {:.3} W",
                f.parts.spin_sliding_w
            );
            for (g, w) in got.iter().zip([physics, palmgren, skf]) {
                assert!((g - w).abs() < 0.005, "{rpm} rpm, {fa} N: {got:?}");
            }
            // the physics terms (no churning, no cage here) stay below both catalogue estimates
            assert!(got[0] < got[1] && got[0] < got[2], "{rpm} rpm, {fa} N: {got:?}");
        }
    }

    /// The spin loss of every spinning Table-2 contact with the default ellipse quadrature
    /// against a 200 × 400 uniform midpoint reference, for the four built-in laws (VALIDATION.md):
    /// pure axial 300 / 1180 / 3000 N at 2000 / 5400 / 10000 rpm under outer and inner raceway
    /// control (inner control spins the outer contacts), and 1180 N axial with 2000 N radial
    /// (every ball a different load). Worst relative differences (regression, printed):
    /// ADORE 4.7e-4, slide-to-roll 3.3e-4, Coulomb 7.7e-5, Eyring 3.5e-3; all within 0.5 %.
    #[test]
    fn slip_quadrature_matches_a_fine_reference_on_the_table2_contacts() {
        use crate::ball_contacts::ball_contacts;
        use crate::quasistatic::RacewayControl;
        use crate::quasistatic::RingDof;
        use raceway_tribology::traction::{AdoreSrr, Coulomb, Eyring};
        let g = table2(12, 65.004);
        let laws: Vec<(&str, Box<dyn TractionLaw>)> = vec![
            ("adore", Box::new(Adore::new(AdoreParams::default()).unwrap())),
            ("adore_srr", Box::new(toml::from_str::<AdoreSrr>("").unwrap())),
            ("coulomb", Box::new(toml::from_str::<Coulomb>("mu = 0.05").unwrap())),
            ("eyring", Box::new(Eyring::default())),
        ];
        let mut worst = [0.0f64; 4];
        let mut contacts = 0;
        for control in [RacewayControl::Outer, RacewayControl::Inner] {
            let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions { control, ..Default::default() });
            let mut ops: Vec<Operating> = Vec::new();
            for fa in [300.0, 1180.0, 3000.0] {
                for rpm in [2000.0, 5400.0, 10000.0] {
                    ops.push(Operating::axial(fa, rpm * RPM));
                }
            }
            let mut radial = Operating::axial(1180.0, 5400.0 * RPM);
            radial.dofs[1] = RingDof::Force(2000.0);
            ops.push(radial);
            for (k, op) in ops.iter().enumerate() {
                let s = jh.solve(op).unwrap();
                // under pure axial load every ball is the same: ball 0 stands for all
                let balls = if k + 1 == ops.len() { &s.balls[..] } else { &s.balls[..1] };
                for b in balls {
                    let ks = ball_contacts(
                        &g,
                        s.shaft_speed,
                        b.orbital_speed,
                        b.spin_speed,
                        b.pitch_angle,
                        b.contact_angle_inner,
                        b.contact_angle_outer,
                    );
                    let loaded = [(b.load_inner, b.semi_axes_inner), (b.load_outer, b.semi_axes_outer)];
                    for (kc, (q, ab)) in ks.iter().zip(loaded) {
                        if q <= 0.0 || kc.spin.abs() < 1.0 {
                            continue;
                        }
                        let h = film(&g, kc.rx, ab, q, kc.entrainment).map_or(0.0, |f| f.central);
                        let c = SlipContact {
                            load: q,
                            a: ab.0,
                            b: ab.1,
                            centre_slip: [0.0; 2],
                            spin: kc.spin,
                            entrainment: kc.entrainment,
                            film: h,
                        };
                        contacts += 1;
                        for (w, (name, law)) in worst.iter_mut().zip(&laws) {
                            let fast = slip_loss(law.as_ref(), &c, SlipQuadrature::default()).power_w;
                            let fine = slip_loss(law.as_ref(), &c, SlipQuadrature::uniform(200, 400)).power_w;
                            let e = (fast / fine - 1.0).abs();
                            assert!(e < 5e-3, "{name}: {fast} vs {fine} W ({c:?})");
                            *w = w.max(e);
                        }
                    }
                }
            }
        }
        println!("{contacts} contacts; worst relative error adore, adore_srr, coulomb, eyring: {worst:?}");
        assert!(contacts > 30);
        // regression of the worst errors (a change of the rule or the laws shows here)
        for (w, want) in worst.iter().zip([4.7e-4, 3.3e-4, 7.7e-5, 3.5e-3]) {
            assert!(*w < 1.5 * want && *w > want / 1.5, "{worst:?}");
        }
    }

    #[test]
    fn bad_friction_tables_name_their_key() {
        let s = FrictionSpec { oil_fraction: 2.0, ..Default::default() };
        assert_eq!(s.check(0.065).unwrap_err().key, "oil_fraction");
        let s = FrictionSpec { bore: Some(Length::si(0.045)), ..Default::default() };
        assert_eq!(s.check(0.065).unwrap_err().key, "outside_diameter");
        let t: FrictionSpec = toml::from_str("oil_fraction = 0.05\nlubrication = \"oil_jet\"").unwrap();
        assert_eq!((t.oil_fraction, t.lubrication), (0.05, Lubrication::OilJet));
        assert!(toml::from_str::<FrictionSpec>("oil = 0.05").is_err());
    }
}
