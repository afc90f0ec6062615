//! The files a report PDF carries inside it (its PDF/A-3 associated
//! files): read them back out of the PDF's `EmbeddedFiles` name tree.
//!
//! The PDF may come from the other side of a case, so it is read as
//! untrusted: its size, the number of files, each file's decompressed size
//! and the depth of the name tree are bounded, and every file name must be
//! a plain relative path (`histories/run.csv`), since `verify` writes the
//! files under a folder of its own.

use std::io::Read;

use lopdf::{Dictionary, Document, Object};

/// The largest PDF `verify` reads.
pub const MAX_PDF_BYTES: u64 = 1 << 30;
/// The largest decompressed attachment (a history's own limit).
pub const MAX_FILE_BYTES: u64 = crate::case::history::MAX_HISTORY_BYTES;
/// The most attachments read from one PDF.
pub const MAX_FILES: usize = 256;
/// The deepest name tree followed.
const MAX_DEPTH: usize = 32;

/// One attached file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Attached {
    /// Its name in the PDF: a relative path with `/` separators.
    pub name: String,
    /// The PDF/A-3 `AFRelationship` (`Source`, `Data`, ...), if given.
    pub relationship: Option<String>,
    pub bytes: Vec<u8>,
}

/// Why the attachments cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum AttachedError {
    #[error("it is not a PDF ejreport can read: {0}")]
    Pdf(String),
    #[error("its attached file {name:?} cannot be used: {why}")]
    BadFile { name: String, why: String },
    #[error("it has more than {MAX_FILES} attached files")]
    TooMany,
}

/// Every attached file of the PDF `bytes`, in name-tree order.
pub fn read(bytes: &[u8]) -> Result<Vec<Attached>, AttachedError> {
    let pdf = |e: lopdf::Error| AttachedError::Pdf(e.to_string());
    let document = Document::load_mem(bytes).map_err(pdf)?;
    let catalog = document.catalog().map_err(pdf)?;
    let Some(tree) = catalog
        .get(b"Names")
        .ok()
        .and_then(|names| dictionary(&document, names))
        .and_then(|names| names.get(b"EmbeddedFiles").ok())
        .and_then(|tree| dictionary(&document, tree))
    else {
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    walk(&document, tree, 0, &mut out)?;
    Ok(out)
}

/// The dictionary an object is or refers to.
fn dictionary<'a>(document: &'a Document, object: &'a Object) -> Option<&'a Dictionary> {
    document.dereference(object).ok()?.1.as_dict().ok()
}

/// Collects the leaves of a name tree node (`/Names` pairs, then `/Kids`).
fn walk(
    document: &Document,
    node: &Dictionary,
    depth: usize,
    out: &mut Vec<Attached>,
) -> Result<(), AttachedError> {
    if depth > MAX_DEPTH {
        return Err(AttachedError::Pdf(format!(
            "its list of attached files is nested deeper than {MAX_DEPTH} levels"
        )));
    }
    if let Ok(names) = node.get(b"Names").and_then(Object::as_array) {
        for pair in names.chunks(2) {
            let [_, spec] = pair else { continue };
            if out.len() == MAX_FILES {
                return Err(AttachedError::TooMany);
            }
            if let Some(spec) = dictionary(document, spec) {
                out.push(file(document, spec)?);
            }
        }
    }
    if let Ok(kids) = node.get(b"Kids").and_then(Object::as_array) {
        for kid in kids {
            if let Some(kid) = dictionary(document, kid) {
                walk(document, kid, depth + 1, out)?;
            }
        }
    }
    Ok(())
}

/// One file specification: its name (`/UF`, else `/F`), relationship and
/// decompressed contents (`/EF /F`).
fn file(document: &Document, spec: &Dictionary) -> Result<Attached, AttachedError> {
    let text = |key: &[u8]| {
        let object = spec.get(key).ok()?;
        let (_, object) = document.dereference(object).ok()?;
        match object {
            Object::String(bytes, _) => Some(
                lopdf::decode_text_string(object)
                    .unwrap_or_else(|_| String::from_utf8_lossy(bytes).into_owned()),
            ),
            _ => None,
        }
    };
    let name = text(b"UF")
        .or_else(|| text(b"F"))
        .ok_or_else(|| AttachedError::Pdf("an attached file has no name".to_string()))?;
    let bad = |why: &str| AttachedError::BadFile {
        name: name.clone(),
        why: why.to_string(),
    };
    check_name(&name).map_err(|why| bad(&why))?;
    let relationship = spec
        .get(b"AFRelationship")
        .ok()
        .and_then(|r| r.as_name().ok())
        .map(|r| String::from_utf8_lossy(r).into_owned());
    let stream = spec
        .get(b"EF")
        .ok()
        .and_then(|ef| dictionary(document, ef))
        .and_then(|ef| ef.get(b"F").ok())
        .and_then(|f| document.dereference(f).ok())
        .and_then(|(_, f)| f.as_stream().ok())
        .ok_or_else(|| bad("it has no embedded contents"))?;
    let filters: Vec<Vec<u8>> = stream
        .filters()
        .map(|f| f.into_iter().map(<[u8]>::to_vec).collect())
        .unwrap_or_default();
    let bytes = match filters.as_slice() {
        [] => {
            if stream.content.len() as u64 > MAX_FILE_BYTES {
                return Err(bad(&format!("it is larger than {MAX_FILE_BYTES} bytes")));
            }
            stream.content.clone()
        }
        [flate] if flate == b"FlateDecode" => {
            let mut out = Vec::new();
            flate2::read::ZlibDecoder::new(stream.content.as_slice())
                .take(MAX_FILE_BYTES + 1)
                .read_to_end(&mut out)
                .map_err(|e| bad(&format!("its compressed contents are damaged: {e}")))?;
            if out.len() as u64 > MAX_FILE_BYTES {
                return Err(bad(&format!(
                    "it decompresses to more than {MAX_FILE_BYTES} bytes"
                )));
            }
            out
        }
        _ => return Err(bad("it is compressed in a way ejreport does not read")),
    };
    Ok(Attached {
        name,
        relationship,
        bytes,
    })
}

/// A name `verify` may write under its own folder: relative, `/`-separated,
/// without `.`, `..` or empty components, backslashes or control characters.
fn check_name(name: &str) -> Result<(), String> {
    if name.is_empty() || name.len() > 1024 {
        return Err("its name must be 1 to 1024 bytes long".to_string());
    }
    if name
        .chars()
        .any(|c| c.is_control() || c == '\\' || c == ':')
    {
        return Err("its name has a control character, `\\` or `:`".to_string());
    }
    if name.starts_with('/') {
        return Err("its name is an absolute path".to_string());
    }
    if name
        .split('/')
        .any(|part| part.is_empty() || part == "." || part == "..")
    {
        return Err("its name has an empty, `.` or `..` component".to_string());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_name;

    #[test]
    fn names_must_stay_inside_the_folder() {
        for good in ["case.yaml", "histories/run.csv", "a b/c.d"] {
            assert!(check_name(good).is_ok(), "{good}");
        }
        for bad in [
            "",
            "/etc/passwd",
            "../x",
            "a/../b",
            "a//b",
            "./a",
            "a/",
            "C:x",
            "a\\b",
            "a\nb",
        ] {
            assert!(check_name(bad).is_err(), "{bad:?}");
        }
    }
}
