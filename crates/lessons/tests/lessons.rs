//! Every built-in lesson, checked at its live state: parsed, states checked against the
//! key table, every template rendered (no missing quantity, every number finite),
//! every `expect` held, every target an element of the page.

use aeropad_lessons::{
    parse_lesson, quantities_at, validate_step, Group, Kind, LessonError, LessonLink, Library,
    StepError, StepState, Template, TemplateError, BUILTIN, QUANTITIES,
};
use aeropad_model::params::KEYS;
use aeropad_model::point_at_load;
use aeropad_model::presets::preset;
use std::collections::BTreeSet;
use std::path::Path;

const INDEX_HTML: &str = include_str!("../../../index.html");

/// Ids in index.html, plus those the page generates for each key's control.
fn page_ids() -> BTreeSet<String> {
    let mut ids: BTreeSet<String> = INDEX_HTML
        .split(" id=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .map(String::from)
        .collect();
    for k in KEYS {
        ids.insert(k.key.to_string());
        ids.insert(format!("{}-num", k.key));
    }
    ids
}

#[test]
fn every_lesson_validates_at_its_live_state() {
    let lib = Library::builtin().unwrap();
    assert!(lib.lessons().len() >= 3);
    let ids = page_ids();
    let is_id = |id: &str| ids.contains(id);
    for lesson in lib.lessons() {
        let t0 = std::time::Instant::now();
        let steps = lesson.validate(&is_id).unwrap_or_else(|e| panic!("{e}"));
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        println!(
            "# {} ({} steps, computed in {ms:.0} ms)",
            lesson.title,
            steps.len()
        );
        let mut previous: Option<&str> = None;
        for (i, (q, r)) in steps.iter().enumerate() {
            assert!(q.numbers.values().all(|v| v.is_finite()));
            println!("{}. {}", i + 1, r.text);
            if let (Some(a), Some(b)) = (&r.question, &r.answer) {
                println!("   Q: {a}\n   A: {b}");
            }
            assert_ne!(
                previous,
                Some(r.text.as_str()),
                "{} step {}",
                lesson.name,
                i + 1
            );
            previous = Some(&r.text);
        }
    }
}

#[test]
fn the_lessons_directory_is_exactly_the_builtin_list() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../lessons");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".json"))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = BUILTIN.iter().map(|(f, _)| f.to_string()).collect();
    listed.sort();
    assert_eq!(
        on_disk, listed,
        "add new lesson files to aeropad_lessons::BUILTIN"
    );
    for (file, json) in BUILTIN {
        assert_eq!(std::fs::read_to_string(dir.join(file)).unwrap(), *json);
    }
}

#[test]
fn the_compiled_lessons_are_the_json_files() {
    // build.rs compiles schema::BUILTIN_FILES to postcard bytes for the page; the JSON
    // files, read and checked here, are what they must decode to, in the same order.
    let files: Vec<&str> = BUILTIN.iter().map(|(f, _)| *f).collect();
    assert_eq!(files, aeropad_lessons::schema::BUILTIN_FILES);
    let from_json = Library::from_files(BUILTIN).expect("the JSON files parse");
    assert_eq!(
        Library::builtin().expect("the compiled lessons decode"),
        from_json
    );
    assert_eq!(
        from_json.names(),
        ["why-a-valve", "overcompensation", "tuning"]
    );
}

#[test]
fn the_teachers_readme_documents_every_quantity() {
    let readme = include_str!("../../../lessons/README.md");
    for q in QUANTITIES {
        assert!(
            readme.contains(&format!("`{}`", q.name)),
            "{} is not in lessons/README.md",
            q.name
        );
    }
}

