//! What a rolling-element bearing declares to the front end ([`raceway_core::model::Declarations`]):
//! its signal groups and the report sections drawn from them. The dynamic model (elements and
//! cage as bodies) declares the per-element race signals, the cage-land signals and the
//! outer-race force, and the power loss and drive (`<bearing>.power`); the spring declares its
//! force on the node. The roller bearing uses [`force_spectrum`], [`per_element`] and
//! [`cage_speed`] for its own sections.

use raceway_core::model::{
    Declarations, Limit, Per, Reference, ResultValue, SectionDecl, SectionItem, SignalGroup,
};

/// The body of a node `body.node`.
pub fn body_of(node: &str) -> Option<String> {
    node.split_once('.').map(|(b, _)| b.to_string())
}

/// The force-spectrum section of a bearing whose force on the shaft is the channel
/// `channel` (`left.outer_race.force.y`, `left.force.y`), with `what` for the caption.
pub fn force_spectrum(d: &mut Declarations, channel: String, what: &str) {
    d.add_group(SignalGroup::new("force_y", what, "force y", "N", Per::Component, "", vec![channel]));
    d.sections.push(SectionDecl {
        id: "bearing-force-spectrum".into(),
        title: "Spectrum of the bearing force".into(),
        caption: format!("{what}, y component"),
        items: vec![SectionItem::Spectrum { group: "force_y".into() }],
    });
}

/// A group of one signal per rolling element, `NAME.<race>_race.<member><j>.<sig>`.
#[allow(clippy::too_many_arguments)]
pub fn per_element(
    d: &mut Declarations,
    id: &str,
    label: &str,
    legend: &str,
    unit: &str,
    member: &str,
    count: usize,
    element: &str,
    sig: &str,
) {
    let n = d.name.clone();
    let channels = (0..count).map(|j| format!("{n}.{element}.{member}{j}.{sig}")).collect();
    d.add_group(SignalGroup::new(id, label, legend, unit, Per::Element, member, channels));
}

/// The cage-speed group `cage_speed` of the channel `channel` and the `cage` section's
/// deviation panel, with the cage speed per shaft speed of the kinematics as reference.
pub fn cage_speed(channel: String, ratio: Option<(f64, String)>) -> (SignalGroup, SectionItem) {
    (
        SignalGroup::new("cage_speed", "cage speed", "cage speed", "rad/s", Per::Cage, "cage", vec![channel]),
        SectionItem::Deviation {
            title: "cage speed".into(),
            group: "cage_speed".into(),
            reference: ratio.map(|(r, label)| Reference { per_shaft_speed: r, label }),
        },
    )
}

/// The `power` section of a dynamic ball bearing: drive and loss (`<bearing>.power`) and the
/// loss by mechanism, against time.
fn power(d: &mut Declarations) {
    let n = d.name.clone();
    let parts = [
        ("drive", "drive power", "drive"),
        ("loss", "power loss", "loss"),
        ("race_traction", "race traction loss", "race traction"),
        ("race_damping", "race contact damping loss", "race damping"),
        ("pockets", "ball–pocket loss", "pockets"),
        ("land", "cage-land loss", "land"),
        ("heat_inner_ring", "heat into the inner ring", "inner ring"),
        ("heat_outer_ring", "heat into the outer ring", "outer ring"),
        ("heat_balls", "heat into the balls", "balls"),
        ("heat_oil", "heat into the oil", "oil"),
    ];
    for (sig, label, legend) in parts {
        d.add_group(SignalGroup::new(
            &format!("power_{sig}"),
            label,
            legend,
            "W",
            Per::Component,
            "",
            vec![format!("{n}.power.{sig}")],
        ));
    }
    let ids = |s: &[&str]| s.iter().map(|x| format!("power_{x}")).collect::<Vec<_>>();
    d.sections.push(SectionDecl {
        id: "power".into(),
        title: "Power loss and drive".into(),
        caption: "the power the shaft's prescribed spin gives the bearing (drive) and what its contacts dissipate (loss), the loss by mechanism, and its heat by destination (race contacts: `friction.ring_heat_share` to the ring, the rest to the ball; pockets and land: to the oil); the EHL rolling resistance is not a force of the dynamic model and not in the loss (docs/life-friction.md).".into(),
        items: vec![
            SectionItem::Traces {
                title: "drive and loss".into(),
                y_label: "power".into(),
                groups: ids(&["drive", "loss"]),
                envelope: false,
                mean_in_caption: true,
            },
            SectionItem::Traces {
                title: "loss by mechanism".into(),
                y_label: "power".into(),
                groups: ids(&["race_traction", "race_damping", "pockets", "land"]),
                envelope: false,
                mean_in_caption: true,
            },
            SectionItem::Traces {
                title: "heat by destination".into(),
                y_label: "power".into(),
                groups: ids(&["heat_inner_ring", "heat_outer_ring", "heat_balls", "heat_oil"]),
                envelope: false,
                mean_in_caption: true,
            },
            SectionItem::Stats {
                groups: ids(&[
                    "drive",
                    "loss",
                    "race_traction",
                    "race_damping",
                    "pockets",
                    "land",
                    "heat_inner_ring",
                    "heat_outer_ring",
                    "heat_balls",
                    "heat_oil",
                ]),
            },
        ],
    });
}

