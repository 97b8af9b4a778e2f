//! Maps TOML errors and key paths back to 1-based source lines, so that every
//! file format of Quadrant (ships, orders) reports problems as `file:line: ...`.

use std::borrow::Cow;
use std::ops::Range;

use serde::de::DeserializeOwned;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// One step of a path into a TOML document: a table key or an array index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

/// A TOML or serde error pinned to a source line, displayed on one line.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.render())]
pub struct LocatedError {
    /// Where the text came from, usually a file path.
    pub origin: String,
    /// 1-based line, `None` when the error has no position.
    pub line: Option<usize>,
    /// Dotted path of the offending field (`dimensions.Lpp_m`), empty for syntax errors.
    pub field: String,
    /// What is wrong and what would be valid, without origin or line.
    pub message: String,
}

impl LocatedError {
    fn render(&self) -> String {
        let origin = one_line(&self.origin);
        let message = one_line(&self.message);
        match self.line {
            Some(line) => format!("{origin}:{line}: {message}"),
            None => format!("{origin}: {message}"),
        }
    }
}

/// 1-based line of a byte offset; offsets past the end give the last line.
pub fn line_of_offset(text: &str, byte_offset: usize) -> usize {
    let end = byte_offset.min(text.len());
    1 + text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// The start of every line of a text, for many offset-to-line lookups at O(log n)
/// each where [`line_of_offset`] counts from the start every time.
#[derive(Debug, Clone)]
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    pub fn new(text: &str) -> Self {
        let starts = std::iter::once(0)
            .chain(
                text.bytes()
                    .enumerate()
                    .filter(|(_, b)| *b == b'\n')
                    .map(|(i, _)| i + 1),
            )
            .collect();
        Self { starts }
    }

    /// 1-based line of a byte offset, as [`line_of_offset`] gives it.
    pub fn line_of(&self, byte_offset: usize) -> usize {
        // The number of line starts at or before the offset (the first is 0).
        self.starts
            .partition_point(|&start| start <= byte_offset)
            .max(1)
    }
}

/// The line of each element of the top-level array `key` (e.g. each `[[order]]`),
/// from one parse of the text: a file of many orders is located in linear time.
/// Empty when the text does not parse or holds no such array.
pub fn lines_of_array_elements(text: &str, key: &str) -> Vec<usize> {
    let Ok(root) = DeTable::parse(text) else {
        return Vec::new();
    };
    let index = LineIndex::new(text);
    match root.get_ref().get(key).map(Spanned::get_ref) {
        Some(DeValue::Array(array)) => array
            .iter()
            .map(|item| index.line_of(item.span().start))
            .collect(),
        _ => Vec::new(),
    }
}

/// Line of a dotted key path such as `["rudder", "table", "C_DR0"]`, or of
/// element `index` of the array found there. `None` when the text does not
/// parse or the path does not exist.
pub fn line_of_key_path(text: &str, keys: &[&str], index: Option<usize>) -> Option<usize> {
    let mut path: Vec<Segment<'_>> = keys.iter().map(|k| Segment::Key(k)).collect();
    path.extend(index.map(Segment::Index));
    line_of_path(text, &path)
}

/// Line of a general path (keys and array indices in any order, e.g. into an
/// array of tables). Keys point at the key itself, indices at the element.
pub fn line_of_path(text: &str, path: &[Segment<'_>]) -> Option<usize> {
    let root = DeTable::parse(text).ok()?;
    span_of_path(root.get_ref(), path).map(|span| line_of_offset(text, span.start))
}

fn span_of_path(root: &DeTable<'_>, path: &[Segment<'_>]) -> Option<Range<usize>> {
    let (first, rest) = path.split_first()?;
    let Segment::Key(key) = first else {
        return None;
    };
    let (k, mut value) = root.get_key_value(*key)?;
    let mut span = k.span();
    for segment in rest {
        match (segment, value.get_ref()) {
            (Segment::Key(key), DeValue::Table(table)) => {
                let (k, v) = table.get_key_value(*key)?;
                span = k.span();
                value = v;
            }
            (Segment::Index(i), DeValue::Array(array)) => {
                value = array.get(*i)?;
                span = value.span();
            }
            _ => return None,
        }
    }
    Some(span)
}

/// Deserializes `text` into `T`, turning syntax and schema errors into a
/// [`LocatedError`] that names the line, the table and the field.
pub fn parse_toml<T: DeserializeOwned>(text: &str, origin: &str) -> Result<T, LocatedError> {
    let root = DeTable::parse(text).map_err(|e| syntax_error(text, origin, &e))?;
    let deserializer = toml::de::Deserializer::from(root.clone());
    T::deserialize(deserializer).map_err(|e| schema_error(text, origin, root.get_ref(), &e))
}

