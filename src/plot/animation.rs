//! A run's playback as an animated GIF: the playback figures rendered offscreen frame
//! by frame (the same drawing as the app's playback view), mapped to one palette for
//! the whole film, each frame stored as its change from the last (`film_palette`),
//! compressed on all cores and written atomically.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use thiserror::Error;

use super::figures::LabelledRun;
use super::figures::playback::{PlaybackOptions, figures};
use super::film_palette::{FilmPalette, delta_frame};
use super::layout::layout_export;
use super::offscreen::{OffscreenRenderer, RenderError};
use super::tessellate::tessellate;
use crate::atomic_write::write_atomically;
use crate::model::ship::Ship;

/// Frames per second accepted (the GIF's delay is in hundredths of a second).
pub const FPS_RANGE: std::ops::RangeInclusive<f64> = 1.0..=50.0;
/// Simulated seconds per second of animation accepted.
pub const SPEEDUP_RANGE: std::ops::RangeInclusive<f64> = 1.0..=1000.0;

/// What to film.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnimationSpec {
    pub size: (u32, u32),
    pub fps: f64,
    /// Simulated seconds per second of film.
    pub speedup: f64,
    pub from_s: f64,
    /// None: to the end of the run.
    pub to_s: Option<f64>,
    /// The text's size, times what the frame's size gives (`--font-scale`).
    pub font_scale: f64,
}

#[derive(Debug, Error)]
pub enum AnimationError {
    #[error("--fps {0} is outside 1 to 50 frames per second")]
    Fps(f64),
    #[error("--speedup {0} is outside 1 to 1000 simulated seconds per second")]
    Speedup(f64),
    #[error("--from {from} s to --to {to} s is no time span within the run (0 to {end} s)")]
    Span { from: f64, to: f64, end: f64 },
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error("cannot encode the GIF: {0}")]
    Encode(String),
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// The simulated times of the frames: from `from` every speedup / fps seconds, as many
/// as fit up to `to` (both ends included where the step divides the span):
/// floor((to - from) fps / speedup) + 1 frames.
pub fn frame_times(spec: &AnimationSpec, run_end_s: f64) -> Result<Vec<f64>, AnimationError> {
    if !FPS_RANGE.contains(&spec.fps) {
        return Err(AnimationError::Fps(spec.fps));
    }
    if !SPEEDUP_RANGE.contains(&spec.speedup) {
        return Err(AnimationError::Speedup(spec.speedup));
    }
    let to = spec.to_s.unwrap_or(run_end_s);
    let from = spec.from_s;
    if !(from.is_finite() && to.is_finite() && from >= 0.0 && to > from && to <= run_end_s + 1e-9) {
        return Err(AnimationError::Span {
            from,
            to,
            end: run_end_s,
        });
    }
    let step = spec.speedup / spec.fps;
    let count = ((to - from) / step + 1e-9).floor() as usize + 1;
    Ok((0..count).map(|k| from + k as f64 * step).collect())
}

