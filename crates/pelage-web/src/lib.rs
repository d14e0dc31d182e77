//! The Pelage viewer in a browser tab: the same scene, panel and render path as `pelage view`
//! (`pelage-viewer`), on WebGPU or WebGL2 through eframe's web runner. Natively this crate is its
//! preset handling, unit-tested like the native viewer's, and the browser test.

pub mod preset;

#[cfg(target_arch = "wasm32")]
mod app;
#[cfg(target_arch = "wasm32")]
mod page;
#[cfg(target_arch = "wasm32")]
mod start;
