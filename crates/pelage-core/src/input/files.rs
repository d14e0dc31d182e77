//! Reading the files a user or a model names: regular files only (never a device such as
//! /dev/zero, a folder or a pipe), never more than a stated size, and — for the files a model
//! refers to (glTF buffers and images, OBJ `mtllib` and `map_Kd`) — only inside the model's folder,
//! unless the caller's [`PathPolicy`] says otherwise.

use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// The most a mesh file may hold.
pub const MAX_MESH_BYTES: u64 = 4 << 30;
/// The most a texture or wetness image file may hold.
pub const MAX_IMAGE_BYTES: u64 = 512 << 20;
/// The most a material library or preset may hold.
pub const MAX_TEXT_BYTES: u64 = 16 << 20;

/// Where the files that a model or a preset names may lie. Every loader that follows a reference
/// takes one, so that whoever opens a file decides: a shared model or preset must not read (and
/// render into a picture) any file the user can read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PathPolicy {
    /// Only in the naming file's own folder and below, links followed to where they lead.
    #[default]
    BesideOnly,
    /// Anywhere the user can read: absolute paths and `..` that climbs out
    /// (`--allow-outside-paths`, and the figures' own presets, which name the shared models).
    Anywhere,
}

impl PathPolicy {
    /// `Anywhere` when `allow` (a command-line switch), else `BesideOnly`.
    pub fn allowing_outside(allow: bool) -> PathPolicy {
        if allow {
            PathPolicy::Anywhere
        } else {
            PathPolicy::BesideOnly
        }
    }
}

/// The folder of a file that names others (a mesh, a material library, a preset), with how far
/// its references may reach.
#[derive(Debug, Clone, Copy)]
pub struct Folder<'a> {
    /// Where relative references start.
    pub path: &'a Path,
    /// How far they may reach.
    pub policy: PathPolicy,
}

impl<'a> Folder<'a> {
    /// The folder `file` lies in.
    pub fn of(file: &'a Path, policy: PathPolicy) -> Folder<'a> {
        Folder { path: file.parent().unwrap_or(Path::new("")), policy }
    }
}

fn human(bytes: u64) -> String {
    if bytes >= 1 << 30 {
        format!("{:.1} GiB", bytes as f64 / (1u64 << 30) as f64)
    } else {
        format!("{:.1} MiB", bytes as f64 / (1u64 << 20) as f64)
    }
}

/// Why `read_regular` read nothing: the file, and the reason without it (for callers that
/// word the message around the file themselves).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct FileError {
    /// The file.
    pub path: String,
    /// Why.
    pub reason: String,
}

impl From<FileError> for String {
    fn from(e: FileError) -> String {
        e.to_string()
    }
}

/// Reads `path` whole if it is a regular file of at most `cap` bytes; the error names the file
/// and what it was to be (`what`: "mesh", "texture", …).
pub fn read_regular(path: &Path, cap: u64, what: &str) -> Result<Vec<u8>, FileError> {
    let fail = |reason: String| FileError { path: path.display().to_string(), reason };
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => fail(format!("no such file ({what})")),
        _ => fail(format!("cannot read the {what}: {e}")),
    })?;
    if !meta.is_file() {
        return Err(fail(format!("not a regular file (a folder, a device or a pipe) for the {what}")));
    }
    if meta.len() > cap {
        return Err(fail(format!("{} is more than a {what} may hold ({})", human(meta.len()), human(cap))));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    let file = std::fs::File::open(path).map_err(|e| fail(format!("cannot read the {what}: {e}")))?;
    // A file that grows while it is read still stops at the cap.
    file.take(cap + 1).read_to_end(&mut bytes).map_err(|e| fail(format!("cannot read the {what}: {e}")))?;
    if bytes.len() as u64 > cap {
        return Err(fail(format!("grew past what a {what} may hold ({})", human(cap))));
    }
    Ok(bytes)
}

/// The file a model at `folder` refers to by `reference` (a glTF URI, percent-encoded, or an OBJ
/// material path): refused when it is absolute, names a scheme (`file:`, `http:` …) or climbs out
/// of the folder with `..`, unless the folder's policy is `Anywhere`.
pub fn resolve_reference(folder: Folder, reference: &str, what: &str) -> Result<PathBuf, String> {
    resolve_in(folder, reference, what, Referrer::Model)
}

/// Whether a reference leaves its folder (absolute, climbing out with `..`, or a URI scheme;
/// percent-decoded first), whether it names a scheme, and the decoded path.
fn leaves_folder(reference: &str) -> (bool, bool, PathBuf) {
    let decoded = percent_encoding::percent_decode_str(reference).decode_utf8_lossy().into_owned();
    let scheme = decoded.split_once(':').is_some_and(|(s, _)| {
        s.len() > 1 && s.chars().all(|c| c.is_ascii_alphanumeric() || "+.-".contains(c))
    });
    let relative = PathBuf::from(&decoded);
    let mut depth = 0i32;
    let mut climbs_out = false;
    for component in relative.components() {
        match component {
            Component::ParentDir => depth -= 1,
            Component::Normal(_) => depth += 1,
            Component::RootDir | Component::Prefix(_) => climbs_out = true,
            Component::CurDir => {}
        }
        climbs_out |= depth < 0;
    }
    (scheme || relative.is_absolute() || climbs_out, scheme, relative)
}

/// Whether `reference` would be refused under `PathPolicy::BesideOnly`.
pub fn lies_outside(reference: &str) -> bool {
    leaves_folder(reference).0
}

