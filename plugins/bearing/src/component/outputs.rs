//! The life and friction of a bearing component at a quasi-static solution: the `life` and
//! `friction` outputs of `raceway quasistatic` ([`QuasiStaticOutputs`]), with the component's
//! `life` and `friction` tables checked (errors name the key).

use super::BallBearingComponent;
use crate::dynamics::Guide;
use crate::friction_loss::{BearingFriction, bearing_friction};
use crate::geometry::{BearingGeometry, GeometryError};
use crate::quasistatic::QuasiStaticSolution;
use crate::rating_life::{BearingLife, bearing_life};
use raceway_tribology::traction::{Adore, AdoreParams, Lubricant, TractionLaw};
use serde::Serialize;
use std::sync::Arc;

/// What `raceway quasistatic` adds per bearing: its life and its friction. Each is None (null)
/// when the bearing is outside the standard's formulas (e.g. γ = D cos α/d_m outside the f_c
/// table, or a contact angle between 0° and 15°); `note` then says why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QuasiStaticOutputs {
    /// Rating lives.
    pub life: Option<BearingLife>,
    /// Friction torque, power loss by mechanism, heat split, Palmgren/SKF estimates.
    pub friction: Option<BearingFriction>,
    /// Why a part is missing.
    pub note: Option<String>,
}

impl BallBearingComponent {
    /// Check the `life` and `friction` tables (keys relative to the component).
    pub fn check_life_friction(&self, g: &BearingGeometry) -> Result<(), GeometryError> {
        self.life
            .check()
            .map_err(|e| GeometryError { key: format!("life.{}", e.key), message: e.message })?;
        self.friction
            .check(g.pitch_diameter)
            .map_err(|e| GeometryError { key: format!("friction.{}", e.key), message: e.message })
    }

    /// The ball–race traction law of the spin loss: `friction.traction`, else the dynamic
    /// bearing's `dynamics.traction`, else `adore` with the notes' coefficients; given the
    /// bearing's lubricant where the law's own table leaves it out.
    fn friction_traction(&self, g: &BearingGeometry) -> Arc<dyn TractionLaw> {
        let law = match (&self.friction.traction, &self.dynamics) {
            (Some(l), _) => l.clone(),
            (None, Some(d)) => d.traction.clone(),
            (None, None) => {
                Arc::new(Adore::new(AdoreParams::default()).expect("default ADORE parameters are valid"))
            }
        };
        let lubricant = Lubricant {
            viscosity: g.lubricant.viscosity.value(),
            pressure_viscosity: g.lubricant.pressure_viscosity.value(),
        };
        law.for_lubricant(&lubricant).unwrap_or(law)
    }

