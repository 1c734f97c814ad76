//! The one output rule of every command that writes a folder: the folder is checked before any
//! work ([`check_out`]); the files are written into a staging folder beside it ([`Staging`]) and
//! moved in only when every one of them is written ([`Staging::commit`]). A run that fails leaves
//! the output folder as it was: all its files or none. JSON is written by [`pretty_json`].

use anyhow::{Context, Result, bail};
use std::fs;
use std::path::{Path, PathBuf};

/// Check an output folder before the work: it is a folder or does not exist yet, and the nearest
/// part of its path that exists is a folder (so that it can be made).
pub fn check_out(out: &Path) -> Result<()> {
    if out.as_os_str().is_empty() {
        bail!("--out is empty");
    }
    if out.exists() {
        if !out.is_dir() {
            bail!("--out {} exists and is not a folder", out.display());
        }
        return Ok(());
    }
    let mut up = out.parent();
    while let Some(p) = up {
        if p.as_os_str().is_empty() {
            break;
        }
        if p.exists() {
            if !p.is_dir() {
                bail!(
                    "--out {}: {} is not a folder, so the output folder cannot be made",
                    out.display(),
                    p.display()
                );
            }
            break;
        }
        up = p.parent();
    }
    Ok(())
}

/// Pretty JSON through a `serde_json::Value`, whose objects sort their keys: the order of the
/// library's report schemas at every level (they were first written as `json!` maps), library
/// types nested in them and flattened fields included.
pub fn pretty_json<T: serde::Serialize + ?Sized>(v: &T) -> Result<String> {
    Ok(serde_json::to_string_pretty(&serde_json::to_value(v)?)?)
}

/// A staging folder beside the output folder (on the same file system, so the files move by
/// renaming). Dropped without [`Staging::commit`], it is removed with what it holds.
pub struct Staging {
    out: PathBuf,
    stage: PathBuf,
    committed: bool,
}

impl Staging {
    /// Make the staging folder for `out` (checked by [`check_out`] first).
    pub fn begin(out: &Path) -> Result<Staging> {
        check_out(out)?;
        let parent = out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        fs::create_dir_all(parent)
            .with_context(|| format!("cannot create folder {}", parent.display()))?;
        let name = out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let stage = parent.join(format!(".{name}.tumble-{}", std::process::id()));
        let _ = fs::remove_dir_all(&stage);
        fs::create_dir(&stage)
            .with_context(|| format!("cannot create staging folder {}", stage.display()))?;
        Ok(Staging {
            out: out.to_path_buf(),
            stage,
            committed: false,
        })
    }

    /// The staging folder: write everything here.
    pub fn dir(&self) -> &Path {
        &self.stage
    }

    /// `name` inside the staging folder.
    pub fn join(&self, name: impl AsRef<Path>) -> PathBuf {
        self.stage.join(name)
    }

    /// Move everything staged into the output folder (files replace files of the same name,
    /// folders are merged), then remove the staging folder.
    pub fn commit(mut self) -> Result<()> {
        // Every clash is found before anything moves, so that a refused commit moves nothing.
        check_clashes(&self.stage, &self.out)?;
        fs::create_dir_all(&self.out)
            .with_context(|| format!("cannot create output folder {}", self.out.display()))?;
        move_into(&self.stage, &self.out)?;
        self.committed = true;
        let _ = fs::remove_dir_all(&self.stage);
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.stage);
        }
    }
}

/// Entries of `from` that cannot replace what `to` holds (a file onto a folder, a folder onto a
/// file).
fn check_clashes(from: &Path, to: &Path) -> Result<()> {
    if !to.exists() {
        return Ok(());
    }
    for e in fs::read_dir(from).with_context(|| format!("cannot read {}", from.display()))? {
        let e = e.with_context(|| format!("cannot read {}", from.display()))?;
        let (src, dst) = (e.path(), to.join(e.file_name()));
        match (src.is_dir(), dst.exists(), dst.is_dir()) {
            (true, true, true) => check_clashes(&src, &dst)?,
            (true, true, false) | (false, true, true) => bail!(
                "cannot write {}: something of another kind (file or folder) is in the way; \
                 nothing was written",
                dst.display()
            ),
            _ => {}
        }
    }
    Ok(())
}

/// Move the entries of `from` into `to`, merging folders that exist in both.
fn move_into(from: &Path, to: &Path) -> Result<()> {
    let mut entries: Vec<_> = fs::read_dir(from)
        .with_context(|| format!("cannot read {}", from.display()))?
        .collect::<std::io::Result<_>>()
        .with_context(|| format!("cannot read {}", from.display()))?;
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let src = e.path();
        let dst = to.join(e.file_name());
        if src.is_dir() && dst.is_dir() {
            move_into(&src, &dst)?;
        } else {
            fs::rename(&src, &dst)
                .with_context(|| format!("cannot move {} into {}", src.display(), to.display()))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dropped_stage_leaves_nothing_and_a_committed_one_merges() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("a/b");
        check_out(&out).unwrap();
        {
            let s = Staging::begin(&out).unwrap();
            fs::write(s.join("x.txt"), "1").unwrap();
            // Dropped: an error before the commit.
        }
        assert!(!out.exists());
        let leftovers: Vec<_> = fs::read_dir(dir.path().join("a")).unwrap().collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
        fs::create_dir_all(out.join("sub")).unwrap();
        fs::write(out.join("sub/old.txt"), "old").unwrap();
        fs::write(out.join("x.txt"), "old").unwrap();
        let s = Staging::begin(&out).unwrap();
        fs::create_dir(s.join("sub")).unwrap();
        fs::write(s.join("sub/new.txt"), "new").unwrap();
        fs::write(s.join("x.txt"), "2").unwrap();
        s.commit().unwrap();
        assert_eq!(fs::read_to_string(out.join("x.txt")).unwrap(), "2");
        assert_eq!(fs::read_to_string(out.join("sub/old.txt")).unwrap(), "old");
        assert_eq!(fs::read_to_string(out.join("sub/new.txt")).unwrap(), "new");
        assert_eq!(fs::read_dir(dir.path().join("a")).unwrap().count(), 1);
        // A folder where a file goes: refused before anything moves.
        fs::create_dir(out.join("y.txt")).unwrap();
        let s = Staging::begin(&out).unwrap();
        fs::write(s.join("a.txt"), "3").unwrap();
        fs::write(s.join("y.txt"), "3").unwrap();
        let e = s.commit().unwrap_err().to_string();
        assert!(e.contains("in the way"), "{e}");
        assert!(!out.join("a.txt").exists());
        assert_eq!(fs::read_dir(dir.path().join("a")).unwrap().count(), 1);
    }

    #[test]
    fn an_output_under_a_file_is_refused_before_any_work() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("file");
        fs::write(&f, "").unwrap();
        let e = check_out(&f).unwrap_err().to_string();
        assert!(e.contains("is not a folder"), "{e}");
        let e = check_out(&f.join("x/y")).unwrap_err().to_string();
        assert!(e.contains("cannot be made"), "{e}");
    }
}