/// What the dynamic model of a rolling-element bearing records and how it is drawn.
pub struct DynamicDeclaration<'a> {
    /// Number of rolling elements.
    pub count: usize,
    /// `ball` or `roller`.
    pub member: &'a str,
    /// A sentence for the element section's caption (the free contact angle, ...), or empty.
    pub note: String,
    /// Radial guide clearance of the cage (m), for its orbit, if the cage is guided.
    pub guide_radius: Option<f64>,
    /// Cage speed per shaft speed from the kinematics at the free geometry, with its label.
    pub cage_ratio: Option<(f64, String)>,
}

/// Declares the race, cage and force signals of a dynamic bearing named `d.name` and the
/// sections `bearing-force-spectrum`, `<member>s` (the elements: `balls`, `rollers`) and `cage`.
pub fn dynamic(d: &mut Declarations, spec: &DynamicDeclaration) {
    let n = d.name.clone();
    let m = spec.member;
    for (sig, what, unit) in [("contact_angle", "contact angle", "rad"), ("slip_speed", "slip speed", "m/s")]
    {
        for race in ["inner", "outer"] {
            let (id, label) = (format!("{race}_{sig}"), format!("{race} race {what}"));
            per_element(d, &id, &label, race, unit, m, spec.count, &format!("{race}_race"), sig);
        }
    }
    force_spectrum(d, format!("{n}.outer_race.force.y"), "outer-race force");
    let groups = |ids: &[&str]| ids.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let mut caption = format!(
        "contact angles (inner and outer race) and slip speeds of {m} 0, dashed: the envelope over the {m}s."
    );
    if !spec.note.is_empty() {
        caption = format!("{caption} {}", spec.note);
    }
    d.sections.push(SectionDecl {
        id: format!("{m}s"),
        title: format!("{} contact angles and sliding speeds", capitalised(m)),
        caption,
        items: vec![
            SectionItem::Traces {
                title: "contact angles".into(),
                y_label: "contact angle".into(),
                groups: groups(&["inner_contact_angle", "outer_contact_angle"]),
                envelope: true,
                mean_in_caption: true,
            },
            SectionItem::Traces {
                title: "sliding (slip) speed at the contact centre".into(),
                y_label: "slip speed".into(),
                groups: groups(&["inner_slip_speed", "outer_slip_speed"]),
                envelope: true,
                mean_in_caption: false,
            },
            SectionItem::Stats {
                groups: groups(&[
                    "inner_contact_angle",
                    "inner_slip_speed",
                    "outer_contact_angle",
                    "outer_slip_speed",
                ]),
            },
        ],
    });
    let one = |id: &str, label: &str, legend: &str, unit: &str, sig: &str| {
        SignalGroup::new(id, label, legend, unit, Per::Cage, "cage", vec![format!("{n}.land.{sig}")])
    };
    d.add_group(one("cage_y", "cage centre y", "y", "m", "cage_centre.y"));
    d.add_group(one("cage_z", "cage centre z", "z", "m", "cage_centre.z"));
    let (speed_group, deviation) = cage_speed(format!("{n}.land.cage_speed"), spec.cage_ratio.clone());
    d.add_group(speed_group);
    d.add_group(one("eccentricity", "land eccentricity ratio", "eccentricity", "1", "eccentricity_ratio"));
    d.sections.push(SectionDecl {
        id: "cage".into(),
        title: "Cage orbit and speed".into(),
        caption: "orbit of the cage centre and cage speed minus its mean.".into(),
        items: vec![
            SectionItem::Orbit {
                title: "cage centre".into(),
                y: "cage_y".into(),
                z: "cage_z".into(),
                limit: spec.guide_radius.map(|r| Limit { radius: r, label: "radial guide clearance".into() }),
            },
            deviation,
            SectionItem::Largest { group: "eccentricity".into() },
        ],
    });
    power(d);
}

