//! Files at the boundary: reading them (size limit, folders, UTF-8) and turning a serde error
//! or a [`FieldError`] into one located line, `FILE:LINE:COL: FIELD = VALUE: what was
//! expected; did you mean `x`?`.
//!
//! The "did you mean" comes from the names serde itself lists (`unknown field`/`unknown
//! variant` messages name every field and variant of the schema) or from the candidates a
//! [`FieldError`] carries (keys of the file's own tables, built-in ships): no hand-kept lists.

use std::ops::Range;
use std::path::Path;

use serde::de::DeserializeOwned;
use toml_edit::{ImDocument, Item, TableLike, Value};

use crate::error::{Error, FieldError};

/// Largest input file read \[bytes\] (scenarios, ship files, GeoJSON): a guard against
/// `/dev/zero` or a wrong file that would be read for ever.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// A file's name and text (parsed again with spans when an error needs a location).
#[derive(Debug, Clone)]
pub struct Source {
    /// Name used in messages.
    pub file: String,
    /// The text.
    pub text: String,
    /// Whether line:column refer to something the user wrote (false for text made from a
    /// Python dict: then messages name the field only).
    pub positions: bool,
}

/// Reads at most [`MAX_FILE_BYTES`] of `path`; the error names the file and the reason (a
/// folder, a device, too large, not there).
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, Error> {
    use std::io::Read;
    let file = path.display();
    let meta =
        std::fs::metadata(path).map_err(|e| Error::input(format!("cannot read {file}: {e}")))?;
    if meta.is_dir() {
        return Err(Error::input(format!(
            "cannot read {file}: it is a folder, not a file"
        )));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(Error::input(format!(
            "cannot read {file}: {} bytes, larger than the limit of {MAX_FILE_BYTES} bytes",
            meta.len()
        )));
    }
    let f =
        std::fs::File::open(path).map_err(|e| Error::input(format!("cannot read {file}: {e}")))?;
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Error::input(format!("cannot read {file}: {e}")))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(Error::input(format!(
            "cannot read {file}: larger than the limit of {MAX_FILE_BYTES} bytes (not a regular file?)"
        )));
    }
    Ok(bytes)
}

/// The folder relative paths inside the file at `path` resolve against.
pub fn base_of(path: &Path) -> std::path::PathBuf {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| std::path::PathBuf::from("."))
}

/// Why `path` cannot be read as an input file, if it cannot: not there, a folder, not a
/// regular file, or larger than [`MAX_FILE_BYTES`].
pub fn file_problem(path: &Path) -> Option<String> {
    match std::fs::metadata(path) {
        Err(_) => Some(format!("no such file ({})", path.display())),
        Ok(m) if m.is_dir() => Some(format!("a folder, expected a file ({})", path.display())),
        Ok(m) if !m.is_file() => Some(format!("not a regular file ({})", path.display())),
        Ok(m) if m.len() > MAX_FILE_BYTES => Some(format!(
            "{} bytes, larger than the limit of {MAX_FILE_BYTES} bytes ({})",
            m.len(),
            path.display()
        )),
        Ok(_) => None,
    }
}

/// Reads a text file (at most [`MAX_FILE_BYTES`]).
pub fn read_text(path: &Path) -> Result<String, Error> {
    Ok(Source::read(path)?.text)
}

impl Source {
    /// Text the user wrote in a file named `file`.
    pub fn new(file: impl Into<String>, text: impl Into<String>) -> Source {
        Source {
            file: file.into(),
            text: text.into(),
            positions: true,
        }
    }

    /// Reads `path` (UTF-8, at most [`MAX_FILE_BYTES`]).
    pub fn read(path: &Path) -> Result<Source, Error> {
        let file = path.display().to_string();
        let bytes = read_bytes(path)?;
        match String::from_utf8(bytes) {
            Ok(text) => Ok(Source::new(file, text)),
            Err(e) => {
                let (l, c) = line_col(
                    &String::from_utf8_lossy(e.as_bytes()),
                    e.utf8_error().valid_up_to(),
                );
                Err(Error::input(format!(
                    "{file}:{l}:{c}: the file is not UTF-8 text"
                )))
            }
        }
    }

