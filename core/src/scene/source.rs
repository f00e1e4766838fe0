//! Where each key of a scene file is: a map from the dotted path serde reports
//! (`component[2].mass`) to the line it is written on.

use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// Lines of every key path in a scene file.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    entries: Vec<(String, usize)>,
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

impl SourceMap {
    /// Build from the file text (which must parse).
    pub fn new(text: &str) -> Result<Self, toml::de::Error> {
        let doc = DeTable::parse(text)?;
        let mut map = SourceMap::default();
        map.walk_table(text, "", doc.get_ref());
        Ok(map)
    }

    fn walk_table(&mut self, text: &str, prefix: &str, t: &DeTable) {
        for (k, v) in t.iter() {
            let path =
                if prefix.is_empty() { k.get_ref().to_string() } else { format!("{prefix}.{}", k.get_ref()) };
            self.entries.push((path.clone(), line_of(text, k.span().start)));
            self.walk_value(text, &path, v);
        }
    }

    fn walk_value(&mut self, text: &str, path: &str, v: &Spanned<DeValue>) {
        match v.get_ref() {
            DeValue::Table(t) => self.walk_table(text, path, t),
            DeValue::Array(a) => {
                for (i, item) in a.iter().enumerate() {
                    let p = format!("{path}[{i}]");
                    // An element of an array of tables starts at its first key.
                    let line = match item.get_ref() {
                        DeValue::Table(t) if item.span().is_empty() => t
                            .iter()
                            .map(|(k, _)| line_of(text, k.span().start))
                            .min()
                            .unwrap_or(line_of(text, v.span().start)),
                        _ => line_of(text, item.span().start),
                    };
                    self.entries.push((p.clone(), line));
                    self.walk_value(text, &p, item);
                }
            }
            _ => {}
        }
    }

    /// Line of `path`, or of its nearest written ancestor.
    pub fn line(&self, path: &str) -> Option<usize> {
        let mut p = path.to_string();
        loop {
            if let Some((_, l)) = self.entries.iter().find(|(k, _)| *k == p) {
                return Some(*l);
            }
            let cut = p.rfind(['.', '['])?;
            p.truncate(cut);
        }
    }

    /// Whether `path` is written in the file.
    pub fn contains(&self, path: &str) -> bool {
        self.entries.iter().any(|(k, _)| k == path)
    }
}
