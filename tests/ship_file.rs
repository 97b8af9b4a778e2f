//! Ship files: the tanker loads, saving round-trips, and every kind of bad
//! input is rejected with `file:line:` and the field's name.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

use std::path::PathBuf;

use proptest::prelude::*;
use quadrant::ship::file::ShipFile;
use quadrant::ship::io::{
    ShipFileError, load_ship_file, parse_ship_file, save_ship_file, ship_file_to_toml,
};
use quadrant::ship::validate::validate;
use quadrant::toml_source::parse_toml;

const ORIGIN: &str = "ships/bad.toml";

fn tanker_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml")
}

fn tanker_text() -> String {
    std::fs::read_to_string(tanker_path()).expect("read ships/tanker.toml")
}

fn tanker() -> ShipFile {
    load_ship_file(&tanker_path()).expect("tanker loads")
}

/// The tanker text with `from` (which must occur exactly once) replaced.
fn mutated(from: &str, to: &str) -> String {
    let text = tanker_text();
    assert_eq!(text.matches(from).count(), 1, "`{from}` must occur once");
    text.replacen(from, to, 1)
}

/// 1-based number of the one line of `text` that starts with `prefix`
/// (ignoring indentation).
fn line_of(text: &str, prefix: &str) -> usize {
    let lines: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.trim_start().starts_with(prefix))
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(lines.len(), 1, "`{prefix}` must start exactly one line");
    lines[0]
}

/// Parses `text`, expecting a one-line error that names origin, line and field.
fn rejection(text: &str, line: usize, field: &str) -> String {
    let message = match parse_ship_file(text, ORIGIN) {
        Ok(_) => panic!("accepted a bad ship file (expected an error about {field})"),
        Err(e) => e.to_string(),
    };
    assert!(!message.contains('\n'), "multi-line message: {message}");
    assert!(
        message.starts_with(&format!("{ORIGIN}:{line}: ")),
        "expected {ORIGIN}:{line}: in {message}"
    );
    assert!(message.contains(field), "expected `{field}` in {message}");
    message
}

#[test]
fn tanker_loads_with_the_papers_values() {
    let ship = tanker();
    assert_eq!(ship.name, "HSVA tanker (model 2507)");
    assert_eq!(ship.dimensions.Lpp_m, 290.0);
    assert_eq!(ship.rudder.table.delta_e_deg.len(), 6);
    assert_eq!(ship.rudder.table.C_LR0.len(), 6);
    assert_eq!(ship.rudder.table.C_DR0.len(), 6);
    assert_eq!(ship.propeller.CT.cos_eps, 1.02);
    assert_eq!(ship.propeller.blades, 5);
    assert!(validate(&ship).is_ok());
}

#[test]
fn save_then_load_is_identical() {
    let ship = tanker();
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("copy.toml");
    save_ship_file(&ship, &path).expect("save");
    let back = load_ship_file(&path).expect("load saved file");
    assert_eq!(back, ship);
    let text = std::fs::read_to_string(&path).expect("read saved file");
    assert!(text.starts_with('#'), "header comment missing: {text}");
    assert_eq!(text, ship_file_to_toml(&ship));
    // Saving again over the existing file works too.
    save_ship_file(&back, &path).expect("overwrite");
}

#[test]
fn save_refuses_an_invalid_ship_and_writes_nothing() {
    let mut ship = tanker();
    ship.wake.t = 1.5;
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("bad.toml");
    let err = save_ship_file(&ship, &path).expect_err("invalid ship saved");
    assert!(matches!(err, ShipFileError::Invalid { .. }));
    let message = err.to_string();
    assert!(message.contains("bad.toml: field `wake.t`"), "{message}");
    assert!(!path.exists());
}

#[test]
fn missing_file_error_names_the_path() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ships/no_such_ship.toml");
    let message = load_ship_file(&path)
        .expect_err("loaded a missing file")
        .to_string();
    assert!(message.contains("no_such_ship.toml"), "{message}");
    assert!(!message.contains('\n'));
}

#[test]
fn rejects_unknown_top_level_key() {
    let text = mutated("estimated = false\n", "estimated = false\nspeed_kn = 3.0\n");
    let m = rejection(&text, line_of(&text, "speed_kn = 3.0"), "speed_kn");
    assert!(m.contains("top-level table"), "{m}");
    assert!(m.contains("expected one of"), "{m}");
}

