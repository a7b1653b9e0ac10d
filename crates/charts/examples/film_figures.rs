//! Writes the figures of docs/MODEL.md §10.6: the three presets' load and flow curves
//! with the 2-D Reynolds film (solid) and the paper's lumped film (dashed), as SVG.
//!
//! `cargo run --release -p aeropad-charts --example film_figures -- [OUT_DIR]`
//! (default `docs/figures`).

use aeropad_charts::{render_svg, ChartKind, Scene, Series};
use aeropad_model::film2d::{curve_with_film, Film};
use aeropad_model::{presets, CurveOptions};
use std::error::Error;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn Error>> {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/figures".into()),
    );
    std::fs::create_dir_all(&out)?;
    let opts = CurveOptions::default();
    for name in presets::NAMES {
        let preset = presets::preset(name).ok_or_else(|| format!("unknown preset {name}"))?;
        let (mut series, mut comparison) = (Vec::new(), Vec::new());
        for (i, m) in preset.family.iter().enumerate() {
            let film = curve_with_film(&m.params, &opts, Film::Reynolds)?;
            let lumped = curve_with_film(&m.params, &opts, Film::Lumped)?;
            let mut s = Series::new(format!("{} (2-D)", m.label), i, film);
            s.primary = m.params == preset.params;
            series.push(s);
            comparison.push(Series::new(m.label.clone(), i, lumped));
        }
        let scene = Scene {
            series,
            comparison,
            ..Scene::default()
        };
        for (kind, tag) in [(ChartKind::Load, "load"), (ChartKind::Flow, "flow")] {
            let path = out.join(format!("film-{name}-{tag}.svg"));
            std::fs::write(&path, render_svg(kind, &scene, 640, 420)?)?;
            println!("{}", path.display());
        }
    }
    Ok(())
}
