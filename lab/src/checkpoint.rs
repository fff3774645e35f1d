//! Checkpoint and restart of a [`World`]: serde_json with exact float round-trip, written
//! atomically (temporary file in the same directory, then rename), so a run killed at any
//! moment leaves either the previous checkpoint or the new one, never a torn file.
//!
//! A restored world continues bit-identically: the state, the neighbour list, the contact
//! histories, the energy budget and the step counter are all saved; only scratch buffers that
//! every step overwrites are not.
//!
//! Nothing is lost on resume:
//!
//! * **Validated on load.** Every loaded world passes [`World::validate_restored`] (the lengths
//!   of every per-particle and per-pair array, the same range checks as a fresh scene); an
//!   error names the file and the field (`run.ckpt.json: mass: invalid length = 215: …`).
//! * **One atomic unit.** A [`Checkpoint`] carries the world, the run's [`Manifest`], the
//!   protocol state that refers to the world (e.g. the shear state), and an [`OutputMark`]
//!   (length and FNV-1a hash) of every append-only output file at the moment of the
//!   checkpoint. On resume each output is checked against its mark — shorter, or a different
//!   prefix, is an error naming the file — and truncated to it, so the rows written after the
//!   checkpoint are written again, once, and the resumed output is byte-identical.
//! * **Same inputs.** A [`Manifest`] lists the effective inputs (flattened `section.key =
//!   value`), their hash and the code version; resuming with different inputs is refused,
//!   naming every differing field.
//!
//! `CURVDEM_ABORT_AT_STEP=N` (a test hook, see [`abort_point`]) aborts the process the first
//! time a run reaches step `N`, to test resume after a kill at a chosen step.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};
use crate::io_util::write_atomic;

use curvdem_kernels::dem::World;

/// Format tag of [`Checkpoint`] files.
pub const CHECKPOINT_FORMAT: &str = "curvdem-checkpoint/1";
/// Format tag of [`Manifest`] files.
pub const MANIFEST_FORMAT: &str = "curvdem-manifest/1";

/// Serialises `world` to JSON text.
pub fn to_json(world: &World) -> Result<String> {
    serde_json::to_string(world).map_err(|e| Error::parse("serialising the world", e))
}

/// Restores a world from JSON text and validates it ([`World::validate_restored`]).
pub fn from_json(s: &str) -> Result<World> {
    let w: World = serde_json::from_str(s).map_err(|e| Error::parse("reading checkpoint", e))?;
    w.validate_restored().map_err(|source| Error::Restore { at: "checkpoint field ".into(), source })?;
    Ok(w)
}

/// Checks before the first step that `path` can be written: creates (and removes) a probe
/// file beside it. `what` names the setting (`run.output`).
pub fn probe_writable(path: &Path, what: &str) -> Result<()> {
    let mut probe = path.as_os_str().to_owned();
    probe.push(".probe");
    let probe = std::path::PathBuf::from(probe);
    let r = std::fs::File::create(&probe).and_then(|mut f| f.write_all(b"probe"));
    let _ = std::fs::remove_file(&probe);
    r.map_err(|e| Error::value(what, path.display(), format!("not writable ({e}); nothing was run")))
}

/// Saves a bare world at `path` (atomically).
pub fn save(world: &World, path: &Path) -> Result<()> { write_atomic(path, to_json(world)?.as_bytes()).map_err(Error::Write) }

/// Loads the world of a checkpoint at `path` — a [`Checkpoint`] file or a bare world, either
/// gzip-compressed (`.gz`) or not — and validates it; errors name the file.
pub fn load(path: &Path) -> Result<World> { Ok(load_checkpoint(path)?.world) }

/// 64-bit FNV-1a of `bytes` (a content fingerprint, not a cryptographic hash).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The code version: the package version and the git commit it was built from ("unknown"
/// outside a git checkout, "-dirty" after it when the tree had changes); also `curvdem
/// --version`.
pub const CODE_VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), " (git ", env!("CURVDEM_GIT_COMMIT"), ")");

