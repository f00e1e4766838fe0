//! The quasi-static report of a roller bearing: the JSON object of `raceway quasistatic --json`
//! (the ball bearing's keys `name`, `ring_displacement`, `stiffness`, `cage_speed_rad_s`, then
//! `rollers[]` with `azimuth_deg`, `load_inner_n`, `load_outer_n`, `slice_loads_inner_n`,
//! `tilt_rad`, `skew_rad`, `flange_load_n`, `film_minimum_inner_m`) and the readable table.
//!
//! `edge_pressure` is the pressure along the most loaded roller's inner contact on an elastic
//! half-space ([`crate::edge_pressure`], one strip per slice, the roller's tilt against the inner
//! race): `roller` (its index), `strip_centres_mm`, `pressure_mpa` (each strip's Hertz peak),
//! `peak_mpa`, `centre_mpa`; that roller's entry repeats the array as `edge_pressure_mpa`. Null
//! when no roller is loaded or the solver fails (the table says why).
//!
//! `skew_rad` is 0: the quasi-static model has no skew (it needs the roller's traction, which
//! only a dynamic model has). `tilt_rad` is the roller's tilt relative to the outer race.

use crate::component::RollerBearingComponent;
use crate::edge_pressure::{EdgeContact, EdgePressure};
use crate::geometry::RollerGeometry;
use crate::solve::RollerSolution;
use raceway_bearing::component::ring_displacement_line;
use serde_json::{Value, json};
use std::fmt::Write;

impl RollerBearingComponent {
    /// The JSON object of a solution.
    pub fn solution_json(&self, g: &RollerGeometry, s: &RollerSolution) -> Value {
        let q = s.ring_displacement;
        let edge = self.edge_pressure(g, s).ok();
        let edge_json = edge.as_ref().map(|(j, e)| {
            json!({
                "roller": j,
                "contact": "inner",
                "strip_centres_mm": e.positions.iter().map(|y| y * 1e3).collect::<Vec<_>>(),
                "pressure_mpa": e.pressures.iter().map(|p| p * 1e-6).collect::<Vec<_>>(),
                "peak_mpa": e.peak() * 1e-6,
                "centre_mpa": e.centre() * 1e-6,
            })
        });
        let mut v = json!({
            "name": self.name,
            "type": "cylindrical_roller_bearing",
            "design": format!("{:?}", self.design),
            "shaft_speed_rad_s": s.shaft_speed,
            "ring_displacement": {
                "axial_m": q[0], "radial_y_m": q[1], "radial_z_m": q[2], "tilt_y_rad": q[3], "tilt_z_rad": q[4]
            },
            "stiffness": s.stiffness.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
            "cage_speed_rad_s": s.cage_speed,
            "centrifugal_force_n": s.centrifugal_force,
            "rollers": s.rollers.iter().zip(&s.slice_loads_inner).map(|(r, slices)| json!({
                "azimuth_deg": r.azimuth.to_degrees(),
                "load_inner_n": r.load_inner,
                "load_outer_n": r.load_outer,
                "slice_loads_inner_n": slices,
                "tilt_rad": r.tilt,
                "skew_rad": 0.0,
                "flange_load_n": r.flange_load,
                "film_minimum_inner_m": self.film_inner(g, r.load_inner, s.shaft_speed).minimum,
            })).collect::<Vec<_>>(),
            "edge_pressure": edge_json,
        });
        if let Some((j, e)) = edge {
            v["rollers"][j]["edge_pressure_mpa"] =
                json!(e.pressures.iter().map(|p| p * 1e-6).collect::<Vec<_>>());
        }
        v
    }

    /// The half-space pressure along the most loaded roller's inner contact: (its index, the
    /// solution), or why there is none.
    pub fn edge_pressure(
        &self,
        g: &RollerGeometry,
        s: &RollerSolution,
    ) -> Result<(usize, EdgePressure), String> {
        let (j, r) = s
            .rollers
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.load_inner.total_cmp(&b.1.load_inner))
            .ok_or("no rollers")?;
        if r.load_inner <= 0.0 {
            return Err("no roller is loaded".into());
        }
        let q = s.ring_displacement;
        let (sn, cs) = r.azimuth.sin_cos();
        let slope = q[4] * cs - q[3] * sn - r.tilt;
        let drop = self
            .geometry
            .profile
            .drop_fn(g.roller_length, g.e_prime, g.rolling_radii.0)
            .map_err(|(k, m)| format!("geometry.profile.{k}: {m}"))?;
        let contact = EdgeContact {
            length: g.roller_length,
            radius: g.rolling_radii.0,
            e_prime: g.e_prime,
            drop: &drop,
            strips: g.slices.len(),
        };
        // the slices' approach is A + slope·x − p(x): the +x end closes as the slope grows, the
        // solver's tilt brings its +y end closer
        Ok((j, contact.solve(r.load_inner, slope)?))
    }

    /// The readable table of a solution.
    pub fn solution_table(&self, g: &RollerGeometry, s: &RollerSolution) -> String {
        let q = s.ring_displacement;
        let mut t = String::new();
        let pi = std::f64::consts::PI;
        let _ = writeln!(
            t,
            "cylindrical roller bearing {} ({:?}) at {:.1} rpm: cage {:.3} rad/s ({:.3} Hz), roller centrifugal force {:.3} N",
            self.name,
            self.design,
            s.shaft_speed * 30.0 / pi,
            s.cage_speed,
            s.cage_speed / (2.0 * pi),
            s.centrifugal_force
        );
        t.push_str(&ring_displacement_line(&q));
        let _ = writeln!(
            t,
            "  {:>8} {:>10} {:>10} {:>12} {:>10} {:>12} {:>10}",
            "ψ (deg)", "Q_i (N)", "Q_o (N)", "q_max/q_mean", "tilt (rad)", "flange (N)", "h_min (µm)"
        );
        for (r, slices) in s.rollers.iter().zip(&s.slice_loads_inner) {
            let mean = r.load_inner / slices.len() as f64;
            let peak = slices.iter().cloned().fold(0.0, f64::max);
            let ratio = if mean > 0.0 { format!("{:.3}", peak / mean) } else { "-".into() };
            let film = self.film_inner(g, r.load_inner, s.shaft_speed).minimum;
            let _ = writeln!(
                t,
                "  {:>8.2} {:>10.3} {:>10.3} {:>12} {:>10.3e} {:>12.3} {:>10.4}",
                r.azimuth.to_degrees(),
                r.load_inner,
                r.load_outer,
                ratio,
                r.tilt,
                r.flange_load,
                film * 1e6
            );
        }
        match self.edge_pressure(g, s) {
            Ok((j, e)) => {
                let at = e.pressures.iter().position(|&p| p == e.peak()).map_or(0.0, |i| e.positions[i]);
                let _ = writeln!(
                    t,
                    "  edge pressure (half-space strips), roller {j} inner contact: peak {:.1} MPa at {:+.3} mm, middle {:.1} MPa",
                    e.peak() * 1e-6,
                    at * 1e3,
                    e.centre() * 1e-6
                );
            }
            Err(why) => {
                let _ = writeln!(t, "  edge pressure: none ({why})");
            }
        }
        let _ = writeln!(t, "  stiffness (N/m, N/rad, N m/rad; order u_x, u_y, u_z, θ_y, θ_z):");
        for r in &s.stiffness {
            let _ =
                writeln!(t, "    {}", r.iter().map(|v| format!("{v:>12.4e}")).collect::<Vec<_>>().join(" "));
        }
        t
    }
}
