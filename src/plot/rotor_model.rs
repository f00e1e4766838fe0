//! The rotor model drawn to scale (as ROSS's `plot_rotor`): every `shaft` of a scene as its
//! sections (outer diameter, the bore dashed) along x, its disks, and marks where the scene
//! puts something on a shaft — bearings (any component with a `node` or `nodes` key: ball and
//! roller bearings, sets, attached bodies), rigid bodies (housings, sleeves: their centre), the
//! springs that tie them to ground and the shaft's own `supports` — each named on a marker
//! line. The shaft and disks are to scale (equal axes); the bearing, body and support symbols
//! are schematic, sized from the local shaft diameter.
//!
//! The marks are read from the scene table by key, not by type, so a plugin's bearing is drawn
//! like the built-in ones; the node positions come from the analysis build of the scene.

use super::{Chart, Series};
use anyhow::{Result, bail};
use raceway_core::fem::ShaftComponent;
use raceway_core::model::{BodyRef, Model};
use raceway_core::scene::LoadedScene;
use serde::Deserialize as _;

/// The picture's size (pixels) in `raceway info --plot`, `modal --out` and the report.
pub const SIZE: (u32, u32) = (1400, 560);

/// What a mark on the rotor is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkKind {
    /// A component on a shaft node (a bearing).
    Bearing,
    /// A rigid body (housing, sleeve) at its centre.
    Body,
    /// A spring from a body to ground, or a support of the shaft.
    Support,
}

/// A named mark at an axial position.
#[derive(Clone, Debug, PartialEq)]
pub struct Mark {
    /// Axial position (m).
    pub x: f64,
    /// The label: the scene name, with what carries a bearing's outer ring (`rear in sleeve`).
    pub label: String,
    pub kind: MarkKind,
}

/// One shaft: its sections and disks (m).
#[derive(Clone, Debug, PartialEq)]
pub struct ShaftOutline {
    pub name: String,
    /// (x start, x end, outer radius, inner radius) per segment.
    pub sections: Vec<[f64; 4]>,
    /// (centre x, width, outer radius, inner radius) per disk; a disk given by mass and inertia
    /// only is drawn 2 % of the shaft long and 1.6 × its local diameter.
    pub disks: Vec<[f64; 4]>,
}

/// A scene's rotor model.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorModel {
    pub title: String,
    pub shafts: Vec<ShaftOutline>,
    pub marks: Vec<Mark>,
}

/// Every `shaft` component of a scene table (the scene loaded, so each reads again).
pub fn shaft_components(table: &toml::Table) -> Result<Vec<ShaftComponent>> {
    let mut out = Vec::new();
    for t in tables(table, "component") {
        let mut t = t.clone();
        if t.remove("type").as_ref().and_then(toml::Value::as_str) != Some("shaft") {
            continue;
        }
        out.push(ShaftComponent::deserialize(toml::Value::Table(t))?);
    }
    Ok(out)
}

fn tables<'a>(table: &'a toml::Table, key: &str) -> impl Iterator<Item = &'a toml::Table> {
    table.get(key).and_then(toml::Value::as_array).into_iter().flatten().filter_map(toml::Value::as_table)
}

/// The axial position of a named body of the model: a node's, a rigid body's centre.
fn x_of(model: &Model, name: &str) -> Option<f64> {
    let s = &model.structure;
    match s.find(name)? {
        BodyRef::Node { flex, node } => Some(s.flex[flex].nodes[node].position.x),
        BodyRef::Rigid(i) => Some(s.rigid[i].position.x),
        _ => None,
    }
}

fn is_node(model: &Model, name: &str) -> bool {
    matches!(model.structure.find(name), Some(BodyRef::Node { .. }))
}

