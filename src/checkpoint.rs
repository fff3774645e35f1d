//! Checkpoint and restart of a [`World`]: serde_json with exact float round-trip, written
//! atomically (temporary file in the same directory, then rename), so a run killed at any
//! moment leaves either the previous checkpoint or the new one, never a torn file.
//!
//! A restored world continues bit-identically: the state, the neighbour list, the contact
//! histories, the energy budget and the step counter are all saved; only scratch buffers that
//! every step overwrites are not.

use std::io::Write;
use std::path::Path;

use curvdem_kernels::dem::World;

/// Serialises `world` to JSON text.
pub fn to_json(world: &World) -> Result<String, String> {
    serde_json::to_string(world).map_err(|e| format!("serialising the world: {e}"))
}

/// Restores a world from JSON text.
pub fn from_json(s: &str) -> Result<World, String> {
    serde_json::from_str(s).map_err(|e| format!("reading checkpoint: {e}"))
}

/// Writes `bytes` to `path` atomically: `path.tmp` is written and synced, then renamed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    {
        let mut f = std::fs::File::create(&tmp).map_err(|e| format!("creating {}: {e}", tmp.display()))?;
        f.write_all(bytes).map_err(|e| format!("writing {}: {e}", tmp.display()))?;
        f.sync_all().map_err(|e| format!("syncing {}: {e}", tmp.display()))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| format!("renaming {} to {}: {e}", tmp.display(), path.display()))
}

/// Saves a checkpoint of `world` at `path` (atomically).
pub fn save(world: &World, path: &Path) -> Result<(), String> { write_atomic(path, to_json(world)?.as_bytes()) }

/// Loads a checkpoint from `path`.
pub fn load(path: &Path) -> Result<World, String> {
    let s = std::fs::read_to_string(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
    from_json(&s)
}
