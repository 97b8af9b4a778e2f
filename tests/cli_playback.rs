//! The command line of the playback: the force-history figure and `animate`.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod cli_support;

use cli_support::{assert_one_line_error, output};

fn png_size(path: &std::path::Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    let image = quadrant::plot::png_export::decode_png(&bytes).unwrap();
    (image.width, image.height)
}

#[test]
fn force_history_of_two_runs_as_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("forces.png");
    let svg = dir.path().join("forces.svg");
    let (code, _, stderr) = output(&[
        "plot",
        "--figure",
        "force-history",
        "--condition",
        "csrs",
        "--maneuver",
        "zigzag:20/20",
        "--maneuver",
        "crashback:0",
        "--png",
        png.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--size",
        "1000x700",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(png_size(&png), (1000, 700));
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "Sway force: zigzag:20/20 (CSRS)",
        "Yaw moment: crashback:0 (CSRS)",
        "Hull lifting",
        "N (MN m)",
    ] {
        assert!(text.contains(label), "{label} missing");
    }
    assert_one_line_error(
        &["plot", "--figure", "force-history", "--png", "x.png"],
        "--maneuver",
    );
}

#[test]
fn animate_writes_a_gif_of_the_expected_frames() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("zigzag.gif");
    let (code, stdout, stderr) = output(&[
        "animate",
        "--condition",
        "csrs",
        "--maneuver",
        "zigzag:20/20",
        "--gif",
        path.to_str().unwrap(),
        "--fps",
        "5",
        "--speedup",
        "60",
        "--size",
        "320x240",
        "--from",
        "0",
        "--to",
        "120",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("bytes"), "{stdout}");
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(&path).unwrap())
        .unwrap();
    assert_eq!((decoder.width(), decoder.height()), (320, 240));
    // Each frame after the first holds only what changed: lay it over the last, as a
    // viewer does, and keep what is shown.
    let mut shown = vec![0u8; 320 * 240 * 4];
    let mut frames: Vec<Vec<u8>> = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        if frames.is_empty() {
            assert_eq!((frame.width, frame.height), (320, 240));
        }
        // 5 frames a second: 20 hundredths each.
        assert_eq!(frame.delay, 20);
        let (left, top, w) = (
            frame.left as usize,
            frame.top as usize,
            frame.width as usize,
        );
        for (k, pixel) in frame.buffer.chunks(4).enumerate() {
            if pixel[3] != 0 {
                let at = ((top + k / w) * 320 + left + k % w) * 4;
                shown[at..at + 4].copy_from_slice(pixel);
            }
        }
        frames.push(shown.clone());
    }
    // The first frame is the paper, opaque everywhere.
    assert!(frames[0].chunks(4).all(|p| p[3] == 255));
    // 120 s at 60 simulated seconds per second and 5 fps: a frame every 12 s, 0 to 120.
    assert_eq!(frames.len(), 11);
    for pair in frames.windows(2) {
        let differing = pair[0]
            .chunks(4)
            .zip(pair[1].chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            differing > 100,
            "successive frames differ in {differing} pixels"
        );
    }
    assert_one_line_error(
        &[
            "animate",
            "--condition",
            "csrs",
            "--maneuver",
            "zigzag:20/20",
            "--gif",
            path.to_str().unwrap(),
            "--fps",
            "99",
        ],
        "--fps 99",
    );
}
