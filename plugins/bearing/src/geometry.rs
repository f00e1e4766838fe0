//! Angular-contact ball bearing geometry (physics-notes §2.1, §7, §8; Harris, *Rolling Bearing
//! Analysis*): the scene description ([`GeometrySpec`], [`CageSpec`], [`LubricantSpec`]) and the
//! checked, derived [`BearingGeometry`].
//!
//! (Over 600 lines, kept whole: one idea, the geometry a scene gives and what is derived from it;
//! the deep-groove route lives in `deep_groove.rs`.)
//!
//! Derived quantities:
//! - curvature-centre distance A0 = B·D, B = f_i + f_o − 1 (§2.1);
//! - free contact angle from the diametral clearance, cos α0 = 1 − P_d/(2A0), or given;
//! - per-race clearance c_i, c_o (§2.1 interpretation, notes §9 item 3): each groove centre is
//!   moved by c towards the ball along the contact line, so the loaded centre distance starts at
//!   A0 − c_i − c_o and the overlap at zero displacement is −(c_i + c_o);
//! - groove-centre loci r_f,i = d_m/2 + (f_i − ½)D cos α0 (Harris' ℜ_i), r_f,o = d_m/2 − (f_o − ½)D cos α0;
//! - Hertz constants of the inner and outer contacts as functions of the contact angle
//!   (`raceway_tribology::hertz`, R_x = (D/2)(1 ∓ D cos α/d_m), R_y = f D/(2f − 1));
//! - characteristic frequencies (§7): cage f_c = (f_s/2)(1 − γ), VC = BPFO = Z f_c,
//!   BPFI = (Z f_s/2)(1 + γ), ball spin BSF = (d_m/2D) f_s (1 − γ²), γ = D cos α/d_m.

use crate::deep_groove::DeepGroove;
use raceway_core::fem::material::{Material, MaterialSpec};
use raceway_core::units::{Angle, Length};
use raceway_tribology::hertz::{HertzMethod, PointContact, effective_modulus};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// An error in a bearing description, naming the key (relative to the component table).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("`{key}`: {message}")]
pub struct GeometryError {
    /// Key of the offending value, e.g. `geometry.inner_conformity`.
    pub key: String,
    /// What is wrong and how to fix it.
    pub message: String,
}

fn err(key: &str, message: impl Into<String>) -> GeometryError {
    GeometryError { key: key.to_string(), message: message.into() }
}

/// The rolling geometry as a scene writes it (table `geometry` of the bearing component).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// Number of balls Z.
    pub ball_count: usize,
    /// Ball diameter D.
    pub ball_diameter: Length,
    /// Pitch diameter d_m.
    pub pitch_diameter: Length,
    /// Free contact angle α0 (give this or `diametral_clearance`).
    #[serde(default)]
    pub contact_angle: Option<Angle>,
    /// Diametral clearance P_d, giving cos α0 = 1 − P_d/(2A0) (give this or `contact_angle`).
    #[serde(default)]
    pub diametral_clearance: Option<Length>,
    /// Diametral radial clearance P_d of a **deep-groove** bearing ([`crate::deep_groove`]):
    /// grooves full on both sides, thrust carried either way, the free contact angle
    /// cos α0 = 1 − P_d/(2A0) reached after the axial play (instead of `contact_angle` or
    /// `diametral_clearance`, and without race clearances). Negative: an interference (radial
    /// preload), every ball compressed by −P_d/2 at rest.
    #[serde(default)]
    pub radial_clearance: Option<Length>,
    /// Inner groove conformity f_i = r_i/D (> 0.5).
    pub inner_conformity: f64,
    /// Outer groove conformity f_o = r_o/D (> 0.5).
    pub outer_conformity: f64,
    /// Gap between ball and inner race along the contact line at zero load (notes §2.1), default 0.
    #[serde(default)]
    pub inner_race_clearance: Option<Length>,
    /// Gap between ball and outer race along the contact line at zero load, default 0.
    #[serde(default)]
    pub outer_race_clearance: Option<Length>,
    /// Inner ring's shoulder (land) diameter beside the groove, for the truncation check of the
    /// contact ellipse at a system solution (optional).
    #[serde(default)]
    pub inner_shoulder_diameter: Option<Length>,
    /// Outer ring's shoulder (land) diameter beside the groove (optional, as the inner one).
    #[serde(default)]
    pub outer_shoulder_diameter: Option<Length>,
}

