//! The measurement file: what reads, and every refusal naming its row and column.

use aeropad_fit::{
    fit, parse_keys, parse_measurement_bytes, parse_measurements, DataError, FitError, FitSpec,
    Quantity, MAX_BYTES,
};
use aeropad_model::Params;

fn refused(text: &str) -> DataError {
    parse_measurements(text).expect_err("refused")
}

#[test]
fn comments_blank_lines_and_optional_columns_read() {
    let text = "# rig 3, 2026\nload_n, h_um ,flow_nl_min,p1_mpa,x_um,h_um_sd\n\n100,12.5,4.1,0.2,14,0.1\n# a comment between rows\n200,8,3.9,0.25,18,0.2\n";
    let d = parse_measurements(text).unwrap();
    assert_eq!(d.load, [100.0, 200.0]);
    let q: Vec<Quantity> = d.series.iter().map(|s| s.quantity).collect();
    assert_eq!(
        q,
        [Quantity::Gap, Quantity::Flow, Quantity::P1, Quantity::X]
    );
    let gap = d.series_of(Quantity::Gap).unwrap();
    assert_eq!(gap.values, [12.5, 8.0]);
    assert_eq!(gap.sd.as_deref(), Some(&[0.1, 0.2][..]));
    assert_eq!(d.series_of(Quantity::P1).unwrap().per_si, 1e-6);
    assert!(d.warnings().is_empty());
}

#[test]
fn extra_columns_are_ignored_with_a_warning_naming_them() {
    let d = parse_measurements("temp_c,load_n,h_um,zone\n20,100,12,bypass\n21,150,10,bypass\n")
        .unwrap();
    assert_eq!(d.ignored, ["temp_c", "zone"]);
    let w = d.warnings();
    assert_eq!(w.len(), 1);
    assert!(w[0].contains("temp_c") && w[0].contains("zone"), "{w:?}");
}

#[test]
fn a_value_that_is_not_a_number_names_row_and_column() {
    // Row 2 is the second data row: the comment line is not counted.
    let e = refused("load_n,h_um\n100,12\n# note\n150,abc\n");
    assert_eq!((e.row(), e.column()), (Some(2), Some("h_um")));
    let msg = e.to_string();
    assert!(
        msg.contains("row 2") && msg.contains("`h_um`") && msg.contains("abc"),
        "{msg}"
    );
    for bad in ["NaN", "inf", "0x10", "1e400", ""] {
        let e = refused(&format!("load_n,h_um\n{bad},12\n"));
        assert_eq!(
            (e.row(), e.column()),
            (Some(1), Some("load_n")),
            "{bad}: {e}"
        );
    }
}

#[test]
fn negative_gap_or_load_is_refused() {
    let e = refused("load_n,h_um\n100,12\n150,-3\n");
    assert_eq!((e.row(), e.column()), (Some(2), Some("h_um")));
    assert!(e.to_string().contains("gap must be > 0"), "{e}");
    let e = refused("load_n,h_um\n100,0\n");
    assert_eq!(e.column(), Some("h_um"));
    let e = refused("load_n,h_um\n-1,12\n");
    assert_eq!((e.row(), e.column()), (Some(1), Some("load_n")));
    assert!(e.to_string().contains("load must be ≥ 0"), "{e}");
    let e = refused("load_n,h_um,h_um_sd\n1,12,0\n");
    assert_eq!(e.column(), Some("h_um_sd"));
}

#[test]
fn a_missing_required_column_is_named() {
    assert_eq!(
        refused("load_n,flow_nl_min\n1,2\n"),
        DataError::MissingColumn { column: "h_um" }
    );
    assert_eq!(
        refused("h_um\n12\n"),
        DataError::MissingColumn { column: "load_n" }
    );
    let e = refused("load_n,h_um,p1_pa,p1_mpa\n1,2,3,4\n");
    assert!(
        e.to_string().contains("p1_mpa") && e.to_string().contains("p1_pa"),
        "{e}"
    );
}

#[test]
fn rows_of_the_wrong_width_are_refused() {
    let e = refused("load_n,h_um\n1,2\n3\n");
    assert_eq!(e.row(), Some(2));
    assert!(e.to_string().contains("1 fields, the header has 2"), "{e}");
}

#[test]
fn empty_binary_and_oversized_files_are_refused() {
    assert_eq!(refused(""), DataError::Empty);
    assert_eq!(refused("# only a comment\n\n"), DataError::Empty);
    assert_eq!(refused("load_n,h_um\n"), DataError::NoRows);
    let e = parse_measurement_bytes(b"load_n,h_um\n1,\x002\n").unwrap_err();
    assert!(matches!(e, DataError::Binary { offset: 14, .. }), "{e}");
    let e = parse_measurement_bytes(b"load_n,h_um\n1,\xff\n").unwrap_err();
    assert!(e.to_string().contains("invalid UTF-8"), "{e}");
    let big = vec![b'1'; MAX_BYTES as usize + 1];
    let e = parse_measurement_bytes(&big).unwrap_err();
    assert!(matches!(e, DataError::TooLarge { .. }), "{e}");
    assert!(e.to_string().contains("10 MB"), "{e}");
}

#[test]
fn unknown_repeated_or_whole_number_keys_are_refused() {
    let e = parse_keys("km,bogus").unwrap_err();
    assert!(
        matches!(&e, FitError::UnknownKey { key, .. } if key == "bogus"),
        "{e}"
    );
    assert!(e.to_string().contains("`bogus`"));
    assert_eq!(
        parse_keys("km,km").unwrap_err(),
        FitError::RepeatedKey { key: "km" }
    );
    assert_eq!(
        parse_keys("n").unwrap_err(),
        FitError::NotContinuous { key: "n" }
    );
    assert_eq!(parse_keys("km,,xn").unwrap_err(), FitError::EmptyKey);
    assert_eq!(parse_keys(" km , xn ").unwrap().len(), 2);
}

#[test]
fn fewer_points_than_parameters_plus_two_are_refused() {
    let d = parse_measurements("load_n,h_um\n100,12\n150,10\n200,8\n250,6\n").unwrap();
    let spec = FitSpec::parse("km,xn,xbp").unwrap();
    let e = fit(&Params::default(), &d, &spec).unwrap_err();
    assert_eq!(
        e,
        FitError::TooFewPoints {
            points: 4,
            params: 3,
            needed: 5
        }
    );
    assert!(e.to_string().contains("at least 5 rows"), "{e}");
}
