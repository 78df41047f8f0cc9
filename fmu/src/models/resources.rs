//! The FMU's `resources/` folder as the host names it.

use std::path::PathBuf;

/// The local folder a host's resource location names: an FMI 2.0 `fmuResourceLocation` URI
/// (`file:///path`, `file://localhost/path`, `file:/path`, percent-encoded; on Windows
/// `file:///C:/path` and `file://server/share/path`) or an FMI 3.0 `resourcePath` (a native
/// path); `None` for anything else (an empty string, another scheme, on Windows a path that is
/// not UTF-8 once decoded).
pub fn resource_folder(location: &str) -> Option<PathBuf> {
    if location.is_empty() {
        return None;
    }
    let Some(rest) = location.strip_prefix("file:") else {
        return (!location.contains("://")).then(|| PathBuf::from(location));
    };
    let (host, path) = match rest.strip_prefix("//") {
        Some(r) => {
            let slash = r.find('/').unwrap_or(r.len());
            (&r[..slash], &r[slash..])
        }
        None => ("", rest),
    };
    if !path.starts_with('/') {
        return None;
    }
    let host = if host.eq_ignore_ascii_case("localhost") {
        ""
    } else {
        host
    };
    native_path(host, percent_decoded(path))
}

/// `path` with every `%XY` replaced by the byte it encodes (RFC 3986 section 2.1).
fn percent_decoded(path: &str) -> Vec<u8> {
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
    out
}

/// On Unix a path is bytes, so the decoded URI path is the path; a URI naming another host
/// names no local folder.
#[cfg(unix)]
fn native_path(host: &str, path: Vec<u8>) -> Option<PathBuf> {
    use std::os::unix::ffi::OsStringExt;
    host.is_empty()
        .then(|| PathBuf::from(std::ffi::OsString::from_vec(path)))
}

/// Elsewhere (Windows) a path is text: the decoded URI path read as UTF-8, as
/// [`windows_path`] writes it.
#[cfg(not(unix))]
fn native_path(host: &str, path: Vec<u8>) -> Option<PathBuf> {
    let path = String::from_utf8(path).ok()?;
    Some(PathBuf::from(windows_path(host, &path)))
}

/// The Windows path of a `file:` URI's host and decoded path: `/C:/x` is `C:\x`,
/// `//server/share/x` (host `server`) is `\\server\share\x` (RFC 8089 appendix E.2, E.3).
/// Written on every platform so that its tests run everywhere.
pub fn windows_path(host: &str, path: &str) -> String {
    let b = path.as_bytes();
    let drive = b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':';
    let path = if drive && host.is_empty() {
        path[1..].to_string()
    } else if host.is_empty() {
        path.to_string()
    } else {
        format!("//{host}{path}")
    };
    path.replace('/', "\\")
}
