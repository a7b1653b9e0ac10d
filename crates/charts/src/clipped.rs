//! The labels of the markers a chart drew at its edge (value beyond the axis), for
//! test hooks and screen-reader text: the same rule and the same text as the edge
//! arrow ([`crate::figure`]'s marks), computed from the scene and the drawn layout.

use crate::axis::Layout;
use crate::figure::marks::edge_value;
use crate::steady::{chart_xy, shown};
use crate::{ChartKind, Scene};

/// The edge labels (true vertical values, e.g. "−97") of the operating point and the
/// hovered point where `kind`'s drawn `layout` cannot show them; empty when both are
/// inside the axes (or absent).
pub fn clipped_labels(kind: ChartKind, scene: &Scene, layout: &Layout) -> Vec<String> {
    [scene.operating.as_ref(), scene.marker.as_ref()]
        .into_iter()
        .flatten()
        .filter(|p| shown(kind, p))
        .map(|p| chart_xy(kind, scene, p))
        .filter(|&(x, y)| !inside(layout, x, y))
        .map(|(_, y)| edge_value(y))
        .collect()
}

fn inside(layout: &Layout, x: f64, y: f64) -> bool {
    let (fx, fy) = (layout.x.fraction(x), layout.y.fraction(y));
    (0.0..=1.0).contains(&fx) && (0.0..=1.0).contains(&fy)
}

#[cfg(test)]
mod tests {
    use super::clipped_labels;
    use crate::test_util::{curve, point};
    use crate::{render_svg_layout, ChartKind, Scene, Series};
    use aeropad_model::Zone;

    fn scene(k_op: f64) -> Scene {
        let pts = (0..30)
            .map(|i| {
                point(
                    2.0 + i as f64,
                    Zone::Regulation,
                    100.0 - i as f64,
                    -35.0 + i as f64,
                )
            })
            .collect();
        let mut op = point(16.0, Zone::Regulation, 120.0, k_op);
        op.stiffness = k_op * 1e6;
        Scene {
            series: vec![Series::new("s", 0, curve(pts))],
            operating: Some(op),
            ..Scene::default()
        }
    }

    #[test]
    fn clipped_operating_point_is_labelled_with_its_true_value() {
        let s = scene(-97.0);
        let (_, layout) = render_svg_layout(ChartKind::Stiffness, &s, 640, 400).unwrap();
        assert!(layout.y.min > -97.0, "the axis does not reach the value");
        assert_eq!(clipped_labels(ChartKind::Stiffness, &s, &layout), ["−97"]);
    }

    #[test]
    fn a_marker_inside_the_axes_is_not_listed() {
        let s = scene(-20.0);
        let (_, layout) = render_svg_layout(ChartKind::Stiffness, &s, 640, 400).unwrap();
        assert!(clipped_labels(ChartKind::Stiffness, &s, &layout).is_empty());
    }
}
