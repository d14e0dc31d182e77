#![cfg(feature = "viewer")]
//! `pelage view` under Xvfb, driven by a script through the same input path as a mouse: a click
//! on the fur makes a clump, a dragged panel slider and a `set` change the picture, the window
//! resizes, the frame-time graph is drawn, and the viewer's scene matches `pelage render` of the
//! same configuration.

mod common;

use std::path::Path;
use std::process::{Child, Command};

use common::*;

/// A private X server for one test; killed when dropped.
struct Xvfb {
    child: Child,
    display: String,
}

impl Xvfb {
    fn start() -> Xvfb {
        use std::io::BufRead;
        // `-displayfd 1`: Xvfb takes the first free display itself and writes its number to stdout
        // once it accepts connections. A number chosen here can belong to another X server or to a
        // stale lock file (CI saw "Server is already active for display 1556").
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"])
            .stdout(std::process::Stdio::piped())
            .spawn()
            .expect("Xvfb runs (apt-get install xvfb); the viewer tests need a display");
        let mut line = String::new();
        let stdout = child.stdout.take().expect("Xvfb's stdout is piped");
        // Xvfb closes stdout when it exits, so a server that fails to start ends this read.
        let _ = std::io::BufReader::new(stdout).read_line(&mut line);
        let number = line.trim();
        assert!(
            !number.is_empty() && number.bytes().all(|b| b.is_ascii_digit()),
            "Xvfb did not report a display (it printed {line:?}; its stderr is above)"
        );
        Xvfb { display: format!(":{number}"), child }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn rgba(path: &Path) -> image::RgbaImage {
    image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgba8()
}

/// Mean absolute difference per channel over a square of `half` pixels around (x, y).
fn box_difference(a: &image::RgbaImage, b: &image::RgbaImage, (x, y): (u32, u32), half: u32) -> f64 {
    let mut sum = 0.0;
    let mut count = 0.0;
    for py in y - half..y + half {
        for px in x - half..x + half {
            let (p, q) = (a.get_pixel(px, py).0, b.get_pixel(px, py).0);
            sum += (0..3).map(|c| (p[c] as f64 - q[c] as f64).abs()).sum::<f64>();
            count += 3.0;
        }
    }
    sum / count
}

const SCRIPT: &str = "\
frames 3
screenshot before.png
screenshot-scene scene.png
click 480 420
frames 4
screenshot after.png
screenshot-scene clicked.png
drag 753 256 800 256
frames 3
screenshot-scene longer.png
set fur.layers 4
frames 3
screenshot-scene fewer-layers.png
alt+drag 300 350 420 350
screenshot-scene swung.png
frames 60
screenshot-scene settled.png
key t
frames 3
screenshot-scene spun.png
minimize
frames 2
restore
resize 820 600
frames 3
screenshot resized.png
exit
";

#[test]
fn a_scripted_session_splashes_tunes_resizes_and_matches_the_cli() {
    let dir = scratch("view");
    std::fs::write(dir.join("session.txt"), SCRIPT).unwrap();
    let x = Xvfb::start();
    let out = Command::new(env!("CARGO_BIN_EXE_pelage"))
        .args(["view", "--script", "session.txt", "--size", "1000x700"])
        .env("DISPLAY", &x.display)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    let (before, after) = (rgba(&dir.join("before.png")), rgba(&dir.join("after.png")));
    assert_eq!(before.dimensions(), (1000, 700));
    // The click's droplet makes a clump there; fur far from it is unchanged.
    let at_click = box_difference(&before, &after, (480, 420), 30);
    let far_away = box_difference(&before, &after, (150, 330), 30);
    eprintln!("difference at the click {at_click:.2}, elsewhere {far_away:.2}");
    assert!(at_click > 4.0 && at_click > far_away * 4.0, "click {at_click:.2}, elsewhere {far_away:.2}");

    // The frame-time graph's bars, in the panel.
    let bars = after.enumerate_pixels().filter(|(x, _, p)| *x >= 700 && p.0[..3] == [90, 220, 120]).count();
    assert!(bars > 100, "{bars} graph pixels");

    // Dragging the panel's fur-length slider lengthens the fur; `set` then changes the layers.
    let shot = |name: &str| rgba(&dir.join(name));
    let (scene, clicked, longer, fewer) =
        (shot("scene.png"), shot("clicked.png"), shot("longer.png"), shot("fewer-layers.png"));
    let mean = |a: &image::RgbaImage, b: &image::RgbaImage| mean_difference(a.as_raw(), b.as_raw());
    eprintln!("slider: {:.2} levels, set: {:.2}", mean(&clicked, &longer), mean(&longer, &fewer));
    assert!(mean(&clicked, &longer) > 2.0, "dragging the length slider changed nothing");
    assert!(mean(&longer, &fewer) > 2.0, "changing fur.layers changed nothing");
    // Alt+drag swings the object; let go, it springs back and settles; the turntable key spins it.
    let (swung, settled, spun) = (shot("swung.png"), shot("settled.png"), shot("spun.png"));
    let (swing, back, turn) = (mean(&fewer, &swung), mean(&fewer, &settled), mean(&settled, &spun));
    eprintln!("swing: {swing:.2} levels, back home: {back:.2}, turntable: {turn:.2}");
    assert!(swing > 4.0 && back < 2.0, "alt+drag: swing {swing:.2}, two seconds after letting go {back:.2}");
    assert!(turn > 2.0, "the turntable did not turn");
    let resized = rgba(&dir.join("resized.png"));
    assert_eq!(resized.dimensions(), (820, 600));
    // New layers rebuilt the fur, and the water stayed: the mask thumbnail still shows it.
    let wet = (8..168).flat_map(|x| (432..592).map(move |y| (x, y))).filter(|&(x, y)| {
        let p = resized.get_pixel(x, y).0;
        p[2] > 150 && p[0] < 100
    });
    assert!(wet.count() > 20, "the droplet was lost when the fur was rebuilt");

    // The viewer's scene is the CLI's render of the same configuration: the view is 700×700.
    ok(pelage(&["render", "-o", "cli.png", "--width", "700", "--height", "700"], &dir));
    let cli = rgba(&dir.join("cli.png"));
    assert_eq!(cli.dimensions(), scene.dimensions());
    let difference = mean(&cli, &scene);
    eprintln!("viewer vs CLI: {difference:.3} levels");
    assert!(difference < 1.5, "viewer and CLI differ by {difference:.2} levels");
}

#[test]
fn a_mesh_that_fails_to_load_keeps_the_scene_and_shows_the_error() {
    let dir = scratch("view-bad");
    std::fs::write(dir.join("broken.obj"), "v 0 0 0\nf 1 2 3\n").unwrap();
    let script = "frames 2\nscreenshot-scene a.png\nopen broken.obj\nframes 2\nscreenshot-scene b.png\nscreenshot w.png\n";
    std::fs::write(dir.join("s.txt"), script).unwrap();
    let x = Xvfb::start();
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_pelage"))
            .args(args)
            .env("DISPLAY", &x.display)
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    ok(run(&["view", "--script", "s.txt", "--size", "640x400"]));
    // The torus stays (same picture), and the panel shows the error in its colour.
    let (a, b) = (rgba(&dir.join("a.png")), rgba(&dir.join("b.png")));
    assert!(mean_difference(a.as_raw(), b.as_raw()) < 0.5, "the scene changed");
    let red = rgba(&dir.join("w.png"))
        .enumerate_pixels()
        .filter(|(x, _, p)| *x >= 340 && p.0[..3] == [255, 110, 90])
        .count();
    assert!(red > 20, "no error text ({red} pixels)");
    // At start, a broken mesh or script is a one-line error and exit 2, not a crash.
    assert_refused(&run(&["view", "broken.obj", "--size", "400x300"]), "broken.obj", "a broken mesh");
    assert_refused(&run(&["view", "--script", "missing.txt"]), "missing.txt", "a missing script");
    assert_refused(&run(&["view", "--groom-length", "bald.png"]), "bald.png: no such file", "a missing map");
    assert_refused(&run(&["view", "--tip-blend", "-1"]), "--tip-blend -1 is out of range", "a bad tip blend");
    std::fs::write(dir.join("typo.txt"), "jump 3\n").unwrap();
    assert_refused(&run(&["view", "--script", "typo.txt"]), "line 1", "a bad script");
}

#[test]
fn a_clip_plays_in_the_viewer_and_the_rest_pose_holds_still() {
    let dir = scratch("view-clip");
    std::fs::write(dir.join("s.txt"), "frames 3\nscreenshot-scene a.png\nframes 9\nscreenshot-scene b.png\n")
        .unwrap();
    let x = Xvfb::start();
    let Some(wuson) = shared_model("wuson_skinned.glb") else { return };
    let wuson = wuson.display().to_string();
    let shots = |clip: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_pelage"))
            .args(["view", &wuson, "--clip", clip, "--script", "s.txt", "--size", "640x400"])
            .env("DISPLAY", &x.display)
            .current_dir(&dir)
            .output()
            .unwrap();
        ok(out);
        mean_difference(rgba(&dir.join("a.png")).as_raw(), rgba(&dir.join("b.png")).as_raw())
    };
    let (running, resting) = (shots("Wuson_Run"), shots("none"));
    assert!(running > 1.0, "the run cycle moves between the shots ({running:.2} levels)");
    assert!(resting < 0.5 * running, "the rest pose only settles ({resting:.2} against {running:.2})");
}

const GROOM_SCRIPT: &str = "\
frames 3
screenshot-scene plain.png
brush cut radius 0.12 strength 1 falloff 0.2 value 0.2
drag 430 440 530 440
save-groom cut.toml
brush comb radius 0.12 strength 1 value 0.8
drag 430 400 530 400
brush tint radius 0.1 strength 1 color 0.1 0.3 0.9
click 480 420
water
frames 12
screenshot-scene painted.png
save-groom groomed.toml
undo
undo
save-groom undone.toml
exit
";

#[test]
fn a_scripted_groom_paints_saves_reopens_and_undoes() {
    let dir = scratch("view-groom");
    std::fs::write(dir.join("groom.txt"), GROOM_SCRIPT).unwrap();
    std::fs::write(dir.join("reopen.txt"), "frames 3\nscreenshot-scene reopened.png\nexit\n").unwrap();
    let x = Xvfb::start();
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_pelage"))
            .args(args)
            .env("DISPLAY", &x.display)
            .current_dir(&dir)
            .output()
            .unwrap();
        ok(out)
    };
    run(&["view", "--script", "groom.txt", "--size", "1000x700"]);
    let shot = |name: &str| rgba(&dir.join(name));
    let (plain, painted) = (shot("plain.png"), shot("painted.png"));
    // Cut, combed and tinted under the strokes; the far side of the torus as it was.
    let (at_strokes, far_away) =
        (box_difference(&plain, &painted, (480, 420), 30), box_difference(&plain, &painted, (150, 330), 30));
    eprintln!("groom: difference under the strokes {at_strokes:.2}, elsewhere {far_away:.2}");
    assert!(at_strokes > 6.0 && far_away < 0.5, "strokes {at_strokes:.2}, elsewhere {far_away:.2}");
    // The saved preset names its maps; reopened, it looks as painted.
    let preset = std::fs::read_to_string(dir.join("groomed.toml")).unwrap();
    for file in ["groomed-groom/length.png", "groomed-groom/direction.png", "groomed-groom/color.png"] {
        assert!(preset.contains(file) && dir.join(file).exists(), "{file} is not saved and named:\n{preset}");
    }
    run(&["view", "--preset", "groomed.toml", "--script", "reopen.txt", "--size", "1000x700"]);
    let reopened = mean_difference(painted.as_raw(), shot("reopened.png").as_raw());
    eprintln!("reopened groom against the painted one: {reopened:.3} levels");
    assert!(reopened < 1.0, "the reopened groom differs by {reopened:.2} levels");
    // Two undos take back the tint and the comb: the maps are the bytes saved after the cut.
    let bytes = |path: &str| std::fs::read(dir.join(path)).unwrap();
    assert_eq!(bytes("undone-groom/length.png"), bytes("cut-groom/length.png"));
    assert!(!dir.join("undone-groom/direction.png").exists(), "the comb's map went with its stroke");
    let (undone, tinted) =
        (pixels(&dir.join("undone-groom/color.png")), pixels(&dir.join("groomed-groom/color.png")));
    assert!(mean_difference(&undone, &tinted) > 0.0, "undo took the tint back");
}
