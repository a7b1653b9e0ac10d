//! Canvases far from the screen are left out of a draw, marked stale, and
//! drawn one a frame when they come near ([`crate::core::charts::near`]).

use crate::core::charts::canvases::{Canvas, Canvases};
use crate::core::charts::near::painted;
use crate::core::effects::{Draw, Effects};
use crate::core::model::Model;
use crate::core::msg::{ChartMsg, Msg};
use crate::core::update::tests::{answer, move_km, started};
use crate::core::update::update;

/// A phone's first screen: the load chart near, every other canvas far.
fn phone(m: &mut Model) {
    let near: Canvases = [Canvas::Steady(0)].into_iter().collect();
    let far = Canvas::all().filter(|c| *c != Canvas::Steady(0)).collect();
    update(m, Msg::Chart(ChartMsg::CanvasesSeen { near, far }));
}

/// A phone's page whose first answer is drawn (the frames after it too).
fn phone_after_first_answer() -> Model {
    let (mut m, first) = started();
    phone(&mut m);
    let fx = answer(&mut m, &first);
    frames(&mut m, fx, 40);
    m
}

/// What `d` paints on screen: what it asks for, less what it skips.
fn shown(d: &Draw) -> Canvases {
    painted(d).minus(d.skip)
}

/// Whether canvases are left for the next frames (the animation's frames aside).
fn left(m: &Model) -> bool {
    m.after_steady.any() || !m.near.due.is_empty()
}

/// Run animation frames until no canvas is left for them (at most `max`); what they
/// drew (`fx`'s first).
fn frames(m: &mut Model, fx: Effects, max: usize) -> Vec<Draw> {
    let (mut drawn, mut t) = (vec![fx.draw], 1000.0);
    for _ in 0..max {
        if !left(m) {
            break;
        }
        t += 16.0;
        drawn.push(update(m, Msg::Chart(ChartMsg::Frame(t))).draw);
    }
    assert!(!left(m), "the frames end");
    drawn
}

#[test]
fn a_phone_draws_only_the_load_chart_of_its_first_answer() {
    let (mut m, first) = started();
    phone(&mut m);
    let fx = answer(&mut m, &first);
    let drawn = frames(&mut m, fx, 40);
    let on_screen: Vec<Canvas> = drawn.iter().flat_map(|d| shown(d).iter()).collect();
    assert_eq!(on_screen, [Canvas::Steady(0)], "one canvas painted");
    // The steady redraw still completes (its last part carries the hooks and status).
    assert!(drawn.iter().any(|d| d.steady_part == Some(3)));
    assert_eq!((m.render_seq, m.curves_seq), (1, 1));
    let stale: Vec<Canvas> = m.near.stale.iter().collect();
    assert_eq!(
        stale.len(),
        crate::core::charts::canvases::COUNT - 1,
        "the rest is stale: {stale:?}"
    );
}

#[test]
fn stale_canvases_that_come_near_are_drawn_one_a_frame() {
    let mut m = phone_after_first_answer();
    // Scrolled down: the flow chart and the first two step charts come near.
    let near: Canvases = [Canvas::Steady(1), Canvas::Step(0), Canvas::Step(1)]
        .into_iter()
        .collect();
    let fx = update(
        &mut m,
        Msg::Chart(ChartMsg::CanvasesSeen {
            near,
            far: Canvases::NONE,
        }),
    );
    assert!(
        fx.frame && !fx.draw.any() && left(&m),
        "drawn at the next frames, not now"
    );
    let drawn = frames(&mut m, fx, 10);
    let revived: Vec<Canvas> = drawn.iter().filter_map(|d| d.revive).collect();
    assert_eq!(revived, near.iter().collect::<Vec<_>>());
    assert!(
        drawn.iter().all(|d| shown(d).iter().count() <= 1),
        "one a frame"
    );
    assert!(m.near.stale.and(near).is_empty(), "current again");
    // Coming near again draws nothing: they are current.
    update(
        &mut m,
        Msg::Chart(ChartMsg::CanvasesSeen {
            near: Canvases::NONE,
            far: near,
        }),
    );
    update(
        &mut m,
        Msg::Chart(ChartMsg::CanvasesSeen {
            near,
            far: Canvases::NONE,
        }),
    );
    assert!(!left(&m));
}

#[test]
fn a_drag_on_a_phone_redraws_only_the_near_steady_chart() {
    let mut m = phone_after_first_answer();
    m.now_ms += 5000.0;
    let req = move_km(&mut m, 1.5e5);
    let fx = answer(&mut m, &req);
    assert!(fx.draw.steady, "the steady redraw of the move");
    assert_eq!(
        shown(&fx.draw).iter().collect::<Vec<_>>(),
        [Canvas::Steady(0)]
    );
    assert_eq!(m.curves_seq, 2, "the move's answer is shown");
}

#[test]
fn a_canvas_that_leaves_before_its_frame_waits_until_it_is_back() {
    let mut m = phone_after_first_answer();
    let flow: Canvases = [Canvas::Steady(1)].into_iter().collect();
    update(
        &mut m,
        Msg::Chart(ChartMsg::CanvasesSeen {
            near: flow,
            far: Canvases::NONE,
        }),
    );
    update(
        &mut m,
        Msg::Chart(ChartMsg::CanvasesSeen {
            near: Canvases::NONE,
            far: flow,
        }),
    );
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(5000.0)));
    assert!(fx.draw.revive.is_none() && !left(&m));
    assert!(m.near.stale.contains(Canvas::Steady(1)), "still stale");
}

#[test]
fn printing_paints_every_stale_canvas_at_once() {
    let mut m = phone_after_first_answer();
    let fx = update(&mut m, Msg::Print);
    let d = fx.draw;
    assert!(d.steady && d.lab_frame && d.dynstiff && d.schematic && d.pressure);
    assert!(d.skip.is_empty());
    assert!(m.near.stale.is_empty());
}

#[test]
fn printing_paints_what_a_redraw_left_for_later_frames() {
    // A phone's first answer, printed before its frames have drawn the rest (the e2e
    // test of printing once found the schematic stale: it was drawn, far, a frame after
    // `beforeprint` had painted the stale canvases).
    let (mut m, first) = started();
    phone(&mut m);
    answer(&mut m, &first);
    assert!(m.after_steady.any(), "parts are left for the next frames");
    let d = update(&mut m, Msg::Print).draw;
    assert!(d.steady && d.lab_frame && d.dynstiff && d.schematic && d.pressure);
    assert!(d.skip.is_empty() && m.near.stale.is_empty());
    assert!(
        !left(&m),
        "nothing is left to be drawn far at a later frame"
    );
    assert_eq!(m.curves_seq, 1, "the same answer, drawn whole");
}

#[test]
fn until_the_observer_speaks_every_canvas_is_near() {
    let (mut m, first) = started();
    let fx = answer(&mut m, &first);
    let drawn = frames(&mut m, fx, 40);
    assert!(drawn.iter().all(|d| d.skip.is_empty()));
    assert!(m.near.stale.is_empty());
}
