//! Scene files: the TOML schema, loading with `--set` overrides, validation, and errors that
//! name the file, line and key (DESIGN.md ideas 1 and 6).
//!
//! (Over 600 lines, kept whole: one idea, loading a scene in the stages below, which share the
//! table, its source map and the error type.)
//!
//! Loading runs in stages so that every mistake is reported where it was written:
//! 1. parse the text (TOML syntax errors carry their line and column);
//! 2. index the line of every key (`SourceMap`);
//! 3. apply `--set` overrides to the parsed table;
//! 4. deserialise the schema, tracking the key path of any error (serde_path_to_error);
//! 5. check values that the types alone cannot (ranges, contradictions);
//! 6. build the model: components expand, elements bind names (dangling names fail here).
//!
//! Plugins' components and elements are typetag trait objects named by their `type` key.

mod bytes;
mod messages;
mod operating;
mod overrides;
mod source;

pub use bytes::ByteSize;
pub use overrides::Override;
pub use source::{LineIndex, SourceMap};

use crate::element::ForceElement;
use crate::model::{BuildError, BuildPurpose, Component, Model, ModelBuilder};
use crate::state::TolClass;
use crate::units::{Angle, AngularVelocity, Frequency, Length, Time, Velocity};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};

/// Integration method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Adaptive Dormand–Prince 5(4) with PI step control and dense output.
    #[default]
    Dopri5,
    /// Classical fixed-step Runge–Kutta 4 (needs `step`).
    Rk4,
}

fn default_rtol() -> f64 {
    1e-9
}

/// Absolute tolerances per kind of state entry.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AbsTolerances {
    /// positions and displacements
    #[serde(default = "AbsTolerances::d_length")]
    pub length: Length,
    /// tilts and orientations
    #[serde(default = "AbsTolerances::d_angle")]
    pub angle: Angle,
    /// velocities
    #[serde(default = "AbsTolerances::d_velocity")]
    pub velocity: Velocity,
    /// angular velocities of non-spinning bodies, tilt rates
    #[serde(default = "AbsTolerances::d_angular_velocity")]
    pub angular_velocity: AngularVelocity,
    /// angular velocities of spinning bodies (balls, cages)
    #[serde(default = "AbsTolerances::d_spin")]
    pub spin: AngularVelocity,
}

impl AbsTolerances {
    fn d_length() -> Length {
        Length::si(1e-10)
    }
    fn d_angle() -> Angle {
        Angle::si(1e-9)
    }
    fn d_velocity() -> Velocity {
        Velocity::si(1e-8)
    }
    fn d_angular_velocity() -> AngularVelocity {
        AngularVelocity::si(1e-7)
    }
    fn d_spin() -> AngularVelocity {
        AngularVelocity::si(1e-4)
    }
    /// The tolerance of a class, SI.
    pub fn of(&self, c: TolClass) -> f64 {
        match c {
            TolClass::Length => self.length.value(),
            TolClass::Angle => self.angle.value(),
            TolClass::Velocity => self.velocity.value(),
            TolClass::AngularVelocity => self.angular_velocity.value(),
            TolClass::Spin => self.spin.value(),
        }
    }
}

impl Default for AbsTolerances {
    fn default() -> Self {
        AbsTolerances {
            length: Self::d_length(),
            angle: Self::d_angle(),
            velocity: Self::d_velocity(),
            angular_velocity: Self::d_angular_velocity(),
            spin: Self::d_spin(),
        }
    }
}

/// Magnitudes beyond which the state is declared blown up and the run stops.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// largest position or displacement
    #[serde(default = "Limits::d_length")]
    pub length: Length,
    /// largest velocity
    #[serde(default = "Limits::d_velocity")]
    pub velocity: Velocity,
    /// largest angular velocity
    #[serde(default = "Limits::d_angular_velocity")]
    pub angular_velocity: AngularVelocity,
}

