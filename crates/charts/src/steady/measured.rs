//! The measured points of a test rig over the model's curves
//! ([`crate::Scene::measured`]): open squares on the load and flow charts (against the
//! measured gap) and on the membrane chart (x against P1, where both were measured),
//! with one legend entry. Points outside the axes are left out, not clamped: a
//! measurement drawn at the edge would read as a value there.

use super::Build;
use crate::figure::{Figure, LegendEntry, Marker, Shape, Swatch};
use crate::fit::{MeasuredPoint, LEGEND_MEASURED};
use crate::ChartKind;

/// Where `p` goes on chart `kind` (display units), if that chart shows it.
pub(crate) fn measured_xy(kind: ChartKind, p: &MeasuredPoint) -> Option<(f64, f64)> {
    let xy = match kind {
        ChartKind::Load => Some((p.h_um, p.load_n)),
        ChartKind::Flow => p.flow_nl_min.map(|q| (p.h_um, q)),
        ChartKind::Membrane => p.p1_mpa.zip(p.x_um),
        ChartKind::Stiffness => None,
    }?;
    (xy.0.is_finite() && xy.1.is_finite()).then_some(xy)
}

/// The measured points' markers and legend entry (none when this chart shows none).
pub(crate) fn add_measured(b: &Build<'_>, fig: &mut Figure) {
    let color = b.theme.text;
    let before = fig.markers.len();
    for p in &b.scene.measured {
        if let Some(at) = measured_xy(b.kind, p) {
            fig.markers.push(Marker {
                at,
                shape: Shape::Square,
                size: 3.5,
                fill: None,
                stroke: Some(color),
                label: None,
                guides: false,
                clamp: false,
                edge_label: false,
            });
        }
    }
    if fig.markers.len() > before {
        fig.legend.push(LegendEntry {
            label: LEGEND_MEASURED.to_string(),
            short_label: None,
            swatch: Swatch::Marker {
                shape: Shape::Square,
                fill: None,
                stroke: Some(color),
            },
            dimmed: false,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Scene, Series};
    use aeropad_model::{solve_curve, CurveOptions, Params};

    fn point(h: f64, f: f64, flow: Option<f64>) -> MeasuredPoint {
        MeasuredPoint {
            h_um: h,
            load_n: f,
            flow_nl_min: flow,
            p1_mpa: None,
            x_um: None,
        }
    }

    fn scene(measured: Vec<MeasuredPoint>) -> Scene {
        let curve = solve_curve(&Params::default(), &CurveOptions::default()).expect("curve");
        Scene {
            series: vec![Series::new("", 0, curve)],
            measured,
            ..Scene::default()
        }
    }

    fn squares(fig: &Figure) -> usize {
        fig.markers
            .iter()
            .filter(|m| m.shape == Shape::Square)
            .count()
    }

    #[test]
    fn each_chart_draws_the_points_it_has_both_coordinates_of() {
        let s = scene(vec![
            point(10.0, 200.0, Some(1.0)),
            point(20.0, 100.0, None),
        ]);
        let count = |k| squares(&super::super::figure(k, &s).unwrap());
        assert_eq!(count(ChartKind::Load), 2);
        assert_eq!(count(ChartKind::Flow), 1);
        assert_eq!(count(ChartKind::Membrane), 0);
        assert_eq!(count(ChartKind::Stiffness), 0);
        let load = super::super::figure(ChartKind::Load, &s).unwrap();
        let square = load
            .markers
            .iter()
            .find(|m| m.shape == Shape::Square)
            .unwrap();
        assert_eq!(square.at, (10.0, 200.0));
        assert!(load.legend.iter().any(|e| e.label == LEGEND_MEASURED));
    }

    #[test]
    fn without_measurements_the_charts_have_no_measured_legend() {
        let fig = super::super::figure(ChartKind::Load, &scene(Vec::new())).unwrap();
        assert_eq!(squares(&fig), 0);
        assert!(fig.legend.iter().all(|e| e.label != LEGEND_MEASURED));
    }
}
