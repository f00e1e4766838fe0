//! raceway-tribology: contact and lubrication laws for rolling-element machines, reusable by any
//! rolling-element plugin and by user crates that bring their own laws.
//!
//! - [`hertz`]: Hertz point contact (exact and closed forms), contacts in series, line contact.
pub mod hertz;
