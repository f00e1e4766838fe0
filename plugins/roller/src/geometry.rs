//! Cylindrical roller bearing geometry (physics-notes-2 §1.1, §1.6, §1.7): the scene description
//! ([`RollerGeometrySpec`], [`FlangeSpec`], [`RollerEndSpec`], [`CageSpec`]) and the checked,
//! derived [`RollerGeometry`].
//!
//! Derived quantities: γ = D/d_m; raceway diameters d_i = d_m − D − P_d/2, d_o = d_m + D + P_d/2
//! (so P_d = d_o − d_i − 2D); rolling radii R_x,i = (D/2)(1 − γ), R_x,o = (D/2)(1 + γ); roller
//! mass ρπD²l_t/4; the slices of each contact with the roller's crown; for flanged designs the
//! roller end–flange contact: contact height h_c = D/2 − R_e sin φ_f above the raceway, a Hertz
//! point contact of the end sphere (R_e) against the flange cone (circumferential curvature
//! ±sin φ_f/r_c: convex on the inner ring, concave on the outer), inner and outer flange contacts
//! of one roller in series.
//!
//! Designs (which ring carries which flanges): `NU` two flanges on the outer ring, none on the
//! inner (axially free); `N` two on the inner, none on the outer (axially free); `NJ` two on the
//! outer and one on the inner (thrust one way, `thrust_direction`); `NUP` two on the outer, one
//! plus a loose flange ring on the inner (thrust both ways).

use raceway_bearing::geometry::{GeometryError, check_element_ring};
use raceway_core::fem::material::{Material, MaterialSpec};
use raceway_core::units::{Angle, Length};
use raceway_tribology::hertz::{HertzMethod, PointContact, effective_modulus, series_stiffness};
use raceway_tribology::lubricant::LubricantSpec;
use raceway_tribology::slices::{LineContactLaw, RollerProfile, Slices};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

fn err(key: &str, message: impl Into<String>) -> GeometryError {
    GeometryError { key: key.to_string(), message: message.into() }
}

fn positive(key: &str, v: f64) -> Result<f64, GeometryError> {
    if v > 0.0 && v.is_finite() {
        Ok(v)
    } else {
        Err(err(key, format!("must be positive, found {v:e} (SI)")))
    }
}

/// Which ring carries which flanges (ISO designations).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Design {
    /// Outer ring with two flanges, inner ring without: axially free.
    #[default]
    NU,
    /// Inner ring with two flanges, outer ring without: axially free.
    N,
    /// Outer ring with two flanges, inner ring with one: thrust in `thrust_direction`.
    NJ,
    /// Outer ring with two flanges, inner ring with one and a loose flange ring: thrust both ways.
    NUP,
}

impl Design {
    /// Axial senses s (of shaft thrust) the flanges carry: none, one or both.
    pub fn thrust_senses(self, thrust: f64) -> &'static [f64] {
        match (self, thrust > 0.0) {
            (Design::NU | Design::N, _) => &[],
            (Design::NJ, true) => &[1.0],
            (Design::NJ, false) => &[-1.0],
            (Design::NUP, _) => &[1.0, -1.0],
        }
    }
}

/// Flange (rib) geometry, the same on both rings.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlangeSpec {
    /// Flange angle φ_f: tilt of the flange face's normal from the axial direction (a
    /// conical rib, e.g. "4 deg").
    pub angle: Angle,
    /// Rib height above the raceway.
    pub rib_height: Length,
    /// Total axial play of the inner ring between its flange contacts (default 0).
    #[serde(default)]
    pub axial_clearance: Option<Length>,
}

/// Roller end shape.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum RollerEndSpec {
    /// Spherical end, its centre on the roller axis.
    Spherical {
        /// Sphere radius R_e (> D/2).
        radius: Length,
    },
    /// Flat end face with a corner radius; the flange touches the corner torus.
    Flat {
        /// Corner radius r_k (< D/2).
        corner_radius: Length,
    },
}

/// How the cage is guided.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CageGuidance {
    /// Roller-guided.
    #[default]
    Roller,
    /// Riding on an inner-ring land.
    InnerLand,
    /// Riding on an outer-ring land.
    OuterLand,
}

/// The cage (the quasi-static model uses only its guidance; the dimensions are checked and kept
/// for the dynamic model).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CageSpec {
    /// Guidance: "roller" (default), "inner_land" or "outer_land".
    #[serde(default)]
    pub guidance: CageGuidance,
    /// Circumferential clearance between roller and pocket.
    #[serde(default)]
    pub pocket_clearance: Option<Length>,
    /// Diametral clearance between cage and its land (land-riding cages).
    #[serde(default)]
    pub guide_clearance: Option<Length>,
    /// Diameter of the cage's guide surface (land-riding cages in the dynamic model): its
    /// outside diameter on an outer-ring land, its bore on an inner-ring land.
    #[serde(default)]
    pub land_diameter: Option<Length>,
    /// Axial width of the guide surface (land-riding cages in the dynamic model).
    #[serde(default)]
    pub land_width: Option<Length>,
}