/// [`CODE_VERSION`], owned.
pub fn code_version() -> String { CODE_VERSION.to_string() }

/// The effective inputs of a run, their hash and the code version.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// [`MANIFEST_FORMAT`].
    pub format: String,
    /// The command (`run`, `triaxial`).
    pub command: String,
    /// [`code_version`] of the program that started the run.
    pub version: String,
    /// FNV-1a (hex) of the inputs, `key=value` lines in key order.
    pub inputs_hash: String,
    /// The effective inputs, `section.key` → value.
    pub inputs: BTreeMap<String, String>,
}

impl Manifest {
    /// The manifest of `command` with `inputs`.
    pub fn new(command: &str, inputs: BTreeMap<String, String>) -> Self {
        let text: String = inputs.iter().map(|(k, v)| format!("{k}={v}\n")).collect();
        Manifest { format: MANIFEST_FORMAT.into(), command: command.into(), version: code_version(), inputs_hash: format!("{:016x}", fnv1a64(text.as_bytes())), inputs }
    }

    /// Every input that differs between `self` (the run's) and `now`, as
    /// `key: A in the run, B now`; keys in `ignore` are skipped.
    pub fn differences(&self, now: &Manifest, ignore: &[&str]) -> Vec<String> {
        let mut keys: Vec<&String> = self.inputs.keys().chain(now.inputs.keys()).collect();
        keys.sort();
        keys.dedup();
        let show = |v: Option<&String>| v.map_or("(absent)".to_string(), |s| s.clone());
        keys.into_iter()
            .filter(|k| !ignore.contains(&k.as_str()))
            .filter(|k| self.inputs.get(*k) != now.inputs.get(*k))
            .map(|k| format!("{k}: {} in the run, {} now", show(self.inputs.get(k)), show(now.inputs.get(k))))
            .collect()
    }

    /// Refuses to resume the run of `self` (read from `file`) with `now`: a different command
    /// or any differing input (except `ignore`) is an error listing every differing field. A
    /// different code version is reported on stderr, not refused.
    pub fn check_resume(&self, now: &Manifest, file: &Path, ignore: &[&str]) -> Result<()> {
        if self.format != MANIFEST_FORMAT {
            return Err(Error::resume(file, format!("manifest format `{}`: valid is `{MANIFEST_FORMAT}`", self.format)));
        }
        if self.command != now.command {
            return Err(Error::resume(file, format!("the run was made by `curvdem {}`, not `curvdem {}`; refusing to resume", self.command, now.command)));
        }
        let differences = self.differences(now, ignore);
        if !differences.is_empty() {
            return Err(Error::InputsDiffer { file: file.to_path_buf(), differences });
        }
        if self.version != now.version {
            eprintln!("note: {} was written by curvdem {}; this is {}", file.display(), self.version, now.version);
        }
        Ok(())
    }

    /// Writes the manifest (pretty JSON) atomically.
    pub fn write(&self, path: &Path) -> Result<()> {
        let s = serde_json::to_string_pretty(self).map_err(|e| Error::parse_file(path, e))?;
        write_atomic(path, s.as_bytes()).map_err(Error::Write)
    }

    /// Reads a manifest; errors name the file.
    pub fn read(path: &Path) -> Result<Manifest> {
        let s = std::fs::read_to_string(path).map_err(|e| Error::io("reading", path, e))?;
        serde_json::from_str(&s).map_err(|e| Error::parse_file(path, e))
    }
}

/// Flattens a TOML value into `prefix.key` → value (arrays and scalars as TOML text).
pub fn flatten_toml(v: &toml::Value, prefix: &str, out: &mut BTreeMap<String, String>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                flatten_toml(x, &key, out);
            }
        }
        other => {
            out.insert(prefix.to_string(), other.to_string());
        }
    }
}

