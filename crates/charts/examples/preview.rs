//! Writes SVG previews of every chart: the default curve, the preset families, a
//! phone-sized rendering at scale 2 and the dark theme; then the teaching drawings on
//! `fig11` at 120 N with a −20 N step: operating point and unstable stretches on the
//! steady charts, the four step charts (whole run, mid-animation, touchdown, no
//! equilibrium), the dynamic stiffness and the schematic (desktop, phone, dark).
//!
//! `cargo run -p aeropad-charts --example preview -- [OUT_DIR]`
//! (default `target/chart-previews`). With `rsvg-convert` installed, every SVG is also
//! converted to PNG.

use aeropad_charts::{
    render_chart_svg, render_svg, ChartKind, DynStiffScene, Prediction, Scene, SchematicScene,
    Series, StabilityMarks, StepKind, StepScene,
};
use aeropad_model::dynamics::{
    dynamic_stiffness, stability_along, stability_at, step_response, DynStiffConfig, MassScan,
    Transient, TransientConfig,
};
use aeropad_model::{
    point_at_load, presets, solve_curve, solve_passive, CurveOptions, CurvePoint, Params,
};
use std::error::Error;
use std::path::{Path, PathBuf};

/// The phone (a 390 px phone at devicePixelRatio 2) and dark-theme variants of scene
/// `$base` of type `$T` (`$base` is evaluated once per variant).
macro_rules! phone_and_dark {
    ($T:ident, $base:expr) => {
        (
            $T {
                scale: 2.0,
                ..$base
            },
            $T {
                dark: true,
                ..$base
            },
        )
    };
}

fn scene_of(name: &str) -> Result<Scene, Box<dyn Error>> {
    let opts = CurveOptions::default();
    if name == "default" {
        let p = Params::default();
        let curve = solve_curve(&p, &opts)?;
        // The operating point at 300 N (on the saturation branch of the default curve).
        let marker = curve
            .points
            .iter()
            .min_by(|a, b| (a.load - 300.0).abs().total_cmp(&(b.load - 300.0).abs()))
            .copied();
        return Ok(Scene {
            series: vec![Series {
                label: "valve-fed pad (k_m = 1.8e5 N/m, x_n = −20 µm)".into(),
                color: 0,
                curve,
                primary: true,
            }],
            passive: Some(solve_passive(&p, &opts)?),
            marker,
            ..Scene::default()
        });
    }
    let preset = presets::preset(name).ok_or_else(|| format!("unknown preset {name}"))?;
    let mut series = Vec::new();
    for (i, m) in preset.family.iter().enumerate() {
        let curve = solve_curve(&m.params, &opts)?;
        series.push(Series {
            label: m.label.clone(),
            color: i,
            curve,
            primary: m.params == preset.params,
        });
    }
    Ok(Scene {
        series,
        passive: Some(solve_passive(&preset.params, &opts)?),
        ..Scene::default()
    })
}

fn main() -> Result<(), Box<dyn Error>> {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| "target/chart-previews".into());
    std::fs::create_dir_all(&out)?;
    for name in ["default", "fig7", "fig10", "fig11"] {
        let scene = scene_of(name)?;
        // Figure building + SVG writing of the four charts (a proxy for the canvas cost).
        let t0 = std::time::Instant::now();
        let mut bytes = 0;
        for kind in ChartKind::ALL {
            bytes += render_svg(kind, &scene, 640, 420)?.len();
        }
        println!(
            "{name}: 4 charts in {:.2} ms, {} kB of SVG",
            t0.elapsed().as_secs_f64() * 1e3,
            bytes / 1000
        );
        for kind in ChartKind::ALL {
            let svg = render_svg(kind, &scene, 640, 420)?;
            std::fs::write(out.join(format!("{name}-{}.svg", kind.name())), svg)?;
        }
        if name == "default" || name == "fig7" {
            let (phone, dark) = phone_and_dark!(Scene, scene.clone());
            for kind in ChartKind::ALL {
                std::fs::write(
                    out.join(format!("{name}-{}-phone.svg", kind.name())),
                    render_svg(kind, &phone, 780, 560)?,
                )?;
                std::fs::write(
                    out.join(format!("{name}-{}-dark.svg", kind.name())),
                    render_svg(kind, &dark, 640, 420)?,
                )?;
            }
        }
    }
    teaching(&out)?;
    png_previews(&out);
    println!("previews in {}", out.display());
    Ok(())
}