#[test]
fn rejects_unknown_key_in_sub_table() {
    let text = mutated("k_NR = 0.12", "k_NR = 0.12\nk_XR = 1.0");
    let m = rejection(&text, line_of(&text, "k_XR"), "k_XR");
    assert!(m.contains("in [rudder]"), "{m}");
}

#[test]
fn rejects_missing_key() {
    let text = mutated("Lpp_m = 290.0 ", "# Lpp removed ");
    let m = rejection(&text, line_of(&text, "[dimensions]"), "Lpp_m");
    assert!(m.contains("in [dimensions]: missing field `Lpp_m`"), "{m}");
}

#[test]
fn rejects_missing_key_in_nested_table() {
    let text = mutated("C_DR0 = [", "C_XR0 = [");
    let m = rejection(&text, line_of(&text, "C_XR0"), "C_XR0");
    assert!(m.contains("in [rudder.table]"), "{m}");
}

#[test]
fn rejects_string_where_number_expected() {
    let text = mutated("B_m = 47.5", "B_m = \"wide\"");
    let m = rejection(&text, line_of(&text, "B_m ="), "B_m");
    assert!(m.contains("in [dimensions]"), "{m}");
    assert!(m.contains("expected f64"), "{m}");
}

#[test]
fn rejects_table_where_number_expected() {
    let text = mutated("B_m = 47.5", "B_m = { value = 47.5 }");
    rejection(&text, line_of(&text, "B_m ="), "B_m");
}

#[test]
fn rejects_wrong_type_in_array() {
    let text = mutated("C_LR0 = [0.0, 0.2401", "C_LR0 = [0.0, \"x\"");
    rejection(&text, line_of(&text, "C_LR0 = ["), "C_LR0[1]");
}

#[test]
fn rejects_syntax_error() {
    let text = mutated("B_m = 47.5", "B_m = = 47.5");
    let m = rejection(&text, line_of(&text, "B_m ="), "syntax");
    assert!(m.contains("TOML syntax error"), "{m}");
}

#[test]
fn rejects_unclosed_table_header() {
    let text = mutated("[wake]", "[wake");
    rejection(&text, line_of(&text, "[wake"), "syntax");
}

#[test]
fn rejects_nan() {
    let text = mutated("Cb = 0.805", "Cb = nan");
    let m = rejection(&text, line_of(&text, "Cb = nan"), "dimensions.Cb");
    assert!(m.contains("NaN is not a finite number"), "{m}");
}

#[test]
fn rejects_infinity() {
    let text = mutated("D_m = 7.91", "D_m = inf");
    let m = rejection(&text, line_of(&text, "D_m ="), "propeller.D_m");
    assert!(m.contains("expected a finite number > 0"), "{m}");
}

#[test]
fn rejects_nan_in_a_coefficient_that_only_needs_to_be_finite() {
    let text = mutated("a9 = -6.732", "a9 = -nan");
    rejection(&text, line_of(&text, "a9 = -nan"), "cross_flow.a9");
}

#[test]
fn rejects_negative_length() {
    let text = mutated("B_m = 47.5", "B_m = -47.5");
    let m = rejection(&text, line_of(&text, "B_m ="), "dimensions.B_m");
    assert!(m.contains("-47.5"), "{m}");
}

#[test]
fn rejects_zero_diameter() {
    let text = mutated("D_m = 7.91", "D_m = 0.0");
    rejection(&text, line_of(&text, "D_m ="), "propeller.D_m");
}

#[test]
fn rejects_block_coefficient_above_one() {
    let text = mutated("Cb = 0.805", "Cb = 1.2");
    let m = rejection(&text, line_of(&text, "Cb ="), "dimensions.Cb");
    assert!(m.contains("(0, 1]"), "{m}");
}

#[test]
fn rejects_rudder_table_out_of_order() {
    let text = mutated(
        "delta_e_deg = [0.0, 15.0, 30.0,",
        "delta_e_deg = [0.0, 30.0, 15.0,",
    );
    let m = rejection(
        &text,
        line_of(&text, "delta_e_deg ="),
        "rudder.table.delta_e_deg[2]",
    );
    assert!(m.contains("increasing"), "{m}");
}