/// Who names a file: a model (its buffers, images, materials) or a preset (its mesh, colour
/// texture and wetness image). Either may only reach its own folder and below.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Referrer {
    /// A mesh file.
    Model,
    /// A preset.
    Preset,
}

/// `resolve_reference` for either kind of file that names another.
pub fn resolve_in(
    folder: Folder,
    reference: &str,
    what: &str,
    referrer: Referrer,
) -> Result<PathBuf, String> {
    let (outside, scheme, relative) = leaves_folder(reference);
    let allowed = folder.policy == PathPolicy::Anywhere;
    let shown = if folder.path.as_os_str().is_empty() { Path::new(".") } else { folder.path };
    let (owner, owners) = match referrer {
        Referrer::Model => ("the model's", "models"),
        Referrer::Preset => ("the preset's", "presets"),
    };
    let refuse = |how: String, folder: &Path| {
        format!(
            "{what} '{}' {how} {owner} folder {}; {owners} may only refer to files beside them (--allow-outside-paths allows it)",
            reference.escape_debug(),
            folder.display()
        )
    };
    if outside && !allowed {
        return Err(refuse("lies outside".into(), shown));
    }
    if scheme {
        return Err(format!("{what} '{}': only files and data: URIs can be read", reference.escape_debug()));
    }
    let path = folder.path.join(relative);
    // The rule is on where the file really is: a link inside the folder may point anywhere.
    if let (false, Ok(root), Ok(target)) = (allowed, shown.canonicalize(), path.canonicalize()) {
        if !target.starts_with(&root) {
            return Err(refuse(format!("is a link to {}, outside", target.display()), &root));
        }
    }
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_stay_in_the_models_folder() {
        let path = Path::new("models/cat");
        let folder = Folder { path, policy: PathPolicy::BesideOnly };
        assert_eq!(
            resolve_reference(folder, "fur%20coat.bin", "buffer 0").unwrap(),
            path.join("fur coat.bin")
        );
        assert_eq!(resolve_reference(folder, "tex/../a.png", "image").unwrap(), path.join("tex/../a.png"));
        for bad in [
            "/etc/shadow",
            "../../../../etc/passwd",
            "a/../../b.bin",
            "file:///etc/passwd",
            "%2E%2E/x.bin",
            "http://host/x",
        ] {
            let error = resolve_reference(folder, bad, "buffer 0").unwrap_err();
            assert!(error.contains("outside the model's folder") && error.contains(bad), "{bad}: {error}");
        }
        // The caller's policy, not a switch somewhere else, lets them through.
        let anywhere = Folder { path, policy: PathPolicy::Anywhere };
        assert_eq!(resolve_reference(anywhere, "../../x.bin", "buffer 0").unwrap(), path.join("../../x.bin"));
        assert_eq!(resolve_reference(anywhere, "/etc/hosts", "image").unwrap(), Path::new("/etc/hosts"));
        let scheme = resolve_reference(anywhere, "http://host/x", "buffer 0").unwrap_err();
        assert!(scheme.contains("only files and data: URIs"), "{scheme}");
        // Refusing one folder's reference leaves the next caller's policy alone.
        assert!(resolve_reference(folder, "/etc/hosts", "image").is_err());
    }

    #[cfg(unix)]
    #[test]
    fn a_link_that_leads_out_of_the_folder_is_refused() {
        let dir = std::env::temp_dir().join(format!("pelage-links-{}", std::process::id()));
        let model = dir.join("model");
        std::fs::create_dir_all(&model).unwrap();
        std::fs::write(dir.join("secret.txt"), "outside").unwrap();
        std::fs::write(model.join("inside.bin"), "inside").unwrap();
        std::os::unix::fs::symlink(dir.join("secret.txt"), model.join("link.bin")).unwrap();
        std::os::unix::fs::symlink(model.join("inside.bin"), model.join("near.bin")).unwrap();
        let folder = Folder { path: &model, policy: PathPolicy::BesideOnly };
        let error = resolve_reference(folder, "link.bin", "buffer 0").unwrap_err();
        assert!(error.contains("is a link to") && error.contains("secret.txt"), "{error}");
        assert!(error.contains("outside the model's folder"), "{error}");
        assert_eq!(resolve_reference(folder, "near.bin", "buffer 0").unwrap(), model.join("near.bin"));
        assert_eq!(resolve_reference(folder, "inside.bin", "buffer 0").unwrap(), model.join("inside.bin"));
        let anywhere = Folder { path: &model, policy: PathPolicy::Anywhere };
        assert_eq!(resolve_reference(anywhere, "link.bin", "buffer 0").unwrap(), model.join("link.bin"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn only_regular_files_of_a_bounded_size_are_read() {
        let dir = std::env::temp_dir().join(format!("pelage-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("small.bin");
        std::fs::write(&file, [7u8; 100]).unwrap();
        assert_eq!(read_regular(&file, 100, "buffer").unwrap().len(), 100);
        let message = |r: Result<Vec<u8>, FileError>| r.unwrap_err().to_string();
        assert!(message(read_regular(&file, 99, "buffer")).contains("more than a buffer may hold"));
        assert!(message(read_regular(&dir, 1 << 20, "mesh")).contains("not a regular file"));
        let start = std::time::Instant::now();
        let zero = read_regular(Path::new("/dev/zero"), MAX_IMAGE_BYTES, "texture").unwrap_err();
        assert!(zero.reason.starts_with("not a regular file") && start.elapsed().as_secs() < 1, "{zero}");
        assert_eq!(zero.path, "/dev/zero");
        assert!(message(read_regular(&dir.join("gone.png"), 10, "texture"))
            .ends_with("gone.png: no such file (texture)"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
