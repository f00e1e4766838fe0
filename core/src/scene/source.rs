//! Where each key of a scene file is: a map from the dotted path serde reports
//! (`component[2].mass`) to the line it is written on.
//!
//! Lines are found by binary search in the byte offsets where lines start, computed once: a
//! scene of large matrices has one entry per number, and counting newlines from the start for
//! each of them made loading quadratic in the file size (0.9 MB took 54 s).

use std::collections::HashMap;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// Byte offsets of the starts of a text's lines, for line numbers of byte offsets.
#[derive(Clone, Debug)]
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    /// Index `text` (one pass).
    pub fn new(text: &str) -> Self {
        Self::of_bytes(text.as_bytes())
    }

    /// Index raw bytes (a file that is not valid UTF-8 still has lines).
    pub fn of_bytes(bytes: &[u8]) -> Self {
        let starts = std::iter::once(0)
            .chain(bytes.iter().enumerate().filter(|(_, b)| **b == b'\n').map(|(i, _)| i + 1));
        LineIndex { starts: starts.collect() }
    }

    /// 1-based line of byte `offset` (offsets past the end are on the last line).
    pub fn line(&self, offset: usize) -> usize {
        // the number of line starts at or before `offset`; starts[0] = 0, so at least 1
        self.starts.partition_point(|&s| s <= offset)
    }

    /// 1-based column (in bytes) of byte `offset` on its line.
    pub fn column(&self, offset: usize) -> usize {
        offset - self.starts[self.line(offset) - 1] + 1
    }
}

/// Lines of every key path in a scene file.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    lines: HashMap<String, usize>,
}

struct Walk<'a> {
    index: LineIndex,
    map: &'a mut SourceMap,
}

impl SourceMap {
    /// Build from the file text (which must parse).
    pub fn new(text: &str) -> Result<Self, toml::de::Error> {
        let doc = DeTable::parse(text)?;
        let mut map = SourceMap::default();
        Walk { index: LineIndex::new(text), map: &mut map }.table("", doc.get_ref());
        Ok(map)
    }

    /// Line of `path`, or of its nearest written ancestor.
    pub fn line(&self, path: &str) -> Option<usize> {
        let mut p = path;
        loop {
            if let Some(l) = self.lines.get(p) {
                return Some(*l);
            }
            let cut = p.rfind(['.', '['])?;
            p = &p[..cut];
        }
    }

    /// Whether `path` is written in the file.
    pub fn contains(&self, path: &str) -> bool {
        self.lines.contains_key(path)
    }
}

impl Walk<'_> {
    fn put(&mut self, path: String, line: usize) {
        // the first place a path is written wins (arrays of tables repeat their header path)
        self.map.lines.entry(path).or_insert(line);
    }

    fn table(&mut self, prefix: &str, t: &DeTable) {
        for (k, v) in t.iter() {
            let path =
                if prefix.is_empty() { k.get_ref().to_string() } else { format!("{prefix}.{}", k.get_ref()) };
            self.put(path.clone(), self.index.line(k.span().start));
            self.value(&path, v);
        }
    }

    fn value(&mut self, path: &str, v: &Spanned<DeValue>) {
        match v.get_ref() {
            DeValue::Table(t) => self.table(path, t),
            DeValue::Array(a) => {
                for (i, item) in a.iter().enumerate() {
                    let p = format!("{path}[{i}]");
                    // An element of an array of tables starts at its first key.
                    let line = match item.get_ref() {
                        DeValue::Table(t) if item.span().is_empty() => t
                            .iter()
                            .map(|(k, _)| self.index.line(k.span().start))
                            .min()
                            .unwrap_or(self.index.line(v.span().start)),
                        _ => self.index.line(item.span().start),
                    };
                    self.put(p.clone(), line);
                    self.value(&p, item);
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_index_matches_counting_newlines() {
        let text = "a = 1\n\nb = 2\r\nc = [\n 1,\n 2]\nlast";
        let idx = LineIndex::new(text);
        for off in 0..=text.len() + 3 {
            let counted = text[..off.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1;
            assert_eq!(idx.line(off), counted, "offset {off}");
        }
        assert_eq!(idx.column(0), 1);
        assert_eq!(idx.column(8), 2); // "b" at offset 7 is column 1 of line 3
    }

    #[test]
    fn keys_and_array_items_have_their_lines() {
        let text = "[simulation]\nduration = \"1 s\"\n\n[[component]]\ntype = \"x\"\nm = [\n  1,\n  2,\n]\n";
        let m = SourceMap::new(text).unwrap();
        assert_eq!(m.line("simulation.duration"), Some(2));
        assert_eq!(m.line("component[0]"), Some(4)); // its header
        assert_eq!(m.line("component[0].m[1]"), Some(8));
        assert_eq!(m.line("component[0].m[7]"), Some(6)); // the nearest written ancestor
        assert!(m.contains("component[0].type"));
        assert!(!m.contains("component[1]"));
    }
}
