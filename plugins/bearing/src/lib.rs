//! raceway-bearing: the angular-contact ball bearing plugin (ball–race, ball–pocket and
//! cage–land contact elements, quasi-static Jones–Harris solver).
//!
//! Not yet written: this crate is a placeholder in the workspace so that the layout of
//! DESIGN.md holds; the bearing arrives with its own issues.