    /// 1-based line and column (in characters) of byte `offset`.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        line_col(&self.text, offset)
    }

    /// `FILE:LINE:COL` of byte `offset` (`FILE:1:1` without one; `FILE` alone where the
    /// text has no positions of its own).
    pub fn at(&self, offset: Option<usize>) -> String {
        if !self.positions {
            return self.file.clone();
        }
        let (l, c) = self.line_col(offset.unwrap_or(0));
        format!("{}:{l}:{c}", self.file)
    }

    fn doc(&self) -> Option<ImDocument<&str>> {
        ImDocument::parse(self.text.as_str()).ok()
    }

    /// Deserialises the text, a serde or syntax error as one located line.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, Error> {
        toml::from_str(&self.text).map_err(|e| self.toml_error(&e))
    }

    /// One line for a validation error: `FILE:L:C: invalid FIELD = VALUE: REASON; did you
    /// mean `x`?`, placed at the field (else the nearest enclosing table that is written).
    pub fn invalid(&self, e: &FieldError) -> Error {
        let at = self
            .doc()
            .and_then(|d| locate(&d, &e.field))
            .map(|s| s.start);
        let candidates: Vec<&str> = e.candidates.iter().map(String::as_str).collect();
        let bare = e.value.trim_matches('"');
        let hint = match did_you_mean(bare, &candidates) {
            Some(c) if c != bare => format!("; did you mean `{c}`?"),
            _ => String::new(),
        };
        Error::input(format!(
            "{}: invalid {} = {}: {}{hint}",
            self.at(at),
            e.field,
            e.value,
            e.reason
        ))
    }

    /// A message that names no field, placed at `table` (`ship`, `waterway`).
    pub fn at_table(&self, table: &str, message: impl std::fmt::Display) -> Error {
        let at = self.doc().and_then(|d| locate(&d, table)).map(|s| s.start);
        Error::input(format!("{}: {table}: {message}", self.at(at)))
    }

    /// One line for a serde/TOML error in this text.
    pub fn toml_error(&self, e: &toml::de::Error) -> Error {
        let msg = e
            .message()
            .trim()
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect::<Vec<_>>()
            .join("; ");
        let span = e.span();
        let start = span.as_ref().map(|s| s.start);
        let mut what = String::new();
        if let (Some(doc), Some(off)) = (self.doc(), start) {
            let path = path_at(&doc, off);
            if !path.is_empty() {
                what.push_str(&path);
                let value = span
                    .as_ref()
                    .and_then(|s| self.text.get(s.clone()))
                    .map(str::trim)
                    .unwrap_or("");
                let is_value = !msg.starts_with("unknown field")
                    && !msg.starts_with("missing field")
                    && !value.is_empty()
                    && !value.starts_with('[')
                    && !value.contains('\n');
                if is_value {
                    what.push_str(" = ");
                    what.push_str(&shorten(value));
                }
                what.push_str(": ");
            }
        }
        let mut range = "";
        if what.is_empty() && msg.starts_with("number too ") {
            // An integer beyond TOML's i64 is a syntax error of the whole document, so the
            // document gives no key path: take the key from the line (`max_evals =
            // 18446744073709551615` used to say only "number too large to fit in target type").
            if let Some((key, value)) = start.and_then(|off| key_on_line(&self.text, off)) {
                what = format!("{key} = {}: ", shorten(value));
                range = " (a TOML integer lies within -9223372036854775808..=9223372036854775807)";
            }
        }
        Error::input(format!(
            "{}: {what}{msg}{range}{}",
            self.at(start),
            suggestion(&msg)
        ))
    }
}

