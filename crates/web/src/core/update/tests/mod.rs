//! `update` without a browser: each test sends messages and checks the effects a
//! page would apply, and the worker's answers come from the real worker code.

mod drag;
mod near;
mod preview;
mod start;

use crate::core::effects::{Effects, Render};
use crate::core::model::Model;
use crate::core::msg::{ChartMsg, LabMsg, Loss, Msg, ParamMsg, WorkerMsg};
use crate::core::state::PageState;
use crate::core::update::update;
use crate::core::update::url::{URL_INTERVAL_MS, URL_MAX_WAIT_MS, URL_QUIET_MS};
use crate::core::worker::schedule::Watchdog;
use aeropad_model::params::KEYS;
use aeropad_worker::protocol::{FromWorker, SolveRequest, ToWorker, PROTOCOL_VERSION};
use aeropad_worker::{handle, Config};

pub(crate) fn key_index(name: &str) -> usize {
    KEYS.iter().position(|k| k.key == name).unwrap()
}

/// A page whose worker has started and said `Ready`, with the first request posted.
pub(crate) fn started() -> (Model, SolveRequest) {
    let mut m = Model::new(PageState::default(), false, Watchdog::default());
    m.now_ms = 1000.0;
    let fx = update(&mut m, Msg::Start);
    assert_eq!(fx.spawn_worker, Some(1), "the first worker is number 1");
    assert!(fx.post.is_empty(), "nothing is posted before Ready");
    let fx = ready(&mut m);
    let req = only_solve(&fx);
    (m, req)
}

fn ready(m: &mut Model) -> Effects {
    let msg = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    from_worker(m, msg)
}

/// `msg` from the page's current worker, delivered to the page.
pub(crate) fn from_worker(m: &mut Model, msg: FromWorker) -> Effects {
    let gen = m.worker_gen;
    update(
        m,
        Msg::Worker(WorkerMsg::Message {
            gen,
            msg: Box::new(msg),
        }),
    )
}

/// Move the k_m slider to `value`: the request it posts.
pub(crate) fn move_km(m: &mut Model, value: f64) -> SolveRequest {
    let key = key_index("km");
    only_solve(&update(m, Msg::Param(ParamMsg::Range { key, value })))
}

pub(crate) fn only_solve(fx: &Effects) -> SolveRequest {
    let solves: Vec<_> = fx.solves().cloned().collect();
    assert_eq!(solves.len(), 1, "one request posted: {fx:?}");
    solves[0].clone()
}

/// The worker's real answer to `req` (from worker `gen`).
fn answer_from(gen: u32, req: &SolveRequest) -> Msg {
    let clock = || 0.0;
    let msg = handle(&ToWorker::Solve(req.clone()), Config::default(), &clock).unwrap();
    Msg::Worker(WorkerMsg::Message {
        gen,
        msg: Box::new(msg),
    })
}

/// Answer every request the page posts until it is idle.
fn settle(m: &mut Model, req: &SolveRequest) {
    let mut fx = answer(m, req);
    loop {
        let Some(next) = fx.solves().next().cloned() else {
            break;
        };
        fx = answer(m, &next);
    }
    assert!(!m.busy());
}

/// The current worker answers `req`.
pub(crate) fn answer(m: &mut Model, req: &SolveRequest) -> Effects {
    let msg = answer_from(m.worker_gen, req);
    update(m, msg)
}

/// A started page whose first answers have arrived (the worker is idle again) and whose
/// address bar has been quiet for a while.
fn idle_after_start() -> (Model, SolveRequest) {
    let (mut m, first) = started();
    settle(&mut m, &first);
    m.now_ms += 10.0 * URL_INTERVAL_MS;
    (m, first)
}

#[test]
fn slider_move_posts_a_request_and_writes_the_url() {
    let (mut m, first) = idle_after_start();
    let km = key_index("km");
    let value = KEYS[km].default_display() * 1.5;
    let fx = update(&mut m, Msg::Param(ParamMsg::Range { key: km, value }));
    let req = only_solve(&fx);
    assert!(req.id > first.id);
    assert!((req.params.km - m.state.params.km).abs() == 0.0);
    let query = fx.write_url.expect("the URL is written");
    assert!(query.contains("km="), "{query}");
    assert!(fx.render.contains(&Render::Busy));
    // A second move inside the URL interval: a request, and a timer instead of a write.
    m.now_ms += 1.0;
    let fx = update(
        &mut m,
        Msg::Param(ParamMsg::Range {
            key: km,
            value: value * 1.1,
        }),
    );
    assert!(fx.write_url.is_none());
    assert!(fx.timers.iter().any(|(_, msg)| *msg == Msg::UrlDue));
    assert!(fx.post.is_empty(), "one in flight: the newer request waits");
    assert!(m.scheduler.has_pending());
}

