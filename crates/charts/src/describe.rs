//! Charts that describe themselves: a plain-text sentence per steady chart from its
//! data ([`describe`], for `aria-label`/`figcaption` and screen readers) and the
//! plotted numbers as a table in display units ([`table`], "Show as table").

use crate::axis::num;
use crate::steady::{
    chart_xy, curves, fold_indices, in_window, labels, primary_index, shown, title,
};
use crate::{ChartKind, Scene, LEGEND_PASSIVE};
use aeropad_model::{CurvePoint, SteadyCurve};

mod load;
mod words;

use words::{gap_at, um, zone_name};

/// The plotted numbers of one chart, ready for an HTML table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Table {
    /// What the table shows (the chart's title).
    pub caption: String,
    /// Column headers with units, e.g. `gap h [µm]`.
    pub headers: Vec<String>,
    /// One row per drawn point, the cells formatted in display units.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// The table as CSV (RFC 4180: a header line, then one line a row, `\r\n` line
    /// ends; a cell with a comma, a quote or a line break is quoted). Numbers are
    /// written with an ASCII `-` in place of the display's minus sign (U+2212) and `∞`
    /// as `inf`, so that a spreadsheet reads them as numbers.
    pub fn csv(&self) -> String {
        let cell = |c: &str| {
            let c = c.replace('\u{2212}', "-").replace('∞', "inf");
            if c.contains([',', '"', '\n', '\r']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c
            }
        };
        let line = |cells: &[String]| {
            let v: Vec<String> = cells.iter().map(|c| cell(c)).collect();
            v.join(",") + "\r\n"
        };
        std::iter::once(&self.headers)
            .chain(&self.rows)
            .map(|r| line(r))
            .collect()
    }
}

/// The gap spans \[µm\] (larger gap first) of the runs of negative stiffness.
fn negative_spans(scene: &Scene, c: &SteadyCurve) -> Vec<(f64, f64)> {
    crate::steady::negative_runs(c, false)
        .into_iter()
        .filter_map(|(a, b)| {
            let hs: Vec<f64> = c.points[a..=b]
                .iter()
                .filter(|p| in_window(scene, p))
                .map(|p| p.h * 1e6)
                .collect();
            let hi = hs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let lo = hs.iter().copied().fold(f64::INFINITY, f64::min);
            (!hs.is_empty()).then_some((hi, lo))
        })
        .collect()
}

fn spans_text(spans: &[(f64, f64)]) -> String {
    let parts: Vec<String> = spans
        .iter()
        .map(|&(hi, lo)| format!("between {} and {} µm", um(hi), um(lo)))
        .collect();
    parts.join(" and ")
}

/// The in-window, drawn, finite points of `c` in chart coordinates, with the point.
fn drawn<'a>(
    kind: ChartKind,
    scene: &Scene,
    c: &'a SteadyCurve,
) -> Vec<((f64, f64), &'a CurvePoint)> {
    c.points
        .iter()
        .filter(|p| shown(kind, p) && in_window(scene, p))
        .map(|p| (chart_xy(kind, scene, p), p))
        .filter(|((x, y), _)| x.is_finite() && !y.is_nan())
        .collect()
}

/// The drawn point with the largest finite y.
fn y_max<'a>(pts: &[((f64, f64), &'a CurvePoint)]) -> Option<((f64, f64), &'a CurvePoint)> {
    pts.iter()
        .filter(|((_, y), _)| y.is_finite())
        .max_by(|a, b| a.0 .1.total_cmp(&b.0 .1))
        .copied()
}

fn describe_load(scene: &Scene, c: &SteadyCurve, pts: &[((f64, f64), &CurvePoint)]) -> String {
    let mut s = format!("Load capacity: {}", load::zones_text(c, scene));
    if let Some(((h, f), _)) = y_max(pts) {
        s += &format!("; maximum load {} N at {} µm", num(f, 0), um(h));
    }
    s
}

fn describe_flow(c: &SteadyCurve, pts: &[((f64, f64), &CurvePoint)]) -> String {
    let mut s = "Air consumption:".to_string();
    if let Some(((h, q), _)) = y_max(pts) {
        s += &format!(" peak {} Nl/min at {} µm", num(q, 2), um(h));
    }
    if let Some(cc) = gap_at(c, c.c) {
        s += &format!(" (point C at {} µm)", um(cc));
    }
    let widest = pts.iter().max_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
    if let Some(((h, q), _)) = widest {
        s += &format!("; {} Nl/min at the widest gap, {} µm", num(*q, 2), um(*h));
    }
    s
}