/// An append-only output file at the moment of a checkpoint: its name (relative to the run
/// directory), length and FNV-1a hash.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputMark {
    /// File name, relative to the run directory.
    pub file: String,
    /// Length, bytes.
    pub bytes: u64,
    /// FNV-1a (hex) of the content.
    pub fnv1a64: String,
}

impl OutputMark {
    /// The mark of `dir/file` now (an absent file is a mark of length 0).
    pub fn of(dir: &Path, file: &str) -> Result<Self> {
        let p = dir.join(file);
        let b = match std::fs::read(&p) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
            Err(e) => return Err(Error::io("reading", &p, e)),
        };
        Ok(OutputMark { file: file.to_string(), bytes: b.len() as u64, fnv1a64: format!("{:016x}", fnv1a64(&b)) })
    }

    /// Checks that `dir/file` still starts with the marked content and truncates it to the
    /// mark (dropping what was written after the checkpoint). `ckpt` names the checkpoint in
    /// the error.
    pub fn reconcile(&self, dir: &Path, ckpt: &Path) -> Result<()> { self.verify(dir, ckpt, true) }

    /// Checks that `dir/file` still starts with the marked content (it may be longer).
    pub fn check(&self, dir: &Path, ckpt: &Path) -> Result<()> { self.verify(dir, ckpt, false) }

    fn verify(&self, dir: &Path, ckpt: &Path, truncate: bool) -> Result<()> {
        let p = dir.join(&self.file);
        let b = match std::fs::read(&p) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound && self.bytes == 0 => return Ok(()),
            Err(e) => return Err(Error::resume(&p, format!("{e}; the checkpoint {} needs its first {} bytes (delete the directory's results or start afresh with --force)", ckpt.display(), self.bytes))),
        };
        if (b.len() as u64) < self.bytes {
            return Err(Error::resume(&p, format!(
                "{} bytes, but the checkpoint {} was written after {} bytes: records are missing (start afresh with --force)",
                b.len(),
                ckpt.display(),
                self.bytes
            )));
        }
        let prefix = &b[..self.bytes as usize];
        if format!("{:016x}", fnv1a64(prefix)) != self.fnv1a64 {
            return Err(Error::resume(&p, format!("its first {} bytes differ from those at the checkpoint {} (edited or corrupt; start afresh with --force)", self.bytes, ckpt.display())));
        }
        if truncate && b.len() as u64 > self.bytes {
            let f = std::fs::OpenOptions::new().write(true).open(&p).map_err(|e| Error::io("opening", &p, e))?;
            f.set_len(self.bytes).map_err(|e| Error::io("truncating", &p, e))?;
            f.sync_all().map_err(|e| Error::io("syncing", &p, e))?;
        }
        Ok(())
    }
}

/// A checkpoint: the world, the manifest of the run, the protocol state that refers to the
/// world, and the marks of the run's append-only outputs — one file, written atomically.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checkpoint {
    /// [`CHECKPOINT_FORMAT`].
    pub format: String,
    /// The run's manifest (`None` for a bare world read back).
    pub manifest: Option<Manifest>,
    /// Protocol state (e.g. the shear state), if the run has one.
    pub state: Option<serde_json::Value>,
    /// Append-only outputs at the moment of the checkpoint.
    pub outputs: Vec<OutputMark>,
    /// The world.
    pub world: World,
}

impl Checkpoint {
    /// A checkpoint of `world` with no manifest, state or outputs.
    pub fn bare(world: World) -> Self { Checkpoint { format: CHECKPOINT_FORMAT.into(), manifest: None, state: None, outputs: Vec::new(), world } }

    /// Checks every output against its mark and truncates it ([`OutputMark::reconcile`]).
    pub fn reconcile_outputs(&self, dir: &Path, ckpt: &Path) -> Result<()> {
        self.outputs.iter().try_for_each(|m| m.reconcile(dir, ckpt))
    }

