//! Canvases drawn only near the screen (issue 13). Each of the page's chart canvases
//! but the design map is watched by one `IntersectionObserver` (`wire.rs`) whose margin
//! is half a screen above and below the viewport. A draw that reaches a canvas outside
//! it paints nothing there: the canvas is marked stale (`data-stale` on it) and is
//! drawn, one canvas an animation frame, when it comes near. Everything else a draw
//! writes (texts, hooks, the status line) is written as before.
//!
//! Why: a canvas's drawing and its first hand-over to the compositor cost 80–126 ms a
//! canvas at 4× CPU, and on a phone nine of the page's eleven chart canvases lie more
//! than a screen below the first. Until the observer has spoken every canvas counts as
//! near, so nothing is left undrawn on its word alone.

use crate::effects::Draw;
use crate::ui::{CHARTS, STEP_CANVASES};

/// A canvas drawn only near the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Canvas {
    /// Steady chart `i` (an index into [`CHARTS`]).
    Steady(usize),
    /// Step chart `i` (an index into [`aeropad_charts::StepKind::ALL`]).
    Step(usize),
    /// The dynamic stiffness chart.
    Dynstiff,
    /// The schematic.
    Schematic,
    /// The pressure map.
    Pressure,
}

/// How many canvases are drawn only near the screen.
pub const COUNT: usize = CHARTS.len() + STEP_CANVASES.len() + 3;

impl Canvas {
    /// Every such canvas, in page order of their bits.
    pub fn all() -> impl Iterator<Item = Canvas> {
        (0..COUNT).map(Canvas::from_bit)
    }

    /// The canvas's element id.
    pub fn id(self) -> &'static str {
        match self {
            Canvas::Steady(i) => CHARTS[i].1,
            Canvas::Step(i) => STEP_CANVASES[i],
            Canvas::Dynstiff => "chart-dynstiff",
            Canvas::Schematic => "schematic",
            Canvas::Pressure => "chart-pressure",
        }
    }

    fn bit(self) -> usize {
        let (steady, steps) = (CHARTS.len(), STEP_CANVASES.len());
        match self {
            Canvas::Steady(i) => i,
            Canvas::Step(i) => steady + i,
            Canvas::Dynstiff => steady + steps,
            Canvas::Schematic => steady + steps + 1,
            Canvas::Pressure => steady + steps + 2,
        }
    }

    fn from_bit(bit: usize) -> Canvas {
        let (steady, steps) = (CHARTS.len(), STEP_CANVASES.len());
        match bit {
            b if b < steady => Canvas::Steady(b),
            b if b < steady + steps => Canvas::Step(b - steady),
            b if b == steady + steps => Canvas::Dynstiff,
            b if b == steady + steps + 1 => Canvas::Schematic,
            _ => Canvas::Pressure,
        }
    }
}

/// A set of [`Canvas`]es.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Canvases(u16);

impl Canvases {
    /// The empty set.
    pub const NONE: Canvases = Canvases(0);

    /// Whether `c` is in the set.
    pub fn contains(self, c: Canvas) -> bool {
        self.0 & (1 << c.bit()) != 0
    }

    /// Put `c` in.
    pub fn insert(&mut self, c: Canvas) {
        self.0 |= 1 << c.bit();
    }

    /// Take `c` out.
    pub fn remove(&mut self, c: Canvas) {
        self.0 &= !(1 << c.bit());
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The canvases of both sets.
    pub fn union(self, other: Canvases) -> Canvases {
        Canvases(self.0 | other.0)
    }

    /// The canvases of this set that are not in `other`.
    pub fn minus(self, other: Canvases) -> Canvases {
        Canvases(self.0 & !other.0)
    }

    /// The canvases in both sets.
    pub fn and(self, other: Canvases) -> Canvases {
        Canvases(self.0 & other.0)
    }

    /// The canvases of the set, in bit order.
    pub fn iter(self) -> impl Iterator<Item = Canvas> {
        Canvas::all().filter(move |c| self.contains(*c))
    }
}

impl FromIterator<Canvas> for Canvases {
    fn from_iter<I: IntoIterator<Item = Canvas>>(iter: I) -> Self {
        let mut set = Canvases::NONE;
        for c in iter {
            set.insert(c);
        }
        set
    }
}

/// What the page knows of its canvases' nearness.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Nearness {
    /// Canvases the observer last reported more than half a screen away.
    pub far: Canvases,
    /// Canvases a draw left out because they were far: they show an older state.
    pub stale: Canvases,
    /// Stale canvases that have come near, to be drawn one an animation frame.
    pub due: Canvases,
}

