//! The design map in words and numbers, as the steady charts have them
//! ([`crate::describe()`], [`crate::table()`]): a plain-text sentence from the computed
//! cells ([`describe_map`], for `aria-describedby` and screen readers) and the cells
//! as a table in display units ([`map_table`], "Show as table" and CSV). Display
//! units come from the key table (`k_m` in N/m, `x_n` in µm), the flat band in N.

use super::scene::{MapScene, COLORBAR_LABEL, KM_AXIS_LABEL, MAP_CAPTION, XN_AXIS_LABEL};
use crate::axis::num;
use crate::describe::Table;
use aeropad_model::design::{Class, MapCell};
use aeropad_model::params::{self, Key};

/// A key of the key table by name (`km`, `xn`: both are always there).
fn key(name: &str) -> &'static Key {
    params::key(name).unwrap_or_else(|| unreachable!("key {name} is in KEYS"))
}

/// "k_m = 250000 N/m, x_n = −12.0 µm" for a point of the plane (SI in).
fn at(km: f64, xn: f64) -> String {
    let (k, x) = (key("km"), key("xn"));
    format!(
        "k_m = {} {}, x_n = {} {}",
        num(k.from_si(km), 0),
        k.unit,
        num(x.from_si(xn), 1),
        x.unit
    )
}

/// The computed cells (not the coarser parents drawn in their place).
fn computed(scene: &MapScene) -> impl Iterator<Item = &MapCell> {
    scene.cells.iter().flatten()
}

/// "38 overcompensated, 20 compensated, 6 none" (classes with no cell left out).
fn class_counts(scene: &MapScene) -> String {
    let parts: Vec<String> = Class::ALL
        .into_iter()
        .rev()
        .map(|c| (c, computed(scene).filter(|m| m.class == c).count()))
        .filter(|&(_, n)| n > 0)
        .map(|(c, n)| format!("{n} {}", c.as_str()))
        .collect();
    parts.join(", ")
}

/// "; widest flat band 42 N at k_m = …, x_n = …" or nothing when no cell has a band.
fn widest_band(scene: &MapScene) -> String {
    let best = computed(scene)
        .filter(|c| c.band_width() > 0.0)
        .max_by(|a, b| a.band_width().total_cmp(&b.band_width()));
    match best {
        Some(c) => format!(
            "; widest flat band {} N at {}",
            num(c.band_width(), 0),
            at(c.km, c.xn)
        ),
        None => "; no cell has a flat band".to_string(),
    }
}

/// The cell (i, j) of the grid that holds (k_m, x_n), or `None` outside the map.
fn cell_index(scene: &MapScene, km: f64, xn: f64) -> Option<(usize, usize)> {
    let spec = &scene.spec;
    let (a, b) = spec.km_range;
    let (c, d) = spec.xn_range;
    let fx = (km.ln() - a.ln()) / (b.ln() - a.ln());
    let fy = (xn - c) / (d - c);
    let inside = |f: f64| (0.0..=1.0).contains(&f);
    if !(inside(fx) && inside(fy)) {
        return None;
    }
    let idx = |f: f64| ((f * spec.n as f64).floor() as usize).min(spec.n - 1);
    Some((idx(fx), idx(fy)))
}

/// "; current k_m = …, x_n = … (compensated, flat band 12 N)".
fn current(scene: &MapScene) -> String {
    let Some((km, xn)) = scene.current else {
        return String::new();
    };
    let shown = cell_index(scene, km, xn).and_then(|(i, j)| scene.shown(i, j));
    let what = match shown {
        Some(c) if c.band_width() > 0.0 => {
            format!(
                " ({}, flat band {} N)",
                c.class.as_str(),
                num(c.band_width(), 0)
            )
        }
        Some(c) => format!(" ({})", c.class.as_str()),
        None => String::new(),
    };
    format!("; current {}{what}", at(km, xn))
}

/// "; the threshold line crosses 12 of 16 rows".
fn threshold(scene: &MapScene) -> String {
    if scene.threshold.is_empty() {
        return String::new();
    }
    let found = scene
        .threshold
        .iter()
        .filter(|(_, km)| km.is_some())
        .count();
    format!(
        "; the threshold line crosses {found} of {} rows",
        scene.threshold.len()
    )
}

/// A plain-text description of the design map from its computed cells: how many of
/// the grid are computed, over which ranges, how many of each class, the widest flat
/// band and where, the current point with its cell's class, the threshold line and
/// the design optimum, e.g. "Design map: 64 of 64 cells over k_m 50000 to 600000 N/m
/// (log) and x_n −40.0 to 10.0 µm; 30 overcompensated, 20 compensated, 14 none; widest
/// flat band 42 N at k_m = 180000 N/m, x_n = −12.0 µm". A map without cells says so.
pub fn describe_map(scene: &MapScene) -> String {
    let (k, x) = (key("km"), key("xn"));
    let spec = &scene.spec;
    let total = spec.n * spec.n;
    let done = scene.done();
    let mut s = format!(
        "Design map: {done} of {total} cells over k_m {} to {} {} (log) and x_n {} to {} {}",
        num(k.from_si(spec.km_range.0), 0),
        num(k.from_si(spec.km_range.1), 0),
        k.unit,
        num(x.from_si(spec.xn_range.0), 1),
        num(x.from_si(spec.xn_range.1), 1),
        x.unit
    );
    if done == 0 {
        s += "; no cell computed yet";
    } else {
        s += &format!("; {}{}", class_counts(scene), widest_band(scene));
    }
    s += &current(scene);
    s += &threshold(scene);
    if let Some((km, xn)) = scene.optimum {
        s += &format!("; design optimum at {}", at(km, xn));
    }
    s
}

