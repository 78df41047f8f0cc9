//! One scratch folder per process, for the readers that take a path (records, experiments) and
//! as the working folder of the CLI harness, so that a relative path the fuzzer writes lands in
//! it and nowhere else.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// This process's scratch folder (made once, in the system's temporary folder).
pub fn folder() -> &'static Path {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("gannet-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a scratch folder in the temporary folder");
        dir
    })
}

/// `bytes` written to the file `name` of the scratch folder; its path.
pub fn file(name: &str, bytes: &[u8]) -> PathBuf {
    let path = folder().join(name);
    std::fs::write(&path, bytes).expect("a file in the scratch folder");
    path
}