/// The cage (all clearances diametral, notes §9 item 4).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CageSpec {
    /// Cage bore.
    pub inner_diameter: Length,
    /// Cage outside diameter.
    pub outer_diameter: Length,
    /// Cage width (axial).
    pub width: Length,
    /// Diametral clearance between cage and its guiding land.
    pub guide_clearance: Length,
    /// Diametral clearance between ball and pocket (pocket diameter = D + clearance).
    pub pocket_clearance: Length,
    /// Cage material; default the paper's Table-2 cage density 1250 kg/m³ with an assumed
    /// polyamide modulus 3.3 GPa, ν = 0.41 (notes §8: the paper gives no modulus).
    #[serde(default)]
    pub material: Option<MaterialSpec>,
}

/// The lubricant (moved to `raceway_tribology::lubricant`, shared with the roller bearing).
pub use raceway_tribology::lubricant::LubricantSpec;

/// Derived cage data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cage {
    /// Bore (m).
    pub inner_diameter: f64,
    /// Outside diameter (m).
    pub outer_diameter: f64,
    /// Width (m).
    pub width: f64,
    /// Diametral guide clearance (m).
    pub guide_clearance: f64,
    /// Diametral pocket clearance (m).
    pub pocket_clearance: f64,
    /// Material.
    pub material: Material,
}

/// Characteristic frequencies of the bearing at one shaft frequency, outer ring fixed (§7), Hz.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CharacteristicFrequencies {
    /// Shaft frequency f_s.
    pub shaft: f64,
    /// Cage (fundamental train) frequency f_c = (f_s/2)(1 − γ).
    pub cage: f64,
    /// Varying-compliance frequency = ball-pass frequency of the outer race, Z f_c.
    pub varying_compliance: f64,
    /// Ball-pass frequency of the inner race (Z f_s/2)(1 + γ).
    pub ball_pass_inner: f64,
    /// Ball spin frequency (d_m/2D) f_s (1 − γ²).
    pub ball_spin: f64,
}

/// Nodes of the Hertz-constant tables in cos α ∈ [0, 1] (uniform).
pub(crate) const TABLE_NODES: usize = 33;

/// Value at `cos_alpha` of a quantity tabulated at [`TABLE_NODES`] uniform nodes of cos α in
/// [0, 1]: 4-point Lagrange interpolation (cubic).
#[inline]
pub(crate) fn cos_table_value(t: &[f64; TABLE_NODES], cos_alpha: f64) -> f64 {
    let x = cos_alpha.clamp(0.0, 1.0) * (TABLE_NODES - 1) as f64;
    // x ≥ 0, so truncation is the floor (and avoids a libm call)
    let i = (x as usize).clamp(1, TABLE_NODES - 3);
    let s = x - i as f64;
    // nodes i−1, i, i+1, i+2 (s measured from node i)
    let (p0, p1, p2, p3) = (t[i - 1], t[i], t[i + 1], t[i + 2]);
    let sm = s + 1.0;
    let (a, b, c) = (s, s - 1.0, s - 2.0);
    -p0 * a * b * c / 6.0 + p1 * sm * b * c / 2.0 - p2 * sm * a * c / 2.0 + p3 * sm * a * b / 6.0
}

