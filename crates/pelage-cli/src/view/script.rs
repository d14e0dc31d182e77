//! `pelage view --script FILE`: timed events replayed through the same input path as a mouse and
//! keyboard, then exit. One command per line, `#` starts a comment:
//!
//! ```text
//! wait 0.5                 # seconds; frames keep rendering
//! frames 3                 # wait for this many frames
//! click 400 300            # left click at a window pixel (ctrl+click 400 300 dries)
//! rclick 400 300           # right click: a droplet
//! drag 100 100 300 120     # left drag (orbit); shift+drag pans, alt+drag swings the object
//! rdrag 100 100 300 120    # right drag: spray (ctrl+rdrag dries)
//! scroll 2                 # wheel lines, positive zooms in
//! key f                    # a key as typed: f, r, t, v, s, d, F12, Escape …
//! set wetness.evaporation 0.2   # a configuration value, as the panel sets it
//! open mesh.obj            # open a mesh, as the panel's open button or a dropped file
//! resize 900 640
//! minimize / restore
//! screenshot shot.png      # the whole window, panel included
//! screenshot-scene scene.png    # the 3D view only
//! exit
//! ```

use std::path::PathBuf;

use pelage_viewer::{Button, Mods};

#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Wait(f32),
    Frames(u32),
    /// A button goes down at a pixel with modifiers held (until its release).
    Press {
        button: Button,
        mods: Mods,
        at: [f32; 2],
    },
    Move([f32; 2]),
    Release {
        button: Button,
        at: [f32; 2],
    },
    Scroll(f32),
    Key(String),
    Set {
        key: String,
        value: String,
    },
    Open(PathBuf),
    Resize(u32, u32),
    Minimize(bool),
    Screenshot(PathBuf),
    SceneShot(PathBuf),
    /// Turns the groom brush on with these settings (`water`: off).
    Brush(Option<pelage::core::fur::groom::Brush>),
    Undo,
    Redo,
    SaveGroom(PathBuf),
    Exit,
}

/// `brush KIND [radius R] [strength S] [falloff F] [value V] [color R G B] [mirror off|x|y|z]`.
fn brush(args: &[&str], line: usize) -> Result<pelage::core::fur::groom::Brush, String> {
    use pelage::core::fur::groom::{Brush, BrushKind, Mirror};
    let (&kind, mut rest) = args.split_first().ok_or(format!("line {line}: brush needs a kind"))?;
    let names: Vec<&str> = BrushKind::ALL.iter().map(|k| k.name()).collect();
    let kind = BrushKind::from_name(kind)
        .ok_or(format!("line {line}: no brush `{kind}`; brushes: {}", names.join(", ")))?;
    let mut brush = Brush { kind, ..Brush::default() };
    while let Some((&setting, tail)) = rest.split_first() {
        let count = if setting == "color" { 3 } else { 1 };
        if tail.len() < count {
            return Err(format!("line {line}: `{setting}` needs {count} value(s)"));
        }
        let (values, after) = tail.split_at(count);
        rest = after;
        if setting == "mirror" {
            brush.mirror = Mirror::from_name(values[0])
                .ok_or(format!("line {line}: mirror `{}`: off, x, y or z", values[0]))?;
            continue;
        }
        if setting == "color" {
            brush.color = numbers::<3>(values, line)?;
            continue;
        }
        let [v] = numbers::<1>(values, line)?;
        match setting {
            "radius" => brush.radius = v,
            "strength" => brush.strength = v,
            "falloff" => brush.falloff = v,
            "value" => brush.value = v,
            other => {
                return Err(format!(
                    "line {line}: brush setting `{other}`: radius, strength, falloff, value, color or mirror"
                ))
            }
        }
    }
    Ok(brush)
}

/// Splits `ctrl+shift+click` into its modifiers and the verb.
fn modifiers(word: &str) -> (Mods, &str) {
    let mut mods = Mods::default();
    let mut parts: Vec<&str> = word.split('+').collect();
    let verb = parts.pop().unwrap_or_default();
    for part in parts {
        match part {
            "ctrl" => mods.ctrl = true,
            "shift" => mods.shift = true,
            "alt" => mods.alt = true,
            _ => {}
        }
    }
    (mods, verb)
}

fn numbers<const N: usize>(args: &[&str], line: usize) -> Result<[f32; N], String> {
    if args.len() != N {
        return Err(format!("line {line}: expected {N} numbers, found {}", args.len()));
    }
    let mut out = [0.0; N];
    for (o, a) in out.iter_mut().zip(args) {
        *o = a
            .parse()
            .ok()
            .filter(|v: &f32| v.is_finite())
            .ok_or(format!("line {line}: `{a}` is not a number"))?;
    }
    Ok(out)
}

/// Frames a scripted drag takes from press to release.
const DRAG_STEPS: usize = 8;