impl Limits {
    fn d_length() -> Length {
        Length::si(1e3)
    }
    fn d_velocity() -> Velocity {
        Velocity::si(1e4)
    }
    fn d_angular_velocity() -> AngularVelocity {
        AngularVelocity::si(1e7)
    }
    /// The limit of a class, SI (angles: none, quaternions are normalised).
    pub fn of(&self, c: TolClass) -> f64 {
        match c {
            TolClass::Length => self.length.value(),
            TolClass::Angle => f64::INFINITY,
            TolClass::Velocity => self.velocity.value(),
            TolClass::AngularVelocity | TolClass::Spin => self.angular_velocity.value(),
        }
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            length: Self::d_length(),
            velocity: Self::d_velocity(),
            angular_velocity: Self::d_angular_velocity(),
        }
    }
}

/// Where a run starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialState {
    /// Every body's initial conditions as the scene gives them (flexible bodies at rest, undeformed).
    #[default]
    AsGiven,
    /// Flexible bodies at their static equilibrium at the speed of t = 0 (gravity, preloads,
    /// constant loads; excitations left out), at rest. Rigid bodies are not supported here.
    StaticEquilibrium,
}

/// `[simulation]`: how long and how to integrate.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationOptions {
    /// Simulated time.
    pub duration: Time,
    /// Integration method.
    #[serde(default)]
    pub method: Method,
    /// Relative tolerance (dopri5).
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Absolute tolerances (dopri5).
    #[serde(default)]
    pub atol: AbsTolerances,
    /// Step size (rk4), or first trial step (dopri5).
    #[serde(default)]
    pub step: Option<Time>,
    /// Largest step (dopri5), default: no limit beyond the output interval.
    #[serde(default)]
    pub max_step: Option<Time>,
    /// Smallest step before the run is declared failed (dopri5).
    #[serde(default)]
    pub min_step: Option<Time>,
    /// Blow-up limits.
    #[serde(default)]
    pub limits: Limits,
    /// Where the run starts: "as_given" (default) or "static_equilibrium".
    #[serde(default)]
    pub initial_state: InitialState,
    /// Most steps in any one output interval (1/`output.rate` of simulated time) before the run
    /// is stopped as crawling, naming the entries that vary fastest (CVODE's `mxstep`).
    #[serde(default = "default_max_steps")]
    pub max_steps: u64,
}

/// Default of `simulation.max_steps`: a million steps per output interval. The paper's coupled
/// rotor takes about 26 steps per 0.1 ms interval, so only a run whose steps have collapsed
/// (a stiff or discontinuous force) gets there, after seconds, not hours.
pub const DEFAULT_MAX_STEPS: u64 = 1_000_000;

fn default_max_steps() -> u64 {
    DEFAULT_MAX_STEPS
}

/// Default of `simulation.min_step` (s): a step below it stops the run with a diagnosis. No
/// scene shipped or tested steps below 1e-9 s; far below that the run is crawling, not
/// resolving physics.
pub const DEFAULT_MIN_STEP: f64 = 1e-12;

fn default_checkpoint() -> Time {
    Time::si(60.0)
}

fn default_max_size() -> ByteSize {
    ByteSize(10e9)
}

fn default_rate() -> Frequency {
    Frequency::si(1000.0)
}

/// `[output]`: what to record and how often.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputOptions {
    /// Sampling rate of the recorded channels.
    #[serde(default = "default_rate")]
    pub rate: Frequency,
    /// Channels or channel prefixes (`disk.position`, `rotor.n3.u_y`, `spring.force`); empty:
    /// the whole state.
    #[serde(default)]
    pub channels: Vec<String>,
    /// Time at which recording starts (to skip a transient).
    #[serde(default)]
    pub start: Option<Time>,
    /// Wall-clock time between checkpoints (`raceway resume` continues from the last); one is
    /// also written when the run is interrupted (SIGTERM, SIGINT). Default 60 s.
    #[serde(default = "default_checkpoint")]
    pub checkpoint: Time,
    /// Most a run may write into its folder, estimated before it starts (samples × columns ×
    /// 8 bytes). Default 10 GB.
    #[serde(default = "default_max_size")]
    pub max_size: ByteSize,
}

impl Default for OutputOptions {
    fn default() -> Self {
        OutputOptions {
            rate: default_rate(),
            channels: Vec::new(),
            start: None,
            checkpoint: default_checkpoint(),
            max_size: default_max_size(),
        }
    }
}

