//! The window: side panel (ship, condition, speed, maneuver, coefficients), view tabs
//! with exports, the plot or table of the chosen view, and a status bar.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use eframe::egui;
use eframe::egui_wgpu::RenderState;

use super::GuiOptions;
use super::export;
use super::paint_callbacks::{self, Backdrop};
use super::plot_view::PlotView;
use super::sensitivity_view::SensitivityExplorer;
use super::session::{BUNDLED_SHIPS, BUNDLED_TANKER, ManeuverKind, Session};
use super::views::{GHOST_LABEL, HullFigure, View, figures};
use crate::characteristics::Characteristics;
use crate::coefficients::Group;
use crate::condition::Condition;
use crate::maneuver::OrderSchedule;
use crate::plot::figure::Figure;
use crate::model::ship::Ship;
use crate::ship::io::load_ship_file;
use crate::validate::paper_values;

/// Frames drawn before a screenshot, so layout and textures have settled.
const SCREENSHOT_AFTER_FRAMES: u32 = 3;

/// What a view's figures are built from: the session's revision, the view, the hull figure.
type FiguresKey = (u64, View, HullFigure);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExportFormat {
    Png,
    Svg,
}

struct Screenshot {
    path: PathBuf,
    frames: u32,
    requested: bool,
}

pub struct QuadrantApp {
    pub session: Session,
    pub view: View,
    pub sensitivity: SensitivityExplorer,
    /// The coefficient picked from the tornado chart, shown open and marked in the
    /// panel; `scroll_to_selected` brings it into view once.
    pub selected_coefficient: Option<String>,
    scroll_to_selected: bool,
    hull_figure: HullFigure,
    plots: HashMap<(View, HullFigure), PlotView>,
    render_state: Option<RenderState>,
    /// The current view's figures and what they were built from (shared, not copied,
    /// frame to frame).
    figures: Option<(FiguresKey, Arc<Vec<Figure>>)>,
    png_size: (u32, u32),
    /// The last export's or file operation's outcome.
    pub message: Option<String>,
    /// The egui pass of the last frame (UI, figures, tessellation), in ms.
    ui_ms: f32,
    /// When the last frame began, and the mean time from one frame to the next while
    /// frames follow each other (during a drag, say): the frame time as the user sees
    /// it, painting and presenting included.
    last_frame_start: Option<Instant>,
    frame_interval_ms: Option<f32>,
    /// Samples per pixel of the render pass egui draws the window in.
    window_samples: u32,
    /// Whether to paint the panels' background as a backdrop (for renderers that do
    /// not clear the window to [`eframe::App::clear_color`]), and its mesh.
    paint_backdrop: bool,
    backdrop: Option<Backdrop>,
    screenshot: Option<Screenshot>,
    screenshot_error: Arc<Mutex<Option<String>>>,
    context: Arc<Mutex<Option<egui::Context>>>,
}

impl QuadrantApp {
    /// The app before it has a window: loads the ship and starts the first runs.
    pub fn from_options(options: &GuiOptions) -> Result<Self, String> {
        let (file, origin) = match &options.ship {
            Some(path) => (
                load_ship_file(path).map_err(|e| e.to_string())?,
                path.display().to_string(),
            ),
            None => (Session::bundled_tanker()?, BUNDLED_TANKER.to_string()),
        };
        let context: Arc<Mutex<Option<egui::Context>>> = Arc::new(Mutex::new(None));
        let wake_context = Arc::clone(&context);
        let wake = Arc::new(move || {
            if let Ok(guard) = wake_context.lock()
                && let Some(ctx) = guard.as_ref()
            {
                ctx.request_repaint();
            }
        });
        let mut session = Session::new(file, origin, options.maneuver.as_ref(), wake);
        if options.screenshot.is_some() {
            session.wait();
        }
        Ok(Self {
            session,
            view: options.view.unwrap_or(View::Trajectory),
            sensitivity: SensitivityExplorer::default(),
            selected_coefficient: None,
            scroll_to_selected: false,
            hull_figure: HullFigure::Drift,
            plots: HashMap::new(),
            render_state: None,
            figures: None,
            png_size: export::PNG_SIZES[0],
            message: None,
            ui_ms: 0.0,
            last_frame_start: None,
            frame_interval_ms: None,
            window_samples: u32::from(super::WINDOW_SAMPLES),
            paint_backdrop: false,
            backdrop: None,
            screenshot: options.screenshot.clone().map(|path| Screenshot {
                path,
                frames: 0,
                requested: false,
            }),
            screenshot_error: Arc::new(Mutex::new(None)),
            context,
        })
    }

