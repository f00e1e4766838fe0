//! What the recorder can write: a named, unit-carrying channel and where its value comes from.

/// Where a recorded channel's value comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChannelSource {
    /// A state entry.
    State(usize),
    /// Spin angle (rad) of a speed profile.
    SpinAngle(usize),
    /// Spin speed (rad/s) of a speed profile.
    SpinSpeed(usize),
    /// Signal `k` of element `e`.
    Element(usize, usize),
}

/// A channel the recorder can write.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// Dotted name, e.g. `disk.position.y` or `shaft_spring.force.y`.
    pub name: String,
    /// SI unit.
    pub unit: String,
    /// Where the value comes from.
    pub source: ChannelSource,
}