/// The rolling geometry as a scene writes it (table `geometry` of the component).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerGeometrySpec {
    /// Number of rollers Z.
    pub roller_count: usize,
    /// Roller diameter D.
    pub roller_diameter: Length,
    /// Effective contact length l (the straight part, less chamfers).
    pub roller_length: Length,
    /// Total roller length l_t, for the mass and the flange-friction arm (default l).
    #[serde(default)]
    pub roller_total_length: Option<Length>,
    /// Pitch diameter d_m.
    pub pitch_diameter: Length,
    /// Diametral clearance P_d = d_o − d_i − 2D (operating value; negative: preload).
    pub diametral_clearance: Length,
    /// Roller profile (default flat).
    #[serde(default)]
    pub profile: RollerProfile,
    /// Number of slices of each contact (default 30).
    #[serde(default)]
    pub slices: Option<usize>,
    /// Line-contact law: "palmgren" (steel constant, default) or "modulus" (scaled by E′).
    #[serde(default)]
    pub contact_law: LineContactLaw,
    /// Flange geometry (required for NJ and NUP).
    #[serde(default)]
    pub flange: Option<FlangeSpec>,
    /// Roller end shape (required for NJ and NUP).
    #[serde(default)]
    pub roller_end: Option<RollerEndSpec>,
}

/// The roller end–flange contact of one roller (inner and outer flange in series).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlangeContact {
    /// Flange angle φ_f (rad).
    pub angle: f64,
    /// Contact height above the inner raceway h_c (m).
    pub height_inner: f64,
    /// Contact height below the outer raceway h_c′ (m).
    pub height_outer: f64,
    /// Radius of the inner-flange contact from the bearing axis r_c (m).
    pub radius_inner: f64,
    /// Hertz constant of the inner flange contact (N/m^1.5).
    pub k_inner: f64,
    /// Hertz constant of the outer flange contact (N/m^1.5).
    pub k_outer: f64,
    /// Series constant of both contacts, Q = K δ^1.5 along the flange normal (N/m^1.5).
    pub k_series: f64,
    /// Half the axial play (m): the flange approach is s·u_axial − this.
    pub half_play: f64,
    /// The inner and outer flange point contacts (the dynamic model's film and pressure).
    pub contacts: (PointContact, PointContact),
}

/// A checked cylindrical roller bearing with its derived geometry. SI units throughout.
#[derive(Clone, Debug)]
pub struct RollerGeometry {
    /// Design (flange arrangement).
    pub design: Design,
    /// Roller count Z.
    pub roller_count: usize,
    /// Roller diameter D (m).
    pub roller_diameter: f64,
    /// Effective length l (m).
    pub roller_length: f64,
    /// Total length l_t (m).
    pub roller_total_length: f64,
    /// Pitch diameter d_m (m).
    pub pitch_diameter: f64,
    /// Diametral clearance P_d (m).
    pub diametral_clearance: f64,
    /// γ = D/d_m.
    pub gamma: f64,
    /// Inner and outer raceway diameters (m).
    pub raceway_diameters: (f64, f64),
    /// Rolling radii R_x of the inner and outer contacts (m).
    pub rolling_radii: (f64, f64),
    /// E′ of roller on ring (Pa).
    pub e_prime: f64,
    /// Roller mass (kg).
    pub roller_mass: f64,
    /// Whole-contact constant K of Q = K δ^(10/9), the same for inner and outer (N/m^(10/9)).
    pub contact_stiffness: f64,
    /// Slices of the inner contact (centres, crown drop, per-slice constant).
    pub slices: Slices,
    /// Slices of the outer contact (same centres and constant; the crown drop of the same roller).
    pub outer_slices: Slices,
    /// The roller end–flange contact, for designs that carry thrust.
    pub flange: Option<FlangeContact>,
    /// Cage.
    pub cage: CageSpec,
    /// Roller material.
    pub roller_material: Material,
    /// Ring material.
    pub race_material: Material,
    /// Lubricant.
    pub lubricant: LubricantSpec,
}

/// Largest slice count accepted.
pub const MAX_SLICES: usize = 500;

fn material(key: &str, m: Option<&MaterialSpec>) -> Result<Material, GeometryError> {
    let m = match m {
        Some(s) => s.resolve().map_err(|e| err(key, e))?,
        None => Material::new(208e9, 0.3, 7800.0),
    };
    m.check().map_err(|e| err(key, e))?;
    Ok(m)
}