    /// The life and friction of this bearing at solution `s` (of its own Jones–Harris model).
    pub fn quasistatic_outputs(&self, s: &QuasiStaticSolution) -> Result<QuasiStaticOutputs, GeometryError> {
        let g = self.geometry()?;
        self.check_life_friction(&g)?;
        let guide = self.dynamics.as_ref().map_or(Guide::Outer, |d| d.land.guide.unwrap_or_default());
        let life = bearing_life(&g, s, &self.life);
        let friction = bearing_friction(&g, s, &self.friction, self.friction_traction(&g).as_ref(), guide);
        let note = match (&life, &friction) {
            (Err(e), _) | (_, Err(e)) => Some(format!("life/friction not rated: {e}")),
            _ => None,
        };
        Ok(QuasiStaticOutputs { life: life.ok(), friction: friction.ok(), note })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE2: &str = r#"
name = "left"
[geometry]
ball_count = 12
ball_diameter = "12.3 mm"
pitch_diameter = "65.004 mm"
contact_angle = "15 deg"
inner_conformity = 0.52
outer_conformity = 0.53
[quasistatic]
load = { axial = "1180 N" }
speed = "5400 rpm"
"#;

    fn component(extra: &str) -> BallBearingComponent {
        toml::from_str(&format!("{TABLE2}{extra}")).unwrap()
    }

    #[test]
    fn outputs_of_the_table2_bearing() {
        let c = component("[life]\ncontamination_factor = 0.2\n[friction]\noil_fraction = 0.1\n");
        let s = c
            .jones_harris()
            .unwrap()
            .solve(&c.operating(5400.0 * std::f64::consts::PI / 30.0).unwrap())
            .unwrap();
        let o = c.quasistatic_outputs(&s).unwrap();
        // notes-2 §3.8 e_C = 0.2: a_ISO 15.8; §4.6 drag 13.4 W at X = 0.1
        let (life, friction) = (o.life.as_ref().unwrap(), o.friction.as_ref().unwrap());
        assert!((life.a_iso - 15.8).abs() < 0.05, "{}", life.a_iso);
        assert!((friction.parts.drag_w - 13.4).abs() < 0.06);
        assert!(o.note.is_none());
        let json = serde_json::to_value(&o).unwrap();
        for key in [
            "dynamic_load_rating_n",
            "equivalent_load_n",
            "basic_rating_life_mrev",
            "basic_rating_life_h",
            "modified_rating_life_mrev",
            "reference_rating_life_mrev",
            "viscosity_ratio",
            "a_iso",
        ] {
            assert!(json["life"][key].is_number(), "{key}");
        }
        assert!(
            json["friction"]["torque_n_m"].is_number() && json["friction"]["parts"]["drag_w"].is_number()
        );
    }

    /// The lubricant's viscosity from two points and the temperature (Walther, ASTM D341) is the
    /// ν of life's κ and of the friction: ISO VG 32 (32 / 5.4 mm²/s at 40 / 100 °C) at 60 °C is
    /// 15.19 mm²/s (physics-notes-2 §6.3); the same bearing with that viscosity written directly
    /// gives the same outputs, and a hotter oil a lower κ and a shorter modified life.
    #[test]
    fn viscosity_from_the_temperature_reaches_life_and_friction() {
        const POINTS: &str = "[lubricant]\npressure_viscosity = \"1.28e-8 1/Pa\"\ndensity = \"855 kg/m^3\"\n\
             viscosity_points = [{ temperature = \"40 degC\", kinematic_viscosity = \"32 mm^2/s\" }, \
             { temperature = \"100 degC\", kinematic_viscosity = \"5.4 mm^2/s\" }]\n";
        let at = |t: &str| {
            let c = component(&format!("{POINTS}temperature = \"{t}\"\n"));
            let s = c
                .jones_harris()
                .unwrap()
                .solve(&c.operating(5400.0 * std::f64::consts::PI / 30.0).unwrap())
                .unwrap();
            (c.quasistatic_outputs(&s).unwrap(), c.geometry().unwrap().lubricant.viscosity.value())
        };
        let (o60, eta60) = at("60 degC");
        let l60 = o60.life.as_ref().unwrap();
        assert!((l60.modified.viscosity_mm2_s - 15.19).abs() < 0.005, "{:?}", l60.modified);
        let direct = component(&format!(
            "[lubricant]\npressure_viscosity = \"1.28e-8 1/Pa\"\ndensity = \"855 kg/m^3\"\nviscosity = \"{eta60} Pa s\"\n"
        ));
        let s = direct
            .jones_harris()
            .unwrap()
            .solve(&direct.operating(5400.0 * std::f64::consts::PI / 30.0).unwrap())
            .unwrap();
        let od = direct.quasistatic_outputs(&s).unwrap();
        assert_eq!(od.life.as_ref().unwrap().viscosity_ratio, l60.viscosity_ratio);
        assert_eq!(od.friction.as_ref().unwrap().power_w, o60.friction.as_ref().unwrap().power_w);
        let (o80, _) = at("80 degC");
        let l80 = o80.life.as_ref().unwrap();
        assert!((l80.modified.viscosity_mm2_s - 8.53).abs() < 0.005);
        assert!(
            l80.viscosity_ratio < l60.viscosity_ratio
                && l80.modified_rating_life_mrev < l60.modified_rating_life_mrev
        );
        // a scene error names the key
        let e = toml::from_str::<BallBearingComponent>(&format!("{TABLE2}{POINTS}")).unwrap_err().to_string();
        assert!(e.contains("lubricant") && e.contains("`temperature`"), "{e}");
    }

    #[test]
    fn bad_tables_name_their_key() {
        let c = component("[life]\nreliability = 50.0\n");
        let s = c.jones_harris().unwrap().solve(&c.operating(0.0).unwrap()).unwrap();
        assert_eq!(c.quasistatic_outputs(&s).unwrap_err().key, "life.reliability");
        let c = component("[friction]\nring_heat_share = 1.5\n");
        assert_eq!(c.quasistatic_outputs(&s).unwrap_err().key, "friction.ring_heat_share");
        assert!(toml::from_str::<BallBearingComponent>(&format!("{TABLE2}[life]\ne_c = 0.3\n")).is_err());
        // a 10° bearing has no ISO 281 X/Y here: no life, no friction estimate, and a note
        let c = component("").clone();
        let mut c10 = c.clone();
        c10.geometry.contact_angle = Some(raceway_core::units::Angle::si(10f64.to_radians()));
        let s = c10.jones_harris().unwrap().solve(&c10.operating(0.0).unwrap()).unwrap();
        let o = c10.quasistatic_outputs(&s).unwrap();
        assert!(o.life.is_none() && o.note.unwrap().contains("10.00°"));
    }
}