impl RotorModel {
    /// The rotor model of a scene; an error says why there is nothing to draw (no shaft) or
    /// why the scene does not build.
    pub fn of(loaded: &LoadedScene) -> Result<Self> {
        let shafts = shaft_components(&loaded.table)?;
        if shafts.is_empty() {
            bail!(
                "the scene has no `shaft` component: the rotor model draws shaft sections (a rigid_shaft or a \
                 rigid body has none)"
            );
        }
        let model = loaded.build_for_analysis()?;
        let mut outlines = Vec::new();
        for s in &shafts {
            let mut x = s.start.map_or(0.0, |v| v.value());
            let mut sections = Vec::new();
            for seg in &s.segments {
                let (ro, ri) =
                    (0.5 * seg.outer_diameter.value(), 0.5 * seg.inner_diameter.map_or(0.0, |d| d.value()));
                sections.push([x, x + seg.length.value(), ro, ri]);
                x += seg.length.value();
            }
            let mut outline = ShaftOutline { name: s.name.clone(), sections, disks: Vec::new() };
            let length = x - s.start.map_or(0.0, |v| v.value());
            for d in &s.disks {
                let at = match (d.node, d.at) {
                    (Some(n), _) => x_of(&model, &format!("{}.n{n}", s.name)),
                    (None, Some(a)) => Some(a.value()),
                    _ => None,
                };
                let Some(at) = at else { continue };
                let r = outline.radius_at(at);
                let (ro, ri, w) = match (d.outer_diameter, d.width) {
                    (Some(o), Some(w)) => {
                        (0.5 * o.value(), 0.5 * d.inner_diameter.map_or(2.0 * r, |v| v.value()), w.value())
                    }
                    _ => (1.6 * r, r, 0.02 * length),
                };
                outline.disks.push([at, w, ro, ri]);
            }
            outlines.push(outline);
        }
        let mut marks = Vec::new();
        for (s, outline) in shafts.iter().zip(&outlines) {
            for (i, sup) in s.supports.iter().enumerate() {
                let x = match (sup.node, sup.at) {
                    (Some(n), _) => x_of(&model, &format!("{}.n{n}", s.name)),
                    (None, Some(a)) => Some(a.value()),
                    _ => None,
                };
                let label = sup.name.clone().unwrap_or_else(|| format!("{}_support{i}", outline.name));
                marks.extend(x.map(|x| Mark { x, label, kind: MarkKind::Support }));
            }
        }
        let named = |t: &toml::Table| t.get("name").and_then(toml::Value::as_str).map(str::to_string);
        for t in tables(&loaded.table, "component") {
            let Some(name) = named(t) else { continue };
            if t.get("type").and_then(toml::Value::as_str) == Some("rigid_body") {
                marks.extend(x_of(&model, &name).map(|x| Mark {
                    x,
                    label: name.clone(),
                    kind: MarkKind::Body,
                }));
                continue;
            }
            let ring = t.get("outer_ring").and_then(toml::Value::as_str).filter(|r| *r != "ground");
            let label = |l: String| match ring {
                Some(r) => format!("{l} in {r}"),
                None => l,
            };
            let nodes: Vec<&str> = match (t.get("node").and_then(toml::Value::as_str), t.get("nodes")) {
                (Some(n), _) => vec![n],
                (None, Some(toml::Value::Array(list))) => {
                    list.iter().filter_map(toml::Value::as_str).collect()
                }
                _ => continue,
            };
            let several = nodes.len() > 1;
            for (k, node) in nodes.into_iter().enumerate() {
                let Some(x) = x_of(&model, node).filter(|_| is_node(&model, node)) else { continue };
                // a set's bearings are `<name>_1` … where the model has them by that name
                let member = format!("{name}_{}", k + 1);
                let known =
                    model.element_names.iter().any(|e| e == &member || e.starts_with(&format!("{member}.")));
                let l = match (several, known) {
                    (false, _) => name.clone(),
                    (true, true) => member,
                    (true, false) => format!("{name}[{k}]"),
                };
                marks.push(Mark { x, label: label(l), kind: MarkKind::Bearing });
            }
        }
        for t in tables(&loaded.table, "element") {
            let Some(name) = named(t) else { continue };
            let end = |k: &str| t.get(k).and_then(toml::Value::as_str);
            let body = match (end("a"), end("b")) {
                (Some("ground"), Some(b)) | (Some(b), Some("ground")) => b,
                _ => continue,
            };
            marks.extend(x_of(&model, body).map(|x| Mark {
                x,
                label: format!("{name} (to ground)"),
                kind: MarkKind::Support,
            }));
        }
        marks.sort_by(|a, b| a.x.total_cmp(&b.x));
        Ok(RotorModel {
            title: format!("rotor model: {}", loaded.scene.name.as_deref().unwrap_or(&loaded.file)),
            shafts: outlines,
            marks,
        })
    }

    /// The bearings' marks only (for the mode shapes).
    pub fn bearings(&self) -> Vec<Mark> {
        self.marks.iter().filter(|m| m.kind == MarkKind::Bearing).cloned().collect()
    }

    /// The outer radius of the shaft section at `x` (the largest of all shafts there; the
    /// nearest section's outside them).
    fn radius_at(&self, x: f64) -> f64 {
        self.shafts.iter().map(|s| s.radius_at(x)).fold(0.0, f64::max)
    }