/// The canvases `d` paints.
pub fn painted(d: &Draw) -> Canvases {
    let steady = (0..CHARTS.len()).filter(|i| d.steady || d.steady_part == Some(*i));
    let steps = (0..STEP_CANVASES.len()).filter(|i| d.lab_frame || d.lab_part == Some(*i));
    let mut set: Canvases = steady
        .map(Canvas::Steady)
        .chain(steps.map(Canvas::Step))
        .collect();
    for (on, c) in [
        (d.dynstiff, Canvas::Dynstiff),
        (d.schematic, Canvas::Schematic),
        (d.pressure, Canvas::Pressure),
    ] {
        if on {
            set.insert(c);
        }
    }
    if let Some(c) = d.revive {
        set.insert(c);
    }
    set
}

/// Leave the far canvases out of `d` (`d.skip`; none when `printing`); they become
/// stale, and the ones it paints are current again.
pub fn defer_far(n: &mut Nearness, d: &mut Draw, printing: bool) {
    let painted = painted(d);
    d.skip = if printing {
        Canvases::NONE
    } else {
        painted.and(n.far)
    };
    n.stale = n.stale.minus(painted).union(d.skip);
    n.due = n.due.minus(painted);
}

/// The observer reported `near` and `far` (the canvases whose nearness changed): the
/// stale ones that came near are due. Returns whether one is due.
pub fn seen(n: &mut Nearness, near: Canvases, far: Canvases) -> bool {
    n.far = n.far.minus(near).union(far);
    n.due = n.due.union(n.stale.and(near)).minus(n.far);
    !n.due.is_empty()
}

/// The next due canvas that is still near, taken out of the due ones.
pub fn next_due(n: &mut Nearness) -> Option<Canvas> {
    n.due = n.due.minus(n.far);
    let c = n.due.iter().next()?;
    n.due.remove(c);
    Some(c)
}

/// Printing: every stale canvas is painted now, and every canvas a redraw left for the
/// next frames (`pending`, emptied: the page prints as it is laid out at `beforeprint`,
/// and a part drawn at a later frame would be drawn far, so stale again).
pub fn print_all(n: &Nearness, pending: &mut Draw) -> Draw {
    let left = std::mem::take(pending);
    let mut d = Draw::default();
    for c in n.stale.union(painted(&left)).iter() {
        match c {
            Canvas::Steady(_) => d.steady = true,
            Canvas::Step(_) => d.lab_frame = true,
            Canvas::Dynstiff => d.dynstiff = true,
            Canvas::Schematic => d.schematic = true,
            Canvas::Pressure => d.pressure = true,
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_canvas_has_its_own_bit_and_id() {
        let all: Vec<Canvas> = Canvas::all().collect();
        assert_eq!(all.len(), COUNT);
        for (bit, c) in all.iter().enumerate() {
            assert_eq!(c.bit(), bit);
            assert_eq!(Canvas::from_bit(bit), *c);
        }
        let mut ids: Vec<&str> = all.iter().map(|c| c.id()).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), COUNT, "one element a canvas");
    }

    #[test]
    fn a_far_canvas_is_left_out_and_stale_until_it_comes_near() {
        let mut n = Nearness::default();
        assert!(!seen(
            &mut n,
            Canvases::NONE,
            [Canvas::Steady(2)].into_iter().collect()
        ));
        let mut d = Draw {
            steady: true,
            ..Draw::default()
        };
        defer_far(&mut n, &mut d, false);
        assert_eq!(d.skip.iter().collect::<Vec<_>>(), [Canvas::Steady(2)]);
        assert!(n.stale.contains(Canvas::Steady(2)));
        assert!(n.due.is_empty());
        // Near again: due, and painted again it is current.
        assert!(seen(
            &mut n,
            [Canvas::Steady(2)].into_iter().collect(),
            Canvases::NONE
        ));
        assert!(n.due.contains(Canvas::Steady(2)));
        let mut d = Draw {
            revive: Some(Canvas::Steady(2)),
            ..Draw::default()
        };
        defer_far(&mut n, &mut d, false);
        assert!(d.skip.is_empty());
        assert!(n.stale.is_empty() && n.due.is_empty());
    }

    #[test]
    fn a_near_canvas_that_is_not_stale_is_not_due() {
        let mut n = Nearness::default();
        let pressure: Canvases = [Canvas::Pressure].into_iter().collect();
        seen(&mut n, Canvases::NONE, pressure);
        assert!(
            !seen(&mut n, pressure, Canvases::NONE),
            "nothing was left out"
        );
    }
}
