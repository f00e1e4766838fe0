//! What a rolling-element bearing declares to the front end ([`raceway_core::model::Declarations`]):
//! its signal groups and the report sections drawn from them. The dynamic model (elements and
//! cage as bodies) declares the per-element race signals, the cage-land signals and the
//! outer-race force; the spring declares its force on the node. The roller bearing calls the
//! same functions with `roller` as the member noun.

use raceway_core::model::{Declarations, Limit, Per, Reference, SectionDecl, SectionItem, SignalGroup};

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
    let per = |race: &str, sig: &str| -> Vec<String> {
        (0..spec.count).map(|j| format!("{n}.{race}_race.{m}{j}.{sig}")).collect()
    };
    for race in ["inner", "outer"] {
        d.add_group(SignalGroup::new(
            &format!("{race}_contact_angle"),
            &format!("{race} race contact angle"),
            race,
            "rad",
            Per::Element,
            m,
            per(race, "contact_angle"),
        ));
    }
    for race in ["inner", "outer"] {
        d.add_group(SignalGroup::new(
            &format!("{race}_slip_speed"),
            &format!("{race} race slip speed"),
            race,
            "m/s",
            Per::Element,
            m,
            per(race, "slip_speed"),
        ));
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
    d.add_group(one("cage_speed", "cage speed", "cage speed", "rad/s", "cage_speed"));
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
            SectionItem::Deviation {
                title: "cage speed".into(),
                group: "cage_speed".into(),
                reference: spec.cage_ratio.clone().map(|(r, label)| Reference { per_shaft_speed: r, label }),
            },
            SectionItem::Largest { group: "eccentricity".into() },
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
        assert_eq!(ids, ["bearing-force-spectrum", "balls", "cage"]);
        assert_eq!(d.group("outer_slip_speed").unwrap().channels[2], "left.outer_race.ball2.slip_speed");
        assert_eq!(d.group("cage_speed").unwrap().channels, ["left.land.cage_speed"]);
        assert_eq!(d.group("force_y").unwrap().channels, ["left.outer_race.force.y"]);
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
                };
                for g in named {
                    assert!(d.group(g).is_some(), "{} names the unknown group {g}", s.id);
                }
            }
        }
    }
}
