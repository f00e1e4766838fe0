//! Linear bearing between a flexible-body node and ground, for rotor-only studies: direct and
//! cross-coupled lateral stiffness and damping, axial stiffness and damping, and tilt
//! stiffness, optionally interpolated in speed from a table (ROSS `BearingElement`):
//!
//!   [F_y, F_z] = −[[k_yy, k_yz], [k_zy, k_zz]]·[u_y, u_z] − [[c_yy, c_yz], [c_zy, c_zz]]·[u̇_y, u̇_z],
//!   F_x = −k_xx u_x − c_xx u̇_x,   M_{y,z} = −k_t θ_{y,z} − c_t θ̇_{y,z}.

use super::{Context, Loads, Resolver};
use super::{ForceElement, SignalSpec, unbound};
use crate::build_error::BuildError;
use crate::joint::SpeedProfile;
use crate::math::Vec3;
use crate::structure::BodyRef;
use crate::units::{AngularDamping, AngularStiffness, AngularVelocity, Damping, Stiffness};
use serde::{Deserialize, Serialize};

/// Bearing coefficients of one kind (stiffness or damping).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coefficients<T, R> {
    /// axial
    pub xx: Option<T>,
    /// direct, y
    pub yy: Option<T>,
    /// direct, z
    pub zz: Option<T>,
    /// cross-coupled: F_y from u_z
    pub yz: Option<T>,
    /// cross-coupled: F_z from u_y
    pub zy: Option<T>,
    /// tilt (both θ_y and θ_z)
    pub tilt: Option<R>,
}

impl<T, R> Default for Coefficients<T, R> {
    fn default() -> Self {
        Coefficients { xx: None, yy: None, zz: None, yz: None, zy: None, tilt: None }
    }
}

/// [xx, yy, zz, yz, zy, tilt] in SI.
pub type CoefficientArray = [f64; 6];

macro_rules! coeff_values {
    ($t:ty, $r:ty) => {
        impl Coefficients<$t, $r> {
            /// Values in SI, missing ones zero.
            pub fn values(&self) -> CoefficientArray {
                let v = |o: Option<$t>| o.map_or(0.0, |q| q.value());
                [
                    v(self.xx),
                    v(self.yy),
                    v(self.zz),
                    v(self.yz),
                    v(self.zy),
                    self.tilt.map_or(0.0, |q| q.value()),
                ]
            }
        }
    };
}
coeff_values!(Stiffness, AngularStiffness);
coeff_values!(Damping, AngularDamping);

/// One row of a speed table.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableRow {
    /// speed of this row
    pub speed: AngularVelocity,
    /// stiffness at that speed
    #[serde(default)]
    pub stiffness: Coefficients<Stiffness, AngularStiffness>,
    /// damping at that speed
    #[serde(default)]
    pub damping: Coefficients<Damping, AngularDamping>,
}

/// Linear (optionally speed-dependent) bearing from a node to ground.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearBearing {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// Node, `body.node`.
    pub body: String,
    /// Constant stiffness (without `table`).
    #[serde(default)]
    pub stiffness: Coefficients<Stiffness, AngularStiffness>,
    /// Constant damping (without `table`).
    #[serde(default)]
    pub damping: Coefficients<Damping, AngularDamping>,
    /// Speed table, linear interpolation in |Ω|, clamped at its ends (replaces stiffness and
    /// damping). Cross-coupled terms are taken as given for either sense of spin.
    #[serde(default)]
    pub table: Vec<TableRow>,
    /// Speed the table is read at; default the node's body speed.
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
    #[serde(skip, default = "unbound")]
    bound: Option<(BodyRef, Option<usize>)>,
    #[serde(skip)]
    last: [f64; 5],
}

impl LinearBearing {
    /// A constant bearing on `body` (for builders).
    pub fn constant(
        name: Option<String>,
        body: String,
        k: Coefficients<Stiffness, AngularStiffness>,
        c: Coefficients<Damping, AngularDamping>,
    ) -> Self {
        LinearBearing {
            name,
            body,
            stiffness: k,
            damping: c,
            table: Vec::new(),
            speed: None,
            bound: None,
            last: [0.0; 5],
        }
    }