#[test]
fn a_drag_writes_the_address_bar_once_when_it_pauses() {
    let (mut m, _) = idle_after_start();
    let km = key_index("km");
    let start = KEYS[km].default_display();
    let (mut writes, mut timers) = (0, 0);
    // One second of moves at 60 per second: the first one is written at once.
    for i in 0..60 {
        let fx = update(
            &mut m,
            Msg::Param(ParamMsg::Range {
                key: km,
                value: start * (1.0 + 0.01 * i as f64),
            }),
        );
        writes += usize::from(fx.write_url.is_some());
        timers += fx
            .timers
            .iter()
            .filter(|(_, msg)| *msg == Msg::UrlDue)
            .count();
        m.now_ms += 1000.0 / 60.0;
    }
    assert_eq!(writes, 1, "only the drag's first move is written");
    assert_eq!(timers, 1, "one timer waits for the pause");
    // The timer fires during the drag's pause, after the last move.
    let last_move = m.now_ms - 1000.0 / 60.0;
    m.now_ms = last_move + URL_QUIET_MS - 100.0;
    let fx = update(&mut m, Msg::UrlDue);
    assert!(fx.write_url.is_none(), "not still yet");
    let rearmed: Vec<_> = fx
        .timers
        .iter()
        .filter(|(_, msg)| *msg == Msg::UrlDue)
        .collect();
    assert_eq!(rearmed.len(), 1);
    m.now_ms += rearmed[0].0;
    let fx = update(&mut m, Msg::UrlDue);
    let query = fx
        .write_url
        .expect("the last state is written once the drag pauses");
    assert_eq!(query, m.state.to_query());
}

#[test]
fn a_drag_that_never_pauses_still_reaches_the_address_bar() {
    let (mut m, _) = idle_after_start();
    let km = key_index("km");
    let start = KEYS[km].default_display();
    let drag_start = m.now_ms;
    let mut i = 0.0;
    let mut move_km = |m: &mut Model| {
        i += 1.0;
        let value = start * (1.0 + 0.001 * i);
        update(m, Msg::Param(ParamMsg::Range { key: km, value }))
    };
    assert!(move_km(&mut m).write_url.is_some());
    while m.now_ms < drag_start + URL_MAX_WAIT_MS {
        m.now_ms += 1000.0 / 60.0;
        assert!(move_km(&mut m).write_url.is_none());
    }
    // The timer fires mid-drag, 1 ms after a move: the burst has held the bar long enough.
    m.now_ms += 1.0;
    let fx = update(&mut m, Msg::UrlDue);
    assert_eq!(fx.write_url, Some(m.state.to_query()));
}

#[test]
fn an_answer_that_is_not_the_newest_is_ignored() {
    let (mut m, first) = started();
    let km = key_index("km");
    let value = KEYS[km].default_display() * 1.5;
    // A newer request while the first is in flight.
    update(&mut m, Msg::Param(ParamMsg::Range { key: km, value }));
    let fx = answer(&mut m, &first);
    assert!(m.scene.is_none(), "the stale answer is not drawn");
    assert!(!fx.draw.steady);
    assert_eq!(m.curves_seq, 0);
    // The pending (newest) request goes out instead, and its answer is drawn.
    let newest = only_solve(&fx);
    let fx = answer(&mut m, &newest);
    assert_eq!(
        (fx.draw.steady, m.after_steady.steady_part),
        (false, Some(0)),
        "the page's first answer: its load chart at the next frame"
    );
    assert_eq!(m.curves_seq, 1);
    assert_eq!(m.scene.as_ref().unwrap().series.len(), 1);
}