/// A scene file.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Short title.
    #[serde(default)]
    pub name: Option<String>,
    /// What the scene models and which assumptions it makes.
    #[serde(default)]
    pub description: Option<String>,
    /// Integration options.
    pub simulation: SimulationOptions,
    /// Output options.
    #[serde(default)]
    pub output: OutputOptions,
    /// Components: bodies and the things that expand into bodies and elements.
    #[serde(default, rename = "component")]
    pub components: Vec<Box<dyn Component>>,
    /// Force elements listed directly.
    #[serde(default, rename = "element")]
    pub elements: Vec<Box<dyn ForceElement>>,
}

/// A mistake in a scene, located.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// File as given.
    pub file: String,
    /// Line in the file, when known.
    pub line: Option<usize>,
    /// Dotted key path (`component[0].mass`), empty for file-level errors.
    pub key: String,
    /// Whether the key was set with `--set`.
    pub from_override: bool,
    /// What is wrong and how to fix it.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
        }
        write!(f, ": ")?;
        if !self.key.is_empty() {
            write!(f, "`{}`", self.key)?;
            if self.from_override {
                write!(f, " (set with --set)")?;
            }
            write!(f, ": ")?;
        }
        write!(f, "{}", self.message)
    }
}
impl std::error::Error for SceneError {}

/// A scene read from a file, with overrides applied, ready to build.
#[derive(Debug)]
pub struct LoadedScene {
    /// File name used in messages.
    pub file: String,
    /// Directory of the file (relative paths in the scene are resolved against it).
    pub dir: PathBuf,
    /// The scene after overrides.
    pub scene: SceneFile,
    /// The table after overrides (what `summary.json` echoes).
    pub table: toml::Table,
    source: SourceMap,
    overridden: Vec<String>,
}

fn serde_path(path: &serde_path_to_error::Path) -> String {
    let mut s = String::new();
    for seg in path.iter() {
        match seg {
            serde_path_to_error::Segment::Seq { index } => s.push_str(&format!("[{index}]")),
            serde_path_to_error::Segment::Map { key }
            | serde_path_to_error::Segment::Enum { variant: key } => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(key);
            }
            serde_path_to_error::Segment::Unknown => {}
        }
    }
    s
}

/// Put a table's `type` key first, recursively, so typetag reads the tag before the fields and
/// keeps the key path of errors inside plugin tables.
fn type_first(v: &mut toml::Value) {
    match v {
        toml::Value::Table(t) => {
            if let Some(ty) = t.remove("type") {
                let rest = std::mem::take(t);
                t.insert("type".into(), ty);
                t.extend(rest);
            }
            for (_, x) in t.iter_mut() {
                type_first(x);
            }
        }
        toml::Value::Array(a) => a.iter_mut().for_each(type_first),
        _ => {}
    }
}

