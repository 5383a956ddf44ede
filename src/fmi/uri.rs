//! `fmuResourceLocation` URIs to local paths (RFC 8089 file URIs with RFC 3986 percent-encoding).
//!
//! A Windows host passes `file:///C:/dir/resources` (RFC 8089 appendix E.2): the path is
//! `C:/dir/resources`, not `/C:/dir/resources`, which Windows reads as a folder `C:` on the current
//! drive ("Path not found").

use std::path::PathBuf;

/// The local folder a `file:` URI names on this platform. Accepts `file:///p`,
/// `file://localhost/p` and `file:/p`; on Windows also a drive letter (`file:///C:/p`).
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    file_uri_to_path_on(uri, cfg!(windows)).map(PathBuf::from)
}

/// [`file_uri_to_path`] for a Unix (`windows == false`) or a Windows file system, so that both
/// can be tested on either.
pub fn file_uri_to_path_on(uri: &str, windows: bool) -> Result<String, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("\"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/').ok_or_else(|| format!("\"{uri}\" has no path"))?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("\"{uri}\" names the remote host \"{host}\""));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("\"{uri}\" does not hold an absolute path"));
    }
    let path = percent_decode(path)?;
    if windows && has_drive_letter(&path[1..]) {
        // "/C:/dir" -> "C:/dir"; also the old "/C|/dir" form (RFC 8089 appendix E.2.2).
        return Ok(format!("{}:{}", &path[1..2], &path[3..]));
    }
    Ok(path)
}

/// Does `p` start with a drive letter and a colon (or a bar), followed by a slash or nothing?
fn has_drive_letter(p: &str) -> bool {
    let b = p.as_bytes();
    b.len() >= 2 && b[0].is_ascii_alphabetic() && (b[1] == b':' || b[1] == b'|') && (b.len() == 2 || b[2] == b'/')
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let byte = hex.and_then(|h| u8::from_str_radix(h, 16).ok());
            out.push(byte.ok_or_else(|| format!("bad percent-escape at position {i} in \"{s}\""))?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("\"{s}\" does not decode to UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_the_forms_importers_send() {
        assert_eq!(
            file_uri_to_path("file:///tmp/a/resources").unwrap(),
            PathBuf::from("/tmp/a/resources")
        );
        assert_eq!(file_uri_to_path("file:/tmp/a").unwrap(), PathBuf::from("/tmp/a"));
        assert_eq!(
            file_uri_to_path("file://localhost/tmp/a").unwrap(),
            PathBuf::from("/tmp/a")
        );
        assert_eq!(
            file_uri_to_path("file:///tmp/with%20space/%C3%A9").unwrap(),
            PathBuf::from("/tmp/with space/é")
        );
    }

    #[test]
    fn a_drive_letter_on_windows() {
        let win = |u| file_uri_to_path_on(u, true);
        assert_eq!(win("file:///C:/dir/resources").unwrap(), "C:/dir/resources");
        assert_eq!(win("file:///Z:/tmp/x/resources").unwrap(), "Z:/tmp/x/resources");
        assert_eq!(win("file:/c:/dir").unwrap(), "c:/dir");
        assert_eq!(win("file://localhost/C:/dir").unwrap(), "C:/dir");
        assert_eq!(win("file:///C|/dir").unwrap(), "C:/dir");
        assert_eq!(win("file:///C:").unwrap(), "C:");
        assert_eq!(win("file:///C%3A/my%20dir/%C3%A9").unwrap(), "C:/my dir/é");
        // No drive letter: a path from the root of the current drive, as given.
        assert_eq!(win("file:///dir/resources").unwrap(), "/dir/resources");
        // Not a drive letter: a longer first segment, or a digit.
        assert_eq!(win("file:///CD:/x").unwrap(), "/CD:/x");
        assert_eq!(win("file:///1:/x").unwrap(), "/1:/x");
        assert!(win("file://server/C:/x").is_err());
    }

    #[test]
    fn a_drive_letter_is_a_folder_name_on_unix() {
        assert_eq!(file_uri_to_path_on("file:///C:/dir", false).unwrap(), "/C:/dir");
        #[cfg(not(windows))]
        assert_eq!(file_uri_to_path("file:///C:/dir").unwrap(), PathBuf::from("/C:/dir"));
        #[cfg(windows)]
        assert_eq!(file_uri_to_path("file:///C:/dir").unwrap(), PathBuf::from("C:/dir"));
    }

    #[test]
    fn rejects_what_is_not_a_local_file() {
        assert!(file_uri_to_path("http://x/y").is_err());
        assert!(file_uri_to_path("file://server/share").is_err());
        assert!(file_uri_to_path("file:///bad%2").is_err());
        assert!(file_uri_to_path("file:relative").is_err());
    }
}
