//! What the side panel keeps between frames (its text fields, the frame-time history) and what it
//! asks the window to do.

use crate::advanced;

/// What the panel asks the window to do, beyond editing the scene.
#[derive(Default)]
pub struct PanelRequests {
    /// A path typed in (empty: the torus).
    pub open_mesh: Option<String>,
    /// Without a file system: ask the host for a file (a browser's picker).
    pub pick_mesh: bool,
    /// Without a file system: ask the host for a preset file to open.
    pub pick_preset: bool,
    /// A preset path typed in, to open.
    pub load_preset: Option<String>,
    /// A path typed in to save the settings to.
    pub save_preset: Option<String>,
    /// One of Figure 7's presets, by name, to open.
    pub figure7: Option<&'static str>,
    /// Save a picture now.
    pub screenshot: bool,
    /// Wait for the display's refresh (true) or not.
    pub vsync: Option<bool>,
}

/// Text fields and history the panel keeps between frames.
pub struct PanelState {
    /// The mesh path being typed.
    pub mesh_field: String,
    /// The preset path being typed.
    pub preset_field: String,
    /// Recent frame times, milliseconds.
    pub frame_ms: std::collections::VecDeque<f32>,
    /// Whether the window waits for the display's refresh.
    pub vsync: bool,
    /// The last message for the user (an error, a file written).
    pub message: Option<String>,
    /// Path fields of the advanced group: the colour texture and the wetness image.
    pub paths: advanced::PathFields,
    /// Whether the host reads and writes files by path (a terminal's viewer); a browser's has
    /// pickers and downloads instead, and no screenshot or vsync switch.
    pub file_system: bool,
}

/// Frames the frame-time graph shows.
pub(crate) const GRAPH_FRAMES: usize = 120;

impl PanelState {
    /// The panel's state at start: `mesh` in the mesh field; `file_system`: the host reads files.
    pub fn new(mesh: String, file_system: bool) -> PanelState {
        PanelState {
            mesh_field: mesh,
            preset_field: "preset.toml".into(),
            frame_ms: Default::default(),
            vsync: true,
            message: None,
            paths: advanced::PathFields::default(),
            file_system,
        }
    }

    /// Adds a frame's time to the graph.
    pub fn record_frame(&mut self, ms: f32) {
        if self.frame_ms.len() == GRAPH_FRAMES {
            self.frame_ms.pop_front();
        }
        self.frame_ms.push_back(ms);
    }
}
