//! Atomic file writes: a reader, or a kill mid-write, never sees a partial file.

use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` so that a reader (or a kill mid-write) never sees a partial file:
/// the data goes to a temporary sibling, is flushed to disk, then renamed over `path`.
/// Missing parent directories are created. An error names the path and the step that failed
/// (`writing out/a.csv (temporary .a.csv.tmp123): No space left on device`) and keeps the
/// kind of the underlying error.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let file_name = path.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    // Unique per process and per call, so that threads writing the same path do not share one.
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let tmp = path.with_file_name(format!(".{file_name}.tmp{}-{call}", std::process::id()));
    let named = |step: &str, e: std::io::Error| std::io::Error::new(e.kind(), format!("{step} {}: {e}", path.display()));
    if let Some(dir) = path.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| named("creating the directory of", e))?;
        }
    }
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(named(&format!("writing (temporary {})", tmp.display()), e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        named(&format!("renaming {} to", tmp.display()), e)
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn write_atomic_replaces_content_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("curvdem-io-{}", std::process::id()));
        let p = dir.join("sub").join("a.txt");
        super::write_atomic(&p, b"one").unwrap();
        super::write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(p.parent().unwrap()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 1, "{names:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn an_error_names_the_path() {
        let dir = std::env::temp_dir().join(format!("curvdem-io-err-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let blocker = dir.join("file");
        std::fs::write(&blocker, b"x").unwrap();
        // a regular file cannot be a directory: creating the parent fails
        let p = blocker.join("a.txt");
        let e = super::write_atomic(&p, b"one").unwrap_err();
        assert!(e.to_string().contains(&p.display().to_string()), "{e}");
        // a directory in the way of the rename
        let d = dir.join("d");
        std::fs::create_dir_all(d.join("inner")).unwrap();
        let e = super::write_atomic(&d, b"one").unwrap_err();
        assert!(e.to_string().contains(&d.display().to_string()) && e.to_string().contains("renaming"), "{e}");
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(left.len(), 2, "no temporary left behind: {left:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
