//! The resource location of fmi2Instantiate (a `file:` URI, RFC 8089) as a native path, and
//! back, by the rules of each platform ([`Convention`]). Both are pure functions of the
//! text and the convention, so that Windows' rules are tested on Linux and the other way
//! round; the FMU uses [`Convention::HOST`].
//!
//! Accepted on both: `file:/p`, `file:///p`, `file:////p`, `file://localhost/p`, the scheme
//! in any case, percent escapes (decoded as UTF-8; a path that is not UTF-8 is refused).
//!
//! | URI | POSIX | Windows |
//! |---|---|---|
//! | `file:///tmp/r` | `/tmp/r` | `\tmp\r` (rooted on the current drive) |
//! | `file:///C:/r`, `file:/C:/r`, `file:///C\|/r`, `file://C:/r` | `/C:/r` (`file://C:/r`: refused) | `C:\r` |
//! | `file:///C:\dir\r` (backslashes, also `%5C`) | `/C:\dir\r` (a backslash is a name byte) | `C:\dir\r` |
//! | `file://server/share/r`, `file:////server/share/r`, `file://///server/share/r` | refused (a remote host); `/server/share/r` for the 4- and 5-slash forms | `\\server\share\r` |
use std::path::PathBuf;

/// Whose path rules apply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// `/` separates, an absolute path starts with `/`, a backslash is an ordinary byte.
    Posix,
    /// `\` or `/` separate; `C:\` drives, `\\server\share` UNC paths.
    Windows,
}

impl Convention {
    /// The convention of the platform this is compiled for.
    pub const HOST: Convention = if cfg!(windows) {
        Convention::Windows
    } else {
        Convention::Posix
    };
}

fn decode_percent(s: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let byte = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("a bad percent escape at byte {i}"))?;
            out.push(byte);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "its percent escapes are not UTF-8".to_owned())
}

/// Whether `p` starts with a drive letter (`C:` or the old `C|`) followed by nothing or a
/// separator.
fn has_drive(p: &str) -> bool {
    let b = p.as_bytes();
    b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && (b[1] == b':' || b[1] == b'|')
        && (b.len() == 2 || b[2] == b'/')
}

/// The native path a `file:` URI names under `convention`, or why it names none.
pub fn native_path(uri: &str, convention: Convention) -> Result<String, String> {
    let rest = uri
        .get(..5)
        .filter(|s| s.eq_ignore_ascii_case("file:"))
        .map(|_| &uri[5..])
        .ok_or("not a file: URI")?;
    let windows = convention == Convention::Windows;
    let rest = if windows {
        rest.replace('\\', "/")
    } else {
        rest.to_owned()
    };
    // `//authority/path`, or a path right away.
    let (host, path) = match rest.strip_prefix("//") {
        Some(r) if !r.starts_with('/') => {
            let (host, p) = r.split_at(r.find('/').unwrap_or(r.len()));
            let host = decode_percent(host)?;
            if host.eq_ignore_ascii_case("localhost") {
                (None, p)
            } else {
                (Some(host), p)
            }
        }
        Some(r) => (None, r),
        None => (None, rest.as_str()),
    };
    let path = decode_percent(path)?;
    if !windows {
        if let Some(host) = host {
            return Err(format!(
                "it names the host {host:?}; only local files are read"
            ));
        }
        return Ok(format!("/{}", path.trim_start_matches('/')));
    }
    let path = path.replace('\\', "/");
    let native = |p: &str| p.replace('/', "\\");
    match host {
        // `file://C:/dir`: a drive taken for a host.
        Some(h) if has_drive(&h) => Ok(native(&drive_path(&format!("{h}{path}")))),
        Some(h) => Ok(format!("\\\\{h}{}", native(&path))),
        None => {
            let trimmed = path.trim_start_matches('/');
            let slashes = path.len() - trimmed.len();
            if has_drive(trimmed) {
                Ok(native(&drive_path(trimmed)))
            } else if slashes >= 2 {
                Ok(format!("\\\\{}", native(trimmed)))
            } else {
                Ok(format!("\\{}", native(trimmed)))
            }
        }
    }
}

/// `C:/dir` from `C:/dir`, `C|/dir` or `C:` (the drive's root).
fn drive_path(p: &str) -> String {
    let mut p = p.to_owned();
    p.replace_range(1..2, ":");
    if p.len() == 2 {
        p.push('/');
    }
    p
}

/// The native path of a resource URI on this platform, or why there is none.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    native_path(uri, Convention::HOST).map(PathBuf::from)
}