impl LoadedScene {
    /// Read and check a scene file, applying `--set` overrides.
    pub fn from_file(path: &Path, overrides: &[Override]) -> Result<Self, SceneError> {
        let file = path.display().to_string();
        let at = |line, message| SceneError {
            file: file.clone(),
            line,
            key: String::new(),
            from_override: false,
            message,
        };
        let bytes = std::fs::read(path).map_err(|e| at(None, format!("cannot read the scene file: {e}")))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            // say where: an editor can jump to the line, `cmp`/`xxd` to the byte
            let offset = e.utf8_error().valid_up_to();
            let lines = LineIndex::of_bytes(e.as_bytes());
            at(
                Some(lines.line(offset)),
                format!(
                    "not valid UTF-8: byte {offset} (column {}, value 0x{:02x}) is not UTF-8 text; save the file as UTF-8",
                    lines.column(offset),
                    e.as_bytes()[offset]
                ),
            )
        })?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_str(&text, &file, dir, overrides)
    }

    /// Read and check scene text; `file` names it in messages.
    pub fn from_str(
        text: &str,
        file: &str,
        dir: PathBuf,
        overrides: &[Override],
    ) -> Result<Self, SceneError> {
        let err = |line, key: &str, from_override, message: String| SceneError {
            file: file.to_string(),
            line,
            key: key.to_string(),
            from_override,
            message,
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| LineIndex::new(text).line(s.start));
            err(line, "", false, messages::toml_syntax(e.message(), text, e.span()))
        })?;
        let source = SourceMap::new(text).map_err(|e| err(None, "", false, e.message().to_string()))?;
        let mut overridden = Vec::new();
        for o in overrides {
            let canonical = overrides::apply(&mut table, o).map_err(|m| err(None, &o.path, true, m))?;
            overridden.push(canonical);
        }
        let mut value = toml::Value::Table(table.clone());
        type_first(&mut value);
        let mut loaded = LoadedScene {
            file: file.to_string(),
            dir,
            scene: SceneFile {
                name: None,
                description: None,
                simulation: SimulationOptions::placeholder(),
                output: OutputOptions::default(),
                components: vec![],
                elements: vec![],
            },
            table,
            source,
            overridden,
        };
        loaded.scene = serde_path_to_error::deserialize(value).map_err(|e| {
            let key = serde_path(e.path());
            loaded.error(&key, messages::friendly(e.inner().message(), &key, &loaded.table))
        })?;
        loaded.validate()?;
        Ok(loaded)
    }

    /// An error located at `key`.
    pub fn error(&self, key: &str, message: impl Into<String>) -> SceneError {
        let from_override = self
            .overridden
            .iter()
            .any(|o| key == o || key.starts_with(&format!("{o}.")) || key.starts_with(&format!("{o}[")));
        SceneError {
            file: self.file.clone(),
            line: if from_override { None } else { self.source.line(key) },
            key: key.to_string(),
            from_override,
            message: message.into(),
        }
    }

    fn validate(&self) -> Result<(), SceneError> {
        let s = &self.scene.simulation;
        if s.duration.value().is_nan() || s.duration.value() <= 0.0 || !s.duration.value().is_finite() {
            return Err(self.error("simulation.duration", "must be positive and finite"));
        }
        if !(s.rtol > 0.0 && s.rtol < 0.1) {
            return Err(self
                .error("simulation.rtol", format!("{} is outside the useful range 0 < rtol < 0.1", s.rtol)));
        }
        for c in TolClass::ALL {
            if s.atol.of(c).is_nan() || s.atol.of(c) <= 0.0 {
                return Err(self.error(
                    &format!("simulation.atol.{}", serde_json::to_value(c).unwrap().as_str().unwrap_or("")),
                    "absolute tolerances must be positive",
                ));
            }
        }
        if let Some(h) = s.step
            && h.value() <= 0.0
        {
            return Err(self.error("simulation.step", "must be positive"));
        }
        if s.method == Method::Rk4 && s.step.is_none() {
            return Err(
                self.error("simulation.step", "method \"rk4\" needs a fixed `step`, e.g. step = \"1 us\"")
            );
        }
        if let (Some(lo), Some(hi)) = (s.min_step, s.max_step)
            && lo.value() >= hi.value()
        {
            return Err(self.error(
                "simulation.min_step",
                format!("min_step ({lo}) must be smaller than max_step ({hi})"),
            ));
        }
        for (key, h) in [("simulation.max_step", s.max_step), ("simulation.min_step", s.min_step)] {
            if let Some(h) = h
                && h.value() <= 0.0
            {
                return Err(self.error(key, "must be positive"));
            }
        }
        for (key, v) in [
            ("simulation.limits.length", s.limits.length.value()),
            ("simulation.limits.velocity", s.limits.velocity.value()),
            ("simulation.limits.angular_velocity", s.limits.angular_velocity.value()),
        ] {
            if v.is_nan() || v <= 0.0 {
                return Err(self.error(key, "blow-up limits must be positive"));
            }
        }
        if s.max_steps == 0 {
            return Err(self.error("simulation.max_steps", "must be at least 1"));
        }
        let o = &self.scene.output;
        if o.rate.value().is_nan() || o.rate.value() <= 0.0 || !o.rate.value().is_finite() {
            return Err(self.error("output.rate", "must be positive"));
        }
        if o.checkpoint.value().is_nan() || o.checkpoint.value() <= 0.0 {
            return Err(self
                .error("output.checkpoint", "the time between checkpoints must be positive, e.g. \"60 s\""));
        }
        if let Some(t0) = o.start
            && (t0.value() < 0.0 || t0.value() >= s.duration.value())
        {
            return Err(
                self.error("output.start", format!("must lie in [0, duration) = [0, {})", s.duration))
            );
        }
        if self.scene.components.is_empty() {
            return Err(self.error("", "the scene has no [[component]]: add at least one body"));
        }
        Ok(())
    }

    /// Build the model for time integration: expand components, bind element names.
    pub fn build(&self) -> Result<Model, SceneError> {
        self.build_for(BuildPurpose::Simulation, &[])
    }

    /// Build the model for static and linearised analyses (components substitute their
    /// quasi-static equivalents, see [`BuildPurpose`]).
    pub fn build_for_analysis(&self) -> Result<Model, SceneError> {
        self.build_for(BuildPurpose::Analysis, &[])
    }

    /// Build for `purpose`, starting the named flexible bodies at the given displacements.
    pub fn build_for(
        &self,
        purpose: BuildPurpose,
        flex_hints: &[(String, Vec<f64>)],
    ) -> Result<Model, SceneError> {
        let mut b = ModelBuilder::for_purpose(purpose);
        for (name, q) in flex_hints {
            b.hint_flex(name, q.clone());
        }
        self.build_into(&mut b)?;
        b.finish().map_err(|e| self.build_error(e))
    }

    /// Build for `purpose`, starting every flexible and rigid body of `other` (another build of
    /// this scene) that this build also has where `y` (a state of `other`) puts it: a run from
    /// the static equilibrium of the analysis build. Rigid bodies only the other build has (or
    /// only this one) are left alone.
    pub fn build_at(&self, purpose: BuildPurpose, other: &Model, y: &[f64]) -> Result<Model, SceneError> {
        let mut b = ModelBuilder::for_purpose(purpose);
        for (name, q) in other.flex_displacements(y) {
            b.hint_flex(&name, q);
        }
        for (name, p, q) in other.rigid_poses(y) {
            b.hint_rigid(&name, p, q);
        }
        self.build_into(&mut b)?;
        b.finish().map_err(|e| self.build_error(e))
    }

    /// Expand this scene's components and elements into a builder (for callers that add more).
    pub fn build_into(&self, b: &mut ModelBuilder) -> Result<(), SceneError> {
        for (i, c) in self.scene.components.iter().enumerate() {
            b.add_component(c.as_ref(), &format!("component[{i}]")).map_err(|e| self.build_error(e))?;
        }
        // A model owns its elements, so each build reads them afresh from the scene table
        // (after overrides); one loaded scene can build many models (sweeps).
        let listed = self.table.get("element").and_then(toml::Value::as_array).map_or(0, Vec::len);
        for i in 0..listed {
            b.set_origin(format!("element[{i}]"));
            b.add_element(self.listed_element(i)?);
        }
        for (i, c) in self.scene.components.iter().enumerate() {
            c.check_scene(&self.table).map_err(|e| self.build_error(e.within(&format!("component[{i}]"))))?;
        }
        Ok(())
    }

    /// The `i`-th `[[element]]` of the table, read afresh.
    fn listed_element(&self, i: usize) -> Result<Box<dyn ForceElement>, SceneError> {
        let key = format!("element[{i}]");
        let mut raw = self.table["element"][i].clone();
        type_first(&mut raw);
        serde_path_to_error::deserialize(raw).map_err(|err| {
            let inner = serde_path(err.path());
            let at = if inner.is_empty() { key.clone() } else { format!("{key}.{inner}") };
            self.error(&at, messages::friendly(err.inner().message(), &at, &self.table))
        })
    }

    fn build_error(&self, e: BuildError) -> SceneError {
        self.error(&e.path, e.message)
    }
}

impl SimulationOptions {
    fn placeholder() -> Self {
        SimulationOptions {
            duration: Time::si(1.0),
            method: Method::Dopri5,
            rtol: default_rtol(),
            atol: AbsTolerances::default(),
            step: None,
            max_step: None,
            min_step: None,
            limits: Limits::default(),
            initial_state: InitialState::AsGiven,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}