#[test]
fn rejects_rudder_table_out_of_order_on_the_elements_line() {
    // One element a line: the error points at the offending element.
    let text = mutated(
        "delta_e_deg = [0.0, 15.0, 30.0, 45.0, 50.0, 90.0]",
        "delta_e_deg = [\n  0.0,\n  15.0,\n  30.0,\n  45.0,\n  44.0,\n  90.0,\n]",
    );
    rejection(&text, line_of(&text, "44.0"), "rudder.table.delta_e_deg[4]");
}

#[test]
fn rejects_rudder_arrays_of_unequal_length() {
    let text = mutated("C_LR0 = [0.0, 0.2401, ", "C_LR0 = [0.0, ");
    let m = rejection(&text, line_of(&text, "C_LR0 = ["), "rudder.table.C_LR0");
    assert!(m.contains("same length"), "{m}");
}

#[test]
fn rejects_wake_fraction_of_one() {
    let text = mutated("w_ship = 0.37", "w_ship = 1.0");
    let m = rejection(&text, line_of(&text, "w_ship ="), "wake.w_ship");
    assert!(m.contains("[0, 1)"), "{m}");
}

#[test]
fn rejects_too_few_blades_and_negative_blades() {
    let text = mutated("blades = 5", "blades = 1");
    rejection(&text, line_of(&text, "blades ="), "propeller.blades");
    let text = mutated("blades = 5", "blades = -5");
    rejection(&text, line_of(&text, "blades ="), "blades");
}

#[test]
fn rejects_an_unsupported_propeller_arrangement() {
    // One propeller cannot turn outward; a pair must.
    let text = mutated("rotation = \"right\"", "rotation = \"outward\"");
    let m = rejection(&text, line_of(&text, "rotation ="), "propeller.rotation");
    assert!(m.contains("\"right\" or \"left\""), "{m}");
    let text = mutated("count = 1 ", "count = 2 ");
    let m = rejection(&text, line_of(&text, "rotation ="), "propeller.rotation");
    assert!(m.contains("\"outward\" or \"inward\""), "{m}");
    let text = mutated("count = 1 ", "count = 3 ");
    let m = rejection(&text, line_of(&text, "count ="), "propeller.count");
    assert!(m.contains("expected 1") && m.contains("or 2"), "{m}");
    let text = mutated("rotation = \"right\"", "rotation = \"clockwise\"");
    rejection(&text, line_of(&text, "rotation ="), "rotation");
}

#[test]
fn rejects_side_force_on_a_symmetric_pair() {
    let text = mutated("count = 1 ", "count = 2 ").replacen(
        "rotation = \"right\"",
        "rotation = \"inward\"",
        1,
    );
    // The tanker's single-screw Y_PT+ would be silently ignored on a pair.
    let m = rejection(&text, line_of(&text, "Y_PT_plus ="), "propeller.Y_PT_plus");
    assert!(m.contains("expected 0.0"), "{m}");
}

#[test]
fn example_messages() {
    // Shown with --nocapture; documents the format.
    for (from, to) in [
        ("Lpp_m = 290.0 ", "# "),
        ("B_m = 47.5", "B_m = -47.5"),
        ("B_m = 47.5", "B_m = \"wide\""),
    ] {
        if let Err(e) = parse_ship_file(&mutated(from, to), ORIGIN) {
            println!("{e}");
        }
    }
}

/// Every float of the ship, in field order, for bit-exact comparison.
fn float_bits(ship: &ShipFile) -> Vec<u64> {
    let value = toml::Value::try_from(ship).expect("to value");
    let mut out = Vec::new();
    collect_bits(&value, &mut out);
    out
}

fn collect_bits(value: &toml::Value, out: &mut Vec<u64>) {
    match value {
        toml::Value::Float(f) => out.push(f.to_bits()),
        toml::Value::Array(items) => items.iter().for_each(|v| collect_bits(v, out)),
        toml::Value::Table(table) => table.values().for_each(|v| collect_bits(v, out)),
        _ => {}
    }
}

fn any_float() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        Just(5e-324),
        Just(f64::MAX),
        (-1e6f64..1e6),
    ]
}

