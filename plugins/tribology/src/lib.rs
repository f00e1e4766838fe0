//! raceway-tribology: contact and lubrication laws for rolling-element machines (Hertz point
//! and line contact, EHL film thickness, traction, ball–pocket and cage–land hydrodynamics).
//!
//! Not yet written: this crate is a placeholder in the workspace so that the layout of
//! DESIGN.md holds; the laws arrive with the tribology issue.