/// A checked angular-contact ball bearing with its derived geometry. SI units throughout.
#[derive(Clone, Debug)]
pub struct BearingGeometry {
    /// Ball count Z.
    pub ball_count: usize,
    /// Ball diameter D (m).
    pub ball_diameter: f64,
    /// Pitch diameter d_m (m).
    pub pitch_diameter: f64,
    /// Inner conformity f_i.
    pub inner_conformity: f64,
    /// Outer conformity f_o.
    pub outer_conformity: f64,
    /// Free contact angle α0 (rad) of an angular-contact bearing: the angle of the groove-centre
    /// line at zero displacement. A deep-groove bearing's is 0 (its groove centres face each
    /// other radially); its clearance angle is in `deep_groove`.
    pub free_contact_angle: f64,
    /// Present for a deep-groove bearing (`radial_clearance`): its clearance, free contact angle
    /// from the clearance and axial play; the race clearances hold P_d/2.
    pub deep_groove: Option<DeepGroove>,
    /// Curvature-centre distance A0 = (f_i + f_o − 1) D (m).
    pub centre_distance: f64,
    /// Per-race clearances along the contact line (c_i, c_o) (m).
    pub race_clearance: (f64, f64),
    /// Locus radius of the inner groove centres r_f,i = ℜ_i (m).
    pub inner_groove_radius: f64,
    /// Locus radius of the outer groove centres r_f,o (m).
    pub outer_groove_radius: f64,
    /// Ball material.
    pub ball_material: Material,
    /// Ring material.
    pub race_material: Material,
    /// Effective modulus E′ of ball on race (Pa).
    pub e_prime: f64,
    /// Ball mass m = ρπD³/6 (kg).
    pub ball_mass: f64,
    /// Ball polar inertia J = m D²/10 (kg m²).
    pub ball_inertia: f64,
    /// Cage, if described.
    pub cage: Option<Cage>,
    /// Lubricant.
    pub lubricant: LubricantSpec,
    /// Hertz method used for the contact constants.
    pub hertz: HertzMethod,
    /// Shoulder diameters (inner ring, outer ring) if given (m).
    pub shoulders: (Option<f64>, Option<f64>),
    inner_table: [f64; TABLE_NODES],
    outer_table: [f64; TABLE_NODES],
}

fn positive(key: &str, v: f64) -> Result<f64, GeometryError> {
    if v > 0.0 && v.is_finite() {
        Ok(v)
    } else {
        Err(err(key, format!("must be positive, found {v:e} (SI)")))
    }
}

/// The ring of rolling elements of a bearing checked, shared by every bearing plugin: 3 to 1000
/// elements, diameter and pitch diameter positive, the element smaller than the pitch diameter and
/// no overlap of neighbours on the pitch circle (chord ≥ D). `noun` is "ball" or "roller"; the keys
/// are `geometry.{noun}_count`, `geometry.{noun}_diameter` and `geometry.pitch_diameter`.
/// Returns (D, d_m).
pub fn check_element_ring(noun: &str, z: usize, d: f64, dm: f64) -> Result<(f64, f64), GeometryError> {
    let count_key = format!("geometry.{noun}_count");
    if z < 3 {
        return Err(err(&count_key, format!("a bearing needs at least 3 {noun}s, found {z}")));
    }
    if z > 1000 {
        return Err(err(&count_key, format!("{z} {noun}s is not a bearing: at most 1000")));
    }
    let d = positive(&format!("geometry.{noun}_diameter"), d)?;
    let dm = positive("geometry.pitch_diameter", dm)?;
    if d >= dm {
        return Err(err(
            &format!("geometry.{noun}_diameter"),
            format!(
                "the {noun} ({:.4} mm) does not fit the annulus: it must be smaller than the pitch diameter ({:.4} mm)",
                d * 1e3,
                dm * 1e3
            ),
        ));
    }
    // Elements must not overlap around the pitch circle: chord between neighbours ≥ D.
    let chord = dm * (PI / z as f64).sin();
    if chord <= d {
        return Err(err(
            &count_key,
            format!(
                "{z} {noun}s of {:.4} mm do not fit on a {:.4} mm pitch circle (neighbour spacing {:.4} mm): use fewer or smaller {noun}s",
                d * 1e3,
                dm * 1e3,
                chord * 1e3
            ),
        ));
    }
    Ok((d, dm))
}

/// A route's free contact angle α0 (rad), its deep groove if it is one, and the race clearances
/// (c_i, c_o) (m).
type FreeAngle = (f64, Option<DeepGroove>, (f64, f64));