/// The dotted key and the value text of a `key = value` line holding byte `offset` of `text`,
/// found from the text alone (for a document that does not parse): the key of the line after
/// the last table header above it (`[a.b]`, or `[[x]]` counted as `x[i]`). `None` where the
/// line is not a plain `key = value` line.
fn key_on_line(text: &str, offset: usize) -> Option<(String, &str)> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = &text[line_start..line_end];
    let (key, rest) = line.split_once('=')?;
    let key = key.trim();
    let plain = |k: &str| {
        !k.is_empty()
            && k.chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.')
    };
    if !plain(key) {
        return None;
    }
    let value = rest.split('#').next().unwrap_or("").trim();
    let mut table = String::new();
    let mut arrays: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    for l in text[..line_start].lines().map(str::trim) {
        if let Some(name) = l.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let name = name.trim();
            let i = arrays.entry(name).or_insert(0);
            table = format!("{name}[{i}]");
            *i += 1;
        } else if let Some(name) = l.strip_prefix('[').and_then(|r| r.split(']').next()) {
            table = name.trim().to_string();
        }
    }
    if !plain(table.replace(['[', ']'], "").as_str()) && !table.is_empty() {
        return None;
    }
    let path = if table.is_empty() {
        key.to_string()
    } else {
        format!("{table}.{key}")
    };
    Some((path, value))
}

/// A number as a short string: `1e308` rather than 309 digits, `inf`, `NaN`.
pub fn short_number(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() > 16 || (v != 0.0 && v.abs() < 1e-4) {
        format!("{v:e}")
    } else {
        plain
    }
}

/// `text` with every over-long decimal number in exponent form: a run of digits with a decimal
/// point and more than 17 digits, or without one and more than 20 (beyond any `u64`), as
/// [`short_number`] writes it (`1e308`, not the 309 digits of `{}`; `5.1e-301`, not 300
/// zeros). Applied to every message of the boundary ([`crate::Error`]), so that a value that
/// reached a message unshortened, from a library's own error or a parser's, still reads short;
/// a message without such a number comes back unchanged.
pub fn shorten_numbers(text: &str) -> std::borrow::Cow<'_, str> {
    let b = text.as_bytes();
    let long_run = |from: usize| -> Option<(usize, usize)> {
        // (end, digits) of the number starting at `from` (a digit).
        let mut i = from;
        let mut digits = 0;
        let mut point = false;
        while i < b.len() {
            if b[i].is_ascii_digit() {
                digits += 1;
            } else if b[i] == b'.' && !point && i + 1 < b.len() && b[i + 1].is_ascii_digit() {
                point = true;
            } else {
                break;
            }
            i += 1;
        }
        let long = if point { digits > 17 } else { digits > 20 };
        long.then_some((i, digits))
    };
    let mut out = String::new();
    let mut copied = 0;
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit()
            && (i == 0
                || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'.' || b[i - 1] == b'_'));
        if starts {
            if let Some((end, _)) = long_run(i) {
                let from = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
                if let Ok(v) = text[from..end].parse::<f64>() {
                    out.push_str(&text[copied..from]);
                    out.push_str(&short_number(v));
                    copied = end;
                }
                i = end;
                continue;
            }
        }
        i += 1;
    }
    if copied == 0 {
        return std::borrow::Cow::Borrowed(text);
    }
    out.push_str(&text[copied..]);
    std::borrow::Cow::Owned(out)
}

/// A name as a file stem: ASCII letters, digits, `-`, `_` and `.` kept, every other character
/// replaced by `_` (`a/b` and `a:b` both become `a_b`).
pub fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A string as written in TOML (quoted, escaped).
pub fn quoted(s: &str) -> String {
    format!("{s:?}")
}

/// 1-based line and column (in characters) of byte `offset` in `text` (clamped to the text,
/// moved back to a character boundary).
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut off = offset.min(text.len());
    while !text.is_char_boundary(off) {
        off -= 1;
    }
    let before = &text[..off];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

/// The candidate nearest to `word` when it is close enough to be a likely typo.
pub fn did_you_mean<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let w = word.to_ascii_lowercase();
    let mut best: Option<(usize, &str)> = None;
    for &c in candidates {
        let cl = c.to_ascii_lowercase();
        let d = if cl == w {
            // Only the case differs (`s` for `S`): the best there is.
            0
        } else if cl.starts_with(&w) || w.starts_with(&cl) {
            // `lpp` for `lpp_m`, `speed_knots` for `speed_kn`.
            1
        } else {
            strsim::damerau_levenshtein(&w, &cl)
        };
        match best {
            Some((bd, _)) if bd <= d => {}
            _ => best = Some((d, c)),
        }
    }
    let (d, c) = best?;
    let limit = (w.chars().count().max(c.chars().count()) / 3).max(2);
    (d <= limit && !w.is_empty()).then_some(c)
}

