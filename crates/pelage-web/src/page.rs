//! The page's side: starting the viewer on a canvas, files in (picker and drop, from the page's
//! script) and out (downloads), and a status the page and the browser test read.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

thread_local! {
    /// Files the page handed over (name, bytes), taken by the next frame.
    static INBOX: RefCell<Vec<(String, Vec<u8>)>> = const { RefCell::new(Vec::new()) };
    /// The viewer's last status, JSON.
    static STATUS: RefCell<String> = RefCell::new(r#"{"state":"starting"}"#.into());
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

/// A file the user picked or dropped: a mesh (`.obj`, `.obj.gz`, `.ply`, `.glb`, `.gltf`) or a
/// preset (`.toml`).
#[wasm_bindgen]
pub fn open_file(name: String, bytes: Vec<u8>) {
    INBOX.with(|i| i.borrow_mut().push((name, bytes)));
}

/// The viewer's state as JSON: backend, frames drawn, time to the first frame, strand-step
/// and draw times, wetness, the mesh, the 3D view's rectangle (CSS pixels) and any error.
#[wasm_bindgen]
pub fn status() -> String {
    STATUS.with(|s| s.borrow().clone())
}

pub(crate) fn set_status(json: String) {
    STATUS.with(|s| *s.borrow_mut() = json);
}

pub(crate) fn take_files() -> Vec<(String, Vec<u8>)> {
    INBOX.with(|i| std::mem::take(&mut *i.borrow_mut()))
}

/// Opens the page's file picker `#{id}` (its script reads the file and calls `open_file`).
pub(crate) fn pick(id: &str) {
    let input = web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id(id));
    match input.and_then(|i| i.dyn_into::<web_sys::HtmlElement>().ok()) {
        Some(input) => input.click(),
        None => log::error!("the page has no #{id} file input"),
    }
}

/// Offers `text` as a download named `name`.
pub(crate) fn download(name: &str, text: &str) -> Result<(), String> {
    let fail = |e: JsValue| format!("cannot offer {name} for download: {e:?}");
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/toml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
    let anchor = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "no anchor")?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    web_sys::Url::revoke_object_url(&url).map_err(fail)
}

/// Milliseconds since the page started loading.
pub(crate) fn now_ms() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map_or(0.0, |p| p.now())
}