impl BearingGeometry {
    /// Check and derive a bearing from its scene description. `cage` and `lubricant` are
    /// optional; materials default to the paper's Table-2 steel (notes §8).
    pub fn new(
        spec: &GeometrySpec,
        cage: Option<&CageSpec>,
        ball_material: Option<&MaterialSpec>,
        race_material: Option<&MaterialSpec>,
        lubricant: Option<LubricantSpec>,
        hertz: HertzMethod,
    ) -> Result<Self, GeometryError> {
        let z = spec.ball_count;
        let (d, dm) = check_element_ring("ball", z, spec.ball_diameter.value(), spec.pitch_diameter.value())?;
        let (fi, fo) = (spec.inner_conformity, spec.outer_conformity);
        for (key, f) in [("geometry.inner_conformity", fi), ("geometry.outer_conformity", fo)] {
            if !(f > 0.5 && f.is_finite()) {
                return Err(err(
                    key,
                    format!(
                        "groove conformity f = r/D must be above 0.5 (a groove tighter than the ball cannot hold it), found {f}; typical 0.515–0.53"
                    ),
                ));
            }
            if f > 1.0 {
                return Err(err(key, format!("groove conformity {f} is not a groove: use 0.5 < f ≤ 1")));
            }
        }
        let a0 = (fi + fo - 1.0) * d;
        let (alpha0, deep_groove, (ci, co)) = if spec.radial_clearance.is_some() {
            Self::deep_groove(spec, a0)?
        } else {
            Self::angular(spec, a0)?
        };
        for (key, c, f) in
            [("geometry.inner_race_clearance", ci, fi), ("geometry.outer_race_clearance", co, fo)]
        {
            // a deep groove's interference (negative radial clearance) makes them negative
            let lowest = if deep_groove.is_some() { -(f - 0.5) * d } else { 0.0 };
            if !(c >= lowest && c < (f - 0.5) * d) {
                return Err(err(
                    key,
                    format!(
                        "a race clearance must lie in [0, (f − ½)D = {:.4} mm), found {:.6} mm",
                        (f - 0.5) * d * 1e3,
                        c * 1e3
                    ),
                ));
            }
        }
        let material = |key: &str, m: Option<&MaterialSpec>| -> Result<Material, GeometryError> {
            let m = match m {
                Some(s) => s.resolve().map_err(|e| err(key, e))?,
                None => Material::new(208e9, 0.3, 7800.0),
            };
            m.check().map_err(|e| err(key, e))?;
            Ok(m)
        };
        let ball_material = material("ball_material", ball_material)?;
        let race_material = material("race_material", race_material)?;
        let lubricant = lubricant.unwrap_or_default();
        lubricant.check().map_err(|(key, m)| err(key, m))?;
        let cage = match cage {
            None => None,
            Some(c) => Some(Self::check_cage(c, z, d, dm)?),
        };
        let e_prime = effective_modulus(
            ball_material.youngs_modulus.value(),
            ball_material.poisson_ratio,
            race_material.youngs_modulus.value(),
            race_material.poisson_ratio,
        );
        let ball_mass = ball_material.density.value() * PI * d.powi(3) / 6.0;
        let mut g = BearingGeometry {
            ball_count: z,
            ball_diameter: d,
            pitch_diameter: dm,
            inner_conformity: fi,
            outer_conformity: fo,
            free_contact_angle: alpha0,
            deep_groove,
            centre_distance: a0,
            race_clearance: (ci, co),
            inner_groove_radius: 0.5 * dm + (fi - 0.5) * d * alpha0.cos(),
            outer_groove_radius: 0.5 * dm - (fo - 0.5) * d * alpha0.cos(),
            ball_material,
            race_material,
            e_prime,
            ball_mass,
            ball_inertia: ball_mass * d * d / 10.0,
            cage,
            lubricant,
            hertz,
            shoulders: (
                spec.inner_shoulder_diameter.map(|v| v.value()),
                spec.outer_shoulder_diameter.map(|v| v.value()),
            ),
            inner_table: [0.0; TABLE_NODES],
            outer_table: [0.0; TABLE_NODES],
        };
        for (inner, key) in
            [(true, "geometry.inner_shoulder_diameter"), (false, "geometry.outer_shoulder_diameter")]
        {
            let given = if inner { g.shoulders.0 } else { g.shoulders.1 };
            if given.is_some() && g.shoulder_edge_angle(inner).is_none() {
                return Err(err(
                    key,
                    "the shoulder must meet the groove: between the groove's bottom and its curvature centre's radius",
                ));
            }
        }
        for n in 0..TABLE_NODES {
            let c = n as f64 / (TABLE_NODES - 1) as f64;
            g.inner_table[n] = g.contact(true, c).map_err(|e| err("geometry", e.to_string()))?.stiffness;
            g.outer_table[n] = g.contact(false, c).map_err(|e| err("geometry", e.to_string()))?.stiffness;
        }
        Ok(g)
    }

