//! The FMU's `resources/` folder as the host names it.

use std::path::PathBuf;

/// The local folder a host's resource location names: an FMI 2.0 `fmuResourceLocation` URI
/// (`file:///path`, `file://localhost/path`, `file:/path`, percent-encoded) or an FMI 3.0
/// `resourcePath` (a path); `None` for anything else (an empty string, another scheme).
pub fn resource_folder(location: &str) -> Option<PathBuf> {
    if location.is_empty() {
        return None;
    }
    let Some(rest) = location.strip_prefix("file:") else {
        return (!location.contains("://")).then(|| PathBuf::from(location));
    };
    let path = match rest.strip_prefix("//") {
        Some(r) => r.strip_prefix("localhost").unwrap_or(r),
        None => rest,
    };
    if !path.starts_with('/') {
        return None;
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (
            bytes[i],
            bytes.get(i + 1).copied().and_then(hex),
            bytes.get(i + 2).copied().and_then(hex),
        ) {
            (b'%', Some(h), Some(l)) => {
                out.push((h * 16 + l) as u8);
                i += 3;
            }
            (b, _, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(out)))
}
