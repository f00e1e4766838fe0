//! Horizontal metrics of the embedded font, read from its TrueType tables.
//!
//! plotters' ab_glyph text drawing puts each glyph at the pen position without its left side
//! bearing and truncates the pen to whole pixels, which spaces digits unevenly ("174 50"). The
//! bitmap renderer therefore draws text one glyph at a time at positions computed here from the
//! font's `hmtx` (advance, left side bearing), `cmap` (format 4) and `kern` (format 0) tables.

/// The horizontal metrics of one TrueType font.
pub(crate) struct FontMetrics {
    data: &'static [u8],
    /// Font units per em.
    pub units_per_em: f64,
    num_h_metrics: usize,
    hmtx: usize,
    /// Offset of the format-4 cmap subtable.
    cmap4: usize,
    /// Offset and count of the format-0 kerning pairs.
    kern: Option<(usize, usize)>,
}

/// The metrics of the embedded DejaVu Sans, read once.
pub(crate) fn embedded() -> Option<&'static FontMetrics> {
    static METRICS: std::sync::OnceLock<Option<FontMetrics>> = std::sync::OnceLock::new();
    METRICS.get_or_init(|| FontMetrics::parse(super::FONT)).as_ref()
}

/// One glyph of a laid-out string, in font units from the start of the string.
pub(crate) struct Placed {
    pub ch: char,
    pub pen: f64,
    pub lsb: f64,
}

fn u16_at(d: &[u8], off: usize) -> Option<u16> {
    Some(u16::from_be_bytes([*d.get(off)?, *d.get(off + 1)?]))
}

fn i16_at(d: &[u8], off: usize) -> Option<i16> {
    u16_at(d, off).map(|v| v as i16)
}

fn u32_at(d: &[u8], off: usize) -> Option<u32> {
    Some(u32::from_be_bytes([*d.get(off)?, *d.get(off + 1)?, *d.get(off + 2)?, *d.get(off + 3)?]))
}

impl FontMetrics {
    /// Reads the tables; `None` if one that is needed is missing or malformed.
    pub fn parse(data: &'static [u8]) -> Option<Self> {
        let num_tables = u16_at(data, 4)? as usize;
        let table = |tag: &[u8; 4]| -> Option<usize> {
            (0..num_tables).map(|i| 12 + 16 * i).find(|&r| data.get(r..r + 4) == Some(tag)).and_then(|r| {
                let off = u32_at(data, r + 8)? as usize;
                (off < data.len()).then_some(off)
            })
        };
        let head = table(b"head")?;
        let hhea = table(b"hhea")?;
        let hmtx = table(b"hmtx")?;
        let cmap = table(b"cmap")?;
        let kern_table = table(b"kern");
        let units_per_em = u16_at(data, head + 18)? as f64;
        let num_h_metrics = u16_at(data, hhea + 34)? as usize;
        if units_per_em == 0.0 || num_h_metrics == 0 {
            return None;
        }
        // The Unicode BMP subtable: (3, 1) or (0, 3), in format 4.
        let count = u16_at(data, cmap + 2)? as usize;
        let cmap4 = (0..count).find_map(|i| {
            let rec = cmap + 4 + 8 * i;
            let (platform, encoding) = (u16_at(data, rec)?, u16_at(data, rec + 2)?);
            let off = cmap + u32_at(data, rec + 4)? as usize;
            ((platform == 3 && encoding == 1 || platform == 0 && encoding == 3) && u16_at(data, off)? == 4)
                .then_some(off)
        })?;
        // Kerning: the first subtable if it is horizontal format 0. Its 16-bit length field
        // overflows in large fonts, so the pair count comes from its header instead.
        let kern = kern_table.and_then(|k| {
            if u16_at(data, k)? != 0 || u16_at(data, k + 2)? == 0 {
                return None;
            }
            let coverage = u16_at(data, k + 4 + 4)?;
            if coverage >> 8 != 0 || coverage & 1 == 0 {
                return None;
            }
            let pairs = u16_at(data, k + 4 + 6)? as usize;
            let start = k + 4 + 14;
            (start + 6 * pairs <= data.len()).then_some((start, pairs))
        });
        Some(FontMetrics { data, units_per_em, num_h_metrics, hmtx, cmap4, kern })
    }

    /// The glyph of a character (0, the missing glyph, if it has none).
    fn glyph(&self, c: char) -> u16 {
        self.try_glyph(c).unwrap_or(0)
    }

