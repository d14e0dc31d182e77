//! Writing results without ever leaving a half-written file: write beside the target, then rename.
//! A temporary being written is known to `remove_temporaries`, so an interrupted run (Ctrl+C,
//! SIGTERM; see `remove_temporaries_on_signals`) leaves none behind either.

use std::path::Path;

/// Writes `bytes` to `path` atomically (a temporary file in the same folder, then a rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut outputs = Outputs::default();
    outputs.stage_bytes(path, bytes)?;
    outputs.commit_io()
}

/// The outputs of one command, all or none: each is written whole to a temporary beside its
/// target first, and only when every one is written are they renamed into place. A full disk or
/// an unwritable folder on the last output leaves every earlier target as it was; dropped before
/// `commit`, the temporaries are removed.
#[derive(Default)]
pub struct Outputs {
    staged: Vec<(std::path::PathBuf, std::path::PathBuf, temporaries::Registered)>,
}

impl Outputs {
    /// Writes `bytes` to `path`'s temporary; the error names the file.
    pub fn stage(&mut self, path: &Path, bytes: &[u8]) -> Result<(), String> {
        self.stage_bytes(path, bytes).map_err(|e| format!("{}: cannot write: {e}", path.display()))
    }

    /// `stage` for an RGBA8 picture.
    pub fn stage_png(&mut self, path: &Path, width: u32, height: u32, rgba: &[u8]) -> Result<(), String> {
        self.stage(path, &encode_png(width, height, rgba)?)
    }

    fn stage_bytes(&mut self, path: &Path, bytes: &[u8]) -> std::io::Result<()> {
        let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let name = path.file_name().ok_or_else(|| std::io::Error::other("the output path names no file"))?;
        let temporary = folder.join(format!(".{}.{}.tmp", name.to_string_lossy(), std::process::id()));
        let known = temporaries::Registered::new(&temporary);
        if let Err(e) = std::fs::write(&temporary, bytes) {
            let _ = std::fs::remove_file(&temporary);
            return Err(e);
        }
        self.staged.push((temporary, path.to_path_buf(), known));
        Ok(())
    }

    /// Renames every staged output into place (renames in one folder do not run out of space).
    pub fn commit(self) -> Result<(), String> {
        let mut outputs = self;
        while let Some((temporary, path, known)) = outputs.staged.pop() {
            if let Err(e) = std::fs::rename(&temporary, &path) {
                outputs.staged.push((temporary, path.clone(), known));
                return Err(format!("{}: cannot write: {e}", path.display()));
            }
        }
        Ok(())
    }

    fn commit_io(self) -> std::io::Result<()> {
        self.commit().map_err(std::io::Error::other)
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        for (temporary, _, _) in &self.staged {
            let _ = std::fs::remove_file(temporary);
        }
    }
}

pub use temporaries::{remove_temporaries, remove_temporaries_on_signals};

#[cfg(unix)]
mod temporaries {
    use std::ffi::{c_char, CString};
    use std::os::unix::ffi::OsStrExt;
    use std::path::Path;
    use std::ptr::null_mut;
    use std::sync::atomic::{AtomicPtr, Ordering};

    const SLOTS: usize = 64;

    /// Temporaries being written, as C strings a signal handler may read: atomics only, no lock.
    /// A C string is never freed: a handler on another thread may still be reading it (a few
    /// dozen bytes per file written).
    pub struct Registry([AtomicPtr<c_char>; SLOTS]);

    impl Registry {
        pub const fn new() -> Registry {
            Registry([const { AtomicPtr::new(null_mut()) }; SLOTS])
        }

        /// The slot now holding `path` (None when all are taken or the path holds a NUL).
        pub fn insert(&self, path: &Path) -> Option<usize> {
            let name = CString::new(path.as_os_str().as_bytes()).ok()?.into_raw();
            self.0.iter().position(|s| {
                s.compare_exchange(null_mut(), name, Ordering::AcqRel, Ordering::Relaxed).is_ok()
            })
        }

        pub fn forget(&self, slot: usize) {
            self.0[slot].store(null_mut(), Ordering::Release);
        }

        /// Removes every file it holds. Async-signal-safe: atomic loads and unlink(2) only.
        pub fn remove_all(&self) {
            for slot in &self.0 {
                let name = slot.load(Ordering::Acquire);
                if !name.is_null() {
                    // SAFETY: a NUL-terminated string from CString::into_raw, never freed.
                    unsafe { libc::unlink(name) };
                }
            }
        }
    }

    static TEMPORARIES: Registry = Registry::new();

    /// One temporary of `write_atomic`, known while it lives.
    pub struct Registered(Option<usize>);

    impl Registered {
        pub fn new(path: &Path) -> Registered {
            Registered(TEMPORARIES.insert(path))
        }
    }

