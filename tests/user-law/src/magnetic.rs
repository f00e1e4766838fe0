//! A toy active magnetic bearing, the plugin contract's worked example of a component that
//! declares its own report section and speed key (docs/plugins.md, issue 13): nothing in the
//! raceway front end knows it, yet `raceway report` draws its section and `raceway sweep` sets
//! its `rotor_speed`.
//!
//! `type = "user_magnetic_bearing"` on a shaft node: a controlled radial force
//! F = −k u − c u̇ − c_r (u̇ − Ω × u) with Ω = `rotor_speed` about x (the rotating damping of
//! eddy currents in the rotor, so a cross-coupled force c_r Ω that grows with speed), and the
//! coil currents i = F / k_i that make it. It records `NAME.gap.y`, `NAME.gap.z` (the rotor's
//! offset in the gap, m) and `NAME.current.y`, `NAME.current.z` (A), and declares the section
//! `magnetic-bearing`: the orbit in the gap against the nominal air gap, and the coil currents.
//!
//! Under a static load W along −z the offset is u_z = −W k/(k² + (c_r Ω)²) and
//! u_y = −c_r Ω u_z / k: the gap's y offset grows in proportion to the speed, which the tests
//! check through a sweep.

use raceway_core::prelude::*;
use raceway_core::units::{AngularVelocity, Damping, Length, Stiffness};
use serde::{Deserialize, Serialize};

/// The scene component `user_magnetic_bearing`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagneticBearing {
    /// Name (the prefix of its channels).
    pub name: String,
    /// Node of the rotor it holds, `body.node`.
    pub node: String,
    /// Closed-loop stiffness k.
    pub stiffness: Stiffness,
    /// Closed-loop damping c.
    pub damping: Damping,
    /// Rotating (eddy-current) damping c_r (default 0).
    #[serde(default)]
    pub rotating_damping: Option<Damping>,
    /// Rotor speed Ω of the cross-coupled term (default 0): the speed key it declares.
    #[serde(default)]
    pub rotor_speed: Option<AngularVelocity>,
    /// Nominal air gap, drawn around the orbit.
    pub air_gap: Length,
    /// Force per coil current k_i (N/A).
    pub force_per_amp: f64,
}

#[typetag::serde(name = "user_magnetic_bearing")]
impl Component for MagneticBearing {
    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        if !(self.force_per_amp > 0.0 && self.force_per_amp.is_finite()) {
            return Err(BuildError::at("force_per_amp", "must be a positive number of N/A"));
        }
        if self.air_gap.value().is_nan() || self.air_gap.value() <= 0.0 {
            return Err(BuildError::at("air_gap", "must be positive"));
        }
        b.add_element(Box::new(MagneticForce { spec: self.clone(), node: None, last: [0.0; 4] }));
        let n = &self.name;
        let mut d = Declarations::new(n.clone(), "user_magnetic_bearing");
        d.body = self.node.split_once('.').map(|(body, _)| body.to_string());
        let one = |id: &str, label: &str, legend: &str, sig: &str| {
            SignalGroup::new(id, label, legend, "m", Per::Ring, "gap", vec![format!("{n}.{sig}")])
        };
        d.add_group(one("gap_y", "offset in the gap, y", "y", "gap.y"));
        d.add_group(one("gap_z", "offset in the gap, z", "z", "gap.z"));
        d.add_group(SignalGroup::new(
            "current",
            "coil current",
            "current",
            "A",
            Per::Contact,
            "coil",
            vec![format!("{n}.current.y"), format!("{n}.current.z")],
        ));
        d.sections.push(SectionDecl {
            id: "magnetic-bearing".into(),
            title: "Magnetic bearing: rotor in the gap and coil currents".into(),
            caption: "orbit of the rotor in the air gap and the coil currents of the y and z axes.".into(),
            items: vec![
                SectionItem::Orbit {
                    title: "rotor in the gap".into(),
                    y: "gap_y".into(),
                    z: "gap_z".into(),
                    limit: Some(Limit { radius: self.air_gap.value(), label: "nominal air gap".into() }),
                },
                SectionItem::Traces {
                    title: "coil currents".into(),
                    y_label: "current".into(),
                    groups: vec!["current".into()],
                    envelope: true,
                    mean_in_caption: true,
                },
                SectionItem::Stats { groups: vec!["gap_y".into(), "gap_z".into(), "current".into()] },
            ],
        });
        b.declare(d);
        Ok(())
    }

    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn speed_keys(&self) -> Vec<String> {
        self.rotor_speed.iter().map(|_| "rotor_speed".to_string()).collect()
    }
}

/// The bearing's force on its node.
#[derive(Debug, Serialize, Deserialize)]
struct MagneticForce {
    spec: MagneticBearing,
    #[serde(skip)]
    node: Option<BodyRef>,
    /// u_y, u_z, i_y, i_z of the last evaluation.
    #[serde(skip)]
    last: [f64; 4],
}

#[typetag::serde(name = "user_magnetic_force")]
impl ForceElement for MagneticForce {
    fn name(&self) -> Option<&str> {
        Some(&self.spec.name)
    }

    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let target = r.body("node", &self.spec.node)?;
        if !matches!(target, BodyRef::Node { .. }) {
            return Err(BuildError::at("node", "a magnetic bearing holds a rotor node, written `body.node`"));
        }
        self.node = Some(target);
        Ok(())
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let Some(target @ BodyRef::Node { flex, node }) = self.node else { return };
        let s = &self.spec;
        let (k, c) = (s.stiffness.value(), s.damping.value());
        let cr = s.rotating_damping.map_or(0.0, |d| d.value());
        let w = s.rotor_speed.map_or(0.0, |w| w.value());
        let b = node * NODE_DOFS;
        let (q, v) = (&ctx.flex_q(flex)[b..b + 3], &ctx.flex_v(flex)[b..b + 3]);
        // Ω × u for spin about x: (−Ω u_z, Ω u_y)
        let fy = -k * q[1] - c * v[1] - cr * (v[1] + w * q[2]);
        let fz = -k * q[2] - c * v[2] - cr * (v[2] - w * q[1]);
        self.last = [q[1], q[2], fy / s.force_per_amp, fz / s.force_per_amp];
        loads.add(target, Vec3::new(0.0, fy, fz), Vec3::zeros());
    }

    fn signals(&self) -> Vec<SignalSpec> {
        vec![
            SignalSpec::new("gap.y", "m"),
            SignalSpec::new("gap.z", "m"),
            SignalSpec::new("current.y", "A"),
            SignalSpec::new("current.z", "A"),
        ]
    }

    fn write_signals(&self, out: &mut [f64]) {
        out[..4].copy_from_slice(&self.last);
    }
}