impl RollerGeometry {
    /// Check and derive a bearing from its scene description; materials default to steel
    /// 208 GPa / 0.3 / 7800 kg/m³, the lubricant to the Table-2 oil.
    pub fn new(
        design: Design,
        spec: &RollerGeometrySpec,
        cage: Option<&CageSpec>,
        roller_material: Option<&MaterialSpec>,
        race_material: Option<&MaterialSpec>,
        lubricant: Option<LubricantSpec>,
    ) -> Result<Self, GeometryError> {
        let z = spec.roller_count;
        let (d, dm) =
            check_element_ring("roller", z, spec.roller_diameter.value(), spec.pitch_diameter.value())?;
        let l = positive("geometry.roller_length", spec.roller_length.value())?;
        let lt = match spec.roller_total_length {
            Some(v) => positive("geometry.roller_total_length", v.value())?,
            None => l,
        };
        if lt < l {
            return Err(err(
                "geometry.roller_total_length",
                format!(
                    "the total length ({:.4} mm) is shorter than the effective length ({:.4} mm)",
                    lt * 1e3,
                    l * 1e3
                ),
            ));
        }
        let pd = spec.diametral_clearance.value();
        if !pd.is_finite() || pd.abs() > 0.05 * d {
            return Err(err(
                "geometry.diametral_clearance",
                format!(
                    "|P_d| must stay below 5 % of the roller diameter ({:.4} mm), found {:.4} mm",
                    0.05 * d * 1e3,
                    pd * 1e3
                ),
            ));
        }
        let n = spec.slices.unwrap_or(30);
        if !(1..=MAX_SLICES).contains(&n) {
            return Err(err("geometry.slices", format!("needs 1 to {MAX_SLICES} slices, found {n}")));
        }
        let roller_material = material("roller_material", roller_material)?;
        let race_material = material("race_material", race_material)?;
        let lubricant = lubricant.unwrap_or_default();
        lubricant.check().map_err(|(key, m)| err(key, m))?;
        let e_prime = effective_modulus(
            roller_material.youngs_modulus.value(),
            roller_material.poisson_ratio,
            race_material.youngs_modulus.value(),
            race_material.poisson_ratio,
        );
        let gamma = d / dm;
        let rolling_radii = (0.5 * d * (1.0 - gamma), 0.5 * d * (1.0 + gamma));
        let raceway_diameters = (dm - d - 0.5 * pd, dm + d + 0.5 * pd);
        let k = spec.contact_law.stiffness(e_prime, l);
        let drop = spec
            .profile
            .drop_fn(l, e_prime, rolling_radii.0)
            .map_err(|(key, m)| err(&format!("geometry.profile.{key}"), m))?;
        let slices = Slices::new(l, n, k, &drop);
        let cage = cage.copied().unwrap_or_default();
        for (key, v) in [
            ("cage.pocket_clearance", cage.pocket_clearance),
            ("cage.guide_clearance", cage.guide_clearance),
            ("cage.land_diameter", cage.land_diameter),
            ("cage.land_width", cage.land_width),
        ] {
            if let Some(v) = v {
                positive(key, v.value())?;
            }
        }
        let mut g = RollerGeometry {
            design,
            roller_count: z,
            roller_diameter: d,
            roller_length: l,
            roller_total_length: lt,
            pitch_diameter: dm,
            diametral_clearance: pd,
            gamma,
            raceway_diameters,
            rolling_radii,
            e_prime,
            roller_mass: roller_material.density.value() * PI * d * d * lt / 4.0,
            contact_stiffness: k,
            outer_slices: slices.clone(),
            slices,
            flange: None,
            cage,
            roller_material,
            race_material,
            lubricant,
        };
        g.flange = g.flange_contact(spec)?;
        Ok(g)
    }

