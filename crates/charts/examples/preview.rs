//! Writes SVG previews of every chart: the default curve, the preset families, a
//! phone-sized rendering at scale 2 and the dark theme.
//!
//! `cargo run -p aeropad-charts --features svg --example preview -- [OUT_DIR]`
//! (default `target/chart-previews`). Convert with e.g. `rsvg-convert -o x.png x.svg`.

use aeropad_charts::{render_svg, ChartKind, Scene, Series};
use aeropad_model::{presets, solve_curve, solve_passive, CurveOptions, Params};
use std::error::Error;
use std::path::PathBuf;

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
            // A 390 px phone at devicePixelRatio 2, and the dark theme.
            let phone = Scene {
                scale: 2.0,
                ..scene.clone()
            };
            let dark = Scene {
                dark: true,
                ..scene.clone()
            };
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
    println!("previews in {}", out.display());
    Ok(())
}
