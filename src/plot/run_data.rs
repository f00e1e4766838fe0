//! The recorded data of a run directory (written by `raceway run SCENE --out DIR`), read back for
//! plots and reports: `channels.npy` (rows = samples, column 0 = time) and `index.json` (the
//! name and unit of every column).
//!
//! ```no_run
//! use raceway::plot::run_data::RunData;
//! let run = RunData::open(std::path::Path::new("out/quickstart"))?;
//! let y = run.channel("disk.position.y")?; // an exact name, or a prefix of exactly one column
//! let window = run.window(Some(0.5), None)?; // samples with t ≥ 0.5 s
//! println!("{} [{}]: {} samples", y.name, y.unit, y.values[window].len());
//! # Ok::<(), anyhow::Error>(())
//! ```
//!
//! The NPY file is read with [`raceway_core::record::read_npy`]; its row count (not the one in
//! `index.json`, which may lag behind in a run cut short) says how many samples there are.

use anyhow::{Context, Result, bail};
use serde::Deserialize;
use std::io::Read;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The name and unit of one column of `channels.npy`.
#[derive(Clone, Debug, PartialEq, Eq, Deserialize)]
pub struct Column {
    /// Channel name, `time` for column 0.
    pub name: String,
    /// Unit of the values as stored (SI): `m`, `rad/s`, `N m`, `1`.
    pub unit: String,
}

/// One column's samples with its name and unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    pub name: String,
    pub unit: String,
    /// Every sample of the run (index them with [`RunData::window`]).
    pub values: Vec<f64>,
}

#[derive(Deserialize)]
struct Index {
    columns: Vec<Column>,
}

/// The samples of a run directory, held in memory.
#[derive(Clone, Debug)]
pub struct RunData {
    dir: PathBuf,
    columns: Vec<Column>,
    rows: usize,
    /// Row-major, `rows × columns.len()`.
    data: Vec<f64>,
}

/// How many column names an error message lists.
const SUGGESTIONS: usize = 8;

impl RunData {
    /// Reads `dir/index.json` and `dir/channels.npy`. Fails with a message naming the file when
    /// the directory or a file is missing or unreadable, or the two disagree on the columns.
    pub fn open(dir: &Path) -> Result<Self> {
        if !dir.is_dir() {
            if dir.exists() {
                bail!("{} is not a directory (give the output directory of `raceway run`)", dir.display());
            }
            bail!("run directory {} does not exist", dir.display());
        }
        let index_path = dir.join("index.json");
        let npy_path = dir.join("channels.npy");
        for p in [&index_path, &npy_path] {
            if !p.exists() {
                bail!(
                    "{} is missing: is {} the output directory of `raceway run`?",
                    p.display(),
                    dir.display()
                );
            }
        }
        let text = std::fs::read_to_string(&index_path)
            .with_context(|| format!("cannot read {}", index_path.display()))?;
        let index: Index = serde_json::from_str(&text)
            .with_context(|| format!("{} is not a run index (with `columns`)", index_path.display()))?;
        if index.columns.is_empty() {
            bail!("{} lists no columns", index_path.display());
        }
        check_npy_header(&npy_path)?;
        let (rows, cols, data) = raceway_core::record::read_npy(&npy_path)
            .with_context(|| format!("cannot read {}", npy_path.display()))?;
        if cols != index.columns.len() {
            bail!(
                "{} has {cols} columns but {} lists {}",
                npy_path.display(),
                index_path.display(),
                index.columns.len()
            );
        }
        Ok(RunData { dir: dir.to_path_buf(), columns: index.columns, rows, data })
    }

    /// The run directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Every column, time first.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// Number of samples.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The values of column `i` (0 is time). Panics when `i` is not a column index.
    pub fn column(&self, i: usize) -> Vec<f64> {
        let n = self.columns.len();
        assert!(i < n, "column {i} of {n}");
        self.data.iter().skip(i).step_by(n).copied().collect()
    }

    /// Sample times (column 0), in seconds.
    pub fn time(&self) -> Vec<f64> {
        self.column(0)
    }

