//! Power loss of the dynamic bearing in a time run (issue 16): what each contact element's forces
//! take out of the mechanical system, and the bearing's totals and drive.
//!
//! Each element's **loss** is the power its forces take from the bodies they act on, less the
//! rate of the energy its Hertz contacts store: −Σ F·v − Σ F_elastic·δ̇. That is exactly what
//! the model dissipates, so the balance drive = Σ losses + d(kinetic + potential energy)/dt
//! holds (checked in `tests/suite/power_balance.rs`). By mechanism:
//! - ball–race: the strips' traction × slip (sliding and spin, the traction law's coefficients
//!   at the strips' slip velocities) and the contact damping (c δ̇², and while the normal force
//!   is clipped at zero the elastic force's rate, which the clip throws away);
//! - ball–pocket: the pocket film's force × the rate of closing (squeeze; the film's wedge term
//!   may return power), the contact damping and the boundary friction μ F v;
//! - cage land: the land films (squeeze and the journal's drag torque) and the contact's damping
//!   and friction.
//!
//! The **EHL rolling resistance** (Goksem–Hargreaves, [`raceway_tribology::friction::rolling`])
//! is not a force of the dynamic model (paper Eqs. 1–12 have none); each race publishes it as an
//! estimate from its contacts' load and entrainment (`rolling_power`), never added to `loss`.
//!
//! The **drive** is the power the prescribed spin of the inner ring's node gives the bearing:
//! the elements' torque on the inner ring about its spin axis, reversed, times the spin speed.
//!
//! The **heat** of the loss, by where it goes (signals `heat_inner_ring`, `heat_outer_ring`,
//! `heat_balls`, `heat_oil`, summing to `loss`): each race contact's loss (traction and damping)
//! goes the bearing's `friction.ring_heat_share` (default 0.5) to its ring and the rest to the
//! ball, as the quasi-static heat split does; the pockets' and the land's losses (their films'
//! squeeze and shear, their contacts' damping and friction) go to the oil. The cage has no
//! bucket of its own: a polymer cage passes its heat to the oil.
//!
//! The elements write their parts into the bearing's [`PowerLedger`] at every evaluation (a few
//! relaxed atomic stores); the element [`BearingPower`] (`<bearing>.power`, no loads) publishes
//! the sums. The engine evaluates every element before any signal is written, so the sums are of
//! one instant.

use super::PreparedDynamics;
use crate::component_made::component_made_serde;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::model::{BodyRef, Context, Loads};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

/// A bearing's power parts of its last evaluation, one slot per element and mechanism (W, N m).
#[derive(Debug, Default)]
pub struct PowerLedger {
    slots: [AtomicU64; SLOTS],
}

/// The ledger's slots.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Slot {
    /// Traction × slip at the inner and outer race contacts.
    InnerTraction = 0,
    OuterTraction,
    /// Contact damping at the inner and outer race contacts.
    InnerDamping,
    OuterDamping,
    /// The ball–pocket element's loss.
    Pockets,
    /// The cage-land element's loss.
    Land,
    /// Drive power through the inner race and (inner-guided cage) the land.
    InnerDrive,
    LandDrive,
    /// Torque of the inner race and the land on the inner ring about its spin axis.
    InnerTorque,
    LandTorque,
}

const SLOTS: usize = Slot::LandTorque as usize + 1;

impl PowerLedger {
    #[inline]
    pub(crate) fn set(&self, slot: Slot, v: f64) {
        self.slots[slot as usize].store(v.to_bits(), Ordering::Relaxed);
    }

    #[inline]
    fn get(&self, slot: Slot) -> f64 {
        f64::from_bits(self.slots[slot as usize].load(Ordering::Relaxed))
    }
}

/// The spin speed the drive holds on a ring body (rad/s): its node's prescribed speed for the
/// attached inner ring, none (0) for the ground or a free housing.
#[inline]
pub(crate) fn drive_speed(ctx: &Context, ring: BodyRef) -> f64 {
    match ring {
        BodyRef::Attached(i) => ctx.spin(ctx.structure.attached[i].speed).speed,
        _ => 0.0,
    }
}

