//! Canvases drawn only near the screen. Each of the page's chart canvases
//! but the design map is watched by one `IntersectionObserver` (`shell::wire`) whose margin
//! is half a screen above and below the viewport. A draw that reaches a canvas outside
//! it paints nothing there: the canvas is marked stale (`data-stale` on it) and is
//! drawn, one canvas an animation frame, when it comes near. Everything else a draw
//! writes (texts, hooks, the status line) is written as before.
//!
//! Why: a canvas's drawing and its first hand-over to the compositor cost 80–126 ms a
//! canvas at 4× CPU, and on a phone nine of the page's eleven chart canvases lie more
//! than a screen below the first. Until the observer has spoken every canvas counts as
//! near, so nothing is left undrawn on its word alone.

use crate::core::charts::canvases::{Canvas, Canvases, CHARTS, STEP_CANVASES};
use crate::core::effects::Draw;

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
