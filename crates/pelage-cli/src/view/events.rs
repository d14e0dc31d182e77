//! The event loop: window events and script commands feed the same handlers.

use super::*;

/// Seconds a scripted frame advances the simulation: fixed, so a script replays identically.
const SCRIPT_DT: f32 = 1.0 / 30.0;

fn button_of(button: MouseButton) -> Option<Button> {
    match button {
        MouseButton::Left => Some(Button::Left),
        MouseButton::Middle => Some(Button::Middle),
        MouseButton::Right => Some(Button::Right),
        _ => None,
    }
}

fn egui_button(button: Button) -> egui::PointerButton {
    match button {
        Button::Left => egui::PointerButton::Primary,
        Button::Middle => egui::PointerButton::Middle,
        Button::Right => egui::PointerButton::Secondary,
    }
}

impl Running {
    /// A scripted pointer event: to egui (so the panel sees it) and to the view, like a real one.
    fn scripted_move(&mut self, at: [f32; 2]) {
        let pixel = Vec2::from_array(at);
        let pos = egui::pos2(at[0], at[1]) / self.pixels_per_point();
        self.egui_input.egui_input_mut().events.push(egui::Event::PointerMoved(pos));
        self.pointer_moved(pixel);
    }

    fn scripted_button(&mut self, button: Button, pressed: bool, at: [f32; 2]) {
        let pos = egui::pos2(at[0], at[1]) / self.pixels_per_point();
        let modifiers = egui::Modifiers {
            alt: self.pointer.mods.alt,
            ctrl: self.pointer.mods.ctrl,
            shift: self.pointer.mods.shift,
            ..Default::default()
        };
        let event = egui::Event::PointerButton { pos, button: egui_button(button), pressed, modifiers };
        self.egui_input.egui_input_mut().events.push(event);
        self.button(button, pressed);
    }

    /// Runs one script command; false while it is still waiting.
    fn play(
        &mut self,
        command: &Command,
        player: &mut Player,
        event_loop: &ActiveEventLoop,
    ) -> Result<(), String> {
        match command {
            Command::Wait(seconds) => {
                player.wait_until = Some(Instant::now() + std::time::Duration::from_secs_f32(*seconds))
            }
            Command::Frames(n) => player.wait_frames = *n,
            Command::Press { button, mods, at } => {
                self.pointer.mods = *mods;
                self.scripted_button(*button, true, *at);
            }
            Command::Move(at) => self.scripted_move(*at),
            Command::Release { button, at } => {
                self.scripted_button(*button, false, *at);
                self.pointer.mods = Default::default();
            }
            Command::Scroll(lines) => self.pointer.wheel(*lines, &mut self.scene),
            Command::Key(name) => match Action::from_key(name) {
                Some(action) => self.action(action, event_loop),
                None => return Err(format!("script: no key `{name}`")),
            },
            Command::Set { key, value } => self.scene.config = with_value(&self.scene.config, key, value)?,
            Command::Open(path) => {
                let config = self.scene.config.clone();
                self.scene.open(&self.gpu.ctx, MeshSource::File(path.clone()), config);
            }
            Command::Minimize(on) => {
                self.window.set_minimized(*on);
                player.wait_frames = 2;
            }
            Command::Resize(w, h) => {
                let _ = self.window.request_inner_size(winit::dpi::PhysicalSize::new(*w, *h));
                player.wait_frames = 2;
            }
            Command::Screenshot(path) => self.screenshot = Some(path.clone()),
            Command::SceneShot(path) => {
                let [w, h] = self.scene.size();
                let rgba = self.scene.read(&self.gpu.ctx)?;
                pelage::core::output::write_png(path, w, h, &rgba)?;
            }
            Command::Brush(brush) => {
                self.scene.groom.active = brush.is_some();
                if let Some(brush) = brush {
                    self.scene.groom.brush = brush.clone();
                }
            }
            Command::Undo => {
                self.scene.undo(false);
            }
            Command::Redo => {
                self.scene.undo(true);
            }
            Command::SaveGroom(path) => {
                let said = self.scene.save_groom(path)?;
                self.panel.message = Some(said);
            }
            Command::Exit => event_loop.exit(),
        }
        Ok(())
    }
}

