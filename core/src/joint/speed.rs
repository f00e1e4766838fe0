//! Prescribed spin speed: a constant speed or a linear run-up (the paper's Fig. 10 is one run
//! through a ramp). A profile gives the spin angle φ(t) = ∫Ω dt, the speed Ω(t) and Ω̇(t).
//!
//! Scene form: `speed = "5400 rpm"`, or
//! `speed = { from = "0 rpm", to = "10000 rpm", duration = "2 s", start = "0 s" }`.

use crate::units::{AngularVelocity, Time};
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::fmt;

/// A prescribed spin-speed profile.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SpeedProfile {
    /// Ω(t) = Ω₀.
    Constant(AngularVelocity),
    /// Ω rises linearly from `from` to `to` over `duration`, beginning at `start`; constant
    /// before and after.
    Ramp {
        /// speed before the ramp
        from: AngularVelocity,
        /// speed after the ramp
        to: AngularVelocity,
        /// time the ramp takes
        duration: Time,
        /// time the ramp begins
        start: Time,
    },
}

/// Angle, speed and acceleration of a spin at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Spin {
    /// φ (rad)
    pub angle: f64,
    /// Ω (rad/s)
    pub speed: f64,
    /// Ω̇ (rad/s²)
    pub acceleration: f64,
}

impl SpeedProfile {
    /// A constant speed in rad/s.
    pub fn constant(omega: f64) -> Self {
        SpeedProfile::Constant(AngularVelocity::si(omega))
    }

    /// Evaluate at time t (s), with φ(0) = 0.
    pub fn at(&self, t: f64) -> Spin {
        match *self {
            SpeedProfile::Constant(w) => Spin { angle: w.value() * t, speed: w.value(), acceleration: 0.0 },
            SpeedProfile::Ramp { from, to, duration, start } => {
                let (w0, w1, t0, dt) = (from.value(), to.value(), start.value(), duration.value());
                let a = (w1 - w0) / dt;
                if t <= t0 {
                    Spin { angle: w0 * t, speed: w0, acceleration: 0.0 }
                } else if t <= t0 + dt {
                    let s = t - t0;
                    Spin { angle: w0 * t + 0.5 * a * s * s, speed: w0 + a * s, acceleration: a }
                } else {
                    let ramp_angle = w0 * (t0 + dt) + 0.5 * a * dt * dt;
                    Spin { angle: ramp_angle + w1 * (t - t0 - dt), speed: w1, acceleration: 0.0 }
                }
            }
        }
    }

    /// Largest speed the profile reaches (rad/s), used for sanity checks.
    pub fn max_speed(&self) -> f64 {
        match *self {
            SpeedProfile::Constant(w) => w.value().abs(),
            SpeedProfile::Ramp { from, to, .. } => from.value().abs().max(to.value().abs()),
        }
    }
}

impl<'de> Deserialize<'de> for SpeedProfile {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = SpeedProfile;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a speed such as \"5400 rpm\", or a ramp { from = \"0 rpm\", to = \"10000 rpm\", duration = \"2 s\" }")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<SpeedProfile, E> {
                AngularVelocity::parse(v).map(SpeedProfile::Constant).map_err(|e| E::custom(e.0))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<SpeedProfile, E> {
                Err(E::custom(format!("bare number {v} where a speed is expected: write e.g. \"{v} rpm\"")))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<SpeedProfile, E> {
                Err(E::custom(format!("bare number {v} where a speed is expected: write e.g. \"{v} rpm\"")))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<SpeedProfile, A::Error> {
                let (mut from, mut to, mut duration, mut start) = (None, None, None, None);
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "from" => from = Some(map.next_value::<AngularVelocity>()?),
                        "to" => to = Some(map.next_value::<AngularVelocity>()?),
                        "duration" => duration = Some(map.next_value::<Time>()?),
                        "start" => start = Some(map.next_value::<Time>()?),
                        other => {
                            return Err(de::Error::unknown_field(
                                other,
                                &["from", "to", "duration", "start"],
                            ));
                        }
                    }
                }
                let from = from.ok_or_else(|| de::Error::missing_field("from"))?;
                let to = to.ok_or_else(|| de::Error::missing_field("to"))?;
                let duration = duration.ok_or_else(|| de::Error::missing_field("duration"))?;
                if duration.value() <= 0.0 {
                    return Err(de::Error::custom("ramp `duration` must be positive"));
                }
                let start = start.unwrap_or(Time::si(0.0));
                Ok(SpeedProfile::Ramp { from, to, duration, start })
            }
        }
        d.deserialize_any(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_angle_is_integral_of_speed() {
        let p = SpeedProfile::Ramp {
            from: AngularVelocity::si(10.0),
            to: AngularVelocity::si(110.0),
            duration: Time::si(2.0),
            start: Time::si(1.0),
        };
        // integrate speed numerically with the midpoint rule
        let n = 100_000;
        let t_end = 4.0;
        let h = t_end / n as f64;
        let mut angle = 0.0;
        for i in 0..n {
            angle += p.at((i as f64 + 0.5) * h).speed * h;
        }
        assert!((angle - p.at(t_end).angle).abs() < 1e-6);
        assert_eq!(p.at(2.0).speed, 60.0);
        assert_eq!(p.at(2.0).acceleration, 50.0);
        assert_eq!(p.at(3.5).acceleration, 0.0);
    }
}
