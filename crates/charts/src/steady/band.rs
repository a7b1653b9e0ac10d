//! A tolerance study's gap band on the load chart ([`crate::Scene::gap_band`]): the
//! band's dashed outline (5 % edge up, 95 % edge down) with one legend entry.

use crate::figure::{Dash, Figure, LegendEntry, Line, Swatch};
use crate::theme::Theme;
use crate::tolerance::{GapBand, LEGEND_GAP_BAND};
use crate::ChartKind;

/// The gap band's outline and legend entry on the load chart (nothing elsewhere).
pub(crate) fn add_gap_band(
    kind: ChartKind,
    band: Option<&GapBand>,
    theme: &Theme,
    fig: &mut Figure,
) {
    let Some(band) = band.filter(|b| !b.load_n.is_empty()) else {
        return;
    };
    if kind != ChartKind::Load {
        return;
    }
    let color = theme.operating;
    fig.lines.push(Line {
        points: band.outline(),
        color,
        alpha: 0.9,
        width: 1.6,
        dash: Dash::Dashed,
    });
    fig.legend.push(LegendEntry {
        label: LEGEND_GAP_BAND.into(),
        short_label: Some("5–95 % gap".into()),
        swatch: Swatch::Line {
            color,
            width: 1.6,
            dash: Dash::Dashed,
        },
        dimmed: false,
    });
}

#[cfg(test)]
mod tests {
    use crate::tolerance::{GapBand, LEGEND_GAP_BAND};
    use crate::{ChartKind, Scene, Series};
    use aeropad_model::{solve_curve, CurveOptions, Params};

    fn scene(band: Option<GapBand>) -> Scene {
        let curve = solve_curve(&Params::default(), &CurveOptions::default()).expect("curve");
        Scene {
            series: vec![Series::new("", 0, curve)],
            gap_band: band,
            ..Scene::default()
        }
    }

    #[test]
    fn the_band_is_drawn_on_the_load_chart_only() {
        let band = GapBand {
            load_n: vec![150.0, 200.0, 250.0],
            h05_um: vec![Some(10.0), Some(9.0), Some(8.0)],
            h95_um: vec![Some(11.0), Some(10.0), Some(9.0)],
        };
        let s = scene(Some(band.clone()));
        let load = super::super::figure(ChartKind::Load, &s).unwrap();
        assert!(load.legend.iter().any(|e| e.label == LEGEND_GAP_BAND));
        assert!(load.lines.iter().any(|l| l.points == band.outline()));
        for kind in [ChartKind::Flow, ChartKind::Membrane, ChartKind::Stiffness] {
            let fig = super::super::figure(kind, &s).unwrap();
            assert!(
                fig.legend.iter().all(|e| e.label != LEGEND_GAP_BAND),
                "{kind:?}"
            );
        }
        let none = super::super::figure(ChartKind::Load, &scene(None)).unwrap();
        assert!(none.legend.iter().all(|e| e.label != LEGEND_GAP_BAND));
    }
}