    /// An angular-contact bearing's free contact angle (given, or from the diametral clearance)
    /// and its race clearances; `a0` is the curvature-centre distance.
    fn angular(spec: &GeometrySpec, a0: f64) -> Result<FreeAngle, GeometryError> {
        let alpha0 = match (spec.contact_angle, spec.diametral_clearance) {
            (Some(a), None) => {
                let a = a.value();
                if !(0.0..PI / 2.0).contains(&a) {
                    return Err(err(
                        "geometry.contact_angle",
                        format!("the free contact angle must lie in [0°, 90°), found {:.3}°", a.to_degrees()),
                    ));
                }
                a
            }
            (None, Some(pd)) => {
                let pd = pd.value();
                if !(pd >= 0.0 && pd < 4.0 * a0) {
                    return Err(err(
                        "geometry.diametral_clearance",
                        format!(
                            "needs 0 ≤ P_d < 4 A0 = {:.4} mm (cos α0 = 1 − P_d/(2A0)), found {:.4} mm",
                            4.0 * a0 * 1e3,
                            pd * 1e3
                        ),
                    ));
                }
                (1.0 - pd / (2.0 * a0)).acos()
            }
            _ => {
                return Err(err(
                    "geometry",
                    "give exactly one of `contact_angle` (e.g. \"15 deg\") or `diametral_clearance` (e.g. \"0.05 mm\")",
                ));
            }
        };
        let ci = spec.inner_race_clearance.map_or(0.0, |c| c.value());
        let co = spec.outer_race_clearance.map_or(0.0, |c| c.value());
        Ok((alpha0, None, (ci, co)))
    }

    /// A deep-groove bearing ([`crate::deep_groove`]): nominal angle 0, the race clearances
    /// holding P_d/2.
    fn deep_groove(spec: &GeometrySpec, a0: f64) -> Result<FreeAngle, GeometryError> {
        let others = [
            ("geometry.contact_angle", spec.contact_angle.is_some()),
            ("geometry.diametral_clearance", spec.diametral_clearance.is_some()),
            ("geometry.inner_race_clearance", spec.inner_race_clearance.is_some()),
            ("geometry.outer_race_clearance", spec.outer_race_clearance.is_some()),
        ];
        if let Some((key, _)) = others.iter().find(|(_, given)| *given) {
            return Err(err(
                key,
                "a deep-groove bearing (`radial_clearance`) takes its free contact angle from the clearance: \
                 give `radial_clearance` alone",
            ));
        }
        let d = spec.ball_diameter.value();
        let (fi, fo) = (spec.inner_conformity, spec.outer_conformity);
        let pd = spec.radial_clearance.map_or(0.0, |c| c.value());
        let (groove, clearance) = DeepGroove::new(pd, a0, (fi - 0.5) * d, (fo - 0.5) * d)
            .map_err(|m| err("geometry.radial_clearance", m))?;
        Ok((0.0, Some(groove), clearance))
    }

    fn check_cage(c: &CageSpec, z: usize, d: f64, dm: f64) -> Result<Cage, GeometryError> {
        let id = positive("cage.inner_diameter", c.inner_diameter.value())?;
        let od = positive("cage.outer_diameter", c.outer_diameter.value())?;
        let width = positive("cage.width", c.width.value())?;
        let guide = c.guide_clearance.value();
        let pocket = c.pocket_clearance.value();
        if !(id < dm && dm < od) {
            return Err(err(
                "cage",
                format!(
                    "the cage must straddle the pitch circle: inner_diameter ({:.3} mm) < pitch diameter ({:.3} mm) < outer_diameter ({:.3} mm)",
                    id * 1e3,
                    dm * 1e3,
                    od * 1e3
                ),
            ));
        }
        // between the rings: above the inner raceway's bottom, below the outer one's (a cage
        // beyond them would have no ring land to run on)
        if !(id > dm - d && od < dm + d) {
            return Err(err(
                "cage",
                format!(
                    "the cage must lie between the rings: pitch diameter − D ({:.3} mm) < inner_diameter ({:.3} mm) and outer_diameter ({:.3} mm) < pitch diameter + D ({:.3} mm)",
                    (dm - d) * 1e3,
                    id * 1e3,
                    od * 1e3,
                    (dm + d) * 1e3
                ),
            ));
        }
        if !(guide > 0.0 && guide.is_finite() && guide < od - id) {
            return Err(err(
                "cage.guide_clearance",
                "must be positive (the cage needs room to run on its land) and smaller than the cage's wall",
            ));
        }
        if !(pocket > 0.0 && pocket < d) {
            return Err(err("cage.pocket_clearance", "must lie in (0, D): pockets are D + clearance across"));
        }
        let pocket_d = d + pocket;
        let chord = dm * (PI / z as f64).sin();
        if pocket_d >= chord {
            return Err(err(
                "cage.pocket_clearance",
                format!(
                    "{z} pockets of {:.4} mm overlap around the {:.4} mm pitch circle (centre spacing {:.4} mm): the cage cannot hold the balls",
                    pocket_d * 1e3,
                    dm * 1e3,
                    chord * 1e3
                ),
            ));
        }
        if width < pocket_d {
            return Err(err(
                "cage.width",
                format!(
                    "the cage ({:.3} mm wide) is narrower than its pockets ({:.3} mm): it cannot hold the balls",
                    width * 1e3,
                    pocket_d * 1e3
                ),
            ));
        }
        let material = match &c.material {
            Some(m) => m.resolve().map_err(|e| err("cage.material", e))?,
            None => Material::new(3.3e9, 0.41, 1250.0),
        };
        material.check().map_err(|e| err("cage.material", e))?;
        Ok(Cage {
            inner_diameter: id,
            outer_diameter: od,
            width,
            guide_clearance: guide,
            pocket_clearance: pocket,
            material,
        })
    }