#[test]
fn a_lost_worker_is_restarted_and_the_newest_request_resent() {
    let (mut m, first) = started();
    let fx = update(
        &mut m,
        Msg::Worker(WorkerMsg::Failed {
            gen: 1,
            loss: Loss::Error("trap".into()),
        }),
    );
    assert!(fx.terminate_worker);
    assert_eq!(fx.spawn_worker, Some(2));
    assert!(fx.render.contains(&Render::WorkerGen(2)));
    assert!(fx.post.is_empty(), "the new worker must say Ready first");
    // The old worker's late answer is ignored.
    let late = update(&mut m, answer_from(1, &first));
    assert_eq!(late, Effects::default());
    let resent = only_solve(&ready(&mut m));
    assert_eq!(resent.id, first.id, "the newest request keeps its id");
    let fx = answer(&mut m, &resent);
    assert_eq!(
        (fx.draw.steady, m.after_steady.steady_part),
        (false, Some(0)),
        "the page's first answer: its load chart at the next frame"
    );
    assert_eq!(m.curves_seq, 1);
}

#[test]
fn a_hung_worker_is_lost_at_the_watchdog_deadline() {
    let (mut m, first) = started();
    let (at, _) = m.watchdog.deadline().unwrap();
    let fire_at = m.watchdog_timer_at.unwrap();
    assert!(fire_at >= at);
    m.now_ms = fire_at;
    let fx = update(&mut m, Msg::Worker(WorkerMsg::WatchdogDue { fire_at }));
    assert!(fx.terminate_worker && fx.spawn_worker.is_some());
    let resent = only_solve(&ready(&mut m));
    assert!(resent.id >= first.id);
}

#[test]
fn a_pin_is_added_and_removed() {
    let (mut m, first) = started();
    settle(&mut m, &first);
    let fx = update(&mut m, Msg::Lab(LabMsg::Pin));
    assert_eq!(m.state.pins.len(), 1);
    assert!(fx.render.contains(&Render::Pins));
    let req = only_solve(&fx);
    assert_eq!(req.family.len(), 1, "the pin is traced with the request");
    assert!(fx.write_url.unwrap().contains("pin="));
    // The same configuration cannot be pinned twice.
    let fx = update(&mut m, Msg::Lab(LabMsg::Pin));
    assert_eq!(m.state.pins.len(), 1);
    assert!(matches!(fx.render[..], [Render::TuneStatus(_)]));
    settle(&mut m, &req);
    m.now_ms += 10.0 * URL_INTERVAL_MS;
    let fx = update(&mut m, Msg::Lab(LabMsg::Unpin(0)));
    assert!(m.state.pins.is_empty());
    assert!(fx.render.contains(&Render::Pins));
    assert!(only_solve(&fx).family.is_empty());
    assert!(!fx.write_url.unwrap().contains("pin="));
}

#[test]
fn curves_seq_counts_only_new_answers() {
    let (mut m, first) = started();
    answer(&mut m, &first);
    assert_eq!((m.render_seq, m.curves_seq), (1, 1));
    // Hover and resize redraw the charts at the next frame but show no new answer.
    let fx = update(
        &mut m,
        Msg::Chart(ChartMsg::Pointer {
            chart: 0,
            x: 1.0,
            y: 1.0,
        }),
    );
    assert!(fx.frame && !fx.draw.steady);
    update(&mut m, Msg::Chart(ChartMsg::Resized));
    let drawn = frames(&mut m, 16.0);
    assert!(drawn.steady && drawn.lab_frame);
    assert_eq!((m.render_seq, m.curves_seq), (2, 1));
}

#[test]
fn the_step_animation_stands_still_while_the_lab_is_off_screen() {
    let (mut m, first) = started();
    answer(&mut m, &first);
    frames(&mut m, 16.0); // the charts the first answer left for the next frames
    m.anim.clock = crate::core::lab::Clock::start(1.0, 0.01);
    m.anim.pending = true;
    update(&mut m, Msg::Chart(ChartMsg::Frame(100.0)));
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(116.0)));
    assert!(fx.frame, "playing on screen: the next frame is asked for");
    let t_on = m.anim.clock.t_s;
    assert!(t_on > 0.0);
    let fx = update(&mut m, Msg::Chart(ChartMsg::LabOnScreen(false)));
    assert!(!fx.frame);
    // The frame asked for before the lab left the screen.
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(132.0)));
    assert!(
        !fx.frame && !fx.draw.lab_frame,
        "no next frame, nothing drawn"
    );
    assert_eq!(m.anim.clock.t_s, t_on, "the clock stands still");
    let fx = update(&mut m, Msg::Chart(ChartMsg::LabOnScreen(true)));
    assert!(fx.frame, "back on screen: the animation goes on");
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(5000.0)));
    assert!(
        fx.draw.lab_frame && fx.draw.schematic,
        "a playing frame draws the step charts and the schematic together"
    );
    update(&mut m, Msg::Chart(ChartMsg::Frame(5016.0)));
    let step = 16e-3 * 0.01;
    assert!(
        (m.anim.clock.t_s - (t_on + step)).abs() < 1e-12,
        "from where it stood, no jump: {} vs {}",
        m.anim.clock.t_s,
        t_on + step
    );
}