fn syntax_error(text: &str, origin: &str, error: &toml::de::Error) -> LocatedError {
    let mut message = format!("TOML syntax error: {}", error.message());
    if let Some(span) = error.span() {
        // Name the offending token (e.g. the duplicated key) unless toml already did.
        let snippet = text.get(span).unwrap_or("");
        if !snippet.is_empty()
            && snippet.len() <= 60
            && !snippet.contains('\n')
            && !message.contains(&format!("`{snippet}`"))
        {
            message.push_str(&format!(" at `{snippet}`"));
        }
    }
    LocatedError {
        origin: origin.to_owned(),
        line: error.span().map(|s| line_of_offset(text, s.start)),
        field: String::new(),
        message,
    }
}

fn schema_error(
    text: &str,
    origin: &str,
    root: &DeTable<'_>,
    error: &toml::de::Error,
) -> LocatedError {
    let raw = &without_type_names(error.message());
    let Some(span) = error.span() else {
        return LocatedError {
            origin: origin.to_owned(),
            line: None,
            field: String::new(),
            message: raw.to_owned(),
        };
    };
    let line = Some(line_of_offset(text, span.start));
    let path = if span.is_empty() {
        // Only the document root has an empty span; errors there belong to it.
        Vec::new()
    } else {
        let mut best = Vec::new();
        let mut current = Vec::new();
        deepest_containing_table(root, &span, &mut current, &mut best);
        best
    };
    let (table, field, message) = if let Some(name) = quoted_after(raw, "missing field `") {
        // The span is that of the table lacking the field.
        let mut field = path.clone();
        field.push(OwnedSegment::Key(name.to_owned()));
        (path, field, format!("{raw} (required)"))
    } else {
        // The table is what remains after the last key and any indices after it.
        let mut split = path.len();
        while split > 0 && matches!(path[split - 1], OwnedSegment::Index(_)) {
            split -= 1;
        }
        split = split.saturating_sub(1);
        let (table, relative) = path.split_at(split);
        let message = if relative.is_empty() || raw.starts_with("unknown field") {
            raw.to_owned()
        } else {
            format!("field `{}`: {raw}", dotted(relative))
        };
        (table.to_vec(), path, message)
    };
    let where_ = if table.is_empty() {
        "top-level table".to_owned()
    } else {
        format!("[{}]", dotted(&table))
    };
    LocatedError {
        origin: origin.to_owned(),
        line,
        field: dotted(&field),
        message: format!("in {where_}: {message}"),
    }
}

/// serde's "expected struct TelegraphNotchesFile" in the reader's words, "expected a
/// table": the schema's Rust type names mean nothing in a file.
fn without_type_names(message: &str) -> String {
    const MARK: &str = "expected struct ";
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(at) = rest.find(MARK) {
        let name = &rest[at + MARK.len()..];
        let name_len = name
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(name.len());
        out.push_str(&rest[..at]);
        out.push_str(if name_len == 0 {
            MARK
        } else {
            "expected a table"
        });
        rest = &name[name_len..];
    }
    out.push_str(rest);
    out
}

/// The text between `prefix` and the next backtick, if `message` starts with `prefix`.
fn quoted_after<'m>(message: &'m str, prefix: &str) -> Option<&'m str> {
    let rest = message.strip_prefix(prefix)?;
    rest.split('`').next()
}

#[derive(Debug, Clone, PartialEq, Eq)]
enum OwnedSegment {
    Key(String),
    Index(usize),
}

fn contains(outer: &Range<usize>, inner: &Range<usize>) -> bool {
    outer.start <= inner.start && inner.end <= outer.end
}

/// Finds the deepest key or value whose span covers `target`. Every table is
/// searched, because a `[header]` table's span covers only its header line.
fn deepest_containing_table(
    table: &DeTable<'_>,
    target: &Range<usize>,
    current: &mut Vec<OwnedSegment>,
    best: &mut Vec<OwnedSegment>,
) {
    for (key, value) in table.iter() {
        current.push(OwnedSegment::Key(key.get_ref().to_string()));
        if (contains(&key.span(), target) || contains(&value.span(), target))
            && current.len() > best.len()
        {
            best.clone_from(current);
        }
        deepest_containing_value(value, target, current, best);
        current.pop();
    }
}