    fn try_glyph(&self, c: char) -> Option<u16> {
        let c = u16::try_from(u32::from(c)).ok()?;
        let d = self.data;
        let t = self.cmap4;
        let seg_count = u16_at(d, t + 6)? as usize / 2;
        let ends = t + 14;
        let starts = ends + 2 * seg_count + 2;
        let deltas = starts + 2 * seg_count;
        let range_offsets = deltas + 2 * seg_count;
        // Binary search for the first segment whose end code is >= c.
        let (mut lo, mut hi) = (0usize, seg_count);
        while lo < hi {
            let mid = (lo + hi) / 2;
            if u16_at(d, ends + 2 * mid)? < c {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        let i = lo;
        if i >= seg_count || u16_at(d, starts + 2 * i)? > c {
            return None;
        }
        let delta = u16_at(d, deltas + 2 * i)?;
        let ro = u16_at(d, range_offsets + 2 * i)? as usize;
        let g = if ro == 0 {
            c.wrapping_add(delta)
        } else {
            let start = u16_at(d, starts + 2 * i)?;
            let at = range_offsets + 2 * i + ro + 2 * (c - start) as usize;
            let g = u16_at(d, at)?;
            if g == 0 {
                return None;
            }
            g.wrapping_add(delta)
        };
        (g != 0).then_some(g)
    }

    /// Advance width and left side bearing of a glyph, in font units.
    fn h_metrics(&self, g: u16) -> (f64, f64) {
        let g = g as usize;
        let d = self.data;
        let last = self.num_h_metrics - 1;
        let advance = u16_at(d, self.hmtx + 4 * g.min(last)).unwrap_or(0) as f64;
        let lsb = if g <= last {
            i16_at(d, self.hmtx + 4 * g + 2)
        } else {
            i16_at(d, self.hmtx + 4 * self.num_h_metrics + 2 * (g - self.num_h_metrics))
        };
        (advance, lsb.unwrap_or(0) as f64)
    }

    /// Kerning between two glyphs, in font units.
    fn kerning(&self, left: u16, right: u16) -> f64 {
        let Some((start, n)) = self.kern else { return 0.0 };
        let key = (u32::from(left) << 16) | u32::from(right);
        let (mut lo, mut hi) = (0usize, n);
        while lo < hi {
            let mid = (lo + hi) / 2;
            let Some(k) = u32_at(self.data, start + 6 * mid) else { return 0.0 };
            match k.cmp(&key) {
                std::cmp::Ordering::Less => lo = mid + 1,
                std::cmp::Ordering::Greater => hi = mid,
                std::cmp::Ordering::Equal => {
                    return i16_at(self.data, start + 6 * mid + 4).unwrap_or(0) as f64;
                }
            }
        }
        0.0
    }

    /// Lays out `text` on one line: every glyph's pen position and bearing, and the total
    /// advance, in font units.
    pub fn layout(&self, text: &str) -> (Vec<Placed>, f64) {
        let mut out = Vec::with_capacity(text.len());
        let mut pen = 0.0;
        let mut prev: Option<u16> = None;
        for ch in text.chars() {
            let g = self.glyph(ch);
            if let Some(p) = prev {
                pen += self.kerning(p, g);
            }
            let (advance, lsb) = self.h_metrics(g);
            out.push(Placed { ch, pen, lsb });
            pen += advance;
            prev = Some(g);
        }
        (out, pen)
    }

    /// Width of `text` in font units.
    pub fn width(&self, text: &str) -> f64 {
        self.layout(text).1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_embedded_font() {
        let f = FontMetrics::parse(super::super::FONT).expect("font tables");
        assert_eq!(f.units_per_em, 2048.0);
        // Digits are tabular: all the same advance.
        let w0 = f.width("0");
        assert!(w0 > 1000.0 && w0 < 1500.0, "{w0}");
        for d in "123456789".chars() {
            assert_eq!(f.width(&d.to_string()), w0);
        }
        // The characters the tick labels use are in the font.
        for c in "−×⁰¹²³⁴⁵⁶⁷⁸⁹⁻µπΩ".chars() {
            assert_ne!(f.glyph(c), 0, "{c} missing");
        }
        // Kerning tightens "AV".
        assert!(f.width("AV") < f.width("A") + f.width("V"));
        assert_eq!(f.glyph('\u{10FFFF}'), 0);
    }
}
