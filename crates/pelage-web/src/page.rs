//! The page's side: files in (picker and drop, from the page's script) and out (downloads), and a
//! status the page and the browser test read.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

thread_local! {
    /// Files the page handed over (name, bytes), taken by the next frame.
    static INBOX: RefCell<Vec<(String, Vec<u8>)>> = const { RefCell::new(Vec::new()) };
    /// The viewer's last status, JSON.
    static STATUS: RefCell<String> = RefCell::new(r#"{"state":"starting"}"#.into());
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