/// Converts every SVG in `out` to PNG with `rsvg-convert` when it is installed.
fn png_previews(out: &Path) {
    let Ok(entries) = std::fs::read_dir(out) else {
        return;
    };
    let mut n = 0;
    for e in entries.flatten() {
        let svg = e.path();
        if svg.extension().is_some_and(|x| x == "svg") {
            let png = svg.with_extension("png");
            let ok = std::process::Command::new("rsvg-convert")
                .arg("-o")
                .arg(&png)
                .arg(&svg)
                .status()
                .is_ok_and(|s| s.success());
            if !ok {
                println!("rsvg-convert unavailable or failed: SVG previews only");
                return;
            }
            n += 1;
        }
    }
    println!("{n} PNG previews");
}

/// Writes `svg` to `out/name`.
fn save(out: &Path, name: &str, svg: String) -> Result<(), Box<dyn Error>> {
    std::fs::write(out.join(name), svg)?;
    Ok(())
}

/// The prediction the step charts show for a load of `load` N.
fn prediction_at(p: &Params, load: f64) -> Prediction {
    match point_at_load(p, load) {
        Ok(q) => Prediction::Steady(q),
        Err(_) => Prediction::NoEquilibrium,
    }
}

/// The dynamics drawings on fig11: operating point 120 N, step −20 N.
fn teaching(out: &Path) -> Result<(), Box<dyn Error>> {
    let preset = presets::preset("fig11").ok_or("no fig11")?;
    let p = preset.params;
    let (load, step) = (120.0, preset.step_n.unwrap_or(-20.0));
    let cfg = TransientConfig {
        duration: 0.06,
        ..TransientConfig::default()
    };
    let (start, run) = step_response(&p, load, step, &cfg)?;
    teach_steady(out, &preset, &start)?;
    teach_steps(out, &p, &start, &run, load, step)?;
    // A heavy moving mass: unstable, touchdown.
    let heavy = Params { mass: 50.0, ..p };
    let (hstart, hrun) = step_response(&heavy, load, step, &cfg)?;
    let td = StepScene {
        prediction: prediction_at(&p, load + step),
        unstable: !stability_at(&heavy, &hstart, &MassScan::default())?.stable,
        h_contact_m: Some(p.h_contact),
        ..StepScene::new(&hrun)
    };
    for kind in [StepKind::Gap, StepKind::P1] {
        let name = format!("step-{}-touchdown.svg", kind.name());
        save(out, &name, render_svg(kind, &td, 640, 360)?)?;
    }
    // A step no equilibrium carries.
    let big = 1200.0;
    let (_, brun) = step_response(&p, load, big, &cfg)?;
    let none = StepScene {
        prediction: prediction_at(&p, load + big),
        h_contact_m: Some(p.h_contact),
        ..StepScene::new(&brun)
    };
    save(
        out,
        "step-gap-noeq.svg",
        render_svg(StepKind::Gap, &none, 640, 360)?,
    )?;
    teach_dynstiff(out, &p, &start)?;
    let touchdown = SchematicScene {
        flow_ref: Some(start.flow * 1.6),
        ..SchematicScene::from_sample(&heavy, hrun.samples.last().ok_or("empty")?)?
    };
    teach_schematic(out, &p, &start, &run, touchdown)
}