#[test]
fn film_choice_reaches_the_request_the_url_and_the_dashed_comparison() {
    use aeropad_model::film2d::Film;
    let (mut m, first) = started();
    assert_eq!(first.film, Film::Lumped);
    settle(&mut m, &first);
    assert!(m.scene.as_ref().expect("scene").comparison.is_empty());
    m.now_ms += 5000.0;
    let fx = update(&mut m, Msg::Film("reynolds".into()));
    let req = only_solve(&fx);
    assert_eq!(req.film, Film::Reynolds);
    assert!(m.state.to_query().contains("film=reynolds"));
    settle(&mut m, &req);
    let scene = m.scene.as_ref().expect("scene");
    assert_eq!(scene.comparison.len(), scene.series.len());
    assert_ne!(scene.comparison[0].curve, scene.series[0].curve);
    // An unknown value changes nothing.
    let fx = update(&mut m, Msg::Film("fem".into()));
    assert_eq!(fx.solves().count(), 0);
    assert_eq!(m.state.film, Film::Reynolds);
}

/// The field requests posted by `fx`.
fn fields(fx: &Effects) -> Vec<aeropad_worker::protocol::FieldRequest> {
    fx.post
        .iter()
        .filter_map(|p| match p {
            ToWorker::Field(r) => Some(*r),
            _ => None,
        })
        .collect()
}

/// Answer every solve until idle; the field requests posted on the way, each checked
/// to go out only with no curve request in flight or waiting.
fn settle_fields(m: &mut Model, req: &SolveRequest) -> Vec<aeropad_worker::protocol::FieldRequest> {
    let mut fx = answer(m, req);
    let mut out = Vec::new();
    loop {
        let f = fields(&fx);
        assert!(
            f.is_empty() || (!m.busy() && fx.solves().count() == 0),
            "{fx:?}"
        );
        out.extend(f);
        let Some(next) = fx.solves().next().cloned() else {
            break;
        };
        fx = answer(m, &next);
    }
    out
}

fn answer_field(m: &mut Model, req: &aeropad_worker::protocol::FieldRequest) -> Effects {
    let msg = handle(&ToWorker::Field(*req), Config::default(), &|| 0.0).unwrap();
    from_worker(m, msg)
}

#[test]
fn pressure_field_comes_after_the_curves_and_follows_the_operating_point() {
    let (mut m, first) = started();
    let asked = settle_fields(&mut m, &first);
    assert_eq!(asked.len(), 1, "one field for the drawn operating point");
    let op = m.lab.as_ref().expect("lab").operating;
    assert_eq!((asked[0].p1, asked[0].h), (op.p1, op.h));
    let fx = answer_field(&mut m, &asked[0]);
    assert!(fx.draw.pressure && fx.render.contains(&Render::PressureReadout));
    let view = m.field_view.as_ref().expect("drawn");
    let sol = view.result.as_ref().expect("field");
    assert!(sol.load > 0.0);
    assert_eq!(m.field_seq, 1);
    // A new operating load: new curves' lab, then a field at the new point.
    m.now_ms += 5000.0;
    let load = m.lab.as_ref().unwrap().load_n * 0.7;
    let fx = update(&mut m, Msg::Lab(LabMsg::LoadRange(load)));
    assert!(fields(&fx).is_empty(), "the curves go first");
    let req = only_solve(&fx);
    let again = settle_fields(&mut m, &req);
    assert_eq!(again.len(), 1);
    assert!(
        again[0].p1 != asked[0].p1 && again[0].h > asked[0].h,
        "{again:?}"
    );
    // An older field answer arriving late is not drawn.
    let fx = answer_field(&mut m, &asked[0]);
    assert!(!fx.draw.pressure);
    let fx = answer_field(&mut m, &again[0]);
    assert!(fx.draw.pressure);
    assert_eq!(m.field_seq, 2);
}