    /// Hertz contact of the ball with the inner (`inner = true`) or outer race at contact angle
    /// with cosine `cos_alpha`: R_x = (D/2)(1 ∓ γ), γ = D cos α/d_m; R_y = f D/(2f − 1).
    pub fn contact(
        &self,
        inner: bool,
        cos_alpha: f64,
    ) -> Result<PointContact, raceway_tribology::hertz::ContactError> {
        let d = self.ball_diameter;
        let g = d * cos_alpha / self.pitch_diameter;
        let (rx, f) = if inner {
            (0.5 * d * (1.0 - g), self.inner_conformity)
        } else {
            (0.5 * d * (1.0 + g), self.outer_conformity)
        };
        PointContact::new(rx, f * d / (2.0 * f - 1.0), self.e_prime, self.hertz)
    }

    /// Load–deflection constant K(α) of Q = K δ^1.5 for the inner or outer contact, from a cubic
    /// interpolation in cos α of exact values tabulated at construction (relative error < 1e-8).
    pub fn contact_stiffness(&self, inner: bool, cos_alpha: f64) -> f64 {
        cos_table_value(if inner { &self.inner_table } else { &self.outer_table }, cos_alpha)
    }

    /// Series load–deflection constant K_n of one ball between its races at contact angle α
    /// (both contacts at the same angle), for the spring model of notes §3.1.
    pub fn series_stiffness(&self, alpha: f64) -> f64 {
        let c = alpha.cos();
        raceway_tribology::hertz::series_stiffness(
            self.contact_stiffness(true, c),
            self.contact_stiffness(false, c),
        )
    }

    /// Axial play P_e = 2 A0 sin α0 (notes §2.1), α0 a deep groove's clearance angle.
    pub fn axial_play(&self) -> f64 {
        match self.deep_groove {
            Some(g) => g.axial_play,
            None => 2.0 * self.centre_distance * self.free_contact_angle.sin(),
        }
    }

    /// Angle from the radial line, about the groove's curvature centre, at which the inner or
    /// outer groove meets its shoulder (rad): cos θ = (ℜ_i − d_si/2)/(f_i D) for the inner ring,
    /// (d_so/2 − r_f,o)/(f_o D) for the outer one. None without a shoulder diameter or for one
    /// that does not meet the groove.
    pub fn shoulder_edge_angle(&self, inner: bool) -> Option<f64> {
        let d = self.ball_diameter;
        let c = if inner {
            (self.inner_groove_radius - 0.5 * self.shoulders.0?) / (self.inner_conformity * d)
        } else {
            (0.5 * self.shoulders.1? - self.outer_groove_radius) / (self.outer_conformity * d)
        };
        (c > 0.0 && c < 1.0).then(|| c.acos())
    }

    /// γ = D cos α / d_m.
    pub fn gamma(&self, alpha: f64) -> f64 {
        self.ball_diameter * alpha.cos() / self.pitch_diameter
    }