fn deepest_containing_value(
    value: &Spanned<DeValue<'_>>,
    target: &Range<usize>,
    current: &mut Vec<OwnedSegment>,
    best: &mut Vec<OwnedSegment>,
) {
    match value.get_ref() {
        DeValue::Table(table) => deepest_containing_table(table, target, current, best),
        DeValue::Array(array) => {
            for (i, item) in array.iter().enumerate() {
                current.push(OwnedSegment::Index(i));
                if contains(&item.span(), target) && current.len() > best.len() {
                    best.clone_from(current);
                }
                deepest_containing_value(item, target, current, best);
                current.pop();
            }
        }
        _ => {}
    }
}

/// Renders a path as `rudder.table.C_DR0[3]`, quoting keys that are not bare.
fn dotted(path: &[OwnedSegment]) -> String {
    let mut out = String::new();
    for segment in path {
        match segment {
            OwnedSegment::Key(key) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(&key_text(key));
            }
            OwnedSegment::Index(i) => out.push_str(&format!("[{i}]")),
        }
    }
    out
}

/// Renders a path given as keys plus an optional final index, the same way
/// as the paths in [`LocatedError::field`].
pub fn dotted_path(keys: &[&str], index: Option<usize>) -> String {
    let mut path: Vec<OwnedSegment> = keys
        .iter()
        .map(|k| OwnedSegment::Key((*k).to_owned()))
        .collect();
    path.extend(index.map(OwnedSegment::Index));
    dotted(&path)
}

fn key_text(key: &str) -> Cow<'_, str> {
    let bare = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare {
        Cow::Borrowed(key)
    } else {
        Cow::Owned(format!("{key:?}"))
    }
}

/// Escapes line breaks and other control characters so a message stays on one line.
pub fn one_line(text: &str) -> Cow<'_, str> {
    if !text.chars().any(char::is_control) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    const DOC: &str = "\
# comment
top = 1

[rudder]
area = 2.0

[rudder.table]
angles = [
    0.0,
    15.0,
    90.0,
]
flat = [1, 2, 3]

[[legs]]
time_s = 1.0

