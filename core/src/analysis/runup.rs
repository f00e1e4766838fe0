//! Run-up (or run-down) vibration diagrams: the amplitude of a response against the
//! instantaneous shaft speed of one run whose speed is a ramp (the paper's Fig. 10).
//!
//! The record is cut into consecutive windows, each [`RunUpOptions::revolutions`] shaft
//! revolutions long at the speed at its start; in each window the amplitude is half the
//! peak-to-peak value about the window (for an orbit, the largest distance from the window's mean
//! centre). A window of a few revolutions follows a slow ramp closely; with a fast ramp the peak
//! lags the steady critical speed, by an amount that shrinks as the ramp slows.

/// How [`run_up`] windows the record.
#[derive(Clone, Copy, Debug)]
pub struct RunUpOptions {
    /// Shaft revolutions per window (default 4).
    pub revolutions: f64,
}

impl Default for RunUpOptions {
    fn default() -> Self {
        RunUpOptions { revolutions: 4.0 }
    }
}

/// One window of a run-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunUpPoint {
    /// Mean time of the window (s).
    pub time: f64,
    /// Times of its first and last samples (s).
    pub span: (f64, f64),
    /// Mean shaft speed over the window (rad/s).
    pub speed: f64,
    /// Amplitude over the window (half peak-to-peak, or largest orbit radius).
    pub amplitude: f64,
}

/// The amplitude of `signals` (one signal: half peak-to-peak; two: the orbit radius about the
/// window's mean point) against the shaft speed `speed(t)` (rad/s), window by window.
/// Windows with fewer than 4 samples are merged into the next; the last partial window is kept
/// when it holds at least half a window.
///
/// # Panics
/// If `signals` is empty or holds more than two signals, or a signal's length differs from
/// `time`'s.
pub fn run_up(
    time: &[f64],
    signals: &[&[f64]],
    speed: impl Fn(f64) -> f64,
    opts: RunUpOptions,
) -> Vec<RunUpPoint> {
    assert!(!signals.is_empty() && signals.len() <= 2, "one signal, or two for an orbit");
    assert!(signals.iter().all(|s| s.len() == time.len()));
    let mut out = Vec::new();
    let mut start = 0;
    while start < time.len() {
        let t0 = time[start];
        let w = speed(t0).abs().max(1e-9);
        let length = opts.revolutions * 2.0 * std::f64::consts::PI / w;
        let mut end = start;
        while end < time.len() && (time[end] < t0 + length || end - start < 4) {
            end += 1;
        }
        let last = end == time.len();
        if last && time[end - 1] - t0 < 0.5 * length && !out.is_empty() {
            break;
        }
        let n = (end - start) as f64;
        let amplitude = if signals.len() == 1 {
            let s = &signals[0][start..end];
            let (lo, hi) =
                s.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
            0.5 * (hi - lo)
        } else {
            let (y, z) = (&signals[0][start..end], &signals[1][start..end]);
            let (my, mz) = (y.iter().sum::<f64>() / n, z.iter().sum::<f64>() / n);
            y.iter().zip(z).map(|(a, b)| (a - my).hypot(b - mz)).fold(0.0, f64::max)
        };
        let tm = time[start..end].iter().sum::<f64>() / n;
        let sm = time[start..end].iter().map(|&t| speed(t)).sum::<f64>() / n;
        out.push(RunUpPoint { time: tm, span: (t0, time[end - 1]), speed: sm, amplitude });
        start = end;
    }
    out
}

/// The window of largest amplitude, if any.
pub fn peak(points: &[RunUpPoint]) -> Option<RunUpPoint> {
    points
        .iter()
        .copied()
        .filter(|p| p.amplitude.is_finite())
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A slow run-up of a damped one-degree-of-freedom rotor through its critical: the
    /// steady unbalance response e r²/√((1 − r²)² + (2ζr)²) sampled at the instantaneous speed
    /// is recovered window by window (1 %), and the peak lies at the damped resonance
    /// r = 1/√(1 − 2ζ²) within one window.
    #[test]
    fn recovers_a_resonance_curve() {
        let (wn, zeta, e) = (2.0 * std::f64::consts::PI * 50.0, 0.05, 1e-5);
        let (w0, w1, dur) = (0.5 * wn, 1.5 * wn, 40.0);
        let speed = |t: f64| w0 + (w1 - w0) * t / dur;
        // phase of the rotation, the integral of the speed
        let angle = |t: f64| w0 * t + 0.5 * (w1 - w0) * t * t / dur;
        let steady = |w: f64| {
            let r = w / wn;
            e * r * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt()
        };
        let n = 400_000;
        let time: Vec<f64> = (0..n).map(|i| dur * i as f64 / n as f64).collect();
        let y: Vec<f64> = time.iter().map(|&t| steady(speed(t)) * angle(t).cos()).collect();
        let z: Vec<f64> = time.iter().map(|&t| steady(speed(t)) * angle(t).sin()).collect();
        let pts = run_up(&time, &[&y, &z], speed, RunUpOptions::default());
        assert!(pts.len() > 450, "{}", pts.len());
        // the window's largest amplitude lies between the steady ones over the speeds it spans
        // (0.5 %: the window's mean centre is off by the part of a revolution it does not hold)
        let within = |p: &RunUpPoint| {
            let (a, b) = (steady(speed(p.span.0)), steady(speed(p.span.1)));
            p.amplitude >= a.min(b) * 0.995 && p.amplitude <= a.max(b) * 1.005
        };
        for p in &pts {
            assert!(within(p), "{p:?} vs {}..{}", steady(speed(p.span.0)), steady(speed(p.span.1)));
        }
        let one = run_up(&time, &[&y], speed, RunUpOptions::default());
        assert!(one.iter().all(within));
        let top = peak(&pts).unwrap();
        let r_peak = 1.0 / (1.0 - 2.0 * zeta * zeta).sqrt();
        let dw = (w1 - w0) / pts.len() as f64;
        assert!((top.speed - r_peak * wn).abs() < 2.0 * dw, "{} vs {}", top.speed, r_peak * wn);
    }
}
