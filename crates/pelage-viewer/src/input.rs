//! Pointer and keys over the 3D view, from the window or a script alike: left drag orbits (shift:
//! pan, alt: swing the object), middle drag pans, the wheel zooms, a click drops water where it
//! hits (ctrl: dries), a right drag sprays. With a groom brush on, the left button paints and the
//! right button orbits.

use pelage::glam::Vec2;

use crate::scene::ViewerScene;

/// A mouse button.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Button {
    /// Drag: orbit (shift: pan, alt: swing the object); click: a droplet; with a brush: paint.
    Left,
    /// Drag: pan.
    Middle,
    /// Drag: spray water (with a brush on: orbit).
    Right,
}

/// The modifier keys held.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Mods {
    /// Shift: a left drag pans.
    pub shift: bool,
    /// Control: a click dries.
    pub ctrl: bool,
    /// Alt: a left drag swings the object.
    pub alt: bool,
}

/// What a key does; the window maps physical keys and the script names to these.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Frame the whole furry mesh again.
    FrameAll,
    /// Save the picture.
    Screenshot,
    /// Start or stop the rain.
    ToggleRain,
    /// Start or stop the turntable.
    ToggleTurntable,
    /// Toggle waiting for the display's refresh.
    ToggleVsync,
    /// Soak the whole coat.
    SoakAll,
    /// Dry the whole coat.
    DryAll,
    /// Undo the last groom stroke.
    Undo,
    /// Redo it.
    Redo,
    /// Close the viewer.
    Quit,
}

impl Action {
    /// The key for each action, as typed (also the script's `key` names).
    pub fn from_key(name: &str) -> Option<Action> {
        Some(match name.to_ascii_lowercase().as_str() {
            "f" | "home" => Action::FrameAll,
            "f12" | "p" => Action::Screenshot,
            "r" => Action::ToggleRain,
            "t" => Action::ToggleTurntable,
            "v" => Action::ToggleVsync,
            "s" => Action::SoakAll,
            "d" => Action::DryAll,
            "ctrl+z" => Action::Undo,
            "ctrl+y" | "ctrl+shift+z" => Action::Redo,
            "escape" | "q" => Action::Quit,
            _ => return None,
        })
    }

    /// The action of the key `name` (as typed or named: "s", "Escape") pressed with `mods`.
    pub fn from_key_with(name: &str, mods: Mods) -> Option<Action> {
        if !mods.ctrl {
            return Action::from_key(name);
        }
        let shift = if mods.shift { "shift+" } else { "" };
        Action::from_key(&format!("ctrl+{shift}{}", name.to_ascii_lowercase()))
    }
}

/// A press in progress: which button, where it started, whether it has moved like a drag.
struct Press {
    button: Button,
    start: Vec2,
    dragging: bool,
    last_spray: Vec2,
}

/// Where the pointer is and what it is doing to the scene.
#[derive(Default)]
pub struct Pointer {
    /// Pixels from the picture's top-left corner.
    pub position: Vec2,
    /// The modifier keys held.
    pub mods: Mods,
    press: Option<Press>,
}

/// Pixels a press may move and still count as a click.
const CLICK_SLOP: f32 = 4.0;
/// Pixels between droplets of a spray.
const SPRAY_STEP: f32 = 12.0;

impl Pointer {
    /// The pointer moved to `position` (view pixels).
    pub fn moved(&mut self, position: Vec2, scene: &mut ViewerScene) {
        let delta = position - self.position;
        self.position = position;
        scene.hover(position);
        let painting = self.painting(scene);
        let Some(press) = &mut self.press else { return };
        press.dragging |= position.distance(press.start) > CLICK_SLOP;
        if painting && press.button == Button::Left {
            scene.paint_at(position);
            return;
        }
        if !press.dragging {
            return;
        }
        match (press.button, self.mods) {
            (Button::Right, _) if scene.groom.active => scene.orbit(delta),
            (Button::Left, Mods { alt: true, .. }) => scene.swing(delta),
            (Button::Left, Mods { shift: true, .. }) | (Button::Middle, _) => scene.pan(delta),
            (Button::Left, _) => scene.orbit(delta),
            (Button::Right, mods) => {
                if position.distance(press.last_spray) >= SPRAY_STEP {
                    press.last_spray = position;
                    scene.splash_at(position, mods.ctrl);
                }
            }
        }
    }

    /// Whether the left button paints with the groom brush (alt and shift keep their moves).
    fn painting(&self, scene: &ViewerScene) -> bool {
        scene.groom.active && !self.mods.alt && !self.mods.shift
    }

    /// A button went down or up over the picture.
    pub fn button(&mut self, button: Button, pressed: bool, scene: &mut ViewerScene) {
        let painting = self.painting(scene);
        if pressed {
            let position = self.position;
            self.press = Some(Press { button, start: position, dragging: false, last_spray: position });
            match button {
                Button::Left if painting => scene.paint_at(position),
                Button::Right if !scene.groom.active => {
                    scene.splash_at(position, self.mods.ctrl);
                }
                _ => {}
            }
            return;
        }
        let Some(press) = self.press.take() else { return };
        if press.button == Button::Left && painting {
            scene.end_stroke();
            return;
        }
        if press.button == Button::Left && !press.dragging {
            scene.splash_at(self.position, self.mods.ctrl);
        }
        if press.button == Button::Left && self.mods.alt || press.dragging {
            scene.release_grab();
        }
    }

    /// The wheel turned `lines` notches: zooms.
    pub fn wheel(&mut self, lines: f32, scene: &mut ViewerScene) {
        scene.zoom(lines);
    }
}
