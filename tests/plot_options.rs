//! `quadrant plot`'s options for slides: shared axes (`--match`, `--ylim`), titles that
//! name an edited ship's edits, and the text size of a small export (`--font-scale`).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

use std::path::Path;

use assert_cmd::Command;

/// The texts of an SVG, in order, with their font sizes.
fn texts(svg: &str) -> Vec<(String, f64)> {
    svg.lines()
        .filter(|l| l.starts_with("<text"))
        .map(|l| {
            let size = l
                .split("font-size=\"")
                .nth(1)
                .and_then(|r| r.split('"').next())
                .and_then(|v| v.parse().ok())
                .unwrap();
            let text = l
                .split('>')
                .nth(1)
                .and_then(|r| r.split('<').next())
                .unwrap()
                .replace("&gt;", ">");
            (text, size)
        })
        .collect()
}

/// Runs `quadrant plot` with `args` in `dir` and returns the SVG's texts.
fn plot(dir: &Path, name: &str, args: &[&str]) -> Vec<(String, f64)> {
    let svg = dir.join(format!("{name}.svg"));
    Command::cargo_bin("quadrant")
        .unwrap()
        .current_dir(dir)
        .args(["plot", "--figure", "force-history", "--condition", "csrs"])
        .args(["--maneuver", "turning:-35", "--duration", "300"])
        .args(args)
        .arg("--png")
        .arg(dir.join(format!("{name}.png")))
        .arg("--svg")
        .arg(&svg)
        .assert()
        .success();
    texts(&std::fs::read_to_string(svg).unwrap())
}

/// The tick labels of the panels: every text that is a number.
fn ticks(texts: &[(String, f64)]) -> Vec<String> {
    texts
        .iter()
        .filter(|(t, _)| t.parse::<f64>().is_ok())
        .map(|(t, _)| t.clone())
        .collect()
}

#[test]
fn two_figures_made_with_each_others_ship_as_match_share_their_axes_and_the_edit_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let tanker = root.join("ships/tanker.toml");
    let text = std::fs::read_to_string(&tanker).unwrap();
    let line = text.lines().find(|l| l.starts_with("k_LR")).unwrap();
    std::fs::write(
        dir.path().join("klr0.toml"),
        text.replacen(line, "k_LR = 0.0", 1),
    )
    .unwrap();
    let tanker = tanker.display().to_string();
    let alone = plot(dir.path(), "alone", &["--ship", "klr0.toml"]);
    let a = plot(dir.path(), "a", &["--match", "klr0.toml"]);
    let b = plot(
        dir.path(),
        "b",
        &["--ship", "klr0.toml", "--match", &tanker],
    );
    // The same axes, panel by panel; without --match the edited ship's differ.
    assert_eq!(ticks(&a), ticks(&b));
    assert_ne!(ticks(&alone), ticks(&b));
    // The edited ship's title names the edit; the file's does not.
    assert_eq!(
        b[0].0,
        "Force breakdown over time: turning:-35 (CSRS); k_LR 5.3 -> 0"
    );
    assert_eq!(a[0].0, "Force breakdown over time: turning:-35 (CSRS)");
    // --ylim fixes every panel's y axis.
    let fixed = plot(dir.path(), "fixed", &["--ylim", "-5,5", "--xlim", "0,300"]);
    let labels = ticks(&fixed);
    assert_eq!(
        labels.iter().filter(|t| *t == "-5").count(),
        3,
        "{labels:?}"
    );
    assert_eq!(labels.iter().filter(|t| *t == "5").count(), 3, "{labels:?}");
    assert!(labels.contains(&"300".to_owned()), "{labels:?}");
}

#[test]
fn a_slide_sized_export_has_text_of_11_px_and_more_and_font_scale_scales_it() {
    let dir = tempfile::tempdir().unwrap();
    let smallest = |texts: &[(String, f64)]| texts.iter().map(|t| t.1).fold(f64::MAX, f64::min);
    let slide = plot(dir.path(), "slide", &["--size", "800x450"]);
    assert_eq!(smallest(&slide), 11.0);
    let larger = plot(
        dir.path(),
        "larger",
        &["--size", "800x450", "--font-scale", "1.5"],
    );
    assert_eq!(smallest(&larger), 16.5);
    Command::cargo_bin("quadrant")
        .unwrap()
        .args([
            "plot",
            "--figure",
            "fig5",
            "--font-scale",
            "9",
            "--png",
            "x.png",
        ])
        .assert()
        .failure()
        .stderr(predicates::str::contains("0.5 to 4"));
}
