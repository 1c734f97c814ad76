//! The file system for [`tumble::scenario`]: the library resolves a scenario without touching
//! files, and reads the ones it names (shape models, Horizons tables, times) through this.

use std::path::{Path, PathBuf};

use tumble::scenario::Files;

/// Reads the files a scenario names from disk.
pub struct DiskFiles;

impl Files for DiskFiles {
    fn read_to_string(&self, path: &Path) -> Result<String, String> {
        std::fs::read_to_string(path).map_err(|e| e.to_string())
    }

    fn absolute(&self, path: &Path) -> PathBuf {
        std::fs::canonicalize(path)
            .unwrap_or_else(|_| std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()))
    }
}