/// The `life` section of a dynamic ball bearing: the reference rating life of the run from its
/// recorded contact loads beside the quasi-static one, and the running life along the run (the
/// component's run results, `component/run_life.rs`).
pub fn run_life(d: &mut Declarations) {
    let v = |key: &str, label: &str, unit: &str| ResultValue::new(&format!("/life/{key}"), label, unit);
    d.sections.push(SectionDecl {
        id: "life".into(),
        title: "Rating life along the run".into(),
        caption: "ISO/TS 16281 reference rating life L10r from the recorded contact load of every ball (its time-equivalent load: the cubic mean on the rotating ring, 10/3 on the stationary one), of the samples from the start of the record up to each time; the last point is the run's life (docs/life-friction.md).".into(),
        items: vec![
            SectionItem::ResultCurve {
                title: "reference rating life of the record up to t".into(),
                x: v("along_run/time_s", "time", "s"),
                y: v("along_run/reference_rating_life_mrev", "L10r", "Mrev"),
            },
            SectionItem::Results {
                title: "life".into(),
                rows: vec![
                    v("reference_rating_life_mrev", "reference rating life L10r of the run", "Mrev"),
                    v("reference_rating_life_h", "the same in hours at the shaft speed", "h"),
                    v(
                        "quasistatic_reference_rating_life_mrev",
                        "quasi-static L10r at the bearing's `quasistatic` operating point",
                        "Mrev",
                    ),
                    v("ratio_to_quasistatic", "run / quasi-static", "1"),
                    v("inner_equivalent_load_n", "inner-ring equivalent contact load", "N"),
                    v("outer_equivalent_load_n", "outer-ring equivalent contact load", "N"),
                    v("note", "how", ""),
                ],
            },
        ],
    });
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().collect::<String>() + c.as_str()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dynamic_bearing_declares_its_channels_and_sections() {
        let mut d = Declarations::new("left", "angular_contact_ball_bearing");
        dynamic(
            &mut d,
            &DynamicDeclaration {
                count: 3,
                member: "ball",
                note: String::new(),
                guide_radius: Some(1e-4),
                cage_ratio: Some((0.4, "kinematic at α0".into())),
            },
        );
        let ids: Vec<&str> = d.sections.iter().map(|s| s.id.as_str()).collect();
        assert_eq!(ids, ["bearing-force-spectrum", "balls", "cage", "power"]);
        assert_eq!(d.group("outer_slip_speed").unwrap().channels[2], "left.outer_race.ball2.slip_speed");
        assert_eq!(d.group("cage_speed").unwrap().channels, ["left.land.cage_speed"]);
        assert_eq!(d.group("force_y").unwrap().channels, ["left.outer_race.force.y"]);
        assert_eq!(d.group("power_loss").unwrap().channels, ["left.power.loss"]);
        // every group a section names exists
        for s in &d.sections {
            for item in &s.items {
                let named: Vec<&String> = match item {
                    SectionItem::Traces { groups, .. } | SectionItem::Stats { groups } => {
                        groups.iter().collect()
                    }
                    SectionItem::Orbit { y, z, .. } => vec![y, z],
                    SectionItem::Deviation { group, .. }
                    | SectionItem::Spectrum { group }
                    | SectionItem::Largest { group } => vec![group],
                    SectionItem::Results { .. } | SectionItem::ResultCurve { .. } => vec![],
                };
                for g in named {
                    assert!(d.group(g).is_some(), "{} names the unknown group {g}", s.id);
                }
            }
        }
    }
}