/// Names between backticks in a serde message (`unknown field `x`, expected one of `a`, `b``).
fn backticked(msg: &str) -> Vec<&str> {
    msg.split('`').skip(1).step_by(2).collect()
}

/// "; did you mean `x`?" for serde's unknown field / variant messages.
fn suggestion(msg: &str) -> String {
    if !(msg.starts_with("unknown field") || msg.starts_with("unknown variant")) {
        return String::new();
    }
    let names = backticked(msg);
    match names.split_first() {
        Some((bad, expected)) => match did_you_mean(bad, expected) {
            Some(s) => format!("; did you mean `{s}`?"),
            None => String::new(),
        },
        None => String::new(),
    }
}

/// One segment of a dotted path: a key and optional array indices.
fn segments(path: &str) -> Vec<(String, Vec<usize>)> {
    path.split('.')
        .map(|seg| {
            let mut parts = seg.split('[');
            let key = parts.next().unwrap_or("").to_string();
            let idx = parts
                .filter_map(|p| p.trim_end_matches(']').parse().ok())
                .collect();
            (key, idx)
        })
        .collect()
}

#[derive(Clone, Copy)]
enum Node<'a> {
    Item(&'a Item),
    Value(&'a Value),
    Table(&'a toml_edit::Table),
}

impl<'a> Node<'a> {
    fn span(self) -> Option<Range<usize>> {
        match self {
            Node::Item(i) => i.span(),
            Node::Value(v) => v.span(),
            Node::Table(t) => t.span(),
        }
    }

    fn table(self) -> Option<&'a dyn TableLike> {
        match self {
            Node::Item(i) => i.as_table_like(),
            Node::Value(Value::InlineTable(t)) => Some(t),
            Node::Value(_) => None,
            Node::Table(t) => Some(t),
        }
    }

    fn index(self, k: usize) -> Option<Node<'a>> {
        match self {
            Node::Item(Item::ArrayOfTables(a)) => a.get(k).map(Node::Table),
            Node::Item(Item::Value(Value::Array(a))) | Node::Value(Value::Array(a)) => {
                a.get(k).map(Node::Value)
            }
            _ => None,
        }
    }

    fn children(self) -> Vec<(String, Option<Range<usize>>, Node<'a>)> {
        let mut out = Vec::new();
        if let Some(t) = self.table() {
            for (k, _) in t.iter() {
                if let Some((key, item)) = t.get_key_value(k) {
                    out.push((k.to_string(), key.span(), Node::Item(item)));
                }
            }
        }
        out
    }

    fn elements(self) -> Vec<Node<'a>> {
        match self {
            Node::Item(Item::ArrayOfTables(a)) => a.iter().map(Node::Table).collect(),
            Node::Item(Item::Value(Value::Array(a))) | Node::Value(Value::Array(a)) => {
                a.iter().map(Node::Value).collect()
            }
            _ => Vec::new(),
        }
    }
}

/// Where a dotted field is written: the span of its value, else of its key, else of the
/// nearest enclosing table that is written.
fn locate(doc: &ImDocument<&str>, path: &str) -> Option<Range<usize>> {
    let mut node = Node::Table(doc.as_table());
    let mut best: Option<Range<usize>> = None;
    'segments: for (key, idx) in segments(path) {
        let Some((k, item)) = node.table().and_then(|t| t.get_key_value(&key)) else {
            break;
        };
        node = Node::Item(item);
        if let Some(span) = node.span().or_else(|| k.span()) {
            best = Some(span);
        }
        for i in idx {
            match node.index(i) {
                Some(n) => {
                    node = n;
                    if let Some(span) = n.span() {
                        best = Some(span);
                    }
                }
                None => break 'segments,
            }
        }
    }
    best
}