/// The bearing's power totals (scene tag `ball_bearing_power`), made by the component beside its
/// contact elements; it adds no loads.
#[derive(Debug)]
pub struct BearingPower {
    /// Element name (`<bearing>.power`).
    pub name: String,
    /// The bearing, whose ledger the contact elements fill.
    pub bearing: Arc<PreparedDynamics>,
    /// Share of a race contact's loss that heats its ring (`friction.ring_heat_share`).
    pub ring_heat_share: f64,
}

component_made_serde!(BearingPower, "ball_bearing_power", "with a `dynamics` table");

/// The totals' signals, in order.
const SIGNALS: [(&str, &str); 11] = [
    ("loss", "W"),
    ("drive", "W"),
    ("drive_torque", "N m"),
    ("race_traction", "W"),
    ("race_damping", "W"),
    ("pockets", "W"),
    ("land", "W"),
    ("heat_inner_ring", "W"),
    ("heat_outer_ring", "W"),
    ("heat_balls", "W"),
    ("heat_oil", "W"),
];

impl BearingPower {
    /// The totals of the last evaluation: [`SIGNALS`]' values.
    fn totals(&self) -> [f64; 11] {
        let l = &self.bearing.power;
        let inner = l.get(Slot::InnerTraction) + l.get(Slot::InnerDamping);
        let outer = l.get(Slot::OuterTraction) + l.get(Slot::OuterDamping);
        let traction = l.get(Slot::InnerTraction) + l.get(Slot::OuterTraction);
        let damping = l.get(Slot::InnerDamping) + l.get(Slot::OuterDamping);
        let (pockets, land) = (l.get(Slot::Pockets), l.get(Slot::Land));
        let share = self.ring_heat_share;
        [
            traction + damping + pockets + land,
            l.get(Slot::InnerDrive) + l.get(Slot::LandDrive),
            -(l.get(Slot::InnerTorque) + l.get(Slot::LandTorque)),
            traction,
            damping,
            pockets,
            land,
            share * inner,
            share * outer,
            (1.0 - share) * (inner + outer),
            pockets + land,
        ]
    }
}

#[typetag::serde(name = "ball_bearing_power")]
impl ForceElement for BearingPower {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, _ctx: &Context, _loads: &mut Loads) {}

    fn signals(&self) -> Vec<SignalSpec> {
        SIGNALS.iter().map(|(n, u)| SignalSpec::new(*n, *u)).collect()
    }

    fn write_signals(&self, out: &mut [f64]) {
        out[..SIGNALS.len()].copy_from_slice(&self.totals());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ledger_keeps_each_slot() {
        let l = PowerLedger::default();
        l.set(Slot::InnerTraction, 1.5);
        l.set(Slot::LandTorque, -2.0);
        assert_eq!(l.get(Slot::InnerTraction), 1.5);
        assert_eq!(l.get(Slot::LandTorque), -2.0);
        assert_eq!(l.get(Slot::Pockets), 0.0);
    }

    #[test]
    fn heat_goes_to_the_rings_the_balls_and_the_oil() {
        use crate::prepared::{Preload, PreparedBearing};
        let bearing = PreparedBearing::new(
            crate::geometry::tests::table2(12, 65.004),
            crate::thrust::ThrustDirection::PlusX,
            crate::quasistatic::JonesHarrisOptions::default(),
            Preload::None,
        )
        .unwrap();
        let spec: super::super::DynamicsSpec = toml::from_str("").unwrap();
        let p = Arc::new(PreparedDynamics::new(bearing, &spec));
        for (slot, v) in [
            (Slot::InnerTraction, 3.0),
            (Slot::InnerDamping, 1.0),
            (Slot::OuterTraction, 2.0),
            (Slot::OuterDamping, 0.5),
            (Slot::Pockets, 0.25),
            (Slot::Land, 7.0),
        ] {
            p.power.set(slot, v);
        }
        let e = BearingPower { name: "b.power".into(), bearing: p, ring_heat_share: 0.3 };
        let t = e.totals();
        // heat_inner_ring 0.3 × 4, heat_outer_ring 0.3 × 2.5, balls 0.7 × 6.5, oil 7.25
        let want = [1.2, 0.75, 4.55, 7.25];
        for (got, w) in t[7..].iter().zip(want) {
            assert!((got - w).abs() < 1e-12, "{t:?}");
        }
        assert!((t[7..].iter().sum::<f64>() - t[0]).abs() < 1e-12, "the heat is the loss");
        assert_eq!(e.signals().len(), t.len());
    }
}