fn describe_membrane(scene: &Scene, c: &SteadyCurve, pts: &[((f64, f64), &CurvePoint)]) -> String {
    let mut s = "Membrane–nozzle distance:".to_string();
    if let Some(p) = c.b.and_then(|i| c.points.get(i)) {
        let (p1, x) = chart_xy(ChartKind::Membrane, scene, p);
        s += &format!(
            " pinned at {} µm up to P1 = {} MPa (by-pass), then",
            um(x),
            num(p1, 3)
        );
    }
    match y_max(pts) {
        Some(((p1, x), _)) => s + &format!(" up to {} µm at P1 = {} MPa", um(x), num(p1, 3)),
        None => s + " no points",
    }
}

fn describe_stiffness(scene: &Scene, c: &SteadyCurve, pts: &[((f64, f64), &CurvePoint)]) -> String {
    let mut s = "Static stiffness:".to_string();
    if let Some(((h, k), _)) = y_max(pts) {
        s += &format!(" largest finite {} N/µm at {} µm", num(k, 1), um(h));
    }
    let spans = negative_spans(scene, c);
    if !spans.is_empty() {
        s += &format!("; negative {}", spans_text(&spans));
    }
    let folds: Vec<String> = fold_indices(c)
        .into_iter()
        .filter(|&i| in_window(scene, &c.points[i]))
        .map(|i| um(c.points[i].h * 1e6))
        .collect();
    if !folds.is_empty() {
        s += &format!("; infinite at the fold at {} µm", folds.join(" and "));
    }
    s
}

/// A plain-text description of steady chart `kind` from the scene's primary curve
/// (gaps in µm with one decimal, loads in N, flows in Nl/min, P1 in MPa, k in N/µm),
/// e.g. "Load capacity: by-pass above 17.5 µm, regulation from 17.5 to 13.6 µm,
/// saturation below 13.6 µm; the gap narrows steadily as the load grows; maximum load
/// 561 N at 0.4 µm" (the load chart's wording for each shape of curve: `load`). Only
/// points inside the gap window count; a scene without series says so.
pub fn describe(kind: ChartKind, scene: &Scene) -> String {
    let Some(series) = scene.series.get(primary_index(scene)) else {
        return format!("{}: nothing to draw", title(kind).1);
    };
    let c = &series.curve;
    let pts = drawn(kind, scene, c);
    match kind {
        ChartKind::Load => describe_load(scene, c, &pts),
        ChartKind::Flow => describe_flow(c, &pts),
        ChartKind::Membrane => describe_membrane(scene, c, &pts),
        ChartKind::Stiffness => describe_stiffness(scene, c, &pts),
    }
}

/// Decimals of the x and y columns of chart `kind`.
fn decimals(kind: ChartKind) -> (usize, usize) {
    match kind {
        ChartKind::Load => (2, 1),
        ChartKind::Flow => (2, 2),
        ChartKind::Membrane => (4, 2),
        ChartKind::Stiffness => (2, 2),
    }
}