    /// For a window whose egui renderer draws with `samples` per pixel instead of the
    /// app's own window's (a test harness's renderer, say).
    pub fn with_window_samples(mut self, samples: u32) -> Self {
        self.window_samples = samples;
        self
    }

    /// For a renderer that clears the window to transparent rather than to the app's
    /// clear colour (egui_kittest's): the panels' background is then painted.
    pub fn with_painted_backdrop(mut self) -> Self {
        self.paint_backdrop = true;
        self
    }

    /// Connects the app to its window (egui context and wgpu device).
    pub fn attach(mut self, cc: &eframe::CreationContext<'_>) -> Self {
        self.render_state = cc.wgpu_render_state.clone();
        if let Some(render_state) = &self.render_state {
            paint_callbacks::install(render_state, self.window_samples);
        }
        if let Ok(mut guard) = self.context.lock() {
            *guard = Some(cc.egui_ctx.clone());
        }
        cc.egui_ctx.all_styles_mut(|style| {
            let widgets = &mut style.visuals.widgets;
            for w in [
                &mut widgets.noninteractive,
                &mut widgets.inactive,
                &mut widgets.hovered,
                &mut widgets.active,
                &mut widgets.open,
            ] {
                w.corner_radius = egui::CornerRadius::ZERO;
            }
        });
        self
    }

    /// The wgpu device and queue the window draws with, once attached.
    pub fn render_state(&self) -> Option<&RenderState> {
        self.render_state.as_ref()
    }

    pub fn screenshot_error(&self) -> Arc<Mutex<Option<String>>> {
        Arc::clone(&self.screenshot_error)
    }

    /// The figures of the current view, rebuilt only when something they show changed.
    pub fn current_figures(&mut self) -> Arc<Vec<Figure>> {
        if self.view == View::Sensitivity {
            return self.sensitivity.figures();
        }
        let key = (self.session.revision, self.view, self.hull_figure);
        if let Some((cached, figures)) = &self.figures
            && *cached == key
        {
            return Arc::clone(figures);
        }
        let file_ship = Ship::from_file(&self.session.file);
        let ship = if crate::ship::validate::validate(&self.session.edited).is_ok() {
            Ship::from_file(&self.session.edited)
        } else {
            file_ship.clone()
        };
        let label = self.session.editor.label();
        let built = figures(
            self.view,
            self.hull_figure,
            &ship,
            &file_ship,
            &label,
            self.session.current.as_deref(),
            self.session.ghost.as_deref(),
        );
        let built = Arc::new(built);
        self.figures = Some((key, Arc::clone(&built)));
        built
    }