/// The computed cells of the map as a table in display units: k_m \[N/m\], x_n \[µm\]
/// (the cell's centre, the key table's units), the class, the flat band's width and
/// its ends F₁, F₂ \[N\] (empty without a band). One row a computed cell, in the
/// grid's order (x_n rows from the bottom, k_m rising along each); cells not computed
/// yet are left out.
pub fn map_table(scene: &MapScene) -> Table {
    let (k, x) = (key("km"), key("xn"));
    let rows = computed(scene)
        .map(|c| {
            let (lo, hi) = c.band.map_or((String::new(), String::new()), |b| {
                (num(b.load_lo, 1), num(b.load_hi, 1))
            });
            vec![
                num(k.from_si(c.km), 0),
                num(x.from_si(c.xn), 2),
                c.class.as_str().to_string(),
                num(c.band_width(), 1),
                lo,
                hi,
            ]
        })
        .collect();
    Table {
        caption: MAP_CAPTION.to_string(),
        headers: vec![
            KM_AXIS_LABEL.to_string(),
            XN_AXIS_LABEL.to_string(),
            "class".to_string(),
            COLORBAR_LABEL.to_string(),
            "band from F₁ [N]".to_string(),
            "band to F₂ [N]".to_string(),
        ],
        rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeropad_model::design::{FlatBand, GapRange, MapSpec};

    /// A 2 × 2 map over k_m 1e4 … 1e6 N/m and x_n −40 … 0 µm; the cell centres are at
    /// k_m = 1e4.5 and 1e5.5 N/m (31623 and 316228), x_n = −30 and −10 µm.
    fn spec() -> MapSpec {
        MapSpec {
            n: 2,
            km_range: (1e4, 1e6),
            xn_range: (-40e-6, 0.0),
            ..MapSpec::new(2)
        }
    }

    fn cell(spec: &MapSpec, i: usize, j: usize, class: Class, band: Option<(f64, f64)>) -> MapCell {
        MapCell {
            km: spec.km(i),
            xn: spec.xn(j),
            class,
            reason: None,
            band: band.map(|(load_lo, load_hi)| FlatBand {
                load_lo,
                load_hi,
                gaps: GapRange {
                    h_min: 9.9e-6,
                    h_max: 10.1e-6,
                },
            }),
        }
    }

    fn scene() -> MapScene {
        let spec = spec();
        let mut s = MapScene::new(spec);
        s.cells[0] = Some(cell(&spec, 0, 0, Class::Unregulated, None));
        s.cells[1] = Some(cell(&spec, 1, 0, Class::Compensated, Some((100.0, 112.0))));
        s.cells[3] = Some(cell(
            &spec,
            1,
            1,
            Class::Overcompensated,
            Some((150.0, 190.0)),
        ));
        s
    }

    #[test]
    fn description_counts_the_classes_and_names_the_widest_band() {
        let s = scene();
        assert_eq!(
            describe_map(&s),
            "Design map: 3 of 4 cells over k_m 10000 to 1000000 N/m (log) and x_n \
             \u{2212}40.0 to 0.0 µm; 1 overcompensated, 1 compensated, 1 none; widest flat \
             band 40 N at k_m = 316228 N/m, x_n = \u{2212}10.0 µm"
        );
    }

    #[test]
    fn description_gives_the_current_cell_the_threshold_and_the_optimum() {
        let mut s = scene();
        // (2e5 N/m, −35 µm) lies in cell (1, 0): compensated, 12 N.
        s.current = Some((2e5, -35e-6));
        s.threshold = vec![(-30e-6, Some(5e4)), (-10e-6, None)];
        s.optimum = Some((3e5, -12e-6));
        let d = describe_map(&s);
        assert!(
            d.ends_with(
                "; current k_m = 200000 N/m, x_n = \u{2212}35.0 µm (compensated, flat band 12 N); \
                 the threshold line crosses 1 of 2 rows; design optimum at k_m = 300000 N/m, \
                 x_n = \u{2212}12.0 µm"
            ),
            "{d}"
        );
        // A current point off the map has no cell to name.
        s.current = Some((5e6, -35e-6));
        assert!(describe_map(&s).contains("x_n = \u{2212}35.0 µm; the threshold"));
    }

    #[test]
    fn a_map_without_cells_says_so() {
        let d = describe_map(&MapScene::new(spec()));
        assert!(d.starts_with("Design map: 0 of 4 cells"), "{d}");
        assert!(d.ends_with("; no cell computed yet"), "{d}");
    }

    #[test]
    fn table_lists_the_computed_cells_in_display_units() {
        let t = map_table(&scene());
        assert_eq!(t.caption, MAP_CAPTION);
        assert_eq!(t.headers.len(), 6);
        assert_eq!(t.headers[0], KM_AXIS_LABEL);
        assert_eq!(t.headers[3], COLORBAR_LABEL);
        // Three computed cells, grid order: (0, 0), (1, 0), (1, 1).
        assert_eq!(t.rows.len(), 3);
        assert_eq!(t.rows[0], ["31623", "\u{2212}30.00", "none", "0.0", "", ""]);
        assert_eq!(
            t.rows[1],
            [
                "316228",
                "\u{2212}30.00",
                "compensated",
                "12.0",
                "100.0",
                "112.0"
            ]
        );
        assert_eq!(t.rows[2][1], "\u{2212}10.00");
        assert_eq!(t.rows[2][3], "40.0");
    }
}