[[legs]]
time_s = 2.0
";

    #[test]
    fn type_names_become_words() {
        assert_eq!(
            without_type_names("invalid type: integer `3`, expected struct TelegraphNotchesFile"),
            "invalid type: integer `3`, expected a table"
        );
        assert_eq!(without_type_names("a struct here"), "a struct here");
        assert_eq!(without_type_names("expected struct "), "expected struct ");
    }

    #[test]
    fn the_line_index_agrees_with_counting() {
        for text in ["", "a", "a\nb\nc", "a\n\nb\n", "\n\n", "é\nx\n"] {
            let index = LineIndex::new(text);
            for offset in 0..=text.len() + 2 {
                assert_eq!(
                    index.line_of(offset),
                    line_of_offset(text, offset),
                    "{text:?} at {offset}"
                );
            }
        }
    }

    #[test]
    fn array_elements_are_located_in_one_pass() {
        assert_eq!(lines_of_array_elements(DOC, "legs"), vec![15, 18]);
        assert_eq!(
            lines_of_array_elements(DOC, "legs"),
            (0..2)
                .map(|i| line_of_path(DOC, &[Segment::Key("legs"), Segment::Index(i)]))
                .collect::<Option<Vec<_>>>()
                .unwrap_or_default()
        );
        assert!(lines_of_array_elements(DOC, "rudder").is_empty());
        assert!(lines_of_array_elements("= broken", "legs").is_empty());
    }

    #[test]
    fn offsets_map_to_lines() {
        assert_eq!(line_of_offset("", 0), 1);
        assert_eq!(line_of_offset("a\nb\nc", 0), 1);
        assert_eq!(line_of_offset("a\nb\nc", 1), 1);
        assert_eq!(line_of_offset("a\nb\nc", 2), 2);
        assert_eq!(line_of_offset("a\nb\nc", 4), 3);
        assert_eq!(line_of_offset("a\nb\nc", 1000), 3);
        // Inside a multi-byte character: no panic.
        assert_eq!(line_of_offset("é\nx", 1), 1);
    }

    #[test]
    fn key_paths_map_to_lines() {
        assert_eq!(line_of_key_path(DOC, &["top"], None), Some(2));
        assert_eq!(line_of_key_path(DOC, &["rudder"], None), Some(4));
        assert_eq!(line_of_key_path(DOC, &["rudder", "area"], None), Some(5));
        assert_eq!(line_of_key_path(DOC, &["rudder", "table"], None), Some(7));
        assert_eq!(
            line_of_key_path(DOC, &["rudder", "table", "angles"], None),
            Some(8)
        );
        assert_eq!(
            line_of_key_path(DOC, &["rudder", "table", "angles"], Some(0)),
            Some(9)
        );
        assert_eq!(
            line_of_key_path(DOC, &["rudder", "table", "angles"], Some(2)),
            Some(11)
        );
        assert_eq!(
            line_of_key_path(DOC, &["rudder", "table", "flat"], Some(2)),
            Some(13)
        );
        let second_leg = [
            Segment::Key("legs"),
            Segment::Index(1),
            Segment::Key("time_s"),
        ];
        assert_eq!(line_of_path(DOC, &second_leg), Some(19));
        // An element of an array of tables is found at its `[[header]]`.
        assert_eq!(
            line_of_path(DOC, &[Segment::Key("legs"), Segment::Index(1)]),
            Some(18)
        );
    }

    #[test]
    fn missing_or_mistyped_paths_give_none() {
        assert_eq!(line_of_key_path(DOC, &[], None), None);
        assert_eq!(line_of_key_path(DOC, &["nope"], None), None);
        assert_eq!(
            line_of_key_path(DOC, &["rudder", "table", "angles"], Some(3)),
            None
        );
        // A number where a table is expected, and an index into a table.
        assert_eq!(line_of_key_path(DOC, &["top", "x"], None), None);
        assert_eq!(line_of_key_path(DOC, &["rudder"], Some(0)), None);
        assert_eq!(line_of_path(DOC, &[Segment::Index(0)]), None);
        assert_eq!(line_of_key_path("x = = 1", &["x"], None), None);
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Doc {
        top: i64,
        inner: Inner,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        x: f64,
        list: Vec<f64>,
    }

    fn err(text: &str) -> LocatedError {
        match parse_toml::<Doc>(text, "t.toml") {
            Ok(doc) => panic!("expected an error, got {doc:?}"),
            Err(e) => e,
        }
    }

    #[test]
    fn schema_errors_name_table_field_and_line() {
        let e = err("top = 1\n[inner]\nx = 1.0\nlist = [1.0]\nbogus = 2\n");
        assert_eq!(e.line, Some(5));
        assert_eq!(e.field, "inner.bogus");
        assert!(
            e.to_string()
                .starts_with("t.toml:5: in [inner]: unknown field `bogus`")
        );

        let e = err("top = 1\n[inner]\nlist = [1.0]\n");
        assert_eq!(e.line, Some(2));
        assert_eq!(e.field, "inner.x");
        assert_eq!(
            e.to_string(),
            "t.toml:2: in [inner]: missing field `x` (required)"
        );

        let e = err("top = 1\n[inner]\nx = 1.0\nlist = [\n1.0,\n\"a\",\n]\n");
        assert_eq!(e.line, Some(6));
        assert_eq!(e.field, "inner.list[1]");
        assert!(
            e.to_string()
                .contains("in [inner]: field `list[1]`: invalid type"),
            "{e}"
        );

        let e = err("top = 1\n[inner]\nx = {a = 1}\nlist = []\n");
        assert_eq!(e.line, Some(3));
        assert_eq!(e.field, "inner.x");
        assert!(
            e.to_string()
                .contains("in [inner]: field `x`: invalid type"),
            "{e}"
        );

        let e = err("[inner]\nx = 1.0\nlist = []\n");
        assert_eq!(e.field, "top");
        assert!(
            e.to_string()
                .contains("in top-level table: missing field `top`")
        );

        let e = err("top = \"one\"\n[inner]\nx = 1.0\nlist = []\n");
        assert_eq!(e.line, Some(1));
        assert_eq!(e.field, "top");
    }

    #[test]
    fn syntax_errors_are_one_line() {
        let e = err("top = 1\n\n[inner]\nx = = 1.0\n");
        assert_eq!(e.line, Some(4));
        assert!(
            e.to_string().starts_with("t.toml:4: TOML syntax error: "),
            "{e}"
        );
        let e = err("top = 1\ntop = 2\n");
        assert_eq!(e.line, Some(2));
        assert!(e.to_string().contains("duplicate key at `top`"), "{e}");
        let e = err("top = \"unterminated\n");
        assert!(!e.to_string().contains('\n'));
    }

    #[test]
    fn odd_keys_are_quoted_and_messages_stay_on_one_line() {
        let e = err("top = 1\n\"we\\nird.key\" = 3\n");
        assert_eq!(e.field, "\"we\\nird.key\"");
        assert!(!e.to_string().contains('\n'), "{e}");
        let e = LocatedError {
            origin: "a\nb".into(),
            line: None,
            field: String::new(),
            message: "x\r\ny".into(),
        };
        assert_eq!(e.to_string(), "a\\nb: x\\r\\ny");
    }
}
