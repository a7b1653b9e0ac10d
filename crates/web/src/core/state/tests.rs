//! Tests of the page state: the URL round trip, link problems, pins and fields.
use super::*;

/// `problem`'s message says each of `parts`.
fn assert_says(problem: &LinkProblem, parts: &[&str]) {
    for part in parts {
        assert!(problem.message.contains(part), "{part:?} in {problem:?}");
    }
}

#[test]
fn defaults_have_an_empty_query() {
    assert_eq!(PageState::default().to_query(), "");
    let r = PageState::from_query("");
    assert_eq!(r.state, PageState::default());
    assert!(r.problems.is_empty());
}

#[test]
fn every_preset_round_trips() {
    for name in presets::NAMES {
        let s = PageState::from_preset(&presets::preset(name).unwrap());
        let q = s.to_query();
        assert!(q.contains(&format!("preset={name}")), "{q}");
        let r = PageState::from_query(&format!("?{q}"));
        assert!(r.problems.is_empty(), "{name}: {:?}", r.problems);
        assert_eq!(r.state, s, "{name}: {q}");
    }
}

#[test]
fn a_bare_preset_link_is_the_figure() {
    let r = PageState::from_query("preset=fig11");
    let fig = presets::preset("fig11").unwrap();
    assert_eq!(r.state.params, fig.params);
    assert_eq!(r.state.family().len(), fig.family.len());
}

#[test]
fn link_parameters_override_the_preset() {
    let r = PageState::from_query("preset=fig7&km=250000&xn=bad");
    assert_eq!(r.state.params.km, 250_000.0);
    assert_eq!(
        r.state.params.xn,
        presets::preset("fig7").unwrap().params.xn,
        "bad xn keeps the preset's"
    );
    assert_eq!(r.problems.len(), 1);
    assert_eq!(r.problems[0].key, "xn");
}

#[test]
fn bad_values_and_keys_are_named_and_use_defaults() {
    let r = PageState::from_query("?km=abc&bogus=1&xn=-25");
    assert_eq!(r.state.params.km, Params::default().km);
    assert!((r.state.params.xn + 25e-6).abs() < 1e-18);
    let keys: Vec<&str> = r.problems.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(keys, ["km", "bogus"]);
    assert_says(&r.problems[0], &["`km`", "default 180000 N/m"]);
    assert_says(&r.problems[1], &["bogus"]);
    assert!(r.problems[1].message.ends_with("ignored."));
}

#[test]
fn unknown_and_repeated_presets_are_named() {
    let r = PageState::from_query("preset=fig99");
    assert_eq!(r.state, PageState::default());
    assert_eq!(r.problems[0].key, "preset");
    assert!(r.problems[0].message.contains("fig99"));
    let r = PageState::from_query("preset=fig7&preset=fig10");
    assert_eq!(r.state.preset, Some("fig7"));
    assert_eq!(r.problems.len(), 1);
}

#[test]
fn fields_accept_exactly_the_allowed_range() {
    for k in params::KEYS {
        let ok = |v: f64| check_field(k, &format_number(v));
        assert_eq!(ok(k.min), Ok(k.min), "{}", k.key);
        assert_eq!(ok(k.max), Ok(k.max), "{}", k.key);
        for bad in [k.min - k.min.abs().max(1.0), k.max + k.max.abs().max(1.0)] {
            let msg = ok(bad).expect_err(k.key);
            assert!(msg.contains(&format!("`{}`", k.key)), "{msg}");
            assert!(
                msg.contains(&format!(
                    "{} … {}",
                    format_number(k.min),
                    format_number(k.max)
                )),
                "{msg}"
            );
        }
    }
    let km = params::key("km").unwrap();
    assert_eq!(
        check_field(km, "5").unwrap_err(),
        "`km` = 5 N/m is outside the allowed range 10000 … 10000000 N/m."
    );
    for text in ["", "  ", "abc", "1e400", "NaN", "0x10", "Infinity", "1,5"] {
        let msg = check_field(km, text).unwrap_err();
        assert!(msg.starts_with("`km`"), "{text:?}: {msg}");
        assert!(msg.contains("10000 … 10000000 N/m"), "{text:?}: {msg}");
    }
    let n = params::key("n").unwrap();
    assert!(check_field(n, "2.5").unwrap_err().contains("whole number"));
    assert_eq!(check_field(n, "4"), Ok(4.0));
    assert_eq!(check_field(params::key("xn").unwrap(), "-0"), Ok(0.0));
}

#[test]
fn unlisted_problems_are_the_codec_total_beyond_the_list() {
    // 30 unknown keys and 3 repeated xn: 33 problems, 20 listed.
    let mut q: Vec<String> = (0..30).map(|i| format!("u{i}=1")).collect();
    q.extend(["xn=1", "xn=2", "xn=3"].map(String::from));
    let q = q.join("&");
    let codec = parse_query(&q, EXTRA_KEYS);
    assert_eq!(codec.total_errors, 31, "{:?}", codec.errors.len());
    let r = PageState::from_query(&q);
    assert_eq!(r.problems.len(), MAX_LISTED);
    assert_eq!(r.problems.len() + r.unlisted, codec.total_errors);
    // Over-long values count as problems like any other bad value.
    let r = PageState::from_query(&format!("km={}", "9".repeat(MAX_VALUE_LEN + 1)));
    assert_eq!((r.problems.len(), r.unlisted), (1, 0));
}

