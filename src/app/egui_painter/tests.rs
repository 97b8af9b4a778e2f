//! The painter against egui_wgpu: the same pixels from the same widgets.

use super::*;
use egui_kittest::Harness;
use egui_kittest::wgpu::WgpuTestRenderer;

/// Widgets of every kind the side panel has: text, a frame, a slider, a button,
/// a check box, and a scrolled, clipped list.
struct Widgets {
    rudder_deg: f64,
    fixed: bool,
}

impl eframe::App for Widgets {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::CentralPanel::default().show(ui, |ui| {
            ui.heading("Zigzag 20/20");
            ui.label("ψ_s = 20.0 deg, δ_m = 20.0 deg");
            ui.add(egui::Slider::new(&mut self.rudder_deg, -35.0..=35.0).text("rudder"));
            ui.checkbox(&mut self.fixed, "fixed duration");
            ui.button("Play").on_hover_text("plays the run");
            egui::ScrollArea::vertical()
                .max_height(60.0)
                .show(ui, |ui| {
                    for i in 0..20 {
                        ui.label(format!("coefficient {i}: {:.3}", 0.1 * f64::from(i)));
                    }
                });
        });
    }
}

fn harness(with_painter: bool) -> Harness<'static, Widgets> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(320.0, 240.0))
        .renderer(WgpuTestRenderer::with_render_options(
            crate::app::renderer_options(),
        ))
        .build_eframe(move |cc| {
            if with_painter && let Some(render_state) = &cc.wgpu_render_state {
                // The test renderer is lavapipe: a CPU adapter gets this painter.
                let device_type = render_state.adapter.get_info().device_type;
                assert_eq!(device_type, wgpu::DeviceType::Cpu);
                assert_eq!(install(&cc.egui_ctx, render_state, 1), WidgetPainter::Own);
            }
            Widgets {
                rudder_deg: 20.0,
                fixed: true,
            }
        });
    harness.run();
    harness
}

#[test]
fn the_painter_draws_what_egui_wgpu_draws() {
    let mut theirs = harness(false);
    let mut ours = harness(true);
    // Every shape the painter hands on is a paint callback: it drew all meshes.
    let shapes = &ours.output().shapes;
    let callbacks = shapes
        .iter()
        .filter(|s| matches!(s.shape, egui::Shape::Callback(_)))
        .count();
    assert!(
        callbacks >= 1 && callbacks == shapes.len(),
        "{callbacks} of {}",
        shapes.len()
    );
    assert!((theirs.output().shapes.iter()).all(|s| !matches!(s.shape, egui::Shape::Callback(_))));

    let theirs = theirs.render().unwrap_or_else(|e| panic!("{e}"));
    let ours = ours.render().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(theirs.dimensions(), ours.dimensions());
    let differing = theirs
        .pixels()
        .zip(ours.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| x.abs_diff(y) > 2))
        .count();
    assert_eq!(differing, 0, "pixels that differ by more than 2 of 255");
    // The picture is not blank: the text's anti-aliased edges give many shades.
    let shades: HashSet<[u8; 4]> = ours.pixels().map(|p| p.0).collect();
    assert!(shades.len() > 50, "{} shades", shades.len());
}

#[test]
fn only_a_cpu_adapter_gets_the_own_painter() {
    use wgpu::DeviceType;
    let painters = [
        DeviceType::Cpu,
        DeviceType::DiscreteGpu,
        DeviceType::IntegratedGpu,
        DeviceType::VirtualGpu,
        DeviceType::Other,
    ]
    .map(WidgetPainter::for_device);
    assert_eq!(
        painters,
        [
            WidgetPainter::Own,
            WidgetPainter::EguiWgpu,
            WidgetPainter::EguiWgpu,
            WidgetPainter::EguiWgpu,
            WidgetPainter::EguiWgpu,
        ]
    );
}

#[test]
fn scissor_rectangles_stay_on_the_screen() {
    let rect = |x0, y0, x1, y1| Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1));
    assert_eq!(
        scissor_px(rect(10.0, 20.0, 110.0, 70.0), 1.5, [800, 600]),
        Some([15, 30, 150, 75])
    );
    assert_eq!(
        scissor_px(rect(-50.0, -10.0, 900.0, 30.0), 1.0, [800, 600]),
        Some([0, 0, 800, 30])
    );
    assert_eq!(
        scissor_px(rect(900.0, 0.0, 950.0, 30.0), 1.0, [800, 600]),
        None
    );
    assert_eq!(scissor_px(Rect::NOTHING, 1.0, [800, 600]), None);
}