    /// The index of the column called `name`, or else of the only column whose name starts
    /// with `name`. Otherwise an error: the columns it could mean (for a prefix of several), or
    /// the first few that contain the text.
    pub fn find(&self, name: &str) -> Result<usize> {
        let name = name.trim();
        if name.is_empty() {
            bail!("empty channel name");
        }
        if let Some(i) = self.columns.iter().position(|c| c.name == name) {
            return Ok(i);
        }
        let prefixed: Vec<usize> =
            (0..self.columns.len()).filter(|&i| self.columns[i].name.starts_with(name)).collect();
        match prefixed.as_slice() {
            [i] => return Ok(*i),
            [] => {}
            many => bail!(
                "channel {name:?} is ambiguous in {}: it starts {} columns: {}",
                self.dir.display(),
                many.len(),
                self.list(many)
            ),
        }
        let lower = name.to_lowercase();
        let mut close: Vec<usize> = (0..self.columns.len())
            .filter(|&i| self.columns[i].name.to_lowercase().contains(&lower))
            .collect();
        if close.is_empty() {
            // Try the last part alone: `guide.y` finds `left.guide_centre.y`'s neighbours.
            let last = lower.rsplit('.').next().unwrap_or(&lower);
            let first = lower.split('.').next().unwrap_or(&lower);
            close = (0..self.columns.len())
                .filter(|&i| {
                    let c = self.columns[i].name.to_lowercase();
                    (!first.is_empty() && c.contains(first)) || (!last.is_empty() && c.ends_with(last))
                })
                .collect();
        }
        if close.is_empty() {
            let all: Vec<usize> = (1..self.columns.len()).collect();
            bail!(
                "no channel {name:?} in {}; its {} channels are: {}",
                self.dir.display(),
                all.len(),
                self.list(&all)
            );
        }
        bail!("no channel {name:?} in {}; close matches: {}", self.dir.display(), self.list(&close))
    }

    /// The column called `name` (or the only one it is a prefix of, see [`find`](Self::find)).
    pub fn channel(&self, name: &str) -> Result<Channel> {
        let i = self.find(name)?;
        let c = &self.columns[i];
        Ok(Channel { name: c.name.clone(), unit: c.unit.clone(), values: self.column(i) })
    }

    /// The samples with `from ≤ t ≤ to` (seconds; `None` for the start or the end of the run).
    /// Fails when no sample is inside, saying which times the run covers.
    pub fn window(&self, from: Option<f64>, to: Option<f64>) -> Result<Range<usize>> {
        if let (Some(a), Some(b)) = (from, to)
            && a > b
        {
            bail!("the time window is empty: from {a} s is after to {b} s");
        }
        let t = self.time();
        let (Some(&t0), Some(&t1)) = (t.first(), t.last()) else {
            bail!("{} holds no samples (did the run fail at the start?)", self.dir.display());
        };
        let start = from.map_or(0, |a| t.partition_point(|&v| v < a));
        let end = to.map_or(t.len(), |b| t.partition_point(|&v| v <= b));
        if start >= end {
            let asked = match (from, to) {
                (Some(a), Some(b)) => format!("between {a} and {b} s"),
                (Some(a), None) => format!("from {a} s on"),
                (None, Some(b)) => format!("up to {b} s"),
                (None, None) => "at all".to_string(),
            };
            bail!("no samples {asked}: the run covers t = {t0} … {t1} s");
        }
        Ok(start..end)
    }

    /// Up to `SUGGESTIONS` column names, with a count of the rest.
    fn list(&self, idx: &[usize]) -> String {
        let mut s: Vec<String> = idx
            .iter()
            .take(SUGGESTIONS)
            .map(|&i| format!("{} [{}]", self.columns[i].name, self.columns[i].unit))
            .collect();
        if idx.len() > SUGGESTIONS {
            s.push(format!("… ({} more)", idx.len() - SUGGESTIONS));
        }
        s.join(", ")
    }
}