    /// The protocol state as `T`; an absent or unreadable state is an error naming the file.
    pub fn state_as<T: serde::de::DeserializeOwned>(&self, ckpt: &Path) -> Result<T> {
        let v = self.state.clone().ok_or_else(|| Error::resume(ckpt, "field `state` is missing"))?;
        serde_json::from_value(v).map_err(|e| Error::parse(format!("{}: field `state`", ckpt.display()), e))
    }
}

/// Saves a checkpoint atomically.
pub fn save_checkpoint(c: &Checkpoint, path: &Path) -> Result<()> {
    let s = serde_json::to_string(c).map_err(|e| Error::parse(format!("serialising {}", path.display()), e))?;
    write_atomic(path, s.as_bytes()).map_err(Error::Write)
}

/// Loads a checkpoint (or a bare world, as a [`Checkpoint::bare`]), gzip-compressed when its
/// name ends in `.gz`, and validates its world; every error names the file and the field.
pub fn load_checkpoint(path: &Path) -> Result<Checkpoint> {
    parse_checkpoint(&crate::io_util::read_text(path)?, path)
}

/// [`load_checkpoint`] from the text `s` of the file `path` (e.g. decompressed).
pub fn parse_checkpoint(s: &str, path: &Path) -> Result<Checkpoint> {
    #[derive(serde::Deserialize)]
    struct Probe {
        format: Option<String>,
    }
    let probe: Probe = serde_json::from_str(s).map_err(|e| Error::parse_file(path, e))?;
    let c = match probe.format.as_deref() {
        None => Checkpoint::bare(serde_json::from_str(s).map_err(|e| Error::parse_file(path, e))?),
        Some(CHECKPOINT_FORMAT) => serde_json::from_str(s).map_err(|e| Error::parse_file(path, e))?,
        Some(f) => return Err(Error::resume(path, format!("checkpoint format `{f}`: valid is `{CHECKPOINT_FORMAT}`"))),
    };
    c.world
        .validate_restored()
        .map_err(|source| Error::Restore { at: format!("{}: field {}", path.display(), if probe.format.is_some() { "world." } else { "" }), source })?;
    Ok(c)
}

/// The preparation step of `CURVDEM_ABORT_AT_PREP_STEP`, if set (read once).
pub fn abort_in_preparation_at() -> Option<u64> {
    static AT: std::sync::OnceLock<Option<u64>> = std::sync::OnceLock::new();
    *AT.get_or_init(|| std::env::var("CURVDEM_ABORT_AT_PREP_STEP").ok().and_then(|s| s.trim().parse().ok()))
}

/// The test hook behind `CURVDEM_ABORT_AT_PREP_STEP=N`: as [`abort_point`], counting the steps
/// of the preparation (all its phases) instead of the shear's.
pub fn abort_point_in_preparation(step: u64) {
    if abort_in_preparation_at().is_some_and(|n| step >= n) {
        eprintln!("CURVDEM_ABORT_AT_PREP_STEP: aborting at preparation step {step}");
        std::process::abort();
    }
}

/// The step of `CURVDEM_ABORT_AT_STEP`, if set (read once).
pub fn abort_at() -> Option<u64> {
    static AT: std::sync::OnceLock<Option<u64>> = std::sync::OnceLock::new();
    *AT.get_or_init(|| std::env::var("CURVDEM_ABORT_AT_STEP").ok().and_then(|s| s.trim().parse().ok()))
}

/// The test hook behind `CURVDEM_ABORT_AT_STEP=N`: aborts the process (as a kill would: no
/// unwinding, no flushing beyond what is already written) when `step >= N`. Unset or
/// unparsable: never.
pub fn abort_point(step: u64) {
    if abort_at().is_some_and(|n| step >= n) {
        eprintln!("CURVDEM_ABORT_AT_STEP: aborting at step {step}");
        std::process::abort();
    }
}
