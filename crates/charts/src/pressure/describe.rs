//! The pressure map in words and numbers, as the steady charts have them
//! ([`crate::describe()`], [`crate::table()`]): a plain-text sentence from the field
//! ([`describe_pressure`], for `aria-describedby` and screen readers) and the field on
//! a coarse grid of nodes as a table ([`pressure_table`], "Show as table" and CSV).
//! Pressures in MPa (absolute, as the colour bar), positions in mm from the pad's centre.

use super::field::PressureMap;
use crate::axis::num;
use crate::describe::Table;

/// Caption stem of the pressure table and start of the description.
pub const PRESSURE_CAPTION: &str = "Pressure p(x, y)";

/// Most node columns (and rows) of the pressure table: every k-th node is listed so
/// that a row fits a page, the pad's edges always included.
pub const TABLE_NODES: usize = 13;

fn mpa(p: f64) -> String {
    num(p * 1e-6, 3)
}

fn mm(v: f64) -> String {
    num(v * 1e3, 1)
}

/// Trapezoid weight of node `k` of `n` along one side (half at the two ends), so the
/// weighted mean of the nodes is the mean of the bilinear field over the quarter pad.
fn weight(k: usize, n: usize) -> f64 {
    if k == 0 || k + 1 == n {
        0.5
    } else {
        1.0
    }
}

/// Area-weighted mean pressure over the pad \[Pa\] (the quarter stands for all four).
fn mean_pa(map: &PressureMap) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..map.nx {
        for j in 0..map.ny {
            let w = weight(i, map.nx) * weight(j, map.ny);
            num += w * map.p_pa[i * map.ny + j];
            den += w;
        }
    }
    num / den
}

/// "(±11.0, 0.0) mm" for quarter node (i, j): mirrored, a coordinate on an axis
/// has no sign.
fn position(map: &PressureMap, i: usize, j: usize) -> String {
    let coord = |k: usize| {
        let v = mm(k as f64 * map.cell_m);
        if k == 0 {
            v
        } else {
            format!("±{v}")
        }
    };
    format!("({}, {}) mm", coord(i), coord(j))
}

/// A plain-text description of the pressure map: the pad's size, the range of the
/// field from the edges' ambient pressure to its highest node and where that lies
/// (mirrored over the four quadrants), the area-weighted mean over the pad, and the
/// colour bar's range, e.g. "Pressure p(x, y) over the whole 60.0 × 30.0 mm pad: from
/// 0.101 MPa (ambient, at the edges) to 0.412 MPa at (±11.0, 0.0) mm; mean 0.201 MPa
/// over the pad; colour bar 0.101 to 0.450 MPa". A map that cannot be drawn says why.
pub fn describe_pressure(map: &PressureMap) -> String {
    if let Err(e) = map.validate() {
        return format!("{PRESSURE_CAPTION}: nothing to draw ({e})");
    }
    let (hx, hy) = map.half();
    let (k, p_max) = map
        .p_pa
        .iter()
        .copied()
        .enumerate()
        .min_by(|a, b| b.1.total_cmp(&a.1)) // the first node of the largest value
        .unwrap_or((0, map.pa_pa));
    let top = map.p_top_pa.unwrap_or(p_max).max(map.pa_pa);
    format!(
        "{PRESSURE_CAPTION} over the whole {} × {} mm pad: from {} MPa (ambient, at the \
         edges) to {} MPa at {}; mean {} MPa over the pad; colour bar {} to {} MPa",
        mm(2.0 * hx),
        mm(2.0 * hy),
        mpa(map.pa_pa),
        mpa(p_max),
        position(map, k / map.ny, k % map.ny),
        mpa(mean_pa(map)),
        mpa(map.pa_pa),
        mpa(top),
    )
}

/// Indices 0, s, 2s, … of `n` nodes with the smallest stride s that keeps at most
/// [`TABLE_NODES`] of them, the last node always included.
fn every_kth(n: usize, stride: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..n).step_by(stride).collect();
    if v.last() != Some(&(n - 1)) {
        v.push(n - 1);
    }
    v
}