/// The teaching example: fig11 at 120 N, "−97 N/µm: the valve's share −103
/// outweighs the pad's +6" — and the same numbers straight from the model.
#[test]
fn fig11_at_120_n_renders_the_models_stiffness() {
    let state: StepState = serde_json::from_str(r#"{"preset":"fig11","load_n":120}"#).unwrap();
    let t = Template::parse(
        "at {load_n:0} N the stiffness is {k_n_per_um:0} N/µm: the valve's share \
         {k_valve_n_per_um:0} outweighs the pad's {k_passive_n_per_um:+0}",
    )
    .unwrap();
    let q = quantities_at(&state, &[Group::Point].into()).unwrap();
    let text = t.render(&q).unwrap();
    assert_eq!(
        text,
        "at 120 N the stiffness is −97 N/µm: the valve's share −103 outweighs the pad's +6"
    );
    let p = point_at_load(&preset("fig11").unwrap().params, 120.0).unwrap();
    let model = format!("{:.0}", p.stiffness * 1e-6).replace('-', "−");
    assert!(
        text.contains(&format!("is {model} N/µm")),
        "{text} vs {model}"
    );
    // And in the built-in lesson's first step, at the same state.
    let lib = Library::builtin().unwrap();
    let step = lib.step("overcompensation", 1).unwrap();
    let (_, r) = validate_step(step, &|_| true).unwrap();
    assert!(r.text.contains("−97 N/µm"), "{}", r.text);
}

#[test]
fn every_quantity_is_produced_by_a_full_computation() {
    let all: BTreeSet<Group> = QUANTITIES.iter().map(|q| q.group).collect();
    let state: StepState =
        serde_json::from_str(r#"{"preset":"fig11","load_n":120,"step_n":-20}"#).unwrap();
    let q = quantities_at(&state, &all).unwrap();
    for x in QUANTITIES {
        let found = match x.kind {
            Kind::Number => q.numbers.contains_key(x.name),
            Kind::Word => q.words.contains_key(x.name),
        } || q.unavailable.contains_key(x.name);
        assert!(found, "{} is not computed", x.name);
    }
    for name in q.numbers.keys().chain(q.words.keys()) {
        assert!(
            aeropad_lessons::quantity_info(name).is_some(),
            "{name} is not in the table"
        );
    }
    // fig11 has one fold: the second is unavailable, with the reason.
    assert!(q.unavailable["fold2_h_um"].contains("1 fold"));
}

#[test]
fn unknown_lessons_and_steps_are_typed_errors_naming_them() {
    let lib = Library::builtin().unwrap();
    match lib.get("nope").unwrap_err() {
        LessonError::UnknownLesson { name, known } => {
            assert_eq!(name, "nope");
            assert!(known.contains("overcompensation"));
        }
        e => panic!("{e}"),
    }
    let n = lib.get("tuning").unwrap().steps.len();
    for step in [0, n + 1] {
        assert_eq!(
            lib.step("tuning", step).unwrap_err(),
            LessonError::UnknownStep {
                lesson: "tuning".into(),
                step,
                count: n
            }
        );
    }
    let link = LessonLink::parse("?lesson=why-a-valve&step=2")
        .unwrap()
        .unwrap();
    let (l, s) = lib.open(&link).unwrap();
    assert_eq!((l.name.as_str(), s), ("why-a-valve", &l.steps[1]));
}

/// A minimal lesson with `step` as its every step.
fn lesson_json(name: &str, steps: usize, step: &str) -> String {
    let steps = vec![step; steps].join(",");
    format!(r#"{{"name":"{name}","title":"T","summary":"S.","steps":[{steps}]}}"#)
}

const GOOD_STEP: &str = r#"{"title":"t","state":{"preset":"fig11","load_n":120},"target":"chart-load",
    "text":"k is {k_n_per_um:0} N/µm. It is negative."}"#;

#[test]
fn broken_lessons_are_refused_naming_what_is_wrong() {
    let ok = lesson_json("demo", 4, GOOD_STEP);
    parse_lesson("demo.json", &ok).unwrap();
    assert!(matches!(
        parse_lesson("other.json", &ok),
        Err(LessonError::FileName { .. })
    ));
    assert_eq!(
        parse_lesson("demo.json", &lesson_json("demo", 3, GOOD_STEP)).unwrap_err(),
        LessonError::StepCount {
            lesson: "demo".into(),
            count: 3
        }
    );
    assert!(matches!(
        parse_lesson("demo.json", "{\"name\":1}"),
        Err(LessonError::Parse { file, .. }) if file == "demo.json"
    ));
    let in_step = |step: &str| match parse_lesson("demo.json", &lesson_json("demo", 4, step)) {
        Err(LessonError::InStep {
            lesson,
            step: 1,
            source,
        }) if lesson == "demo" => source,
        other => panic!("{other:?}"),
    };
    let bad_key = GOOD_STEP.replace(r#""load_n":120"#, r#""load_n":120,"params":{"km":1}"#);
    assert!(matches!(in_step(&bad_key), StepError::Param(e) if e.key() == "km"));
    let bad_q = GOOD_STEP.replace("k_n_per_um", "k_typo");
    assert!(matches!(in_step(&bad_q),
        StepError::Template { field: "text", source: TemplateError::UnknownQuantity { name } } if name == "k_typo"));
    let bad_target = GOOD_STEP.replace("chart-load", "#x<y");
    assert!(matches!(in_step(&bad_target), StepError::Target { .. }));
    let bad_expect = GOOD_STEP.replace(
        r#""text""#,
        r#""expect":[{"quantity":"zone","min":1}],"text""#,
    );
    assert!(
        matches!(in_step(&bad_expect), StepError::Expect { quantity, .. } if quantity == "zone")
    );
}

#[test]
fn validation_at_the_state_catches_what_parsing_cannot() {
    let lib = Library::from_files(&[("demo.json", &lesson_json("demo", 4, GOOD_STEP))]).unwrap();
    let step = &lib.get("demo").unwrap().steps[0];
    let (_, r) = validate_step(step, &|_| true).unwrap();
    assert_eq!(r.text, "k is −97 N/µm. It is negative.");
    assert!(matches!(
        validate_step(step, &|_| false),
        Err(StepError::Target { .. })
    ));
    // A claim the numbers contradict.
    let mut wrong = step.clone();
    wrong.expect = serde_json::from_str(r#"[{"quantity":"k_n_per_um","min":0}]"#).unwrap();
    assert!(matches!(
        validate_step(&wrong, &|_| true),
        Err(StepError::Expect { .. })
    ));
    // A load the curve cannot carry.
    let mut heavy = step.clone();
    heavy.state.load_n = Some(5000.0);
    assert!(matches!(
        validate_step(&heavy, &|_| true),
        Err(StepError::LoadOutOfRange { .. })
    ));
    // One sentence is not a step's text.
    let mut short = step.clone();
    short.text = "k is {k_n_per_um:0} N/µm.".into();
    assert!(matches!(
        validate_step(&short, &|_| true),
        Err(StepError::Sentences { count: 1, .. })
    ));
    // A quantity the state does not have.
    let mut fold2 = step.clone();
    fold2.text = "Second fold at {fold2_h_um:1} µm. Yes.".into();
    assert!(matches!(
        validate_step(&fold2, &|_| true),
        Err(StepError::Template {
            source: TemplateError::Unavailable { .. },
            ..
        })
    ));
}
