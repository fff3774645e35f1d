//! Build script: records the git commit of the source tree (`CURVDEM_GIT_COMMIT`, "unknown"
//! outside a git checkout) for the run manifests' code version, with `-dirty` appended when the
//! code differs from that commit (tracked files of the crates the program is built from, or
//! the workspace's manifests; data and documents do not count).

use std::process::Command;

/// The workspace's code, relative to its root: what a binary that writes manifests is built from.
const CODE: &[&str] = &["kernels", "lab", "output", "harness", "src", "Cargo.toml", "Cargo.lock"];

fn git(args: &[&str]) -> Option<String> {
    let o = Command::new("git").args(args).output().ok()?;
    let s = String::from_utf8(o.stdout).ok()?.trim().to_string();
    (o.status.success() && !s.is_empty()).then_some(s)
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let Some(commit) = git(&["rev-parse", "--short=12", "HEAD"]) else {
        println!("cargo:rustc-env=CURVDEM_GIT_COMMIT=unknown");
        return;
    };
    let root = git(&["rev-parse", "--show-toplevel"]).unwrap_or_else(|| "..".to_string());
    let mut status = vec!["-C", root.as_str(), "status", "--porcelain", "--untracked-files=no", "--"];
    status.extend_from_slice(CODE);
    let dirty = git(&status).is_some();
    println!("cargo:rustc-env=CURVDEM_GIT_COMMIT={commit}{}", if dirty { "-dirty" } else { "" });
    // rerun when HEAD moves, the index changes (add, commit) or any code file is edited
    if let Some(dir) = git(&["rev-parse", "--absolute-git-dir"]) {
        for f in ["HEAD", "logs/HEAD", "index"] {
            let p = std::path::Path::new(&dir).join(f);
            if p.exists() {
                println!("cargo:rerun-if-changed={}", p.display());
            }
        }
    }
    for c in CODE {
        let p = std::path::Path::new(&root).join(c);
        if p.exists() {
            println!("cargo:rerun-if-changed={}", p.display());
        }
    }
}