/// The dotted path of the innermost key or value whose span holds byte `offset` (tables
/// are searched even where they have no span of their own, as `passage` in `[passage.N]`).
fn path_at(doc: &ImDocument<&str>, offset: usize) -> String {
    fn inside(s: &Option<Range<usize>>, offset: usize) -> bool {
        s.as_ref().is_some_and(|s| s.contains(&offset))
    }
    fn join(k: &str, sub: Option<String>) -> String {
        match sub {
            Some(s) if s.starts_with('[') => format!("{k}{s}"),
            Some(s) if !s.is_empty() => format!("{k}.{s}"),
            _ => k.to_string(),
        }
    }
    fn walk(node: Node, offset: usize, depth: usize) -> Option<String> {
        if depth > 64 {
            return None;
        }
        for (k, kspan, child) in node.children() {
            for (i, e) in child.elements().into_iter().enumerate() {
                if let Some(sub) = walk(e, offset, depth + 1) {
                    return Some(join(&format!("{k}[{i}]"), Some(sub)));
                }
                if inside(&e.span(), offset) {
                    return Some(format!("{k}[{i}]"));
                }
            }
            if let Some(sub) = walk(child, offset, depth + 1) {
                return Some(join(&k, Some(sub)));
            }
            if inside(&kspan, offset) || inside(&child.span(), offset) {
                return Some(k);
            }
        }
        None
    }
    walk(Node::Table(doc.as_table()), offset, 0).unwrap_or_default()
}

fn shorten(s: &str) -> String {
    let one: String = s.split_whitespace().collect::<Vec<_>>().join(" ");
    if one.chars().count() > 60 {
        format!("{}...", one.chars().take(57).collect::<String>())
    } else {
        one
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn long_numbers_in_messages_are_shortened() {
        let big = format!("{}", 1e308);
        let tiny = format!("{}", 5.144e-301);
        let m = format!(
            "invalid x = {big}, -{big}: speed {tiny} m/s; u64 {} kept; 0.1 kept",
            u64::MAX
        );
        assert_eq!(
            shorten_numbers(&m),
            format!(
                "invalid x = 1e308, -1e308: speed 5.144e-301 m/s; u64 {} kept; 0.1 kept",
                u64::MAX
            )
        );
        let plain = "file.toml:12:3: invalid a = 1.5: expected 0 < a <= 10";
        assert!(matches!(
            shorten_numbers(plain),
            std::borrow::Cow::Borrowed(_)
        ));
        assert_eq!(
            shorten_numbers("floating point `100000000000000000000000000.0`, expected usize"),
            "floating point `1e26`, expected usize"
        );
        assert_eq!(crate::Error::input(m.clone()).message, shorten_numbers(&m));
    }

    use super::*;

    #[test]
    fn line_and_column() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
        assert_eq!(line_col("é\nx", 1), (1, 1));
        assert_eq!(line_col("é\nx", 99), (2, 2));
    }

    #[test]
    fn suggestions() {
        let c = ["name", "scale", "speed_kn", "rudder_rate_deg_s"];
        assert_eq!(did_you_mean("speed_kts", &c), Some("speed_kn"));
        assert_eq!(did_you_mean("sclae", &c), Some("scale"));
        assert_eq!(did_you_mean("rudder_rate", &c), Some("rudder_rate_deg_s"));
        assert_eq!(did_you_mean("colour", &c), None);
        assert_eq!(did_you_mean("", &c), None);
        // A case-only difference beats a one-letter one.
        assert_eq!(did_you_mean("s", &["N", "S"]), Some("S"));
    }

    #[test]
    fn locates_fields() {
        let text = "a = 1\n[t]\nb = \"x\"\n[[c]]\nd = 1\n[[c]]\nd = 2\ne = [1, 2]\n";
        let doc = ImDocument::parse(text).unwrap();
        let at = |p: &str| line_col(text, locate(&doc, p).unwrap().start);
        assert_eq!(at("a"), (1, 5));
        assert_eq!(at("t.b"), (3, 5));
        assert_eq!(at("c[1].d"), (7, 5));
        assert_eq!(at("c[1].e[1]"), (8, 9));
        assert_eq!(at("t.missing"), (2, 1));
        assert_eq!(path_at(&doc, text.find("d = 2").unwrap()), "c[1].d");
        assert_eq!(path_at(&doc, text.find("x").unwrap()), "t.b");
    }
}