    fn side_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Quadrant");
        ui.label("Four-quadrant maneuvering (Oltmann & Sharma 1984)");
        ui.separator();
        self.ship_controls(ui);
        ui.separator();
        self.run_controls(ui);
        ui.separator();
        self.coefficient_panel(ui);
    }

    fn ship_controls(&mut self, ui: &mut egui::Ui) {
        let label = ui.strong("Ship");
        // Some(Err(name)): a bundled ship; Some(Ok(path)): a file.
        let mut chosen: Option<Result<PathBuf, &'static str>> = None;
        let _ = egui::ComboBox::from_id_salt("ship")
            .width(230.0)
            .selected_text(self.session.edited.name.clone())
            .show_ui(ui, |ui| {
                for (name, _) in BUNDLED_SHIPS {
                    if ui
                        .selectable_label(self.session.ship_origin == name, name)
                        .clicked()
                    {
                        chosen = Some(Err(name));
                    }
                }
                for path in Session::bundled_ship_paths() {
                    let text = path.display().to_string();
                    if ui
                        .selectable_label(self.session.ship_origin == text, &text)
                        .clicked()
                    {
                        chosen = Some(Ok(path));
                    }
                }
            })
            .response
            .labelled_by(label.id);
        if self.session.file.estimated {
            ui.colored_label(
                egui::Color32::from_rgb(190, 100, 0),
                "estimated coefficients",
            );
        }
        ui.horizontal(|ui| {
            if ui.button("Open…").clicked()
                && let Some(path) = rfd::FileDialog::new()
                    .add_filter("Ship file", &["toml"])
                    .pick_file()
            {
                chosen = Some(Ok(path));
            }
            if ui.button("Save as…").clicked()
                && let Some(path) = rfd::FileDialog::new()
                    .add_filter("Ship file", &["toml"])
                    .set_file_name("ship.toml")
                    .save_file()
            {
                self.message = Some(match export::ship_toml(&self.session.edited, &path) {
                    Ok(()) => format!("saved {}", path.display()),
                    Err(e) => e,
                });
            }
        });
        match chosen {
            Some(Ok(path)) => {
                if let Err(e) = self.session.open_ship(&path) {
                    self.message = Some(e);
                }
            }
            Some(Err(name)) => match Session::bundled_ship(name) {
                Ok(file) => self.session.replace_ship(file, name.into()),
                Err(e) => self.message = Some(e),
            },
            None => {}
        }
    }

    fn run_controls(&mut self, ui: &mut egui::Ui) {
        let before = (
            self.session.condition,
            self.session.speed_kn,
            self.session.editor.clone(),
        );
        egui::Grid::new("run").num_columns(2).show(ui, |ui| {
            let condition_label = ui.label("Condition");
            let _ = egui::ComboBox::from_id_salt("condition")
                .selected_text(self.session.condition.name())
                .show_ui(ui, |ui| {
                    for c in Condition::ALL {
                        ui.selectable_value(&mut self.session.condition, c, c.name())
                            .on_hover_text(match c {
                                Condition::Cprm => {
                                    "constant propeller rate, model resistance and wake"
                                }
                                Condition::Cprs => {
                                    "constant propeller rate, ship resistance and wake"
                                }
                                Condition::Csrs => {
                                    "constant steam rate, ship resistance and wake; Eq. (7)"
                                }
                            });
                    }
                })
                .response
                .labelled_by(condition_label.id);
            ui.end_row();
            ui.label("Approach speed");
            ui.add(
                egui::DragValue::new(&mut self.session.speed_kn)
                    .range(0.0..=30.0)
                    .speed(0.1)
                    .suffix(" kn"),
            );
            ui.end_row();
            let maneuver_label = ui.label("Maneuver");
            let editor = &mut self.session.editor;
            let _ = egui::ComboBox::from_id_salt("maneuver")
                .selected_text(editor.kind.title())
                .show_ui(ui, |ui| {
                    for kind in ManeuverKind::ALL {
                        ui.selectable_value(&mut editor.kind, kind, kind.title());
                    }
                })
                .response
                .labelled_by(maneuver_label.id);
            ui.end_row();
            let angle =
                |ui: &mut egui::Ui, value: &mut f64, range: std::ops::RangeInclusive<f64>| {
                    ui.add(
                        egui::DragValue::new(value)
                            .range(range)
                            .speed(0.5)
                            .suffix(" deg"),
                    );
                };
            match editor.kind {
                ManeuverKind::Zigzag => {
                    ui.label("Rudder delta_m");
                    angle(ui, &mut editor.zigzag_rudder_deg, 1.0..=40.0);
                    ui.end_row();
                    ui.label("Heading psi_s");
                    angle(ui, &mut editor.zigzag_heading_deg, 1.0..=90.0);
                    ui.end_row();
                }
                ManeuverKind::Turning => {
                    ui.label("Rudder (+ port)");
                    angle(ui, &mut editor.turning_rudder_deg, -40.0..=40.0);
                    ui.end_row();
                }
                ManeuverKind::Crashback => {
                    ui.label("Rudder (+ port)");
                    angle(ui, &mut editor.crashback_rudder_deg, -40.0..=40.0);
                    ui.end_row();
                }
                ManeuverKind::Orders => {
                    ui.label("Orders file");
                    if ui.button("Open…").clicked()
                        && let Some(path) = rfd::FileDialog::new()
                            .add_filter("Orders", &["toml"])
                            .pick_file()
                    {
                        match OrderSchedule::load(&path) {
                            Ok(schedule) => editor.orders = Some(schedule),
                            Err(e) => self.message = Some(e.to_string()),
                        }
                    }
                    ui.end_row();
                }
            }
        });
        if (
            self.session.condition,
            self.session.speed_kn,
            self.session.editor.clone(),
        ) != before
        {
            self.session.resimulate_all();
        }
    }

    fn coefficient_panel(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.strong("Coefficients");
            if ui
                .add_enabled(self.session.is_modified(), egui::Button::new("Reset all"))
                .on_hover_text("restore every value of the ship file")
                .clicked()
            {
                self.session.reset_all();
            }
        });
        egui::ScrollArea::vertical().show(ui, |ui| {
            // The approach speed is a setting of the run (above), shared by the ghost.
            for group in Group::ALL.into_iter().filter(|g| *g != Group::Approach) {
                let indices: Vec<usize> = (0..self.session.coefficients.len())
                    .filter(|&i| self.session.coefficients[i].group == group)
                    .collect();
                if indices.is_empty() {
                    continue;
                }
                let holds_selected = self.scroll_to_selected
                    && indices.iter().any(|&i| {
                        Some(&self.session.coefficients[i].key)
                            == self.selected_coefficient.as_ref()
                    });
                egui::CollapsingHeader::new(group.title())
                    .default_open(matches!(
                        group,
                        Group::HullLifting | Group::RudderInteraction
                    ))
                    .open(holds_selected.then_some(true))
                    .show(ui, |ui| {
                        for i in indices {
                            ui.push_id(i, |ui| self.coefficient_row(ui, i));
                        }
                    });
            }
        });
    }

    fn coefficient_row(&mut self, ui: &mut egui::Ui, index: usize) {
        let Some(c) = self.session.coefficients.get(index) else {
            return;
        };
        let file_value = c.get(&self.session.file);
        let mut value = c.get(&self.session.edited);
        let (min, max) = c.range;
        let tooltip = format!(
            "{}\n{} ({})\nfile value: {}",
            c.meaning, c.equation, c.key, file_value
        );
        let symbol = c.symbol.clone();
        let unit = c.unit;
        let selected = self.selected_coefficient.as_ref() == Some(&c.key);
        let scroll = selected && self.scroll_to_selected;
        if scroll {
            self.scroll_to_selected = false;
        }
        let changed = ui
            .horizontal(|ui| {
                let text = if selected {
                    egui::RichText::new(symbol)
                        .strong()
                        .color(ui.visuals().selection.stroke.color)
                        .background_color(ui.visuals().selection.bg_fill)
                } else {
                    egui::RichText::new(symbol)
                };
                let label = ui
                    .add_sized([70.0, 18.0], egui::Label::new(text).truncate())
                    .on_hover_text(&tooltip);
                if selected && scroll {
                    label.scroll_to_me(Some(egui::Align::Center));
                }
                let slider = egui::Slider::new(&mut value, min..=max)
                    .suffix(if unit == "-" {
                        String::new()
                    } else {
                        format!(" {unit}")
                    })
                    .clamping(egui::SliderClamping::Never);
                let changed = ui
                    .add(slider)
                    .labelled_by(label.id)
                    .on_hover_text(&tooltip)
                    .changed();
                // Only a modified value offers its reset, which also marks it as changed.
                let reset = value != file_value
                    && ui
                        .add(egui::Button::new("reset").small())
                        .on_hover_text("reset to the file's value")
                        .clicked();
                (changed, reset)
            })
            .inner;
        match changed {
            (_, true) => self.session.reset_coefficient(index),
            (true, false) if value.is_finite() => self.session.set_coefficient(index, value),
            _ => {}
        }
    }

    fn tabs(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            for view in View::ALL {
                ui.selectable_value(&mut self.view, view, view.title());
            }
            ui.separator();
            if self.view == View::Forces {
                ui.selectable_value(&mut self.hull_figure, HullFigure::Drift, "Fig. 5 drift");
                ui.selectable_value(&mut self.hull_figure, HullFigure::Yaw, "Fig. 6 yaw");
                ui.selectable_value(
                    &mut self.hull_figure,
                    HullFigure::CrossFlow,
                    "Fig. 7 cross flow",
                );
                ui.separator();
            }
            if self.view != View::Characteristics
                && ui
                    .button("Fit")
                    .on_hover_text("fit to data (or double-click the plot)")
                    .clicked()
            {
                if self.view == View::Sensitivity {
                    self.sensitivity.fit();
                } else {
                    self.plot_view().fit();
                }
            }
            ui.menu_button("Export", |ui| self.export_menu(ui));
        });
    }

    fn plot_view(&mut self) -> &mut PlotView {
        self.plots.entry((self.view, self.hull_figure)).or_default()
    }

    fn export_menu(&mut self, ui: &mut egui::Ui) {
        let stem = self.view.name();
        egui::ComboBox::from_label("PNG size")
            .selected_text(format!("{}x{}", self.png_size.0, self.png_size.1))
            .show_ui(ui, |ui| {
                for size in export::PNG_SIZES {
                    ui.selectable_value(&mut self.png_size, size, format!("{}x{}", size.0, size.1));
                }
            });
        let has_plot = self.view != View::Characteristics;
        if ui
            .add_enabled(has_plot, egui::Button::new("View as PNG…"))
            .clicked()
            && let Some(path) = save_dialog("PNG image", "png", stem)
        {
            let result = self.export_view(&path, self.png_size, ExportFormat::Png);
            self.report(result, &path);
        }
        if ui
            .add_enabled(has_plot, egui::Button::new("View as SVG…"))
            .clicked()
            && let Some(path) = save_dialog("SVG image", "svg", stem)
        {
            let result = self.export_view(&path, self.png_size, ExportFormat::Svg);
            self.report(result, &path);
        }
        let run = self.session.current.clone();
        if ui
            .add_enabled(run.is_some(), egui::Button::new("Time history as CSV…"))
            .clicked()
            && let Some(run) = run
            && let Some(path) = save_dialog("CSV", "csv", "history")
        {
            let result = export::history_csv(&run, &path);
            self.report(result, &path);
        }
        if ui.button("Edited ship as TOML…").clicked()
            && let Some(path) = save_dialog("Ship file", "toml", "ship")
        {
            let result = export::ship_toml(&self.session.edited, &path);
            self.report(result, &path);
        }
    }

    /// Writes the current view's figures (what the export menu does after its dialog).
    pub fn export_view(
        &mut self,
        path: &std::path::Path,
        size: (u32, u32),
        format: ExportFormat,
    ) -> Result<(), String> {
        let figures = self.current_figures();
        if figures.is_empty() {
            return Err(format!(
                "the {} view has no plot to export",
                self.view.title()
            ));
        }
        match format {
            ExportFormat::Png => export::figures_png(&figures, size, path),
            ExportFormat::Svg => export::figures_svg(&figures, size, path),
        }
    }

    fn report(&mut self, result: Result<(), String>, path: &std::path::Path) {
        self.message = Some(match result {
            Ok(()) => format!("wrote {}", path.display()),
            Err(e) => format!("export failed: {e}"),
        });
    }

    fn characteristics(&self, ui: &mut egui::Ui) {
        let columns = |run: Option<&crate::maneuver::ManeuverRun>| {
            run.map(|r| Characteristics::of(r).values())
        };
        let current = columns(self.session.current.as_deref());
        let ghost = columns(self.session.ghost.as_deref());
        let is_tanker = self.session.file.name == "HSVA tanker (model 2507)"
            && (self.session.speed_kn - 15.0).abs() < 1e-9;
        let paper = self
            .session
            .editor
            .maneuver()
            .ok()
            .filter(|_| is_tanker)
            .and_then(|m| paper_values(self.session.condition, &m));
        let Some(rows) = current.as_ref().or(ghost.as_ref()) else {
            ui.label("no run yet");
            return;
        };
        if rows.is_empty() {
            ui.label(
                "a schedule of orders has no standard characteristics; see the time histories",
            );
            return;
        }
        let cell = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
        egui::Grid::new("characteristics")
            .striped(true)
            .num_columns(6)
            .show(ui, |ui| {
                for head in [
                    "characteristic",
                    "edited",
                    GHOST_LABEL,
                    "difference",
                    "paper",
                    "edited − paper",
                ] {
                    ui.strong(head);
                }
                ui.end_row();
                for (i, (name, _)) in rows.iter().enumerate() {
                    let now = current.as_ref().and_then(|c| c.get(i)).and_then(|c| c.1);
                    let before = ghost.as_ref().and_then(|c| c.get(i)).and_then(|c| c.1);
                    let printed = paper
                        .as_ref()
                        .and_then(|p| p.iter().find(|(column, _)| column == name.key()).map(|(_, v)| *v));
                    ui.monospace(name.key());
                    ui.monospace(cell(now));
                    ui.monospace(cell(before));
                    ui.monospace(cell(now.zip(before).map(|(a, b)| a - b)));
                    ui.monospace(cell(printed));
                    ui.monospace(cell(now.zip(printed).map(|(a, b)| a - b)));
                    ui.end_row();
                }
            });
        if paper.is_none() {
            ui.add_space(8.0);
            ui.label("The paper's values appear for the tanker at 15 kn in the rows of its Tables 4 and 5 (CPRM, CSRS).");
        }
    }

    fn status_bar(&self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let simulated = self
                .session
                .current
                .as_ref()
                .map_or(0.0, |r| r.history.duration_s());
            ui.label(format!("simulated {simulated:.1} s"));
            ui.separator();
            match self.frame_interval_ms {
                Some(frame) => ui.label(format!("frame {frame:.1} ms (UI {:.1} ms)", self.ui_ms)),
                None => ui.label(format!("UI {:.1} ms", self.ui_ms)),
            };
            if self.session.is_busy() {
                ui.separator();
                ui.spinner();
                ui.label("simulating…");
            }
            if let Some(problem) = &self.session.problem {
                ui.separator();
                ui.colored_label(egui::Color32::DARK_RED, problem);
            }
            if let Some(message) = &self.message {
                ui.separator();
                ui.label(message);
            }
        });
    }

    /// Shows the coefficient `key` in the panel: its group opened, the row marked and
    /// scrolled into view.
    pub fn select_coefficient(&mut self, key: String) {
        self.selected_coefficient = Some(key);
        self.scroll_to_selected = true;
    }

    /// Blocks until a running sensitivity sweep has finished (for tests and
    /// screenshots).
    pub fn wait_for_sweep(&mut self) {
        let context = self.sweep_context();
        self.sensitivity.wait(&context);
    }

    /// Names the ship, condition and maneuver of a sweep, for its chart's title.
    fn sweep_context(&self) -> String {
        format!(
            "{}, {}, {}",
            self.session.file.name,
            self.session.condition.name(),
            self.session.editor.label()
        )
    }

    /// Averages the time between frames that follow each other closely; a pause (the
    /// window idle, waiting for input) is not a frame time and is left out.
    fn note_frame_interval(&mut self, now: Instant) {
        const CONTINUOUS_S: f32 = 0.25;
        if let Some(last) = self.last_frame_start.replace(now) {
            let interval_s = now.duration_since(last).as_secs_f32();
            if interval_s < CONTINUOUS_S {
                let ms = interval_s * 1e3;
                self.frame_interval_ms = Some(
                    self.frame_interval_ms
                        .map_or(ms, |mean| 0.9 * mean + 0.1 * ms),
                );
            }
        }
    }

    fn take_screenshot_when_ready(&mut self, ctx: &egui::Context) {
        let Some(shot) = &mut self.screenshot else {
            return;
        };
        shot.frames += 1;
        if shot.requested
            || shot.frames < SCREENSHOT_AFTER_FRAMES
            || self.session.is_busy()
            || self.sensitivity.is_running()
        {
            ctx.request_repaint();
            return;
        }
        shot.requested = true;
        let path = shot.path.clone();
        let error = Arc::clone(&self.screenshot_error);
        let closer = ctx.clone();
        ctx.request_screenshot(move |image| {
            let rgba = crate::plot::offscreen::RgbaImage {
                width: image.size[0] as u32,
                height: image.size[1] as u32,
                pixels: image.pixels.iter().flat_map(|p| p.to_array()).collect(),
            };
            let written = crate::plot::png_export::encode_png(&rgba)
                .map_err(|e| e.to_string())
                .and_then(|bytes| {
                    crate::atomic_write::write_atomically(&path, &bytes).map_err(|e| {
                        format!("{}: cannot write the screenshot: {e}", path.display())
                    })
                });
            if let (Err(message), Ok(mut slot)) = (written, error.lock()) {
                *slot = Some(message);
            }
            closer.send_viewport_cmd(egui::ViewportCommand::Close);
        });
        ctx.request_repaint();
    }
}