proptest! {
    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        if let Err(e) = parse_ship_file(&text, ORIGIN) {
            prop_assert!(!e.to_string().contains('\n'));
        }
    }

    #[test]
    fn mutated_tanker_never_panics(
        edits in proptest::collection::vec(
            (any::<prop::sample::Index>(), 0usize..8, "[\\PC\\n\\[\\]=\".,{}#-]{0,6}"),
            1..4,
        )
    ) {
        let mut text = tanker_text();
        for (at, cut, insert) in edits {
            let mut start = at.index(text.len() + 1);
            while !text.is_char_boundary(start) {
                start -= 1;
            }
            let mut end = (start + cut).min(text.len());
            while !text.is_char_boundary(end) {
                end += 1;
            }
            text.replace_range(start..end, &insert);
        }
        if let Err(e) = parse_ship_file(&text, ORIGIN) {
            let message = e.to_string();
            prop_assert!(!message.contains('\n'), "{}", message);
            prop_assert!(message.starts_with(ORIGIN), "{}", message);
        }
    }

    #[test]
    fn numbers_replaced_by_anything_never_panic(
        which in any::<prop::sample::Index>(),
        value in prop_oneof![
            any::<f64>().prop_map(|v| format!("{v:?}")),
            Just("nan".to_owned()),
            Just("-inf".to_owned()),
            Just("{}".to_owned()),
            Just("[]".to_owned()),
            Just("[[1.0]]".to_owned()),
            Just("1979-05-27".to_owned()),
            Just("99999999999999999999".to_owned()),
            Just("true".to_owned()),
        ],
    ) {
        let text = tanker_text();
        let lines: Vec<&str> = text.lines().collect();
        let i = which.index(lines.len());
        let mut out: Vec<String> = lines.iter().map(|l| (*l).to_owned()).collect();
        if let Some((key, _)) = lines[i].split_once(" = ") {
            out[i] = format!("{key} = {value}");
        }
        // Either outcome is fine; an error must be one line naming the file.
        if let Err(e) = parse_ship_file(&out.join("\n"), ORIGIN) {
            let message = e.to_string();
            prop_assert!(message.starts_with(ORIGIN) && !message.contains('\n'), "{}", message);
        }
    }

    #[test]
    fn floats_and_names_round_trip_bit_exact(
        floats in proptest::collection::vec(any_float(), 12),
        name in "\\PC{0,20}|[\\n\\t\"'\\\\]{1,5}",
    ) {
        let mut ship = tanker();
        ship.name = name;
        ship.dimensions.Lpp_m = floats[0];
        ship.dimensions.LCB_m = floats[1];
        ship.ideal_fluid.X_ud_bis = floats[2];
        ship.hull_lifting.k = floats[3];
        ship.cross_flow.a9 = floats[4];
        ship.resistance.ship.R_Tuuu_bis = floats[5];
        ship.wake.t = floats[6];
        ship.propeller.CT.r#const = floats[7];
        ship.rudder.table.C_LR0[3] = floats[8];
        ship.rudder.table.delta_e_deg[5] = floats[9];
        ship.turbine.B_b = floats[10];
        ship.steering_gear.T_L_s = floats[11];
        let text = ship_file_to_toml(&ship);
        // Not validated: round-tripping must hold for out-of-range values too.
        let back: ShipFile = parse_toml(&text, "roundtrip").map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, &ship);
        prop_assert_eq!(float_bits(&back), float_bits(&ship));
    }
}

#[test]
fn rejects_an_unknown_table_reading_and_names_the_valid_ones() {
    let text = mutated("interpolation = \"pchip\"", "interpolation = \"spline\"");
    // The message names the table and the field, as serde's other errors do.
    let m = rejection(&text, line_of(&text, "interpolation ="), "interpolation");
    assert!(
        m.contains("[rudder.table]") && m.contains("`spline`"),
        "{m}"
    );
    assert!(m.contains("`linear` or `pchip`"), "{m}");
}

#[test]
fn a_table_without_a_reading_is_read_with_straight_lines() {
    let text = tanker_text();
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("interpolation ="))
        .expect("the tanker names its reading");
    let without = text.replacen(&format!("{line}\n"), "", 1);
    let file = parse_ship_file(&without, ORIGIN).expect("loads without the key");
    assert_eq!(file.rudder.table.interpolation, None);
    let ship = quadrant::model::ship::Ship::from_file(&file);
    assert_eq!(
        ship.rudder.table.reading(),
        quadrant::model::rudder::TableReading::Linear
    );
    // Saved, the absent key stays absent.
    assert!(!ship_file_to_toml(&file).contains("interpolation"));
    assert!(ship_file_to_toml(&tanker()).contains("interpolation = \"pchip\""));
}
