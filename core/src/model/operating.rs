//! The quasi-static operating point a component reports to the front end (`raceway
//! quasistatic`, the Python package): the front end asks every component through
//! [`super::Component::operating_point`] and prints what comes back, so it names no bearing
//! type and no result key. A plugin documents its own JSON keys. The same holds for what a
//! component derives from a completed run ([`RunRecord`], [`super::Component::run_results`]).

use serde_json::Value;

/// The displacements of a system solution by node or rigid-body name
/// ([`OperatingRequest::solution`]).
pub type SolutionDisplacements<'a> = &'a dyn Fn(&str) -> Option<[f64; 5]>;

/// What the front end asks for.
pub struct OperatingRequest<'a> {
    /// Inner-ring (shaft) speed in rad/s given on the command line; it overrides the
    /// component's own operating speed.
    pub speed: Option<f64>,
    /// The traction-law variant (`--traction`): friction from the scene's traction law instead
    /// of a raceway-control hypothesis, where the component has one.
    pub traction: bool,
    /// The speed (rad/s) at t = 0 of a spinning node named as in the scene (`rotor.n3`), or
    /// `None` for a node that does not spin or does not exist. Asking may build the model.
    pub node_speed: &'a dyn Fn(&str) -> Option<f64>,
    /// At a system solution (`raceway static`): the displacement (u_x, u_y, u_z, θ_y, θ_z) there
    /// of a node named as in the scene (`rotor.n3`) or of a rigid body (`sleeve`: its centre of
    /// mass and small rotation from its scene pose); None for a name that is neither. `None`
    /// when the request is not at a system solution: each component solves its own operating
    /// point alone.
    pub solution: Option<SolutionDisplacements<'a>>,
}

impl OperatingRequest<'_> {
    /// The speed to use: the request's, else the component's own, else its node's, else 0.
    pub fn speed_for(&self, own: Option<f64>, node: Option<&str>) -> f64 {
        self.speed.or(own).or_else(|| node.and_then(|n| (self.node_speed)(n))).unwrap_or(0.0)
    }
}

/// A component's answer: a JSON object for `--json` (its keys are the plugin's, `name` among
/// them), the readable text the command prints without `--json`, and the characteristic
/// frequencies at this operating point that a spectrum should mark.
#[derive(Clone, Debug)]
pub struct OperatingReport {
    /// The component's name (what `--bearing NAME` selects).
    pub name: String,
    /// The `--json` object.
    pub json: Value,
    /// The readable table, lines ending in `\n`.
    pub text: String,
    /// Characteristic frequencies at this operating point (cage, element passes, ...).
    pub frequencies: Vec<Frequency>,
}

/// A characteristic frequency a component declares at its operating point, for the lines of a
/// spectrum (the run report marks those with `mark` and lists all).
#[derive(Clone, Debug, PartialEq)]
pub struct Frequency {
    /// Short label, `f_VC` (the report adds the component's name where there are several).
    pub label: String,
    /// Frequency (Hz).
    pub hz: f64,
    /// What it is and where it comes from, one sentence fragment.
    pub what: String,
    /// Whether a spectrum marks it by default.
    pub mark: bool,
}

/// A completed run's record as the front end hands it to [`super::Component::run_results`]:
/// the sample times and each recorded channel by its full name.
pub struct RunRecord<'a> {
    /// Sample times (s), equally spaced.
    pub time: &'a [f64],
    /// The samples of the channel of that full name (`left.inner_race.ball0.load`), `None` if it
    /// was not recorded.
    pub channel: &'a dyn Fn(&str) -> Option<Vec<f64>>,
}