/// The `file:` URI of an absolute native path under `convention` (given as the bytes of its
/// text: UTF-8, or WTF-8 on Windows): `file:///abs/path` (POSIX), `file:///C:/dir`,
/// `file://server/share/dir` (Windows, also from `\\?\` paths). Every byte outside RFC
/// 3986's unreserved set and `/` is escaped, but a drive's colon.
pub fn file_uri(path: &[u8], convention: Convention) -> String {
    fn escape(uri: &mut String, bytes: &[u8]) {
        for &b in bytes {
            if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
                uri.push(b as char);
            } else {
                uri.push_str(&format!("%{b:02X}"));
            }
        }
    }
    let mut uri = String::from("file://");
    if convention == Convention::Posix {
        escape(&mut uri, path);
        return uri;
    }
    let mut p: Vec<u8> = path
        .iter()
        .map(|&b| if b == b'\\' { b'/' } else { b })
        .collect();
    if let Some(unc) = p.strip_prefix(b"//?/UNC/".as_slice()) {
        p = [b"//".as_slice(), unc].concat();
    } else if let Some(local) = p.strip_prefix(b"//?/".as_slice()) {
        p = local.to_vec();
    }
    if let Some(unc) = p.strip_prefix(b"//".as_slice()) {
        escape(&mut uri, unc);
    } else if p.len() >= 2 && p[0].is_ascii_alphabetic() && p[1] == b':' {
        uri.push('/');
        uri.push(p[0] as char);
        uri.push(':');
        escape(&mut uri, &p[2..]);
    } else {
        escape(&mut uri, &p);
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::Convention::{Posix, Windows};
    use super::{file_uri, native_path};

    fn ok(uri: &str, c: super::Convention) -> String {
        native_path(uri, c).unwrap_or_else(|e| panic!("{uri}: {e}"))
    }

    #[test]
    fn posix_forms() {
        for uri in [
            "file:/tmp/a%20b/resources",
            "file:///tmp/a%20b/resources",
            "file:////tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
            "file://LOCALHOST/tmp/a%20b/resources",
            "FILE:///tmp/a b/resources",
        ] {
            assert_eq!(ok(uri, Posix), "/tmp/a b/resources", "{uri}");
        }
        // A drive letter and a backslash are ordinary names on POSIX.
        assert_eq!(ok("file:///C:/x", Posix), "/C:/x");
        assert_eq!(ok("file:///a%5Cb", Posix), "/a\\b");
        assert_eq!(ok("file:///r%C3%A9s/%E3%83%AD", Posix), "/rés/ロ");
    }

    #[test]
    fn windows_drive_forms() {
        for uri in [
            "file:///C:/Users/x/r%C3%A9s",
            "file:/C:/Users/x/r%C3%A9s",
            "file://localhost/C:/Users/x/r%C3%A9s",
            "file:////C:/Users/x/r%C3%A9s",
            "file:///C|/Users/x/r%C3%A9s",
            "file://C:/Users/x/r%C3%A9s",
            "file:///C:\\Users\\x\\rés",
            "file:///C%3A%5CUsers%5Cx/r%C3%A9s",
            "file:C:/Users/x/rés",
        ] {
            assert_eq!(ok(uri, Windows), "C:\\Users\\x\\rés", "{uri}");
        }
        assert_eq!(ok("file:///d:", Windows), "d:\\");
        assert_eq!(ok("file:///C:/", Windows), "C:\\");
        // No drive: rooted on the current drive.
        assert_eq!(ok("file:///tmp/r", Windows), "\\tmp\\r");
    }

    #[test]
    fn windows_unc_forms() {
        for uri in [
            "file://server/share/fmu%20x/resources",
            "file:////server/share/fmu%20x/resources",
            "file://///server/share/fmu%20x/resources",
            "file:\\\\server\\share\\fmu x\\resources",
        ] {
            assert_eq!(
                ok(uri, Windows),
                "\\\\server\\share\\fmu x\\resources",
                "{uri}"
            );
        }
    }

    #[test]
    fn refused() {
        for c in [Posix, Windows] {
            assert_eq!(native_path("http://x/y", c).unwrap_err(), "not a file: URI");
            assert_eq!(native_path("C:\\dir\\r", c).unwrap_err(), "not a file: URI");
            assert_eq!(native_path("fil", c).unwrap_err(), "not a file: URI");
            assert!(native_path("file:///a%zz", c)
                .unwrap_err()
                .contains("percent"));
            assert!(native_path("file:///a%C3", c)
                .unwrap_err()
                .contains("UTF-8"));
        }
        let e = native_path("file://server/share/r", Posix).unwrap_err();
        assert!(e.contains("\"server\""), "{e}");
        assert!(native_path("file://C:/r", Posix).is_err());
    }

    #[test]
    fn file_uri_forms() {
        assert_eq!(
            file_uri("/tmp/a b/rés".as_bytes(), Posix),
            "file:///tmp/a%20b/r%C3%A9s"
        );
        assert_eq!(
            file_uri("C:\\Users\\A b\\rés".as_bytes(), Windows),
            "file:///C:/Users/A%20b/r%C3%A9s"
        );
        assert_eq!(
            file_uri(b"\\\\server\\share\\r", Windows),
            "file://server/share/r"
        );
        assert_eq!(
            file_uri(b"\\\\?\\C:\\long\\r", Windows),
            "file:///C:/long/r"
        );
        assert_eq!(
            file_uri(b"\\\\?\\UNC\\server\\share\\r", Windows),
            "file://server/share/r"
        );
    }

    /// Every path survives the trip to a URI and back, under each convention.
    #[test]
    fn round_trip() {
        for p in [
            "/tmp/origami-fmu-x/resources",
            "/tmp/Ünïcødé ロボット 🤖/a%b#c?d;e/resources",
            "/",
        ] {
            assert_eq!(ok(&file_uri(p.as_bytes(), Posix), Posix), p);
        }
        for p in [
            "C:\\users\\root\\Temp\\origami-fmu-x\\resources",
            "Z:\\tmp\\Ünïcødé ロボット 🤖\\a%b#c?d;e\\resources",
            "\\\\server\\share\\r",
            "\\tmp\\r",
        ] {
            assert_eq!(ok(&file_uri(p.as_bytes(), Windows), Windows), p);
        }
    }
}