    impl Drop for Registered {
        fn drop(&mut self) {
            if let Some(slot) = self.0 {
                TEMPORARIES.forget(slot);
            }
        }
    }

    /// Removes every temporary being written (what the signal handlers do).
    pub fn remove_temporaries() {
        TEMPORARIES.remove_all();
    }

    extern "C" fn on_signal(signal: libc::c_int) {
        remove_temporaries();
        // SAFETY: signal(2) and raise(2) are async-signal-safe; the default action then ends the
        // process as the signal would have.
        unsafe {
            libc::signal(signal, libc::SIG_DFL);
            libc::raise(signal);
        }
    }

    /// Installs SIGINT and SIGTERM handlers that remove the temporaries and then die of the signal.
    pub fn remove_temporaries_on_signals() {
        for signal in [libc::SIGINT, libc::SIGTERM] {
            // SAFETY: the handler only does async-signal-safe work.
            unsafe { libc::signal(signal, on_signal as *const () as libc::sighandler_t) };
        }
    }
}

#[cfg(not(unix))]
mod temporaries {
    pub struct Registered;
    impl Registered {
        pub fn new(_: &std::path::Path) -> Registered {
            Registered
        }
    }
    /// Nothing to remove: without unix signals no write is cut short by one.
    pub fn remove_temporaries() {}
    /// No signals to handle here.
    pub fn remove_temporaries_on_signals() {}
}

/// Encodes RGBA8 pixels (top row first) as PNG and writes them atomically.
pub fn write_png(path: &Path, width: u32, height: u32, rgba: &[u8]) -> Result<(), String> {
    let mut outputs = Outputs::default();
    outputs.stage_png(path, width, height, rgba)?;
    outputs.commit()
}

/// An RGBA8 picture as PNG bytes.
pub fn encode_png(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    let mut encoded = Vec::new();
    image::codecs::png::PngEncoder::new(&mut encoded)
        .write_image(rgba, width, height, image::ExtendedColorType::Rgba8)
        .map_err(|e| e.to_string())?;
    Ok(encoded)
}

use image::ImageEncoder as _;

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn temporaries_being_written_are_removed_on_request() {
        let dir = std::env::temp_dir().join(format!("pelage-temporaries-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let temporary = dir.join(".out.png.tmp");
        std::fs::write(&temporary, b"half").unwrap();
        // A registry of its own: the process-wide one holds other tests' temporaries.
        let registry = temporaries::Registry::new();
        let slot = registry.insert(&temporary).unwrap();
        registry.remove_all();
        assert!(!temporary.exists(), "a registered temporary is removed");
        registry.forget(slot);
        std::fs::write(&temporary, b"mine").unwrap();
        registry.remove_all();
        assert!(temporary.exists(), "once forgotten, the file is no longer touched");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn outputs_are_all_written_or_none() {
        let folder = std::env::temp_dir().join(format!("pelage-outputs-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let (first, second) = (folder.join("out.png"), folder.join("mask.png"));
        std::fs::write(&first, b"the user's picture").unwrap();
        let mut outputs = Outputs::default();
        outputs.stage(&first, b"new picture").unwrap();
        // The second output cannot be written: the first stays as it was, no temporary is left.
        assert!(outputs.stage(&folder.join("missing/mask.png"), b"mask").is_err());
        drop(outputs);
        assert_eq!(std::fs::read(&first).unwrap(), b"the user's picture");
        assert_eq!(std::fs::read_dir(&folder).unwrap().count(), 1, "no temporary left behind");
        let mut outputs = Outputs::default();
        outputs.stage(&first, b"new picture").unwrap();
        outputs.stage(&second, b"mask").unwrap();
        assert_eq!(std::fs::read(&first).unwrap(), b"the user's picture", "nothing replaced before commit");
        outputs.commit().unwrap();
        assert_eq!(std::fs::read(&first).unwrap(), b"new picture");
        assert_eq!(std::fs::read(&second).unwrap(), b"mask");
        assert_eq!(std::fs::read_dir(&folder).unwrap().count(), 2);
        std::fs::remove_dir_all(&folder).unwrap();
    }

    #[test]
    fn png_round_trips_and_leaves_no_temporary() {
        let folder = std::env::temp_dir().join(format!("pelage-output-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let path = folder.join("x.png");
        let pixels: Vec<u8> = (0..2 * 3 * 4).map(|i| i as u8 * 10).collect();
        write_png(&path, 2, 3, &pixels).unwrap();
        let back = image::open(&path).unwrap().to_rgba8();
        assert_eq!((back.width(), back.height()), (2, 3));
        assert_eq!(back.into_raw(), pixels);
        assert_eq!(std::fs::read_dir(&folder).unwrap().count(), 1);
        assert!(write_png(&folder.join("missing/x.png"), 2, 3, &pixels).is_err());
        std::fs::remove_dir_all(&folder).unwrap();
    }
}
