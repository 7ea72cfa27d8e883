//! Output locations, checked before a run starts: missing parent folders are created and the
//! place is probed for writing, so that a bad `--output`, `--csv` or `--mcap` is an input error
//! naming the user's path, found in a second rather than after the search.

use std::path::Path;

use crate::error::Error;

fn probe(what: &str, shown: &Path, dir: &Path) -> Result<(), Error> {
    let probe = dir.join(format!(".shiproute-probe.{}", std::process::id()));
    match std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
    {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(Error::input(format!(
            "invalid {what} = {}: cannot write in {}: {e}",
            shown.display(),
            dir.display()
        ))),
    }
}

/// The folder `dir` exists (created with its parents if missing) and is writable.
pub fn prepare_dir(what: &str, dir: &Path) -> Result<(), Error> {
    if dir.as_os_str().is_empty() {
        return Err(Error::input(format!(
            "invalid {what} = \"\": expected a folder"
        )));
    }
    if dir.exists() && !dir.is_dir() {
        return Err(Error::input(format!(
            "invalid {what} = {}: not a folder",
            dir.display()
        )));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        Error::input(format!(
            "invalid {what} = {}: cannot create the folder: {e}",
            dir.display()
        ))
    })?;
    probe(what, dir, dir)
}

/// The file `path` can be written: not a folder, its folder exists (created if missing) and is
/// writable.
pub fn prepare_file(what: &str, path: &Path) -> Result<(), Error> {
    if path.as_os_str().is_empty() {
        return Err(Error::input(format!(
            "invalid {what} = \"\": expected a file name"
        )));
    }
    if path.is_dir() {
        return Err(Error::input(format!(
            "invalid {what} = {}: a folder, expected a file name",
            path.display()
        )));
    }
    // A device or pipe (`/dev/stdout`) is written directly, not through a temporary file in
    // its folder: nothing to probe there.
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file()) {
        return Ok(());
    }
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if parent.exists() && !parent.is_dir() {
        return Err(Error::input(format!(
            "invalid {what} = {}: {} is not a folder",
            path.display(),
            parent.display()
        )));
    }
    std::fs::create_dir_all(parent).map_err(|e| {
        Error::input(format!(
            "invalid {what} = {}: cannot create the folder {}: {e}",
            path.display(),
            parent.display()
        ))
    })?;
    probe(what, path, parent)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn creates_missing_folders_and_rejects_what_cannot_be_written() {
        let tmp = std::env::temp_dir().join(format!("front-output-{}", std::process::id()));
        let file = tmp.join("a/b/c.csv");
        prepare_file("--csv", &file).unwrap();
        assert!(tmp.join("a/b").is_dir());
        let e = prepare_file("--csv", &tmp.join("a")).unwrap_err();
        assert!(e.message.contains("a folder"), "{e}");
        prepare_dir("--output", &tmp.join("d/e")).unwrap();
        assert!(tmp.join("d/e").is_dir());
        let e = prepare_dir("--output", Path::new("/proc/x")).unwrap_err();
        assert_eq!(e.kind, crate::Kind::Input);
        assert!(e.message.starts_with("invalid --output = /proc/x"), "{e}");
        let e = prepare_file("path", Path::new("")).unwrap_err();
        assert!(e.message.contains("expected a file name"), "{e}");
        std::fs::remove_dir_all(&tmp).unwrap();
    }
}