#[test]
fn lab_extras_and_pins_round_trip() {
    let mut s = PageState::from_preset(&presets::preset("fig11").unwrap());
    s.load_n = Some(120.0);
    s.step_n = Some(-20.0);
    assert!(s.pin());
    assert!(!s.pin(), "the same configuration is pinned once");
    s.params.km = 250_000.0;
    s.params.xn = -25e-6;
    s.preset = None;
    assert!(s.pin());
    let q = s.to_query();
    assert!(q.contains("load=120&step=-20&pin="), "{q}");
    let r = PageState::from_query(&q);
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    assert_eq!(r.state, s);
    assert_eq!(r.state.pins[1].label(), "k_m 250000, x_n −25");
    assert_eq!(r.state.pins[0].color, pin_color(0));
    assert_eq!(r.state.pins[1].color, pin_color(1));
    assert_eq!(r.state.step(), -20.0);
    assert_eq!(PageState::default().step(), DEFAULT_STEP_N);
}

#[test]
fn bad_pins_and_forces_are_named_and_ignored() {
    let r = PageState::from_query("load=abc&step=1e400&pin=km%3Dbad&pin=xn%3D-25&load=5");
    let keys: Vec<&str> = r.problems.iter().map(|p| p.key.as_str()).collect();
    // The second `load` is taken: the first was not a force.
    assert_eq!(keys, ["load", "step", "pin"], "{:?}", r.problems);
    assert_says(&r.problems[2], &["pin 1", "`km`"]);
    assert_eq!(r.state.pins.len(), 1);
    assert_eq!(r.state.load_n, Some(5.0));
    assert_eq!(r.state.step_n, None);
    let r = PageState::from_query("load=1&load=2");
    assert_eq!((r.state.load_n, r.problems.len()), (Some(1.0), 1));
    // At most MAX_PINS pins, one problem for the rest.
    let many: Vec<String> = (1..=8).map(|i| format!("pin=xn%3D-{i}")).collect();
    let r = PageState::from_query(&many.join("&"));
    assert_eq!(r.state.pins.len(), MAX_PINS);
    assert_eq!(r.problems.len(), 1, "{:?}", r.problems);
}

#[test]
fn a_hostile_link_lists_a_bounded_number_of_problems() {
    let many = (0..5_000)
        .map(|i| format!("k{i}=1"))
        .collect::<Vec<_>>()
        .join("&");
    let r = PageState::from_query(&many);
    assert_eq!(r.problems.len(), MAX_LISTED);
    assert_eq!(r.unlisted, 5_000 - MAX_LISTED);
    assert_eq!(r.state, PageState::default());
    // 100 kB of garbage, every kind at once: bounded and quick, defaults kept.
    let unit = "km=1e400&xn=NaN&%zz=%&xn=0x10&<b>=<i>&ps=&";
    let huge = unit.repeat(100_000 / unit.len() + 1);
    assert!(huge.len() > 100_000);
    let t0 = std::time::Instant::now();
    let r = PageState::from_query(&huge);
    assert!(t0.elapsed().as_secs_f64() < 1.0, "{:?}", t0.elapsed());
    assert!(r.problems.len() <= MAX_LISTED);
    assert!(r.unlisted > 2_000, "{}", r.unlisted);
    assert_eq!(r.state, PageState::default());
    // Small links list every problem.
    assert_eq!(PageState::from_query("a=1&b=2").unlisted, 0);
}

#[test]
fn script_in_a_value_is_only_text() {
    let r = PageState::from_query("km=%3Cscript%3Ealert(1)%3C/script%3E");
    assert_eq!(r.state, PageState::default());
    assert_eq!(r.problems[0].key, "km");
}

#[test]
fn a_link_restores_the_map_and_the_design_range() {
    let r = PageState::from_query("map=1&dlo=100&dhi=180.5");
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    assert!(r.state.map);
    let d = r.state.design.expect("a design range");
    assert_eq!(
        (d.lo_n, d.hi_n, d.tol_um),
        (100.0, 180.5, 0.2),
        "dtol defaults"
    );
    assert_eq!(d.load_range(), Some((100.0, 180.5)));
    assert_eq!(r.state.to_query(), "map=1&dlo=100&dhi=180.5&dtol=0.2");
    // The defaults write none of the keys.
    assert_eq!(PageState::default().to_query(), "");
}

#[test]
fn a_bad_map_or_design_entry_is_named_and_ignored() {
    let r = PageState::from_query("map=yes&dlo=abc&dtol=-1&dhi=200&dhi=300");
    let keys: Vec<&str> = r.problems.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(keys, ["map", "dlo", "dtol", "dhi"], "{:?}", r.problems);
    assert_says(&r.problems[2], &["tolerance"]);
    assert!(!r.state.map);
    let d = r.state.design.expect("dhi is good");
    assert_eq!((d.lo_n, d.hi_n, d.tol_um), (150.0, 200.0, 0.2));
}

#[test]
fn film_round_trips_through_the_url() {
    let mut s = PageState::from_query("preset=fig7").state;
    assert_eq!(s.film, Film::Lumped);
    assert!(!s.to_query().contains("film"), "the default is not written");
    s.film = Film::Reynolds;
    let q = s.to_query();
    assert!(q.contains("film=reynolds"), "{q}");
    let back = PageState::from_query(&q);
    assert!(back.problems.is_empty(), "{:?}", back.problems);
    assert_eq!(back.state, s);
}

#[test]
fn a_bad_film_is_a_problem_naming_film() {
    let r = PageState::from_query("film=finite-elements&km=2e5");
    assert_eq!(r.state.film, Film::Lumped);
    assert_eq!(r.problems.len(), 1, "{:?}", r.problems);
    assert_eq!(r.problems[0].key, "film");
    assert!(r.problems[0].message.contains("finite-elements"));
    let twice = PageState::from_query("film=reynolds&film=lumped");
    assert_eq!(twice.state.film, Film::Reynolds);
    assert_eq!(twice.problems[0].key, "film");
}
