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
use crate::units::number_text;

/// Frames per second accepted (the GIF's delay is in hundredths of a second).
pub const FPS_RANGE: std::ops::RangeInclusive<f64> = 1.0..=50.0;
/// Simulated seconds per second of animation accepted.
pub const SPEEDUP_RANGE: std::ops::RangeInclusive<f64> = 1.0..=1000.0;

/// The most frames a film holds: 1000 s of film at 10 fps, hours to render at the
/// largest size.
pub const MAX_FRAMES: usize = 10_000;
/// The most pixels a frame holds: 3840x2160 (4K UHD). Rendering, the palette's
/// samples and each frame's indices stay a few hundred MB.
pub const MAX_FRAME_PIXELS: u64 = 3840 * 2160;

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
    #[error("--fps {} is outside 1 to 50 frames per second", number_text(*.0))]
    Fps(f64),
    #[error("--speedup {} is outside 1 to 1000 simulated seconds per second", number_text(*.0))]
    Speedup(f64),
    #[error(
        "--size {}x{} is {} pixels a frame; a film's frames hold at most {MAX_FRAME_PIXELS} (3840x2160)",
        .0.0, .0.1, u64::from(.0.0) * u64::from(.0.1)
    )]
    Size((u32, u32)),
    #[error(
        "the film would have {} frames ({span_s} s at --fps {fps} and --speedup {speedup}); at most {MAX_FRAMES}: raise --speedup, lower --fps or film less with --from/--to",
        number_text(*.count)
    )]
    Frames {
        count: f64,
        span_s: String,
        fps: f64,
        speedup: f64,
    },
    #[error(
        "--from {} s to --to {} s is no time span within the run (0 to {} s)",
        number_text(*.from), number_text(*.to), number_text(*.end)
    )]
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

impl AnimationSpec {
    /// Checks what can be checked before the run: the rates, the frame size, and the
    /// frame count when the span's end is known (`--to`, or `end_s`, the run's end
    /// where it is fixed in advance).
    pub fn check(&self, end_s: Option<f64>) -> Result<(), AnimationError> {
        if !FPS_RANGE.contains(&self.fps) {
            return Err(AnimationError::Fps(self.fps));
        }
        if !SPEEDUP_RANGE.contains(&self.speedup) {
            return Err(AnimationError::Speedup(self.speedup));
        }
        if u64::from(self.size.0) * u64::from(self.size.1) > MAX_FRAME_PIXELS {
            return Err(AnimationError::Size(self.size));
        }
        if let Some(to) = self.to_s.or(end_s) {
            self.check_count(to)?;
        }
        Ok(())
    }

    /// floor((to - from) fps / speedup) + 1, refused above [`MAX_FRAMES`].
    fn check_count(&self, to_s: f64) -> Result<usize, AnimationError> {
        let span_s = to_s - self.from_s;
        let count = (span_s * self.fps / self.speedup + 1e-9).floor() + 1.0;
        if count > MAX_FRAMES as f64 {
            return Err(AnimationError::Frames {
                count,
                span_s: number_text(span_s),
                fps: self.fps,
                speedup: self.speedup,
            });
        }
        Ok(count.max(1.0) as usize)
    }
}

/// The simulated times of the frames: from `from` every speedup / fps seconds, as many
/// as fit up to `to` (both ends included where the step divides the span):
/// floor((to - from) fps / speedup) + 1 frames, at most [`MAX_FRAMES`].
pub fn frame_times(spec: &AnimationSpec, run_end_s: f64) -> Result<Vec<f64>, AnimationError> {
    spec.check(None)?;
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
    let count = spec.check_count(to)?;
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
        // An orders run of 100 000 s at 50 fps and x1: 5 000 001 frames, refused.
        let message = frame_times(&spec(50.0, 1.0, 0.0, None), 100_000.0)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert_eq!(
            message,
            "the film would have 5000001 frames (100000 s at --fps 50 and --speedup 1); at most 10000: raise --speedup, lower --fps or film less with --from/--to"
        );
        assert_eq!(
            frame_times(&spec(10.0, 1.0, 0.0, None), 999.9)
                .map(|t| t.len())
                .ok(),
            Some(10_000)
        );
        let mut large = spec(1.0, 1000.0, 0.0, None);
        large.size = (8192, 8192);
        assert_eq!(
            large
                .check(None)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default(),
            "--size 8192x8192 is 67108864 pixels a frame; a film's frames hold at most 8294400 (3840x2160)"
        );
        large.size = (3840, 2160);
        assert!(large.check(Some(1e5)).is_ok());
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