    /// Characteristic frequencies at shaft frequency `shaft_hz` (Hz) and contact angle `alpha`
    /// (rad), outer ring fixed (notes §7).
    pub fn frequencies(&self, shaft_hz: f64, alpha: f64) -> CharacteristicFrequencies {
        let g = self.gamma(alpha);
        let z = self.ball_count as f64;
        let cage = 0.5 * shaft_hz * (1.0 - g);
        CharacteristicFrequencies {
            shaft: shaft_hz,
            cage,
            varying_compliance: z * cage,
            ball_pass_inner: 0.5 * z * shaft_hz * (1.0 + g),
            ball_spin: self.pitch_diameter / (2.0 * self.ball_diameter) * shaft_hz * (1.0 - g * g),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The paper's Table-2 bearings (Z = 12 / 15, D = 12.3 mm, d_m = 65.004 / 70.004 mm, 15°),
    /// with f_i = 0.52, f_o = 0.53 assumed as in the notes' checks.
    pub(crate) fn table2(z: usize, dm_mm: f64) -> BearingGeometry {
        let spec = GeometrySpec {
            ball_count: z,
            ball_diameter: Length::si(12.3e-3),
            pitch_diameter: Length::si(dm_mm * 1e-3),
            contact_angle: Some(Angle::si(15f64.to_radians())),
            diametral_clearance: None,
            radial_clearance: None,
            inner_conformity: 0.52,
            outer_conformity: 0.53,
            inner_race_clearance: None,
            outer_race_clearance: None,
            inner_shoulder_diameter: None,
            outer_shoulder_diameter: None,
        };
        BearingGeometry::new(&spec, None, None, None, None, HertzMethod::Exact).unwrap()
    }

    /// physics-notes §7: f_VC = 441.30 Hz (left, 5400 rpm) and 435.90 Hz (right, 4200 rpm) at
    /// 15°, f_c 36.775 / 29.060 Hz; tolerance 0.005 Hz (the notes' rounding).
    #[test]
    fn characteristic_frequencies_match_the_notes() {
        let left = table2(12, 65.004).frequencies(90.0, 15f64.to_radians());
        assert!((left.varying_compliance - 441.30).abs() < 5e-3, "{left:?}");
        assert!((left.cage - 36.775).abs() < 5e-4, "{left:?}");
        let right = table2(15, 70.004).frequencies(70.0, 15f64.to_radians());
        assert!((right.varying_compliance - 435.90).abs() < 5e-3, "{right:?}");
        assert!((right.cage - 29.060).abs() < 5e-4, "{right:?}");
        // ratios f_VC/f_s of §7: left 4.9034, right 6.2271; BPFO + BPFI = Z f_s
        assert!((left.varying_compliance / 90.0 - 4.9034).abs() < 1e-4);
        assert!((right.varying_compliance / 70.0 - 6.2271).abs() < 1e-4);
        assert!((left.varying_compliance + left.ball_pass_inner - 12.0 * 90.0).abs() < 1e-9);
        // §7: α = 18° gives 442.8 Hz, α = 20° gives 444.0 Hz for the left bearing at 5400 rpm
        let g = table2(12, 65.004);
        assert!((g.frequencies(90.0, 18f64.to_radians()).varying_compliance - 442.8).abs() < 0.05);
        assert!((g.frequencies(90.0, 20f64.to_radians()).varying_compliance - 444.0).abs() < 0.05);
    }

    /// notes §2.3: Table-2 left bearing at 15°, exact K_i = 3.1938e10, K_o = 2.9381e10, series
    /// 1.0824e10 N/m^1.5 (0.2 %); the interpolated table agrees with a direct solve to 1e-7.
    #[test]
    fn hertz_constants_and_table() {
        let g = table2(12, 65.004);
        let c = 15f64.to_radians().cos();
        assert!((g.contact_stiffness(true, c) / 3.1938e10 - 1.0).abs() < 2e-3);
        assert!((g.contact_stiffness(false, c) / 2.9381e10 - 1.0).abs() < 2e-3);
        assert!((g.series_stiffness(15f64.to_radians()) / 1.0824e10 - 1.0).abs() < 2e-3);
        for k in 0..50 {
            let c = 0.013 + k as f64 * 0.0197;
            for inner in [true, false] {
                let exact = g.contact(inner, c).unwrap().stiffness;
                assert!((g.contact_stiffness(inner, c) / exact - 1.0).abs() < 1e-7, "{c}");
            }
        }
        // A0 = (0.52 + 0.53 − 1) 12.3 mm = 0.615 mm; ball mass 7.60 g, J = 1.150e-7 (notes §3.2)
        assert!((g.centre_distance - 0.615e-3).abs() < 1e-12);
        assert!((g.ball_mass - 7.60e-3).abs() < 5e-6);
        assert!((g.ball_inertia - 1.150e-7).abs() < 5e-10);
    }

    #[test]
    fn clearance_gives_the_free_contact_angle() {
        // cos α0 = 1 − P_d/(2 A0): P_d = 2 A0 (1 − cos 15°) must give 15°
        let mut spec = GeometrySpec {
            ball_count: 12,
            ball_diameter: Length::si(12.3e-3),
            pitch_diameter: Length::si(65.004e-3),
            contact_angle: None,
            diametral_clearance: Some(Length::si(2.0 * 0.615e-3 * (1.0 - 15f64.to_radians().cos()))),
            radial_clearance: None,
            inner_conformity: 0.52,
            outer_conformity: 0.53,
            inner_race_clearance: None,
            outer_race_clearance: None,
            inner_shoulder_diameter: None,
            outer_shoulder_diameter: None,
        };
        let g = BearingGeometry::new(&spec, None, None, None, None, HertzMethod::Exact).unwrap();
        assert!((g.free_contact_angle - 15f64.to_radians()).abs() < 1e-12);
        assert!(
            (g.inner_groove_radius - (32.502e-3 + 0.02 * 12.3e-3 * 15f64.to_radians().cos())).abs() < 1e-15
        );
        let check = |s: &GeometrySpec, key: &str| {
            let e = BearingGeometry::new(s, None, None, None, None, HertzMethod::Exact).unwrap_err();
            assert_eq!(e.key, key, "{e}");
        };
        spec.contact_angle = Some(Angle::si(0.2));
        check(&spec, "geometry");
        spec.diametral_clearance = None;
        spec.inner_conformity = 0.5;
        check(&spec, "geometry.inner_conformity");
        spec.inner_conformity = 0.52;
        spec.ball_diameter = Length::si(70e-3);
        check(&spec, "geometry.ball_diameter");
        spec.ball_diameter = Length::si(12.3e-3);
        spec.ball_count = 17;
        check(&spec, "geometry.ball_count");
    }

    #[test]
    fn cage_that_cannot_hold_the_balls_is_refused() {
        let spec = GeometrySpec {
            ball_count: 15,
            ball_diameter: Length::si(12.3e-3),
            pitch_diameter: Length::si(70.004e-3),
            contact_angle: Some(Angle::si(15f64.to_radians())),
            diametral_clearance: None,
            radial_clearance: None,
            inner_conformity: 0.52,
            outer_conformity: 0.53,
            inner_race_clearance: None,
            outer_race_clearance: None,
            inner_shoulder_diameter: None,
            outer_shoulder_diameter: None,
        };
        let mut cage = CageSpec {
            inner_diameter: Length::si(66e-3),
            outer_diameter: Length::si(77e-3),
            width: Length::si(17e-3),
            guide_clearance: Length::si(0.4e-3),
            pocket_clearance: Length::si(0.2e-3),
            material: None,
        };
        let g = BearingGeometry::new(&spec, Some(&cage), None, None, None, HertzMethod::Exact).unwrap();
        assert_eq!(g.cage.unwrap().material.density.value(), 1250.0);
        // 15 pockets of 12.3 + 2.5 mm on a 70.004 mm circle (spacing 14.64 mm) overlap
        cage.pocket_clearance = Length::si(2.5e-3);
        let e = BearingGeometry::new(&spec, Some(&cage), None, None, None, HertzMethod::Exact).unwrap_err();
        assert_eq!(e.key, "cage.pocket_clearance");
        cage.pocket_clearance = Length::si(0.2e-3);
        cage.outer_diameter = Length::si(69e-3);
        let e = BearingGeometry::new(&spec, Some(&cage), None, None, None, HertzMethod::Exact).unwrap_err();
        assert_eq!(e.key, "cage");
        cage.outer_diameter = Length::si(77e-3);
        cage.width = Length::si(10e-3);
        let e = BearingGeometry::new(&spec, Some(&cage), None, None, None, HertzMethod::Exact).unwrap_err();
        assert_eq!(e.key, "cage.width");
    }
}