    /// The chart: to scale in mm, radius up, the shafts about y = 0.
    pub fn chart(&self) -> Chart {
        let mm = 1e3;
        let mut chart = Chart::new(&self.title, "axial position (mm)", "radius (mm)").equal_aspect(true);
        for s in &self.shafts {
            let (mut ox, mut oy, mut bx, mut by) = (vec![], vec![], vec![], vec![]);
            for &[a, b, ro, ri] in &s.sections {
                rect(&mut ox, &mut oy, a * mm, b * mm, -ro * mm, ro * mm);
                if ri > 0.0 {
                    rect(&mut bx, &mut by, a * mm, b * mm, -ri * mm, ri * mm);
                }
            }
            chart = chart.series(Series::line(&format!("shaft {}", s.name), ox, oy).color([40, 70, 130]));
            if !bx.is_empty() {
                chart = chart.series(Series::dashed("bore", bx, by).color([40, 70, 130]));
            }
            let (mut dx, mut dy) = (vec![], vec![]);
            for &[x, w, ro, ri] in &s.disks {
                let (a, b) = ((x - 0.5 * w) * mm, (x + 0.5 * w) * mm);
                rect(&mut dx, &mut dy, a, b, ri * mm, ro * mm);
                rect(&mut dx, &mut dy, a, b, -ro * mm, -ri * mm);
            }
            if !dx.is_empty() {
                chart = chart.series(Series::line("disks", dx, dy).color([150, 90, 30]));
            }
        }
        let mut sym: [(Vec<f64>, Vec<f64>); 3] = Default::default();
        for m in &self.marks {
            let r = self.radius_at(m.x) * mm;
            let h = 0.3 * r.max(1e-3);
            let x = m.x * mm;
            match m.kind {
                MarkKind::Bearing => {
                    let (xs, ys) = &mut sym[0];
                    for sg in [1.0, -1.0] {
                        // a square with its diagonals on the shaft's surface
                        rect(xs, ys, x - 0.5 * h, x + 0.5 * h, sg * r, sg * (r + h));
                        xs.extend([x - 0.5 * h, x + 0.5 * h, f64::NAN, x - 0.5 * h, x + 0.5 * h, f64::NAN]);
                        ys.extend([sg * r, sg * (r + h), f64::NAN, sg * (r + h), sg * r, f64::NAN]);
                    }
                }
                MarkKind::Body => {
                    let (xs, ys) = &mut sym[1];
                    for sg in [1.0, -1.0] {
                        rect(xs, ys, x - 0.8 * h, x + 0.8 * h, sg * (r + h), sg * (r + 1.8 * h));
                    }
                }
                MarkKind::Support => {
                    let (xs, ys) = &mut sym[2];
                    // a triangle below, its tip on the bearing or the shaft
                    let top = -(r + if self.marks.iter().any(|o| o.x == m.x && o.kind == MarkKind::Body) {
                        1.8 * h
                    } else {
                        0.0
                    });
                    xs.extend([x, x - 0.5 * h, x + 0.5 * h, x, f64::NAN]);
                    ys.extend([top, top - h, top - h, top, f64::NAN]);
                }
            }
            chart.vlines.push((x, m.label.clone()));
        }
        let names = ["bearings", "rigid bodies (housings, sleeves)", "springs to ground, supports"];
        let colours = [[0, 0, 0], [110, 110, 110], [20, 130, 60]];
        for ((xs, ys), (name, c)) in sym.into_iter().zip(names.into_iter().zip(colours)) {
            if !xs.is_empty() {
                chart = chart.series(Series::line(name, xs, ys).color(c));
            }
        }
        chart
    }
}

impl ShaftOutline {
    fn radius_at(&self, x: f64) -> f64 {
        let inside = self.sections.iter().filter(|s| x >= s[0] - 1e-12 && x <= s[1] + 1e-12);
        let r = inside.map(|s| s[2]).fold(0.0, f64::max);
        if r > 0.0 {
            return r;
        }
        let dist = |s: &[f64; 4]| (x - s[0]).abs().min((x - s[1]).abs());
        self.sections.iter().min_by(|a, b| dist(a).total_cmp(&dist(b))).map_or(0.0, |s| s[2])
    }
}

/// A closed rectangle [a, b] × [lo, hi] appended to a polyline, broken from the next by NaN.
fn rect(xs: &mut Vec<f64>, ys: &mut Vec<f64>, a: f64, b: f64, lo: f64, hi: f64) {
    xs.extend([a, b, b, a, a, f64::NAN]);
    ys.extend([lo, lo, hi, hi, lo, f64::NAN]);
}

/// Marks each chart (mode shapes along x in mm) with the bearings' axial positions.
pub fn mark_bearings(charts: Vec<Chart>, bearings: &[Mark]) -> Vec<Chart> {
    charts
        .into_iter()
        .map(|mut c| {
            for m in bearings {
                c.vlines.push((m.x * 1e3, m.label.clone()));
            }
            c
        })
        .collect()
}