/// The points drawn in steady chart `kind` as a table in display units: columns x, y
/// (the axis labels) and the zone, with a first "curve" column when more than one
/// curve is drawn (a preset family, or a curve and the passive pad). Rows in the
/// curves' order (series as given, then the passive pad), points in traced order,
/// only those inside the gap window.
pub fn table(kind: ChartKind, scene: &Scene) -> Table {
    let ((xl, _), (yl, _)) = labels(kind);
    let all = curves(kind, scene);
    let named = all.len() > 1;
    let mut headers: Vec<String> = vec![xl.into(), yl.into(), "zone".into()];
    if named {
        headers.insert(0, "curve".into());
    }
    let (dx, dy) = decimals(kind);
    let mut rows = Vec::new();
    for (series, c) in all {
        let name = match series {
            Some(i) if scene.series[i].label.is_empty() => format!("curve {}", i + 1),
            Some(i) => scene.series[i].label.clone(),
            None => LEGEND_PASSIVE.to_string(),
        };
        for ((x, y), p) in drawn(kind, scene, c) {
            let mut row = vec![num(x, dx), num(y, dy), zone_name(p.zone).to_string()];
            if named {
                row.insert(0, name.clone());
            }
            rows.push(row);
        }
    }
    Table {
        caption: title(kind).0.to_string(),
        headers,
        rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{curve, point};
    use crate::Series;
    use aeropad_model::Zone::*;

    /// By-pass down to B = 10.9 µm, regulation to C = 8.2 µm with k < 0 at 10.2 and
    /// 9.1 µm, saturation below; 528 N at 5 µm.
    fn scene() -> Scene {
        let pts = vec![
            point(14.0, Bypass, 100.0, 30.0),
            point(12.0, Bypass, 200.0, 40.0),
            point(10.9, Regulation, 250.0, 20.0),
            point(10.2, Regulation, 280.0, -5.0),
            point(9.1, Regulation, 300.0, -8.0),
            point(8.2, Saturation, 350.0, 60.0),
            point(5.0, Saturation, 528.0, 100.0),
        ];
        Scene {
            series: vec![Series::new("valve", 0, curve(pts))],
            ..Scene::default()
        }
    }

    #[test]
    fn load_description_names_the_zones_and_the_maximum() {
        // The gap narrows at every point as the load grows: the zones are gap ranges
        // (the load chart reads the shape from h and F; the stiffness chart's
        // description reports the k < 0 points).
        assert_eq!(
            describe(ChartKind::Load, &scene()),
            "Load capacity: by-pass above 10.9 µm, regulation from 10.9 to 8.2 µm, \
             saturation below 8.2 µm; the gap narrows steadily as the load grows; \
             maximum load 528 N at 5.0 µm"
        );
    }

    #[test]
    fn other_descriptions_give_their_numbers() {
        let sc = scene();
        // Flow is 0.5 Nl/min per µm of gap in the constructed points.
        assert_eq!(
            describe(ChartKind::Flow, &sc),
            "Air consumption: peak 7.00 Nl/min at 14.0 µm (point C at 8.2 µm); \
             7.00 Nl/min at the widest gap, 14.0 µm"
        );
        // P1 = 0.2 MPa + 1 kPa/N, x = 10 µm + 0.01 µm/N.
        assert_eq!(
            describe(ChartKind::Membrane, &sc),
            "Membrane–nozzle distance: pinned at 12.5 µm up to P1 = 0.450 MPa (by-pass), \
             then up to 15.3 µm at P1 = 0.728 MPa"
        );
        assert_eq!(
            describe(ChartKind::Stiffness, &sc),
            "Static stiffness: largest finite 100.0 N/µm at 5.0 µm; negative between 10.2 \
             and 9.1 µm"
        );
    }

    #[test]
    fn description_follows_the_window_and_a_valve_that_never_regulates() {
        let mut sc = scene();
        sc.h_range_um = (9.5, 40.0);
        assert!(describe(ChartKind::Load, &sc).ends_with("maximum load 280 N at 10.2 µm"));
        let bypass = curve(vec![
            point(20.0, Bypass, 10.0, 2.0),
            point(4.0, Bypass, 90.0, 30.0),
        ]);
        let sc = Scene {
            series: vec![Series::new("", 0, bypass)],
            ..Scene::default()
        };
        assert_eq!(
            describe(ChartKind::Load, &sc),
            "Load capacity: the valve stays in by-pass (no regulation); maximum load 90 N at 4.0 µm"
        );
    }

    #[test]
    fn table_lists_the_plotted_points_in_display_units() {
        let mut sc = scene();
        let t = table(ChartKind::Load, &sc);
        assert_eq!(t.caption, "Load capacity F vs gap h");
        assert_eq!(t.headers, ["gap h [µm]", "load capacity F [N]", "zone"]);
        assert_eq!(t.rows.len(), 7);
        assert_eq!(t.rows[0], ["14.00", "100.0", "by-pass"]);
        assert_eq!(t.rows[6], ["5.00", "528.0", "saturation"]);
        let k = table(ChartKind::Stiffness, &sc);
        assert_eq!(k.rows[4], ["9.10", "\u{2212}8.00", "regulation"]);
        // With the passive pad the rows name their curve; the window drops points.
        sc.passive = Some(curve(vec![
            point(30.0, Passive, 1.0, 0.5),
            point(6.0, Passive, 400.0, 90.0),
        ]));
        sc.h_range_um = (0.0, 12.0);
        let t = table(ChartKind::Load, &sc);
        assert_eq!(t.headers[0], "curve");
        // 6 valve points at h ≤ 12 µm, 1 passive one.
        assert_eq!(t.rows.len(), 7);
        assert_eq!(t.rows[6], [LEGEND_PASSIVE, "6.00", "400.0", "passive"]);
        assert_eq!(t.rows[0][0], "valve");
        // The membrane chart has no passive pad.
        assert_eq!(table(ChartKind::Membrane, &sc).headers.len(), 3);
    }

    #[test]
    fn csv_quotes_what_needs_it_and_writes_plain_numbers() {
        let t = Table {
            caption: "c".into(),
            headers: vec!["x [µm]".into(), "note".into()],
            rows: vec![
                vec!["\u{2212}8.00".into(), "a, b".into()],
                vec!["\u{2212}∞".into(), "say \"hi\"".into()],
            ],
        };
        assert_eq!(
            t.csv(),
            "x [µm],note\r\n-8.00,\"a, b\"\r\n-inf,\"say \"\"hi\"\"\"\r\n"
        );
    }
}
