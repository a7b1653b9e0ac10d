//! The teaching lab's pure logic: the operating-point panel's texts (eq-24 terms, the
//! sign of D, stability, the critical mass and the one plain sentence of what is
//! happening), the infinite-stiffness status line, and the step animation's clock.
//! No DOM: tested natively; the shell's lab panel shows the texts.

use crate::core::fmt::sig;
use aeropad_model::dynamics::{CriticalMass, Outcome, Sample, Stability};
use aeropad_model::params::Params;
use aeropad_model::steady::{CurvePoint, Zone};
use aeropad_worker::protocol::TuneTarget;

/// A positive k above this many times the passive pad's |−∂F/∂h| counts as
/// quasi-static infinite stiffness in the sentence (a negative k is overcompensation,
/// however large).
pub const INFINITE_FACTOR: f64 = 20.0;

/// A stiffness \[N/m\] in N/µm, with ∞ at folds.
pub fn n_per_um(k: f64) -> String {
    format!("{} N/µm", sig(k * 1e-6, 4))
}

/// The denominator D of eq 24 with its sign spelled out.
pub fn denominator_text(d: f64) -> String {
    let sign = if d > 0.0 {
        "positive"
    } else if d < 0.0 {
        "negative: the S-bend (overcompensation)"
    } else {
        "zero: a fold"
    };
    format!("{} ({sign})", sig(d, 3))
}

/// "stable at M = 0.5 kg" / "unstable at M = 0.5 kg".
pub fn stability_text(s: &Stability) -> String {
    format!(
        "{} at M = {} kg",
        if s.stable { "stable" } else { "unstable" },
        sig(s.mass_kg, 3)
    )
}

/// The critical mass as a number with its meaning, or the scan's note.
pub fn critical_text(c: &CriticalMass) -> String {
    match *c {
        CriticalMass::Crossing {
            mass_kg,
            frequency_hz,
            stable_below,
        } => format!(
            "{} kg ({} above it; oscillation at {} Hz)",
            sig(mass_kg, 4),
            if stable_below { "unstable" } else { "stable" },
            sig(frequency_hz, 3)
        ),
        _ => c.note(),
    }
}

/// One plain sentence of what happens at the operating point `p` (instability first).
pub fn sentence(p: &CurvePoint, stability: Option<&Stability>) -> String {
    if let Some(s) = stability.filter(|s| !s.stable) {
        return format!(
            "Unstable at M = {} kg: the slightest disturbance grows into an oscillation of the pad.",
            sig(s.mass_kg, 3)
        );
    }
    match p.zone {
        Zone::Bypass => "By-pass: the valve acts as a fixed restrictor.".into(),
        Zone::Saturation => {
            "Saturation: the nozzle is wide open; the pad behaves like a passive pad.".into()
        }
        Zone::Passive => {
            "Passive pad: no valve, the orifices are fed straight from the supply.".into()
        }
        Zone::Regulation => {
            if p.fold || !p.stiffness.is_finite() {
                "Quasi-static infinite stiffness: the gap hardly moves with load.".into()
            } else if p.stiffness < 0.0 {
                "The valve overcompensates: adding load lifts the pad.".into()
            } else if p.stiffness > INFINITE_FACTOR * p.k_passive.abs() {
                "Quasi-static infinite stiffness: the gap hardly moves with load.".into()
            } else if p.stiffness > p.k_passive {
                "The valve compensates: the pad is stiffer than it would be without the valve."
                    .into()
            } else {
                "The valve regulates, but the pad is softer than it would be without the valve."
                    .into()
            }
        }
    }
}

/// The status line after the infinite-stiffness tuning set `target` to `value` (SI),
/// just past `threshold` (where the S-bend vanishes), in `p`.
pub fn tune_done(target: TuneTarget, value: f64, threshold: f64, p: &Params) -> String {
    match target {
        TuneTarget::Km => format!(
            "k_m set to {} N/m: the S-bend just vanishes at {} N/m for x_n = {} µm (quasi-static infinite stiffness).",
            sig(value, 4),
            sig(threshold, 4),
            sig(p.xn * 1e6, 4)
        ),
        TuneTarget::Xn => format!(
            "x_n set to {} µm: the S-bend just vanishes at {} µm for k_m = {} N/m (quasi-static infinite stiffness).",
            sig(value * 1e6, 4),
            sig(threshold * 1e6, 4),
            sig(p.km, 4)
        ),
    }
}