impl App {
    /// Plays script commands until one waits; a frame is drawn between waits.
    fn advance_script(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let (Some(player), Some(running)) = (self.player.as_mut(), self.running.as_mut()) else {
            return Ok(());
        };
        if player.wait_frames > 0 {
            player.wait_frames -= 1;
            return Ok(());
        }
        if player.wait_until.is_some_and(|t| Instant::now() < t) {
            return Ok(());
        }
        player.wait_until = None;
        while let Some(command) = player.commands.pop_front() {
            running.play(&command, player, event_loop)?;
            // Pointer steps take a frame each, so widgets see a press before the motion.
            let pointer =
                matches!(command, Command::Press { .. } | Command::Move(_) | Command::Release { .. });
            if pointer
                || player.wait_frames > 0
                || player.wait_until.is_some()
                || matches!(command, Command::Screenshot(_) | Command::Exit)
            {
                break;
            }
        }
        if player.commands.is_empty()
            && player.wait_frames == 0
            && player.wait_until.is_none()
            && self.result.is_ok()
        {
            // A script that does not say `exit` ends when it runs out (after this frame).
            player.commands.push_back(Command::Exit);
        }
        Ok(())
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, message: String) {
        self.result = Err(message);
        event_loop.exit();
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_none() && self.start.is_some() {
            match self.open(event_loop) {
                Ok(running) => {
                    running.window.request_redraw();
                    self.running = Some(running);
                }
                Err(e) => self.fail(event_loop, e),
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(running) = self.running.as_mut() else { return };
        let consumed = running.egui_input.on_window_event(&running.window, &event).consumed;
        if !matches!(event, WindowEvent::RedrawRequested) {
            // Any input wakes a still scene (the panel may have changed something).
            running.last_activity = Instant::now();
            running.window.request_redraw();
        }
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => running.gpu.resize(size.width, size.height),
            WindowEvent::DroppedFile(path) => {
                running.panel.mesh_field = path.display().to_string();
                let config = running.scene.config.clone();
                running.scene.open(&running.gpu.ctx, MeshSource::File(path), config);
            }
            WindowEvent::ModifiersChanged(m) => {
                let s = m.state();
                running.pointer.mods =
                    pelage_viewer::Mods { shift: s.shift_key(), ctrl: s.control_key(), alt: s.alt_key() };
            }
            WindowEvent::CursorMoved { position, .. } => {
                running.pointer_moved(Vec2::new(position.x as f32, position.y as f32))
            }
            WindowEvent::MouseInput { state, button, .. } if !consumed || state == ElementState::Released => {
                if let Some(button) = button_of(button) {
                    running.button(button, state == ElementState::Pressed);
                }
            }
            WindowEvent::MouseWheel { delta, .. } if !consumed => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                running.pointer.wheel(lines, &mut running.scene);
            }
            WindowEvent::KeyboardInput { event, .. }
                if !consumed
                    && event.state == ElementState::Pressed
                    && !running.egui.egui_wants_keyboard_input() =>
            {
                let name = match &event.logical_key {
                    winit::keyboard::Key::Character(c) => c.to_string(),
                    winit::keyboard::Key::Named(named) => format!("{named:?}"),
                    _ => String::new(),
                };
                if let Some(action) = Action::from_key_with(&name, running.pointer.mods) {
                    running.action(action, event_loop);
                }
            }
            WindowEvent::RedrawRequested => {
                let minimized =
                    running.window.inner_size().width == 0 || running.window.is_minimized() == Some(true);
                let fixed = self.player.is_some().then_some(SCRIPT_DT);
                if let Err(e) = self.advance_script(event_loop) {
                    return self.fail(event_loop, e);
                }
                let Some(running) = self.running.as_mut() else { return };
                if minimized {
                    // Nothing to show: poll gently until the window is restored.
                    std::thread::sleep(std::time::Duration::from_millis(50));
                } else if let Err(e) = running.frame(fixed) {
                    return self.fail(event_loop, e);
                }
                // A still scene waits for the next event instead of redrawing the same picture;
                // a script always runs on.
                if fixed.is_some() || running.wants_frame() {
                    running.window.request_redraw();
                }
            }
            _ => {}
        }
    }
}