    /// Stiffness and damping at spin speed `w` (rad/s).
    pub fn coefficients_at(&self, w: f64) -> (CoefficientArray, CoefficientArray) {
        if self.table.is_empty() {
            return (self.stiffness.values(), self.damping.values());
        }
        let rows = &self.table;
        let (i0, i1, s) = if w <= rows[0].speed.value() {
            (0, 0, 0.0)
        } else if w >= rows[rows.len() - 1].speed.value() {
            (rows.len() - 1, rows.len() - 1, 0.0)
        } else {
            let i =
                rows.windows(2).position(|p| w >= p[0].speed.value() && w <= p[1].speed.value()).unwrap_or(0);
            let (a, b) = (rows[i].speed.value(), rows[i + 1].speed.value());
            (i, i + 1, (w - a) / (b - a))
        };
        let lerp = |a: CoefficientArray, b: CoefficientArray| {
            let mut o = [0.0; 6];
            for k in 0..6 {
                o[k] = a[k] + s * (b[k] - a[k]);
            }
            o
        };
        (
            lerp(rows[i0].stiffness.values(), rows[i1].stiffness.values()),
            lerp(rows[i0].damping.values(), rows[i1].damping.values()),
        )
    }
}

#[typetag::serde(name = "linear_bearing")]
impl ForceElement for LinearBearing {
    fn speed_keys(&self) -> Vec<String> {
        self.speed.iter().map(|_| "speed".to_string()).collect()
    }

    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let target = r.body("body", &self.body)?;
        if !matches!(target, BodyRef::Node { .. }) {
            return Err(BuildError::at(
                "body",
                "a linear bearing sits on a flexible-body node, written `body.node`",
            ));
        }
        if !self.table.is_empty() {
            if self.table.windows(2).any(|p| p[1].speed.value() <= p[0].speed.value()) {
                return Err(BuildError::at("table", "table rows must be in increasing speed"));
            }
            if self.stiffness.values().iter().chain(self.damping.values().iter()).any(|v| *v != 0.0) {
                return Err(BuildError::at(
                    "table",
                    "give either a `table` or constant `stiffness`/`damping`, not both",
                ));
            }
        }
        let speed = match (self.speed, r.structure().speed_of(target)) {
            (Some(p), _) => Some(r.add_speed(p)),
            (None, s) => s,
        };
        if !self.table.is_empty() && speed.is_none() {
            return Err(BuildError::at(
                "speed",
                "a speed table needs a speed: give `speed` or a spinning host body",
            ));
        }
        self.bound = Some((target, speed));
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let (target, speed) = self.bound.expect("bound");
        let BodyRef::Node { flex, node } = target else { return };
        // the table is read at |Ω|: coefficients of a reversed spin are those of the same speed
        let w = speed.map_or(0.0, |s| ctx.spin(s).speed.abs());
        let (k, c) = self.coefficients_at(w);
        let b = node * 5;
        let (q, v) = (&ctx.flex_q(flex)[b..b + 5], &ctx.flex_v(flex)[b..b + 5]);
        let fx = -k[0] * q[0] - c[0] * v[0];
        let fy = -(k[1] * q[1] + k[3] * q[2]) - (c[1] * v[1] + c[3] * v[2]);
        let fz = -(k[4] * q[1] + k[2] * q[2]) - (c[4] * v[1] + c[2] * v[2]);
        let my = -k[5] * q[3] - c[5] * v[3];
        let mz = -k[5] * q[4] - c[5] * v[4];
        self.last = [fx, fy, fz, my, mz];
        loads.add(target, Vec3::new(fx, fy, fz), Vec3::new(0.0, my, mz));
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let (target, speed) = self.bound.expect("bound");
        let BodyRef::Node { flex, node } = target else { return 0.0 };
        let (k, _) = self.coefficients_at(speed.map_or(0.0, |s| ctx.spin(s).speed.abs()));
        let q = &ctx.flex_q(flex)[node * 5..node * 5 + 5];
        // the symmetric part stores energy; the skew part of cross-coupling does not
        let kyz = 0.5 * (k[3] + k[4]);
        0.5 * (k[0] * q[0] * q[0]
            + k[1] * q[1] * q[1]
            + k[2] * q[2] * q[2]
            + 2.0 * kyz * q[1] * q[2]
            + k[5] * (q[3] * q[3] + q[4] * q[4]))
    }
    fn signals(&self) -> Vec<SignalSpec> {
        SignalSpec::node_load()
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.last);
    }
}