/// Reads a script; clicks and drags become their presses, moves and releases, one per frame.
pub fn parse(text: &str) -> Result<Vec<Command>, String> {
    let mut commands = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        let words: Vec<&str> = content.split_whitespace().collect();
        let Some((&first, args)) = words.split_first() else { continue };
        let (mods, verb) = modifiers(first);
        let command = match verb {
            "wait" => Command::Wait(numbers::<1>(args, line)?[0].max(0.0)),
            "frames" => Command::Frames(numbers::<1>(args, line)?[0].max(0.0) as u32),
            "click" | "rclick" => {
                let button = if verb == "click" { Button::Left } else { Button::Right };
                let at = numbers::<2>(args, line)?;
                commands.extend([Command::Move(at), Command::Press { button, mods, at }]);
                Command::Release { button, at }
            }
            "drag" | "rdrag" => {
                // Spread over frames, as a hand would: a UI widget sees a press, then motion.
                let [x0, y0, x1, y1] = numbers::<4>(args, line)?;
                let button = if verb == "drag" { Button::Left } else { Button::Right };
                commands.extend([Command::Move([x0, y0]), Command::Press { button, mods, at: [x0, y0] }]);
                let steps = DRAG_STEPS as f32;
                commands.extend((1..=DRAG_STEPS).map(|i| {
                    let t = i as f32 / steps;
                    Command::Move([x0 + (x1 - x0) * t, y0 + (y1 - y0) * t])
                }));
                Command::Release { button, at: [x1, y1] }
            }
            "scroll" => Command::Scroll(numbers::<1>(args, line)?[0]),
            "key" if args.len() == 1 => Command::Key(args[0].to_string()),
            "set" if args.len() == 2 => Command::Set { key: args[0].to_string(), value: args[1].to_string() },
            "minimize" => Command::Minimize(true),
            "restore" => Command::Minimize(false),
            "open" if args.len() == 1 => Command::Open(args[0].into()),
            "resize" => {
                let [w, h] = numbers::<2>(args, line)?;
                if !(1.0..=8192.0).contains(&w) || !(1.0..=8192.0).contains(&h) {
                    return Err(format!("line {line}: a window is 1 to 8192 pixels a side"));
                }
                Command::Resize(w as u32, h as u32)
            }
            "screenshot" if args.len() == 1 => Command::Screenshot(args[0].into()),
            "screenshot-scene" if args.len() == 1 => Command::SceneShot(args[0].into()),
            "brush" => Command::Brush(Some(brush(args, line)?)),
            "water" => Command::Brush(None),
            "undo" => Command::Undo,
            "redo" => Command::Redo,
            "save-groom" if args.len() == 1 => Command::SaveGroom(args[0].into()),
            "exit" => Command::Exit,
            _ => return Err(format!("line {line}: cannot read `{content}` (see `pelage view --help`)")),
        };
        commands.push(command);
    }
    Ok(commands)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_command_parses() {
        let text = "wait 0.5 # settle\nframes 2\nclick 10 20\nctrl+rclick 1 2\nshift+drag 0 0 5 5\n\
                    scroll -1\nkey F12\nset fur.layers 8\nresize 640 480\nscreenshot a.png\n\
                    screenshot-scene b.png\n\nexit\n";
        let commands = parse(text).unwrap();
        // Each click is a move, a press and a release; a drag adds one move per step.
        assert_eq!(commands.len(), 12 + 2 * 2 + 2 + DRAG_STEPS);
        let ctrl = Mods { ctrl: true, ..Default::default() };
        assert_eq!(commands[6], Command::Press { button: Button::Right, mods: ctrl, at: [1.0, 2.0] });
        let shift = Mods { shift: true, ..Default::default() };
        assert_eq!(commands[9], Command::Press { button: Button::Left, mods: shift, at: [0.0, 0.0] });
        assert_eq!(commands[9 + DRAG_STEPS], Command::Move([5.0, 5.0]));
        assert!(commands.contains(&Command::Set { key: "fur.layers".into(), value: "8".into() }));
        assert_eq!(commands.last(), Some(&Command::Exit));
    }

    #[test]
    fn brush_commands_parse_their_settings() {
        use pelage::core::fur::groom::{Brush, BrushKind, Mirror};
        let text = "brush tint radius 0.2 color 0.1 0.2 0.3 mirror x strength 1\nwater\nundo\nredo\nsave-groom g.toml\n";
        let commands = parse(text).unwrap();
        let tint = Brush {
            kind: BrushKind::Tint,
            radius: 0.2,
            strength: 1.0,
            color: [0.1, 0.2, 0.3],
            mirror: Mirror::X,
            ..Brush::default()
        };
        assert_eq!(
            commands,
            [
                Command::Brush(Some(tint)),
                Command::Brush(None),
                Command::Undo,
                Command::Redo,
                Command::SaveGroom("g.toml".into())
            ]
        );
        for (text, expected) in [
            ("brush paint\n", "line 1: no brush `paint`; brushes: comb, grow"),
            ("brush comb mirror w\n", "line 1: mirror `w`: off, x, y or z"),
            ("brush comb color 1 2\n", "line 1: `color` needs 3 value(s)"),
            ("brush comb size 3\n", "line 1: brush setting `size`"),
        ] {
            let message = parse(text).unwrap_err();
            assert!(message.starts_with(expected), "{message}");
        }
    }

    #[test]
    fn mistakes_name_the_line() {
        for (text, expected) in [
            ("wait soon\n", "line 1: `soon` is not a number"),
            ("frames 1\nclick 1\n", "line 2: expected 2 numbers"),
            ("jump 3\n", "line 1: cannot read `jump 3`"),
            ("resize 0 10\n", "line 1: a window is"),
        ] {
            let message = parse(text).unwrap_err();
            assert!(message.starts_with(expected), "{message}");
        }
    }
}
