//! The design map's update logic without a browser: pool jobs are answered by the real
//! worker code ([`aeropad_worker::handle`]).

use crate::core::effects::Effects;
use crate::core::map::{MapMsg, PoolFx, MAP_CELLS};
use crate::core::model::Model;
use crate::core::msg::{Msg, ParamMsg};
use crate::core::state::PageState;
use crate::core::update::update;
use crate::core::worker::schedule::Watchdog;
use aeropad_model::params::KEYS;
use aeropad_worker::protocol::{FromWorker, ToWorker, PROTOCOL_VERSION};
use aeropad_worker::{handle, Config};

fn send(m: &mut Model, msg: MapMsg) -> Effects {
    m.now_ms += 1.0;
    update(m, Msg::Map(msg))
}

/// `msg` from pool member `member` (start `gen`).
fn from_member(m: &mut Model, member: usize, gen: u32, msg: FromWorker) -> Effects {
    let msg = Box::new(msg);
    send(m, MapMsg::Worker { member, gen, msg })
}

/// Pool member `member` (start `gen`) says `Ready`.
fn ready(m: &mut Model, member: usize, gen: u32) -> Effects {
    let protocol = PROTOCOL_VERSION;
    from_member(m, member, gen, FromWorker::Ready { protocol })
}

/// A page with the map shown and every pool member ready; the jobs posted by then.
fn shown() -> (Model, Vec<PoolFx>) {
    let mut m = Model::new(PageState::default(), false, Watchdog::default());
    m.map.pool_size = 2;
    let fx = send(&mut m, MapMsg::Show(true));
    let spawns: Vec<_> = fx
        .pool
        .iter()
        .filter_map(|p| match p {
            PoolFx::Spawn { member, gen } => Some((*member, *gen)),
            PoolFx::Post { .. } => None,
        })
        .collect();
    assert_eq!(spawns.len(), 2, "two members start");
    let mut posts = Vec::new();
    for (member, gen) in spawns {
        posts.extend(ready(&mut m, member, gen).pool);
    }
    (m, posts)
}

/// Answer every posted job with the real worker until nothing more is posted.
fn run_all(m: &mut Model, mut posts: Vec<PoolFx>, limit: usize) -> usize {
    let mut answered = 0;
    while let Some(p) = posts.pop() {
        let PoolFx::Post { member, job } = p else {
            continue;
        };
        let answer = handle(&ToWorker::Map(*job), Config::default(), &|| 0.0).unwrap();
        let gen = m.map.members[member].gen;
        posts.extend(from_member(m, member, gen, answer).pool);
        answered += 1;
        if answered >= limit {
            break;
        }
    }
    answered
}

#[test]
fn map_fills_every_cell_and_reaches_100_percent() {
    let (mut m, posts) = shown();
    assert_eq!(posts.len(), 2, "each ready member gets a task");
    run_all(&mut m, posts, 10_000);
    assert_eq!(m.map.done(), MAP_CELLS * MAP_CELLS);
    assert_eq!(m.map.percent(), 100);
    assert!(m.map.done_ms.is_some());
    assert!(
        !m.map.threshold.is_empty(),
        "the threshold line is computed after the cells"
    );
}

#[test]
fn km_xn_move_the_crosshair_but_never_restart_the_map() {
    let (mut m, posts) = shown();
    run_all(&mut m, posts, 3);
    let job = m.map.map_job;
    let km = KEYS.iter().position(|k| k.key == "km").unwrap();
    m.now_ms += 1000.0;
    let fx = update(
        &mut m,
        Msg::Param(ParamMsg::Range {
            key: km,
            value: 300_000.0,
        }),
    );
    assert_eq!(m.map.map_job, job, "k_m is the map's own axis");
    assert!(fx.draw.map, "the crosshair is redrawn at once");
    let ps = KEYS.iter().position(|k| k.key == "ps").unwrap();
    let v = KEYS[ps].default_display() * 0.9;
    update(&mut m, Msg::Param(ParamMsg::Range { key: ps, value: v }));
    assert_ne!(
        m.map.map_job, job,
        "a supply pressure change restarts the map"
    );
    assert_eq!(m.map.done(), 0, "the old cells are dropped");
}

#[test]
fn cancelled_answers_are_ignored() {
    let (mut m, posts) = shown();
    let ps = KEYS.iter().position(|k| k.key == "ps").unwrap();
    let v = KEYS[ps].default_display() * 0.9;
    update(&mut m, Msg::Param(ParamMsg::Range { key: ps, value: v }));
    // The two old jobs come back: no cell of the new map comes from them.
    run_all(&mut m, posts, 2);
    assert!(m.map.cells.iter().flatten().count() <= 2 * crate::core::map::BATCH);
    let spec = m.map.spec.unwrap();
    let params = crate::core::map::map_key(&m.state.params);
    for (idx, c) in m.map.cells.iter().enumerate() {
        if let Some(c) = c {
            let (i, j) = (idx % spec.n, idx / spec.n);
            assert_eq!(
                *c,
                spec.cell(&params, i, j).unwrap(),
                "cell from the new parameters"
            );
        }
    }
}