#[test]
fn the_pressure_map_is_described_and_tabled_once_its_field_is_drawn() {
    use crate::core::classroom::text::{description, table, version};
    use crate::core::classroom::Described;
    let (mut m, first) = started();
    let asked = settle_fields(&mut m, &first);
    assert_eq!(description(&m, Described::Pressure), None, "no field yet");
    let before = version(&m, Described::Pressure);
    answer_field(&mut m, &asked[0]);
    let said = description(&m, Described::Pressure).expect("a drawn field");
    assert!(said.contains("MPa"), "{said}");
    assert!(!table(&m, Described::Pressure).unwrap().rows.is_empty());
    assert_ne!(version(&m, Described::Pressure), before);
}

#[test]
fn a_new_curve_answer_leaves_the_pressure_map_as_drawn() {
    let (mut m, first) = started();
    let asked = settle_fields(&mut m, &first);
    let fx = answer_field(&mut m, &asked[0]);
    assert!(fx.draw.pressure, "a field answer draws the map");
    // A slider move: its curves are drawn, the heat map is not (its field has not changed).
    m.now_ms += 5000.0;
    let km = KEYS.iter().position(|k| k.key == "km").unwrap();
    let req = only_solve(&update(
        &mut m,
        Msg::Param(ParamMsg::Range {
            key: km,
            value: 2.0e5,
        }),
    ))
    .clone();
    // Its curves, then its lab (each a steady redraw); the new field is not answered here.
    let mut fx = answer(&mut m, &req);
    let (mut steady, mut pressure) = (fx.draw.steady, fx.draw.pressure);
    loop {
        let Some(next) = fx.solves().next().cloned() else {
            break;
        };
        fx = answer(&mut m, &next);
        steady |= fx.draw.steady;
        pressure |= fx.draw.pressure;
    }
    assert!(
        steady && m.lab.is_some(),
        "the curves and the lab are drawn"
    );
    assert!(!pressure, "the heat map is not drawn again");
    // A resize redraws it at the next frames.
    update(&mut m, Msg::Chart(ChartMsg::Resized));
    let drawn = frames(&mut m, 1.0e4);
    assert!(drawn.steady && drawn.pressure);
}

#[test]
fn a_drag_holds_back_the_lab_and_the_field_until_it_pauses() {
    use crate::core::worker::schedule::{FIELD_SETTLE_MS, SETTLE_MS};
    let (mut m, first) = started();
    // The page's first curves come with their lab (no drag yet).
    assert!(first.lab.is_some(), "the first lab is not held back");
    let asked = settle_fields(&mut m, &first);
    answer_field(&mut m, &asked[0]);
    let km = key_index("km");
    let mut moved = m.now_ms + 5000.0;
    let mut timers = 0;
    let first_move = moved;
    for i in 0..5 {
        // A move every 16 ms; its curves come back 6 ms later.
        m.now_ms = moved;
        let value = 1.2e5 + 1.0e4 * f64::from(i);
        let req = only_solve(&update(
            &mut m,
            Msg::Param(ParamMsg::Range { key: km, value }),
        ));
        assert!(req.lab.is_none(), "a move asks for its curves alone");
        m.now_ms += 6.0;
        let fx = answer(&mut m, &req);
        assert!(fx.draw.steady, "each move's curves are drawn");
        assert!(
            fx.post.is_empty(),
            "no lab, no field between two moves: {fx:?}"
        );
        timers += fx
            .timers
            .iter()
            .filter(|(_, t)| *t == Msg::Worker(WorkerMsg::Settled))
            .count();
        moved += 16.0;
    }
    assert_eq!(timers, 1, "one pause timer for the whole drag");
    assert!(
        m.charts_busy(),
        "aria-busy: the lab and its marks are still to come"
    );
    let last = moved - 16.0;
    // The timer, armed at the first move, fires before the pause is long enough: it
    // waits again for the rest.
    m.now_ms = first_move + SETTLE_MS;
    let fx = update(&mut m, Msg::Worker(WorkerMsg::Settled));
    assert!(fx.post.is_empty());
    assert_eq!(
        fx.timers,
        vec![(last - first_move, Msg::Worker(WorkerMsg::Settled))]
    );
    // The drag has paused: the lab, then the field of the new operating point.
    m.now_ms = last + SETTLE_MS;
    let fx = update(&mut m, Msg::Worker(WorkerMsg::Settled));
    let req = only_solve(&fx);
    assert!(req.lab.is_some(), "the lab comes once the drag pauses");
    assert_eq!(req.params.km, m.state.params.km);
    let after_lab = settle_fields(&mut m, &req);
    assert!(after_lab.is_empty(), "the field waits longer than the lab");
    m.now_ms = last + FIELD_SETTLE_MS;
    let again = fields(&update(&mut m, Msg::Worker(WorkerMsg::Settled)));
    assert_eq!(again.len(), 1, "then the field");
    assert_eq!(again[0].params.km, m.state.params.km);
}

