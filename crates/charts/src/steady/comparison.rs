//! [`Scene::comparison`]: curves drawn thin and dashed in their series' colours (the
//! lumped film next to the 2-D film), with one legend entry.

use super::layers::line_points;
use super::Build;
use crate::figure::{Dash, Figure, LegendEntry, Line, Swatch};
use crate::LEGEND_COMPARISON;

/// Width of a comparison line \[CSS px\].
const WIDTH: f64 = 1.4;

/// The comparison curves, dashed, under the series.
pub(crate) fn add_comparison(b: &Build<'_>, fig: &mut Figure) {
    for s in &b.scene.comparison {
        fig.lines.push(Line {
            points: line_points(b.kind, b.scene, &s.curve, b.y_span),
            color: b.theme.series(s.color),
            alpha: 0.9,
            width: WIDTH,
            dash: Dash::Dashed,
        });
    }
}

/// One legend entry for all comparison curves (none without any).
pub(crate) fn add_comparison_legend(b: &Build<'_>, fig: &mut Figure) {
    let Some(first) = b.scene.comparison.first() else {
        return;
    };
    fig.legend.push(LegendEntry {
        label: LEGEND_COMPARISON.into(),
        short_label: Some("lumped".into()),
        swatch: Swatch::Line {
            color: b.theme.series(first.color),
            width: WIDTH,
            dash: Dash::Dashed,
        },
        dimmed: false,
    });
}

#[cfg(test)]
mod tests {
    use crate::figure::Dash;
    use crate::steady::figure;
    use crate::{ChartKind, Scene, Series, LEGEND_COMPARISON};
    use aeropad_model::film2d::{curve_with_film, Film};
    use aeropad_model::{solve_curve, CurveOptions, Params};

    #[test]
    fn comparison_curves_are_dashed_with_one_legend_entry() {
        let p = Params::default();
        let opts = CurveOptions {
            min_points: 30,
            max_points: 60,
            ..CurveOptions::default()
        };
        let lumped = solve_curve(&p, &opts).expect("lumped");
        let film = curve_with_film(&p, &opts, Film::Reynolds).expect("2-D");
        let base = Scene {
            series: vec![Series::new("2-D", 0, film)],
            ..Scene::default()
        };
        let with = Scene {
            comparison: vec![Series::new("lumped", 0, lumped)],
            ..base.clone()
        };
        for kind in [ChartKind::Load, ChartKind::Flow, ChartKind::Stiffness] {
            let a = figure(kind, &base).expect("fig");
            let b = figure(kind, &with).expect("fig");
            assert_eq!(b.lines.len(), a.lines.len() + 1, "{kind:?}");
            let dashed =
                |f: &crate::Figure| f.lines.iter().filter(|l| l.dash == Dash::Dashed).count();
            assert_eq!(dashed(&b), dashed(&a) + 1, "{kind:?}");
            let n = |f: &crate::Figure| {
                f.legend
                    .iter()
                    .filter(|e| e.label == LEGEND_COMPARISON)
                    .count()
            };
            assert_eq!((n(&a), n(&b)), (0, 1), "{kind:?}");
        }
    }
}
