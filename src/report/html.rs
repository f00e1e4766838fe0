//! A small HTML writer for the report: escaping, tables, and the one template that turns the
//! sections' data ([`Block`]s: text, figures, tables) into the page.

use std::fmt::Write as _;

/// Text with `& < > " '` escaped for HTML.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// Escaped text with `` `code` `` spans turned into `<code>`.
pub fn text(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in s.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{}</code>", esc(part));
        } else {
            out.push_str(&esc(part));
        }
    }
    out
}

/// A table: a header row and rows of cells, every cell given as HTML already.
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::from("<table>\n<tr>");
    for h in header {
        let _ = write!(s, "<th>{}</th>", esc(h));
    }
    s.push_str("</tr>\n");
    for r in rows {
        s.push_str("<tr>");
        for c in r {
            let _ = write!(s, "<td>{c}</td>");
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table>\n");
    s
}

/// Rows of (name, value) as a two-column table, values given as HTML.
pub fn facts(rows: &[(&str, String)]) -> String {
    let mut s = String::from("<table class=\"facts\">\n");
    for (k, v) in rows {
        let _ = writeln!(s, "<tr><th>{}</th><td>{v}</td></tr>", esc(k));
    }
    s.push_str("</table>\n");
    s
}

/// What a section returns: its content as data, rendered by [`render`].
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A sub-heading, text with `` `code` `` spans.
    Heading(String),
    /// A paragraph, text with `` `code` `` spans and `**strong**` parts, in a style.
    Text(Style, String),
    /// A figure: the image's path relative to the page, its caption (text with code spans) and
    /// the SVG versions (relative paths).
    Figure {
        /// Image path.
        src: String,
        /// Caption.
        caption: String,
        /// SVG files.
        svgs: Vec<String>,
    },
    /// A table: header and rows of cells (cells are text with code spans).
    Table(Vec<String>, Vec<Vec<String>>),
    /// A collapsed part with its summary line.
    Details(String, Vec<Block>),
    /// A data file beside the page: its relative path.
    Data(String),
}

/// The style of a paragraph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Body text.
    Plain,
    /// A side note.
    Note,
    /// Something missing or not drawn.
    Absent,
}

/// Text with code spans and `**strong**` parts.
fn rich(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in s.split("**").enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<strong>{}</strong>", text(part));
        } else {
            out.push_str(&text(part));
        }
    }
    out
}

/// The HTML of `blocks`, the one template of every section.
pub fn render(blocks: &[Block]) -> String {
    let mut s = String::new();
    for b in blocks {
        match b {
            Block::Heading(t) => {
                let _ = writeln!(s, "<h3>{}</h3>", text(t));
            }
            Block::Text(style, t) => {
                let class = match style {
                    Style::Plain => "",
                    Style::Note => " class=\"note\"",
                    Style::Absent => " class=\"absent\"",
                };
                let _ = writeln!(s, "<p{class}>{}</p>", rich(t));
            }
            Block::Figure { src, caption, svgs } => {
                let links: Vec<String> = svgs
                    .iter()
                    .map(|p| format!("<a href=\"{}\">{}</a>", esc(p), esc(p.rsplit('/').next().unwrap_or(p))))
                    .collect();
                let svg =
                    if links.is_empty() { String::new() } else { format!(" (SVG: {})", links.join(", ")) };
                let _ = writeln!(
                    s,
                    "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}{svg}</figcaption></figure>",
                    esc(src),
                    esc(caption),
                    text(caption)
                );
            }
            Block::Table(header, rows) => {
                let header: Vec<&str> = header.iter().map(String::as_str).collect();
                let rows: Vec<Vec<String>> =
                    rows.iter().map(|r| r.iter().map(|c| text(c)).collect()).collect();
                s.push_str(&table(&header, &rows));
            }
            Block::Data(href) => {
                let name = href.rsplit('/').next().unwrap_or(href);
                let _ =
                    writeln!(s, "<p class=\"note\">Data: <a href=\"{}\">{}</a>.</p>", esc(href), esc(name));
            }
            Block::Details(summary, inner) => {
                let _ = writeln!(s, "<details><summary>{}</summary>", text(summary));
                s.push_str(&render(inner));
                s.push_str("</details>\n");
            }
        }
    }
    s
}

pub const STYLE: &str =
    "body { font-family: sans-serif; max-width: 1150px; margin: 2em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.3em; margin-top: 2em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
img { max-width: 100%; height: auto; border: 1px solid #eee; }
figure { margin: 1em 0; } figcaption { font-size: 0.9em; color: #444; }
.absent { color: #8a5300; background: #fff6e5; padding: 0.4em 0.7em; border-left: 3px solid #e0a030; }
.note { color: #444; font-size: 0.92em; }
.failed { color: #b00; font-weight: bold; }
code { background: #f4f4f4; padding: 0 0.2em; }
";
