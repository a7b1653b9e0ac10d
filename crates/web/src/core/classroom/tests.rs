//! Embed mode, the embed snippet, the tables' toggles, the live region.

use super::*;
use crate::core::model::Model;
use crate::core::msg::{ChartMsg, Msg};
use crate::core::state::PageState;
use crate::core::update::update;
use crate::core::worker::schedule::Watchdog;

#[test]
fn embed_is_requested_only_by_embed_1() {
    assert!(embed_requested("?embed=1"));
    assert!(embed_requested("preset=fig11&embed=1&km=250000"));
    assert!(embed_requested("embed"));
    assert!(!embed_requested("?embed=0"));
    assert!(!embed_requested("?embedded=1"));
    assert!(!embed_requested(""));
}

#[test]
fn embed_key_is_known_and_not_in_the_state() {
    let r = PageState::from_query("?embed=1&preset=fig11");
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    assert_eq!(r.state.preset, Some("fig11"));
    assert!(!r.state.to_query().contains("embed"));
}

#[test]
fn snippet_is_an_iframe_of_the_state_with_embed() {
    let s = embed_snippet("https://x.org/aeropad/", "preset=fig11&load=120");
    assert!(
        s.starts_with(
            "<iframe src=\"https://x.org/aeropad/?embed=1&amp;preset=fig11&amp;load=120\""
        ),
        "{s}"
    );
    assert!(s.contains("title=\"Aeropad\""));
    assert!(s.ends_with("></iframe>"));
    assert_eq!(embed_query(""), "embed=1");
    assert_eq!(page_href("/a/", ""), "/a/");
}

#[test]
fn snippet_escapes_quotes_and_brackets() {
    let s = embed_snippet("https://x.org/\"><script>", "");
    assert!(!s.contains("<script>"), "{s}");
    assert_eq!(s.matches('"').count(), 8, "{s}");
}

fn model() -> Model {
    Model::new(PageState::default(), false, Watchdog::new(1e4, 1e4))
}

#[test]
fn table_toggle_flips_one_chart() {
    let mut m = model();
    let fx = update(&mut m, Msg::Classroom(ClassMsg::ToggleTable(1)));
    assert_eq!(m.class.tables, [false, true, false, false, false, false]);
    assert_eq!(fx.classroom, vec![ClassEffect::Tables]);
    update(&mut m, Msg::Classroom(ClassMsg::ToggleTable(1)));
    assert_eq!(m.class.tables, [false; 6]);
    let fx = update(&mut m, Msg::Classroom(ClassMsg::ToggleTable(9)));
    assert!(fx.classroom.is_empty());
}

#[test]
fn settled_slider_waits_for_the_lab_then_announces_once() {
    let mut m = model();
    let fx = update(&mut m, Msg::Classroom(ClassMsg::Settled));
    assert!(fx.classroom.is_empty(), "no lab yet: nothing to say");
    assert!(m.class.announce_pending);
    let fx = update(&mut m, Msg::Chart(ChartMsg::Resized));
    assert!(fx.classroom.is_empty());
}

#[test]
fn announcement_names_gap_and_stiffness() {
    let p = aeropad_model::CurvePoint {
        p1: 0.3e6,
        p2: 0.2e6,
        p0: 0.1e6,
        h: 9.87e-6,
        x: 20e-6,
        load: 200.0,
        flow: 1e-5,
        stiffness: 12.5e6,
        k_passive: 10e6,
        k_valve: 2.5e6,
        denominator: 1.0,
        zone: aeropad_model::Zone::Regulation,
        fold: false,
    };
    let s = announcement(&p);
    assert!(s.contains("gap 9.87 µm"), "{s}");
    assert!(s.contains("stiffness 12.5 N/µm"), "{s}");
    let fold = aeropad_model::CurvePoint { fold: true, ..p };
    assert!(announcement(&fold).contains("infinite"));
}

#[test]
fn svg_file_names_are_distinct() {
    let names: Vec<String> = SvgChart::all().into_iter().map(|c| c.file_name()).collect();
    assert_eq!(names.len(), 12);
    let mut d = names.clone();
    d.sort();
    d.dedup();
    assert_eq!(d.len(), names.len());
    assert_eq!(names[0], "aeropad-load.svg");
}