#[test]
fn the_lab_and_the_pressure_map_are_drawn_a_frame_after_the_curves() {
    let (mut m, first) = started();
    let fx = answer(&mut m, &first);
    assert!(m.lab.is_some());
    assert!(
        !fx.draw.steady && fx.draw.steady_part.is_none(),
        "the load chart waits for the next frame"
    );
    assert!(
        !fx.draw.lab_frame && !fx.draw.dynstiff,
        "not the lab in the same task"
    );
    assert!(fx.frame, "a frame is asked for");
    // Then one canvas a frame: the four steady charts, the dynamic stiffness,
    // the four step charts, the schematic, then the pressure map.
    let mut drawn = Vec::new();
    for k in 0..13 {
        let fx = update(
            &mut m,
            Msg::Chart(ChartMsg::Frame(50.0 + 40.0 * f64::from(k))),
        );
        assert!(!fx.draw.steady, "without drawing the curves again");
        let d = fx.draw;
        let groups = [
            d.steady_part.map(|i| format!("steady {i}")),
            d.dynstiff.then(|| "dynamic stiffness".to_string()),
            d.lab_part.map(|i| format!("step {i}")),
            d.schematic.then(|| "schematic".to_string()),
            d.pressure.then(|| "pressure".to_string()),
        ];
        let groups: Vec<String> = groups.into_iter().flatten().collect();
        assert!(groups.len() <= 1, "frame {k}: one canvas, not {groups:?}");
        assert!(
            !d.lab_frame,
            "frame {k}: the playing animation waits for the parts"
        );
        drawn.extend(groups);
        if !m.after_steady.any() {
            break; // the playing step animation's own frames follow
        }
    }
    let expected = [
        "steady 0",
        "steady 1",
        "steady 2",
        "steady 3",
        "dynamic stiffness",
        "step 0",
        "step 1",
        "step 2",
        "step 3",
        "schematic",
        "pressure",
    ];
    assert_eq!(drawn, expected, "in this order, each once");
}

#[test]
fn a_field_answer_after_a_resize_draws_the_map_once() {
    let (mut m, first) = started();
    // The resize observer's first call comes before any answer (as at load).
    update(&mut m, Msg::Chart(ChartMsg::Resized));
    let asked = settle_fields(&mut m, &first);
    let fx = answer_field(&mut m, &asked[0]);
    assert!(fx.draw.pressure, "the field answer draws the map");
    let later = frames(&mut m, 1.0e4);
    assert!(!later.pressure, "and no frame draws the same map again");
    // A resize after it still redraws it.
    update(&mut m, Msg::Chart(ChartMsg::Resized));
    assert!(frames(&mut m, 2.0e4).pressure);
}

/// Animation frames from `t0` (16 ms apart) while the page asks for them (at most 10):
/// what they drew, together.
fn frames(m: &mut Model, t0: f64) -> crate::core::effects::Draw {
    let mut all = crate::core::effects::Draw::default();
    for k in 0..10 {
        let fx = update(m, Msg::Chart(ChartMsg::Frame(t0 + 16.0 * f64::from(k))));
        all.steady |= fx.draw.steady;
        all.dynstiff |= fx.draw.dynstiff;
        all.lab_frame |= fx.draw.lab_frame;
        all.schematic |= fx.draw.schematic;
        all.pressure |= fx.draw.pressure;
        if !fx.frame {
            break;
        }
    }
    all
}

#[test]
fn a_move_right_after_a_lab_goes_before_the_lab_charts() {
    let (mut m, first) = started();
    answer(&mut m, &first);
    // A move before the lab's charts are drawn: its curves go first.
    m.now_ms += 1000.0;
    let req = move_km(&mut m, 1.5e5);
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(2000.0)));
    assert!(
        !fx.draw.dynstiff && fx.frame,
        "the lab's charts wait while the move's curves are computed"
    );
    answer(&mut m, &req);
    let fx = update(&mut m, Msg::Chart(ChartMsg::Frame(2016.0)));
    assert!(fx.draw.dynstiff, "then they are drawn");
}