/// The field of the quarter pad x ≥ 0, y ≥ 0 (the other quadrants mirror it) as a
/// table in MPa: one column per listed x \[mm\], one row per listed y \[mm\] from the
/// long edge (largest y) down to the centre line, as the map shows it. Every k-th
/// node along both sides (the same k, the smallest that keeps at most
/// [`TABLE_NODES`] along the longer side), the edges always listed. A map that cannot
/// be drawn gives a table without rows.
pub fn pressure_table(map: &PressureMap) -> Table {
    let caption = format!("{PRESSURE_CAPTION} [MPa] on the quarter pad x ≥ 0, y ≥ 0");
    if map.validate().is_err() {
        return Table {
            caption,
            headers: vec!["y [mm] \\ x [mm]".to_string()],
            rows: Vec::new(),
        };
    }
    let longest = map.nx.max(map.ny);
    let stride = (longest - 1).div_ceil(TABLE_NODES - 1).max(1);
    let (xs, ys) = (every_kth(map.nx, stride), every_kth(map.ny, stride));
    let mut headers = vec!["y [mm] \\ x [mm]".to_string()];
    headers.extend(xs.iter().map(|&i| mm(i as f64 * map.cell_m)));
    let rows = ys
        .iter()
        .rev()
        .map(|&j| {
            let mut row = vec![mm(j as f64 * map.cell_m)];
            row.extend(xs.iter().map(|&i| mpa(map.p_pa[i * map.ny + j])));
            row
        })
        .collect();
    Table {
        caption: format!(
            "{caption}, nodes {} mm apart",
            mm(stride as f64 * map.cell_m)
        ),
        headers,
        rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quarter pad of `nx` × `ny` nodes 1 mm apart with p = pa + c·x (c in Pa/m):
    /// a linear field whose pad mean is pa + c·(A/2)/2 exactly.
    fn linear(nx: usize, ny: usize, c: f64) -> PressureMap {
        let pa = 1e5;
        PressureMap {
            nx,
            ny,
            cell_m: 1e-3,
            p_pa: (0..nx * ny)
                .map(|k| pa + c * (k / ny) as f64 * 1e-3)
                .collect(),
            pa_pa: pa,
            p_top_pa: None,
            loop_m: (0.02, 0.01),
            orifice_d_m: 0.3e-3,
            scale: 1.0,
            dark: false,
        }
    }

    #[test]
    fn the_mean_of_a_linear_field_is_its_value_at_the_middle() {
        // 31 × 16 nodes: the quarter is 30 × 15 mm, the pad 60 × 30 mm.
        let m = linear(31, 16, 1e7);
        let want = 1e5 + 1e7 * 0.015;
        assert!((mean_pa(&m) - want).abs() < 1e-6 * want);
    }

    #[test]
    fn description_names_the_range_its_place_and_the_mean() {
        // p rises 0.01 MPa per mm of x: 0.400 MPa at x = 30 mm on every row; the first
        // node of the largest value is on the x axis.
        let m = linear(31, 16, 1e7);
        assert_eq!(
            describe_pressure(&m),
            "Pressure p(x, y) over the whole 60.0 × 30.0 mm pad: from 0.100 MPa (ambient, \
             at the edges) to 0.400 MPa at (±30.0, 0.0) mm; mean 0.250 MPa over the pad; \
             colour bar 0.100 to 0.400 MPa"
        );
        let m = PressureMap {
            p_top_pa: Some(0.45e6),
            ..m
        };
        assert!(describe_pressure(&m).ends_with("colour bar 0.100 to 0.450 MPa"));
    }

    #[test]
    fn a_bad_map_is_described_with_its_error() {
        let mut m = linear(5, 3, 1e7);
        m.p_pa.pop();
        let d = describe_pressure(&m);
        assert!(
            d.starts_with("Pressure p(x, y): nothing to draw (pressure map:"),
            "{d}"
        );
        assert!(pressure_table(&m).rows.is_empty());
    }

    #[test]
    fn table_lists_every_kth_node_with_the_edges() {
        // 31 × 16 nodes: stride 3 (30 / 12 = 2.5, rounded up) lists x = 0, 3, …, 30 mm
        // and y = 0, 3, …, 15 mm.
        let m = linear(31, 16, 1e7);
        let t = pressure_table(&m);
        assert_eq!(t.headers.len(), 1 + 11);
        assert_eq!(t.headers[1], "0.0");
        assert_eq!(t.headers[11], "30.0");
        assert_eq!(t.rows.len(), 6);
        // First row: the long edge y = 15 mm; last: the centre line.
        assert_eq!(t.rows[0][0], "15.0");
        assert_eq!(t.rows[5][0], "0.0");
        // p = 0.1 MPa + 0.01 MPa/mm · x.
        assert_eq!(t.rows[2][1], "0.100");
        assert_eq!(t.rows[2][4], "0.190");
        assert_eq!(t.rows[2][11], "0.400");
        assert!(t.caption.ends_with("nodes 3.0 mm apart"), "{}", t.caption);
        // A grid that is not a multiple of the stride still ends at its edge.
        let t = pressure_table(&linear(30, 5, 1e7));
        assert_eq!(t.headers.last().map(String::as_str), Some("29.0"));
        assert_eq!(t.rows[0][0], "4.0");
    }
}