/// How a step response ended, in words.
pub fn outcome_text(o: &Outcome) -> String {
    match *o {
        Outcome::Settled => "settled at a new equilibrium".into(),
        Outcome::TimeUp => "still moving at the end of the run".into(),
        Outcome::Touchdown { t } => format!("touchdown at t = {} ms", sig(t * 1e3, 3)),
        Outcome::LiftOff { t } => format!("lift-off at t = {} ms", sig(t * 1e3, 3)),
    }
}

/// The sample at time `t` \[s\] (the last one at or before it; the first before the run).
pub fn sample_at(samples: &[Sample], t: f64) -> Option<&Sample> {
    let i = samples.partition_point(|s| s.t <= t);
    samples.get(i.saturating_sub(1))
}

/// `f` of the run at time `t` \[s\], linearly interpolated between samples (clamped to
/// the run), as the step charts draw it.
pub fn value_at(samples: &[Sample], t: f64, f: impl Fn(&Sample) -> f64) -> Option<f64> {
    let i = samples.partition_point(|s| s.t <= t);
    let (a, b) = match (
        i.checked_sub(1).and_then(|j| samples.get(j)),
        samples.get(i),
    ) {
        (Some(a), Some(b)) if b.t > a.t => (a, b),
        (Some(a), _) => return Some(f(a)),
        (None, b) => return b.map(&f),
    };
    let w = (t - a.t) / (b.t - a.t);
    Some(f(a) + w * (f(b) - f(a)))
}

/// What the step animation is doing (`data-step-state`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Play {
    /// The clock runs.
    Playing,
    /// Stopped by the user.
    Paused,
    /// The clock reached the end of the run.
    Ended,
}

impl Play {
    /// The attribute value: `playing`, `paused`, `ended`.
    pub fn as_str(self) -> &'static str {
        match self {
            Play::Playing => "playing",
            Play::Paused => "paused",
            Play::Ended => "ended",
        }
    }
}

/// The animation clock of the step-force lab: simulated time \[s\] advancing at
/// `speed` simulated seconds per real second, up to `end_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// State.
    pub play: Play,
    /// Simulated time since the step \[s\].
    pub t_s: f64,
    /// End of the run \[s\].
    pub end_s: f64,
    /// Slow-motion factor (e.g. 1/200).
    pub speed: f64,
}

impl Clock {
    /// A clock at t = 0 of a run ending at `end_s`, playing.
    pub fn start(end_s: f64, speed: f64) -> Self {
        Clock {
            play: Play::Playing,
            t_s: 0.0,
            end_s: end_s.max(0.0),
            speed,
        }
    }

    /// Advance by `real_ms` of wall-clock time (only while playing).
    pub fn advance(&mut self, real_ms: f64) {
        if self.play != Play::Playing || !(real_ms.is_finite() && real_ms > 0.0) {
            return;
        }
        // A frame after a long pause (hidden tab) counts as at most 100 ms.
        self.t_s += real_ms.min(100.0) * 1e-3 * self.speed;
        if self.t_s >= self.end_s {
            self.t_s = self.end_s;
            self.play = Play::Ended;
        }
    }

    /// Play (from the start again if it had ended).
    pub fn play(&mut self) {
        if self.play == Play::Ended {
            self.t_s = 0.0;
        }
        self.play = Play::Playing;
    }

    /// Pause (an ended run stays ended).
    pub fn pause(&mut self) {
        if self.play == Play::Playing {
            self.play = Play::Paused;
        }
    }

