//! Friction torque and power loss of rolling bearings, written once for any rolling element
//! (physics-notes-2 §4, §6.1).
//!
//! Physics-based contact terms (for the quasi-static model and, per contact, for the dynamic
//! elements):
//! - [`slip`]: traction × slip integrated over the Hertz ellipse (spin and sliding) with the
//!   scene's [`crate::traction::TractionLaw`] (notes §4.5);
//! - [`rolling`]: EHL rolling (hydrodynamic) resistance, the Goksem–Hargreaves isothermal
//!   rolling traction as used by Zhou & Hoeprich (1991), applied to a ball as a strip of width
//!   2a (notes §4.3);
//! - [`drag`]: drag of the rolling elements in the oil–air mixture (Harris' form with a sphere
//!   C_D(Re) curve and the oil volume fraction X as an input, notes §4.4);
//! - [`pocket`]: Couette shear of a ball turning in a flooded cylindrical pocket, ball centred.
//!
//! Independent catalogue-level estimates (for validation, never added to the physics terms:
//! both contain the viscous loss, notes §7 item 12):
//! - [`palmgren`]: M = M0 + M1 (notes §4.1);
//! - [`skf`]: the SKF-model structure M = φ_ish φ_rs M_rr + M_sl (notes §4.2) with the
//!   angular-contact series constants as inputs (the 72 B values in the notes are unconfirmed).
//!
//! [`HeatSplit`] carries where a loss goes (inner ring, outer ring, rolling elements, oil).

pub mod drag;
pub mod palmgren;
pub mod pocket;
pub mod rolling;
pub mod skf;
pub mod slip;

use serde::Serialize;

/// Where a power loss is dissipated (W).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct HeatSplit {
    /// Into the inner ring.
    pub inner_ring_w: f64,
    /// Into the outer ring.
    pub outer_ring_w: f64,
    /// Into the rolling elements.
    pub elements_w: f64,
    /// Into the oil (churning, drag, shear of the cage films).
    pub oil_w: f64,
}

impl HeatSplit {
    /// A contact's loss `power` (W) between its ring and its element, `ring_share` to the ring
    /// (0.5: the usual 50/50 split, notes §6.1 and §7 item 18).
    pub fn contact(power: f64, inner: bool, ring_share: f64) -> HeatSplit {
        let ring = ring_share * power;
        let mut h = HeatSplit { elements_w: power - ring, ..Default::default() };
        if inner {
            h.inner_ring_w = ring;
        } else {
            h.outer_ring_w = ring;
        }
        h
    }

    /// A loss carried away by the oil.
    pub fn oil(power: f64) -> HeatSplit {
        HeatSplit { oil_w: power, ..Default::default() }
    }

    /// Total (W).
    pub fn total(&self) -> f64 {
        self.inner_ring_w + self.outer_ring_w + self.elements_w + self.oil_w
    }
}

impl std::ops::AddAssign for HeatSplit {
    fn add_assign(&mut self, o: HeatSplit) {
        self.inner_ring_w += o.inner_ring_w;
        self.outer_ring_w += o.outer_ring_w;
        self.elements_w += o.elements_w;
        self.oil_w += o.oil_w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heat_split_adds_up() {
        let mut h = HeatSplit::contact(10.0, true, 0.5);
        h += HeatSplit::contact(4.0, false, 0.25);
        h += HeatSplit::oil(1.0);
        assert_eq!((h.inner_ring_w, h.outer_ring_w, h.elements_w, h.oil_w), (5.0, 1.0, 8.0, 1.0));
        assert_eq!(h.total(), 15.0);
    }
}