fn save_dialog(what: &str, extension: &str, stem: &str) -> Option<PathBuf> {
    rfd::FileDialog::new()
        .add_filter(what, &[extension])
        .set_file_name(format!("{stem}.{extension}"))
        .save_file()
}

impl eframe::App for QuadrantApp {
    /// The panels' colour: the panels themselves are drawn without a fill.
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let started = Instant::now();
        self.note_frame_interval(started);
        self.session.poll();
        let context = self.sweep_context();
        self.sensitivity.poll(&context);
        // A screenshot of the sensitivity view shows a sweep of the starting maneuver.
        if self.screenshot.is_some()
            && self.view == View::Sensitivity
            && self.sensitivity.sweep.is_none()
            && !self.sensitivity.is_running()
            && self.sensitivity.problem.is_none()
        {
            self.sensitivity.start(&self.session, Some(ui.ctx()));
        }
        let ctx = ui.ctx().clone();
        // The panels get no fill of their own: the window is cleared to their colour
        // (`clear_color`), which costs a software rasterizer nothing, where egui's
        // shader filling the window costs it tens of milliseconds.
        let style = ui.style().clone();
        if self.paint_backdrop && self.render_state.is_some() {
            paint_callbacks::paint_backdrop(&ctx, style.visuals.panel_fill, &mut self.backdrop);
        }
        let side = egui::Frame::side_top_panel(&style).fill(egui::Color32::TRANSPARENT);
        let central = egui::Frame::central_panel(&style).fill(egui::Color32::TRANSPARENT);
        egui::Panel::left("controls")
            .default_size(360.0)
            .frame(side)
            .show(ui, |ui| self.side_panel(ui));
        egui::Panel::top("tabs")
            .frame(side)
            .show(ui, |ui| self.tabs(ui));
        egui::Panel::bottom("status")
            .frame(side)
            .show(ui, |ui| self.status_bar(ui));
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            if self.view == View::Characteristics {
                egui::ScrollArea::vertical().show(ui, |ui| self.characteristics(ui));
            } else if self.view == View::Sensitivity {
                let render_state = self.render_state.clone();
                if let Some(key) = self
                    .sensitivity
                    .show(ui, &self.session, render_state.as_ref())
                {
                    self.select_coefficient(key);
                }
            } else {
                let figures = self.current_figures();
                let revision = self.session.revision;
                let render_state = self.render_state.clone();
                self.plot_view()
                    .show(ui, render_state.as_ref(), &figures, revision);
            }
        });
        self.take_screenshot_when_ready(&ctx);
        let _ = frame;
        self.ui_ms = started.elapsed().as_secs_f32() * 1e3;
    }
}