    /// Back to t = 0, playing.
    pub fn restart(&mut self) {
        self.t_s = 0.0;
        self.play = Play::Playing;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::dynamics::stability_at;
    use aeropad_model::dynamics::MassScan;
    use aeropad_model::presets::preset;
    use aeropad_model::steady::point_at_load;

    #[test]
    fn the_clock_plays_pauses_and_ends() {
        let mut c = Clock::start(0.06, 0.005);
        c.advance(1000.0); // capped at 100 ms real = 0.5 ms simulated
        assert!((c.t_s - 0.0005).abs() < 1e-12);
        c.pause();
        c.advance(50.0);
        assert!((c.t_s - 0.0005).abs() < 1e-12);
        c.play();
        for _ in 0..200 {
            c.advance(100.0);
        }
        assert_eq!(c.play, Play::Ended);
        assert_eq!(c.t_s, 0.06);
        c.pause();
        assert_eq!(c.play.as_str(), "ended");
        c.play();
        assert_eq!((c.play, c.t_s), (Play::Playing, 0.0));
        c.advance(f64::NAN);
        assert_eq!(c.t_s, 0.0);
    }

    #[test]
    fn fig11_at_120_n_overcompensates() {
        let fig = preset("fig11").expect("fig11");
        let p = point_at_load(&fig.params, 120.0).expect("120 N is carried");
        let s = stability_at(&fig.params, &p, &MassScan::default()).expect("stability");
        assert!(p.stiffness < 0.0);
        assert_eq!(
            sentence(&p, Some(&s)),
            "The valve overcompensates: adding load lifts the pad."
        );
        assert!(denominator_text(p.denominator).contains("negative"));
        let unstable = Stability {
            stable: false,
            ..s.clone()
        };
        assert!(sentence(&p, Some(&unstable)).starts_with("Unstable at M = "));
        assert!(stability_text(&s).starts_with("stable at M = "));
    }

    #[test]
    fn zones_have_their_sentences() {
        let fig = preset("fig11").expect("fig11");
        let mut p = point_at_load(&fig.params, 120.0).expect("a point");
        p.zone = Zone::Bypass;
        assert!(sentence(&p, None).starts_with("By-pass"));
        p.zone = Zone::Saturation;
        assert!(sentence(&p, None).starts_with("Saturation"));
        p.zone = Zone::Regulation;
        p.stiffness = f64::INFINITY;
        assert!(sentence(&p, None).starts_with("Quasi-static infinite stiffness"));
        p.stiffness = 2.0 * p.k_passive.abs();
        assert!(sentence(&p, None).starts_with("The valve compensates"));
        p.stiffness = 50.0 * p.k_passive.abs();
        assert!(sentence(&p, None).starts_with("Quasi-static infinite stiffness"));
        p.stiffness = -50.0 * p.k_passive.abs();
        assert!(sentence(&p, None).starts_with("The valve overcompensates"));
    }

    #[test]
    fn samples_are_found_by_time() {
        let s = |t: f64| Sample {
            t,
            h: t,
            v: 0.0,
            p1: 0.0,
            p0: 0.0,
            p2: 0.0,
            x: 0.0,
            flow: 0.0,
            load: 0.0,
            f_ext: 0.0,
        };
        let run = [s(0.0), s(1.0), s(2.0)];
        assert_eq!(sample_at(&run, -1.0).map(|s| s.t), Some(0.0));
        assert_eq!(sample_at(&run, 1.5).map(|s| s.t), Some(1.0));
        assert_eq!(sample_at(&run, 9.0).map(|s| s.t), Some(2.0));
        assert!(sample_at(&[], 1.0).is_none());
        assert_eq!(value_at(&run, 1.25, |s| s.h), Some(1.25));
        assert_eq!(value_at(&run, -1.0, |s| s.h), Some(0.0));
        assert_eq!(value_at(&run, 5.0, |s| s.h), Some(2.0));
        assert_eq!(value_at(&[], 5.0, |s| s.h), None);
        let text = tune_done(TuneTarget::Km, 259_184.0, 258_925.0, &Params::default());
        assert!(
            text.starts_with("k_m set to 259200 N/m: the S-bend just vanishes at 258900 N/m"),
            "{text}"
        );
    }
}