#[test]
fn a_lost_member_is_restarted_and_its_cells_recomputed() {
    let (mut m, posts) = shown();
    let PoolFx::Post { member, job } = posts[0].clone() else {
        panic!("not a post");
    };
    let gen = m.map.members[member].gen;
    let fx = send(&mut m, MapMsg::Lost { member, gen });
    assert!(
        fx.pool.iter().any(
            |p| matches!(p, PoolFx::Spawn { member: mm, gen: g } if *mm == member && *g > gen)
        ),
        "the member starts again"
    );
    let new_gen = m.map.members[member].gen;
    let fx = ready(&mut m, member, new_gen);
    let again = fx
        .pool
        .iter()
        .any(|p| matches!(p, PoolFx::Post { job: j, .. } if j.task == job.task));
    assert!(again, "its unfinished cells are posted again");
}

#[test]
fn click_sets_both_sliders_and_the_url() {
    let (mut m, posts) = shown();
    run_all(&mut m, posts, 4);
    let spec = m.map.spec.unwrap();
    m.map.layout = Some(aeropad_charts::map::MapLayout {
        plot: aeropad_charts::axis::PixelRect {
            left: 0,
            top: 0,
            right: 480,
            bottom: 480,
        },
        spec,
    });
    m.now_ms += 1000.0;
    let fx = send(
        &mut m,
        MapMsg::Pointer {
            x: 5.0,
            y: 475.0,
            click: true,
        },
    );
    assert_eq!(m.state.params.km, spec.km(0));
    assert_eq!(m.state.params.xn, spec.xn(0));
    assert!(fx.write_url.is_some(), "the URL follows");
    assert!(
        fx.solves().count() > 0 || m.busy(),
        "the curves are asked for"
    );
}

#[test]
fn bad_design_input_names_the_field_and_changes_nothing() {
    let (mut m, _) = shown();
    let before = m.state.params;
    send(&mut m, MapMsg::DesignField(1, "abc".into()));
    let fx = send(&mut m, MapMsg::DesignRun);
    let (field, msg) = m.map.design_error.clone().expect("an error");
    assert_eq!(field, "design-hi");
    assert!(msg.contains("F_hi"), "{msg}");
    assert!(fx.map_panel);
    assert_eq!(m.state.params, before);
    assert!(m.map.design_job.is_none());
}

#[test]
fn design_sets_the_sliders_to_the_optimum() {
    let (mut m, _) = shown();
    // Give every member's current task back, so the design goes out at once.
    for w in &mut m.map.members {
        w.task = None;
    }
    let fx = send(&mut m, MapMsg::DesignRun);
    let job = fx
        .pool
        .iter()
        .find_map(|p| match p {
            PoolFx::Post { member, job }
                if matches!(job.task, aeropad_worker::mapjob::MapTask::Design(_)) =>
            {
                Some((*member, job.clone()))
            }
            _ => None,
        })
        .expect("the design is posted first");
    let answer = handle(&ToWorker::Map(*job.1), Config::default(), &|| 0.0).unwrap();
    // Typing while the design computes does not change the range it answers for.
    send(&mut m, MapMsg::DesignField(0, "170".into()));
    let gen = m.map.members[job.0].gen;
    from_member(&mut m, job.0, gen, answer);
    let (d, lo, hi) = m.map.result.expect("a design");
    assert_eq!((lo, hi), (150.0, 250.0));
    assert_eq!((m.state.params.km, m.state.params.xn), (d.km, d.xn));
    assert!(crate::core::map::text::design_text(&m.map).contains("gap spread"));
    // The range designed for is part of the state: in the link, and on the load chart.
    assert_eq!(
        m.state.design,
        Some(crate::core::state::DesignLink::default())
    );
    let q = m.state.to_query();
    assert!(q.contains("map=1&dlo=150&dhi=250&dtol=0.2"), "{q}");
    let again = PageState::from_query(&q);
    assert!(again.problems.is_empty(), "{:?}", again.problems);
    let (a, b) = (&again.state, &m.state);
    assert_eq!(
        (a.map, a.design),
        (b.map, b.design),
        "the link restores the view"
    );
    assert!(
        aeropad_worker::protocol::same_configuration(&a.params, &b.params),
        "and the designed k_m, x_n (to the link's 12 digits)"
    );
}

#[test]
fn the_map_is_described_and_tabled_from_its_computed_cells() {
    use crate::core::classroom::text::{description, table, version};
    use crate::core::classroom::Described;
    let (mut m, posts) = shown();
    let empty = description(&m, Described::Map).expect("a grid once shown");
    assert!(empty.contains("no cell computed yet"), "{empty}");
    let before = version(&m, Described::Map);
    run_all(&mut m, posts, 10_000);
    let done = m.map.done();
    let said = description(&m, Described::Map).unwrap();
    assert!(said.contains(&format!("{done} of {done} cells")), "{said}");
    assert_eq!(
        table(&m, Described::Map).unwrap().rows.len(),
        done,
        "one row a cell"
    );
    assert_ne!(
        version(&m, Described::Map),
        before,
        "new cells make it stale"
    );
}
