//! Starting the viewer on the page's canvas, with the graphics API the page asks for.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

thread_local! {
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
}

/// Which graphics API the page asks for: `webgpu`, `webgl2`, or empty for WebGPU where the
/// browser has it and WebGL2 otherwise.
fn backends(wanted: &str) -> Result<wgpu::Backends, String> {
    match wanted {
        "" | "auto" => Ok(wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL),
        "webgpu" => Ok(wgpu::Backends::BROWSER_WEBGPU),
        "webgl2" => Ok(wgpu::Backends::GL),
        other => Err(format!("backend={other}: use webgpu, webgl2 or auto")),
    }
}

/// Starts the viewer on the canvas `canvas_id` with the `backend` the page asks for.
#[wasm_bindgen]
pub async fn start(canvas_id: String, backend: String) -> Result<(), JsValue> {
    eframe::WebLogger::init(log::LevelFilter::Warn).ok();
    let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
    let canvas = document
        .get_element_by_id(&canvas_id)
        .ok_or_else(|| format!("no element #{canvas_id}"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()?;
    let mut setup = eframe::egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup.instance_descriptor.backends = backends(&backend)?;
    // The fur wants the adapter's own limits (shell layers, storage buffers), not WebGPU's
    // conservative defaults.
    setup.device_descriptor = std::sync::Arc::new(|adapter| wgpu::DeviceDescriptor {
        label: Some("pelage"),
        required_limits: adapter.limits(),
        ..Default::default()
    });
    let options = eframe::WebOptions {
        wgpu_options: eframe::egui_wgpu::WgpuConfiguration {
            wgpu_setup: eframe::egui_wgpu::WgpuSetup::CreateNew(setup),
            ..Default::default()
        },
        ..Default::default()
    };
    let runner = eframe::WebRunner::new();
    runner.start(canvas, options, Box::new(|cc| Ok(Box::new(crate::app::WebViewer::new(cc)?)))).await?;
    RUNNER.with(|r| *r.borrow_mut() = Some(runner));
    Ok(())
}
