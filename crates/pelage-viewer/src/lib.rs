//! The viewer's insides, shared by `pelage view` (a window) and the web page (a canvas): the scene
//! on the library's render path, the panel with every setting, the water and groom tools, and the
//! pointer's meaning. The host owns the window, the GPU surface and the files.

#![deny(missing_docs)]

mod advanced;
mod grab;
mod groom;
mod groom_panel;
mod groom_tools;
pub mod input;
pub mod layout;
mod light_panel;
pub mod panel;
mod panel_state;
pub mod scene;
pub mod source;
mod timeline;
mod widgets;

pub use input::{Action, Button, Mods, Pointer};
pub use layout::{layout, over_view, MaskThumbnail};
pub use panel::{FIGURE7, MASK_SIZE, PANEL_WIDTH};
pub use panel_state::{PanelRequests, PanelState};
pub use scene::ViewerScene;
pub use source::{Host, MeshSource};
