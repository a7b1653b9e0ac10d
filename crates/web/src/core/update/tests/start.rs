//! The page's start. Its first curves come with their lab, in one answer; the
//! load chart is drawn at the next frame after that answer's task, each of the other
//! three at one of the frames after.

use crate::core::msg::{ChartMsg, Msg};
use crate::core::update::tests::{answer, move_km, started};
use crate::core::update::update;

#[test]
fn the_page_asks_for_its_first_curves_and_their_lab_at_once() {
    // One answer, one redraw of the four charts, at the start; a move's curves come
    // alone and their lab follows at the pause (a_drag_holds_back_…).
    let (mut m, first) = started();
    assert!(first.lab.is_some(), "the first request has the lab");
    let fx = answer(&mut m, &first);
    assert!(fx.frame && m.after_steady.steady_part == Some(0) && m.lab.is_some());
    assert_eq!(fx.solves().count(), 0, "no second request for the lab");
    assert!(!m.busy());
    m.now_ms += 5000.0;
    let req = move_km(&mut m, 1.5e5);
    assert!(req.lab.is_none(), "a move's curves come alone");
}

#[test]
fn the_first_answer_draws_one_chart_a_frame_from_the_next() {
    // The answer's task decodes it and renders the lab panel and the descriptions; the
    // load chart comes at the next frame, which paints it (a 173 ms task at 4× CPU was
    // both, in a trace of the load).
    let (mut m, first) = started();
    let fx = answer(&mut m, &first);
    assert!(fx.draw.steady_part.is_none() && !fx.draw.steady && fx.frame);
    for chart in 0..4 {
        let fx = update(
            &mut m,
            Msg::Chart(ChartMsg::Frame(16.0 * (chart + 1) as f64)),
        );
        assert_eq!(fx.draw.steady_part, Some(chart), "frame {chart}");
        assert!(!fx.draw.steady);
    }
    assert_eq!(
        (m.render_seq, m.curves_seq),
        (1, 1),
        "one redraw, in four parts"
    );
    // A later answer draws the four at once.
    m.now_ms += 5000.0;
    let req = move_km(&mut m, 1.5e5);
    let fx = answer(&mut m, &req);
    assert!(fx.draw.steady && fx.draw.steady_part.is_none());
}

#[test]
fn a_full_redraw_before_the_rest_of_the_first_answer_drops_the_rest() {
    let (mut m, first) = started();
    answer(&mut m, &first);
    // A hover before the next frame: that frame draws all four, and not the rest again.
    let hover = Msg::Chart(ChartMsg::Pointer {
        chart: 0,
        x: 1.0,
        y: 1.0,
    });
    update(&mut m, hover);
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(16.0)));
    assert!(fx.draw.steady);
    for k in 2..8 {
        let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(16.0 * f64::from(k))));
        assert_eq!(fx.draw.steady_part, None, "the rest is not drawn again");
    }
}
