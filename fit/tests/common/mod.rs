//! Helpers shared by the tests: scratch folders, a MAT-file writer, the drops folder.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};

/// A fresh scratch folder for test `name`.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gannet-fit-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// One level-5 `miMATRIX` element of a real double matrix (column-major `data`).
pub fn matrix_element(name: &str, rows: usize, cols: usize, data: &[f64]) -> Vec<u8> {
    let mut body = vec![];
    let tag = |b: &mut Vec<u8>, kind: u32, size: usize| {
        b.extend_from_slice(&kind.to_le_bytes());
        b.extend_from_slice(&(size as u32).to_le_bytes());
    };
    tag(&mut body, 6, 8); // miUINT32 array flags
    body.extend_from_slice(&6u32.to_le_bytes()); // mxDOUBLE_CLASS
    body.extend_from_slice(&0u32.to_le_bytes());
    tag(&mut body, 5, 8); // miINT32 dimensions
    body.extend_from_slice(&(rows as i32).to_le_bytes());
    body.extend_from_slice(&(cols as i32).to_le_bytes());
    tag(&mut body, 1, name.len()); // miINT8 name
    body.extend_from_slice(name.as_bytes());
    body.resize(body.len().div_ceil(8) * 8, 0);
    tag(&mut body, 9, 8 * data.len()); // miDOUBLE real part
    for v in data {
        body.extend_from_slice(&v.to_le_bytes());
    }
    let mut out = vec![];
    tag(&mut out, 14, body.len());
    out.extend(body);
    out
}

/// A MAT-file of `matrices` (name, rows, cols, column-major data), compressed or not.
pub fn mat_file(matrices: &[(&str, usize, usize, Vec<f64>)], compressed: bool) -> Vec<u8> {
    let mut text = b"MATLAB 5.0 MAT-file, written by gannet-fit's tests".to_vec();
    text.resize(116, b' ');
    let mut out = text;
    out.extend_from_slice(&[0u8; 8]);
    out.extend_from_slice(&0x0100u16.to_le_bytes());
    out.extend_from_slice(b"IM");
    for (name, rows, cols, data) in matrices {
        let m = matrix_element(name, *rows, *cols, data);
        if compressed {
            let mut z = flate2::write::ZlibEncoder::new(vec![], flate2::Compression::default());
            z.write_all(&m).unwrap();
            let z = z.finish().unwrap();
            out.extend_from_slice(&15u32.to_le_bytes());
            out.extend_from_slice(&(z.len() as u32).to_le_bytes());
            out.extend(z);
        } else {
            out.extend(m);
        }
    }
    out
}

/// The authors' drops: `$GANNET_DROPS_DIR`, else `<workspace>/../shared/data/drops`. `None`
/// (with the reason printed) when absent; a panic when absent under `CI=true`.
pub fn drops_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("GANNET_DROPS_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/drops"));
    if dir.join("SR45100.mat").is_file() {
        return Some(dir);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("the measured drops are not at {} (CI=true)", dir.display());
    }
    eprintln!(
        "skipped: the measured drops are not at {} (set GANNET_DROPS_DIR)",
        dir.display()
    );
    None
}