    /// The flange contact of a design that carries thrust (the flange and roller-end tables are
    /// then required); checked when given for the others, `None` for them.
    fn flange_contact(&self, spec: &RollerGeometrySpec) -> Result<Option<FlangeContact>, GeometryError> {
        let needs = !self.design.thrust_senses(1.0).is_empty();
        let (f, end) = match (spec.flange, spec.roller_end) {
            (Some(f), Some(e)) => (f, e),
            (None, _) if needs => {
                return Err(err(
                    "geometry.flange",
                    format!(
                        "a {:?} bearing carries thrust on its flanges: give `flange = {{ angle, rib_height }}`",
                        self.design
                    ),
                ));
            }
            (_, None) if needs => {
                return Err(err(
                    "geometry.roller_end",
                    format!(
                        "a {:?} bearing carries thrust on its flanges: give `roller_end = {{ shape = \"spherical\", radius }}`",
                        self.design
                    ),
                ));
            }
            _ => return Ok(None),
        };
        let d = self.roller_diameter;
        let phi = f.angle.value();
        if !(phi > 0.0 && phi < PI / 6.0) {
            return Err(err(
                "geometry.flange.angle",
                format!(
                    "the flange angle must lie in (0°, 30°) (a flat rib, 0°, would touch at the roller axis), found {:.3}°",
                    phi.to_degrees()
                ),
            ));
        }
        let rib = positive("geometry.flange.rib_height", f.rib_height.value())?;
        if rib >= 0.5 * d {
            return Err(err(
                "geometry.flange.rib_height",
                "a rib as high as the roller axis is not a rib: use below D/2",
            ));
        }
        let half_play = f.axial_clearance.map_or(0.0, |c| c.value());
        if !(half_play >= 0.0 && half_play.is_finite()) {
            return Err(err("geometry.flange.axial_clearance", "must not be negative"));
        }
        // End surface: (height of the contact above the raceway, principal radii of the end).
        let (h_c, end_radii, key) = match end {
            RollerEndSpec::Spherical { radius } => {
                let re = positive("geometry.roller_end.radius", radius.value())?;
                if re <= 0.5 * d {
                    return Err(err(
                        "geometry.roller_end.radius",
                        "a spherical end's radius must exceed D/2",
                    ));
                }
                (0.5 * d - re * phi.sin(), (re, re), "geometry.roller_end.radius")
            }
            RollerEndSpec::Flat { corner_radius } => {
                let rk = positive("geometry.roller_end.corner_radius", corner_radius.value())?;
                if rk >= 0.5 * d {
                    return Err(err("geometry.roller_end.corner_radius", "must be below D/2"));
                }
                // the corner torus point whose normal is the flange normal: meridian radius r_k,
                // the other principal radius (ρ + r_k sin φ)/sin φ (Meusnier), ρ = D/2 − r_k
                let rho = 0.5 * d - rk;
                (
                    rk * (1.0 - phi.sin()),
                    ((rho + rk * phi.sin()) / phi.sin(), rk),
                    "geometry.roller_end.corner_radius",
                )
            }
        };
        if !(h_c > 0.0 && h_c < rib) {
            return Err(err(
                key,
                format!(
                    "the flange contact sits {:.4} mm above the raceway (h_c = D/2 − R_e sin φ_f): it must lie on the rib, between 0 and rib_height = {:.4} mm",
                    h_c * 1e3,
                    rib * 1e3
                ),
            ));
        }
        let (di, dout) = self.raceway_diameters;
        let (r_in, r_out) = (0.5 * di + h_c, 0.5 * dout - h_c);
        // circumferential direction: end curvature 1/R_end,circ ± cone curvature sin φ/r_c
        let contact = |cone: f64, key: &str| -> Result<PointContact, GeometryError> {
            let rx = 1.0 / (1.0 / end_radii.0 + cone);
            PointContact::new(rx, end_radii.1, self.e_prime, HertzMethod::Exact)
                .map_err(|e| err(key, format!("flange contact: {e}")))
        };
        let ci = contact(phi.sin() / r_in, "geometry.flange")?;
        let co = contact(-phi.sin() / r_out, "geometry.flange")?;
        Ok(Some(FlangeContact {
            angle: phi,
            height_inner: h_c,
            height_outer: h_c,
            radius_inner: r_in,
            k_inner: ci.stiffness,
            k_outer: co.stiffness,
            k_series: series_stiffness(ci.stiffness, co.stiffness),
            half_play: 0.5 * half_play,
            contacts: (ci, co),
        }))
    }

    /// Cage speed with the outer ring fixed, ω_c = ω_i (1 − γ)/2 (rad/s).
    pub fn cage_speed(&self, shaft: f64) -> f64 {
        0.5 * shaft * (1.0 - self.gamma)
    }

    /// Centrifugal force of one roller at cage speed ω_c, F_c = ½ m d_m ω_c² (N).
    pub fn centrifugal_force(&self, cage_speed: f64) -> f64 {
        0.5 * self.roller_mass * self.pitch_diameter * cage_speed * cage_speed
    }

    /// Mean entrainment speed of the raceway contacts, ũ = (d_m/4)(1 − γ²)|ω_i| (m/s).
    pub fn entrainment_speed(&self, shaft: f64) -> f64 {
        0.25 * self.pitch_diameter * (1.0 - self.gamma * self.gamma) * shaft.abs()
    }

    /// Characteristic frequencies at shaft frequency `fs` (Hz), outer ring fixed:
    /// (cage, roller pass outer Z f_c, roller pass inner (Z f_s/2)(1 + γ), roller spin
    /// (d_m/2D) f_s (1 − γ²)).
    pub fn frequencies(&self, fs: f64) -> [f64; 4] {
        let (z, g) = (self.roller_count as f64, self.gamma);
        let fc = 0.5 * fs * (1.0 - g);
        [
            fc,
            z * fc,
            0.5 * z * fs * (1.0 + g),
            self.pitch_diameter / (2.0 * self.roller_diameter) * fs * (1.0 - g * g),
        ]
    }
}
