//! Finding or installing the Python peers and calling them.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

/// The repository root (two levels above this crate).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A Python interpreter with the pinned peers of `peers/requirements.txt`.
///
/// `CASTELJAU_BENCH_PYTHON` names one to use as it is; otherwise a virtual
/// environment is made under `target/bench-venv` once and reused while the
/// requirements file is unchanged.
pub fn python() -> Result<PathBuf, String> {
    if let Ok(p) = std::env::var("CASTELJAU_BENCH_PYTHON") {
        return Ok(PathBuf::from(p));
    }
    let root = repo_root();
    let reqs_path = root.join("crates/bench/peers/requirements.txt");
    let reqs = std::fs::read_to_string(&reqs_path).map_err(|e| format!("{reqs_path:?}: {e}"))?;
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let venv = target.join("bench-venv");
    let py = venv.join("bin/python");
    let stamp = venv.join("requirements.installed");
    if std::fs::read_to_string(&stamp).ok().as_deref() == Some(reqs.as_str()) && py.exists() {
        return Ok(py);
    }
    eprintln!("installing the benchmark peers into {}", venv.display());
    run(Command::new("python3").arg("-m").arg("venv").arg(&venv))?;
    run(Command::new(&py)
        .args(["-m", "pip", "install", "--quiet", "-r"])
        .arg(&reqs_path))?;
    std::fs::write(&stamp, reqs).map_err(|e| e.to_string())?;
    Ok(py)
}

fn run(cmd: &mut Command) -> Result<(), String> {
    let status = cmd.status().map_err(|e| format!("{cmd:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed with {status}"))
    }
}

/// Runs `peers/<script>` on a JSON request and returns its JSON answer.
pub fn call(python: &Path, script: &str, request: &Value) -> Result<Value, String> {
    let dir = std::env::temp_dir().join(format!("casteljau-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let req = dir.join("request.json");
    std::fs::write(&req, request.to_string()).map_err(|e| e.to_string())?;
    let out = Command::new(python)
        .arg(repo_root().join("crates/bench/peers").join(script))
        .arg(&req)
        .output()
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout);
    let v: Value = serde_json::from_str(text.trim()).map_err(|e| {
        format!(
            "peer answer {text:?}: {e}; stderr {}",
            String::from_utf8_lossy(&out.stderr)
        )
    })?;
    if let Some(e) = v.get("error") {
        return Err(format!("peer error: {e}"));
    }
    Ok(v)
}

/// Writes `values` as raw little-endian f64 into the bench's temp folder.
pub fn write_params(name: &str, values: &[f64]) -> Result<PathBuf, String> {
    let dir = std::env::temp_dir().join(format!("casteljau-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("{name}.f64"));
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(&path, bytes).map_err(|e| e.to_string())?;
    Ok(path)
}

/// Removes the bench's temp folder.
pub fn cleanup() {
    let dir = std::env::temp_dir().join(format!("casteljau-bench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(dir);
}