/// Checks that `path` starts with an NPY header whose shape fits the file, so that reading it
/// cannot run past its end.
fn check_npy_header(path: &Path) -> Result<()> {
    let bad =
        |why: &str| anyhow::anyhow!("{} is not a channels file written by raceway: {why}", path.display());
    let mut f = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let len = f.metadata().with_context(|| format!("cannot read {}", path.display()))?.len();
    let mut head = [0u8; 10];
    f.read_exact(&mut head).map_err(|_| bad("too short"))?;
    if &head[..6] != b"\x93NUMPY" {
        return Err(bad("no NPY signature"));
    }
    let header_len = u64::from(u16::from_le_bytes([head[8], head[9]]));
    if 10 + header_len > len {
        return Err(bad("the header runs past the end"));
    }
    let mut dict = vec![0u8; header_len as usize];
    f.read_exact(&mut dict).map_err(|_| bad("cannot read the header"))?;
    let dict = String::from_utf8_lossy(&dict);
    if !dict.contains("'<f8'") {
        return Err(bad("the values are not little-endian f64"));
    }
    let shape =
        dict.split("'shape': (").nth(1).and_then(|s| s.split(')').next()).ok_or_else(|| bad("no shape"))?;
    let dims: Vec<u64> = shape.split(',').filter_map(|s| s.trim().parse().ok()).collect();
    let [rows, cols] = dims[..] else {
        return Err(bad("not a 2-D array"));
    };
    let bytes = rows.checked_mul(cols).and_then(|n| n.checked_mul(8));
    match bytes {
        Some(b) if b <= len - 10 - header_len => Ok(()),
        _ => Err(bad(&format!("the header promises {rows}×{cols} values, more than the file holds"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_run(dir: &Path, names: &[(&str, &str)], rows: &[Vec<f64>]) {
        let mut w = raceway_core::record::NpyWriter::create(
            std::fs::File::create(dir.join("channels.npy")).unwrap(),
            names.len(),
        )
        .unwrap();
        for r in rows {
            w.push(r).unwrap();
        }
        w.flush().unwrap();
        let cols: Vec<serde_json::Value> =
            names.iter().map(|(n, u)| serde_json::json!({"name": n, "unit": u})).collect();
        std::fs::write(dir.join("index.json"), serde_json::json!({ "columns": cols }).to_string()).unwrap();
    }

    fn sample() -> (tempfile::TempDir, RunData) {
        let dir = tempfile::tempdir().unwrap();
        let names = [
            ("time", "s"),
            ("disk.position.x", "m"),
            ("disk.position.y", "m"),
            ("disk.position.y_dot", "m/s"),
            ("left.guide_centre.y", "m"),
        ];
        let rows: Vec<Vec<f64>> = (0..11)
            .map(|k| (0..5).map(|c| if c == 0 { k as f64 * 0.1 } else { (k * 10 + c) as f64 }).collect())
            .collect();
        write_run(dir.path(), &names, &rows);
        let run = RunData::open(dir.path()).unwrap();
        (dir, run)
    }

    #[test]
    fn reads_columns_by_name_and_prefix() {
        let (_d, run) = sample();
        assert_eq!(run.rows(), 11);
        assert_eq!(run.columns().len(), 5);
        assert_eq!(run.time()[3], 0.30000000000000004);
        // Exact beats prefix (`disk.position.y` also starts `disk.position.y_dot`).
        let y = run.channel("disk.position.y").unwrap();
        assert_eq!((y.unit.as_str(), y.values[2]), ("m", 22.0));
        assert_eq!(run.find("disk.position.x").unwrap(), 1);
        assert_eq!(run.find("left").unwrap(), 4);
        assert_eq!(run.find("disk.position.y_").unwrap(), 3);
        let e = format!("{:#}", run.find("disk.position").unwrap_err());
        assert!(e.contains("ambiguous") && e.contains("disk.position.x") && e.contains("y_dot"), "{e}");
        let e = format!("{:#}", run.find("guide_centre.z").unwrap_err());
        assert!(e.contains("\"guide_centre.z\"") && e.contains("left.guide_centre.y"), "{e}");
        let e = format!("{:#}", run.find("nothing_like_it").unwrap_err());
        assert!(e.contains("its 4 channels are") && e.contains("disk.position.x"), "{e}");
    }

    #[test]
    fn windows_select_samples_by_time() {
        let (_d, run) = sample();
        assert_eq!(run.window(None, None).unwrap(), 0..11);
        assert_eq!(run.window(Some(0.25), Some(0.5)).unwrap(), 3..6);
        assert_eq!(run.window(Some(0.95), None).unwrap(), 10..11);
        let e = format!("{:#}", run.window(Some(2.0), None).unwrap_err());
        assert!(e.contains("the run covers t = 0 … 1 s"), "{e}");
        assert!(run.window(Some(0.5), Some(0.2)).is_err());
    }

    #[test]
    fn broken_run_directories_are_errors_not_panics() {
        let dir = tempfile::tempdir().unwrap();
        let e = format!("{:#}", RunData::open(&dir.path().join("nope")).unwrap_err());
        assert!(e.contains("does not exist"), "{e}");
        let e = format!("{:#}", RunData::open(dir.path()).unwrap_err());
        assert!(e.contains("index.json is missing"), "{e}");
        write_run(dir.path(), &[("time", "s"), ("a", "m")], &[vec![0.0, 1.0]]);
        let npy = dir.path().join("channels.npy");
        let good = std::fs::read(&npy).unwrap();
        // Cut short, a lying header, no header at all, garbage.
        for (what, bytes) in [
            ("cut", good[..good.len() - 4].to_vec()),
            ("header", {
                let mut b = good.clone();
                b[8] = 0xff;
                b[9] = 0xff;
                b
            }),
            ("short", good[..5].to_vec()),
            ("garbage", b"hello world, not numpy".to_vec()),
        ] {
            std::fs::write(&npy, &bytes).unwrap();
            let e = format!("{:#}", RunData::open(dir.path()).unwrap_err());
            assert!(e.contains("channels.npy"), "{what}: {e}");
        }
        std::fs::write(&npy, &good).unwrap();
        std::fs::write(dir.path().join("index.json"), r#"{"columns": [{"name": "time", "unit": "s"}]}"#)
            .unwrap();
        let e = format!("{:#}", RunData::open(dir.path()).unwrap_err());
        assert!(e.contains("has 2 columns but") && e.contains("lists 1"), "{e}");
        std::fs::write(dir.path().join("index.json"), "{").unwrap();
        let e = format!("{:#}", RunData::open(dir.path()).unwrap_err());
        assert!(e.contains("not a run index"), "{e}");
        // No samples: opens, but has no time window.
        write_run(dir.path(), &[("time", "s"), ("a", "m")], &[]);
        let run = RunData::open(dir.path()).unwrap();
        assert!(format!("{:#}", run.window(None, None).unwrap_err()).contains("no samples"));
    }
}