/// The GIF of `run` (and its ghost) over the spec's span; `progress` hears of each
/// frame rendered (done, of total).
pub fn gif_bytes(
    ship: &Ship,
    run: &LabelledRun,
    ghost: Option<&LabelledRun>,
    spec: &AnimationSpec,
    mut progress: impl FnMut(usize, usize),
) -> Result<Vec<u8>, AnimationError> {
    let times = frame_times(spec, run.run.history.duration_s())?;
    let (width, height) = spec.size;
    let too_large = |what: &str, v: u32| AnimationError::Encode(format!("{what} {v} over 65535"));
    let w = u16::try_from(width).map_err(|_| too_large("width", width))?;
    let h = u16::try_from(height).map_err(|_| too_large("height", height))?;
    let encode = |e: gif::EncodingError| AnimationError::Encode(e.to_string());
    let delay = (100.0 / spec.fps).round() as u16;
    let mut renderer = OffscreenRenderer::new()?;
    let mut render = |t: f64| -> Result<Vec<u8>, AnimationError> {
        let shown = figures(ship, run, ghost, &PlaybackOptions::at(t));
        let placed = layout_export(&shown, width, height, spec.font_scale);
        Ok(renderer.render(&tessellate(&placed.scene))?.pixels)
    };
    // The first, middle and last frames show every colour the film will use.
    let (first, last) = (times[0], times[times.len() - 1]);
    let samples = [render(first)?, render(0.5 * (first + last))?, render(last)?];
    let palette = FilmPalette::learn(&samples.each_ref().map(Vec::as_slice));
    let mut bytes = Vec::new();
    {
        let mut encoder = gif::Encoder::new(&mut bytes, w, h, palette.rgb()).map_err(encode)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(encode)?;
        // Render a few frames, map and compress them on all cores, write them, go on:
        // the frames in memory stay few however long the film.
        let chunk = 4 * rayon::current_num_threads().max(1);
        let (mut done, total) = (0, times.len());
        let mut previous: Option<Vec<u8>> = None;
        for times in times.chunks(chunk) {
            let mut images = Vec::with_capacity(times.len());
            for t in times {
                images.push(render(*t)?);
                done += 1;
                progress(done, total);
            }
            let indexed: Vec<Vec<u8>> = images.par_iter().map(|p| palette.indices(p)).collect();
            let mut frames = Vec::with_capacity(indexed.len());
            for current in indexed {
                let mut frame = delta_frame(previous.as_deref(), &current, w, h);
                frame.delay = delay;
                frames.push(frame);
                previous = Some(current);
            }
            frames
                .par_iter_mut()
                .for_each(gif::Frame::make_lzw_pre_encoded);
            for frame in &frames {
                encoder.write_lzw_pre_encoded_frame(frame).map_err(encode)?;
            }
        }
    }
    Ok(bytes)
}

/// [`gif_bytes`] written atomically to `path`.
pub fn write_gif(
    path: &Path,
    ship: &Ship,
    run: &LabelledRun,
    ghost: Option<&LabelledRun>,
    spec: &AnimationSpec,
    progress: impl FnMut(usize, usize),
) -> Result<usize, AnimationError> {
    let bytes = gif_bytes(ship, run, ghost, spec, progress)?;
    write_atomically(path, &bytes).map_err(|source| AnimationError::Write {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(bytes.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(fps: f64, speedup: f64, from_s: f64, to_s: Option<f64>) -> AnimationSpec {
        AnimationSpec {
            size: (320, 240),
            fps,
            speedup,
            from_s,
            to_s,
            font_scale: 1.0,
        }
    }

    #[test]
    fn frame_count_follows_duration_speedup_and_fps() {
        // 634 s at x30 and 10 fps: a frame every 3 s, 212 frames (0 to 633 s).
        let times = frame_times(&spec(10.0, 30.0, 0.0, None), 634.0).unwrap_or_default();
        assert_eq!(times.len(), 212);
        assert_eq!(times[1], 3.0);
        let times = frame_times(&spec(5.0, 60.0, 0.0, Some(120.0)), 634.0).unwrap_or_default();
        assert_eq!(times.len(), 11);
        assert_eq!(times[10], 120.0);
        assert!(matches!(
            frame_times(&spec(60.0, 30.0, 0.0, None), 10.0),
            Err(AnimationError::Fps(_))
        ));
        assert!(matches!(
            frame_times(&spec(10.0, 0.5, 0.0, None), 10.0),
            Err(AnimationError::Speedup(_))
        ));
        assert!(matches!(
            frame_times(&spec(10.0, 30.0, 50.0, Some(20.0)), 100.0),
            Err(AnimationError::Span { .. })
        ));
        assert!(matches!(
            frame_times(&spec(10.0, 30.0, 0.0, Some(200.0)), 100.0),
            Err(AnimationError::Span { .. })
        ));
    }
}