/// Steady charts of `preset` with the operating point and the stability at two masses.
fn teach_steady(
    out: &Path,
    preset: &presets::Preset,
    start: &CurvePoint,
) -> Result<(), Box<dyn Error>> {
    let p = preset.params;
    let opts = CurveOptions::default();
    let curve = solve_curve(&p, &opts)?;
    for mass in [0.5, 2.0] {
        let pm = Params { mass, ..p };
        let flags = stability_along(&pm, &curve)?;
        let scene = Scene {
            series: vec![Series {
                label: preset.family[0].label.clone(),
                color: 0,
                curve: curve.clone(),
                primary: true,
            }],
            passive: Some(solve_passive(&p, &opts)?),
            operating: Some(*start),
            stability: Some(StabilityMarks {
                mass_kg: mass,
                series: vec![Some(flags)],
                passive: None,
            }),
            ..Scene::default()
        };
        for kind in ChartKind::ALL {
            let name = format!("teach-steady-m{mass}-{}.svg", kind.name());
            save(out, &name, render_svg(kind, &scene, 640, 420)?)?;
        }
    }
    Ok(())
}

/// The step charts of `run`: whole, mid-animation, phone and dark.
fn teach_steps(
    out: &Path,
    p: &Params,
    start: &CurvePoint,
    run: &Transient,
    load: f64,
    step: f64,
) -> Result<(), Box<dyn Error>> {
    let whole = StepScene {
        prediction: prediction_at(p, load + step),
        unstable: !stability_at(p, start, &MassScan::default())?.stable,
        h_contact_m: Some(p.h_contact),
        ..StepScene::new(run)
    };
    let mid = StepScene {
        t_now_s: Some(0.012),
        ..whole.clone()
    };
    let (phone, dark) = phone_and_dark!(StepScene, mid.clone());
    let shots = [
        ("whole", &whole, 640, 360),
        ("mid", &mid, 640, 360),
        ("phone", &phone, 780, 600),
        ("dark", &dark, 640, 360),
    ];
    for kind in StepKind::ALL {
        let k = kind.name();
        for (tag, sc, w, h) in shots {
            save(
                out,
                &format!("step-{k}-{tag}.svg"),
                render_svg(kind, sc, w, h)?,
            )?;
        }
    }
    Ok(())
}

/// The dynamic stiffness at `start`: desktop, phone and dark.
fn teach_dynstiff(out: &Path, p: &Params, start: &CurvePoint) -> Result<(), Box<dyn Error>> {
    let ds = dynamic_stiffness(p, start, &DynStiffConfig::default())?;
    let dsc = DynStiffScene::new(&ds);
    let (phone, dark) = phone_and_dark!(DynStiffScene, dsc.clone());
    save(out, "dynstiff.svg", render_chart_svg(&dsc, 640, 520)?.0)?;
    save(
        out,
        "dynstiff-phone.svg",
        render_chart_svg(&phone, 780, 900)?.0,
    )?;
    save(
        out,
        "dynstiff-dark.svg",
        render_chart_svg(&dark, 640, 520)?.0,
    )
}

/// Schematic: the operating point, a transient sample mid-step, phone, dark, touchdown.
fn teach_schematic(
    out: &Path,
    p: &Params,
    start: &CurvePoint,
    run: &Transient,
    touchdown: SchematicScene,
) -> Result<(), Box<dyn Error>> {
    let steady = SchematicScene::from_point(p, start)?;
    let sample = run
        .samples
        .iter()
        .min_by(|a, b| (a.t - 0.002).abs().total_cmp(&(b.t - 0.002).abs()))
        .copied()
        .ok_or("no sample")?;
    let moving = SchematicScene {
        flow_ref: Some(start.flow * 1.6),
        ..SchematicScene::from_sample(p, &sample)?
    };
    let (phone, dark) = phone_and_dark!(SchematicScene, steady);
    let shots: [(&str, SchematicScene, u32, u32); 5] = [
        ("schematic.svg", steady, 760, 460),
        ("schematic-sample.svg", moving, 760, 460),
        ("schematic-phone.svg", phone, 780, 920),
        ("schematic-dark.svg", dark, 760, 460),
        ("schematic-touchdown.svg", touchdown, 760, 460),
    ];
    for (name, sc, w, h) in shots {
        save(out, name, render_chart_svg(&sc, w, h)?.0)?;
    }
    Ok(())
}
