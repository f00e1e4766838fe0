//! A streaming writer of 2-D little-endian f64 NPY files (format 1.0). Rows are appended as they
//! come; the header's row count is rewritten on every `flush`, so a file cut short by a crash
//! still loads with numpy (it then holds the rows of the last flush).

use std::fs::File;
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::Path;

const HEADER_LEN: usize = 128;

/// Streams rows of `cols` f64 values to an NPY file.
#[derive(Debug)]
pub struct NpyWriter {
    out: BufWriter<File>,
    cols: usize,
    rows: u64,
}

fn header(rows: u64, cols: usize) -> Vec<u8> {
    let dict = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({rows}, {cols}), }}");
    let mut h = Vec::with_capacity(HEADER_LEN);
    h.extend_from_slice(b"\x93NUMPY\x01\x00");
    let len = (HEADER_LEN - 10) as u16;
    h.extend_from_slice(&len.to_le_bytes());
    h.extend_from_slice(dict.as_bytes());
    while h.len() < HEADER_LEN - 1 {
        h.push(b' ');
    }
    h.push(b'\n');
    h
}

impl NpyWriter {
    /// Create (truncate) the file.
    pub fn create(path: &Path, cols: usize) -> io::Result<Self> {
        let mut out = BufWriter::new(File::create(path)?);
        out.write_all(&header(0, cols))?;
        Ok(NpyWriter { out, cols, rows: 0 })
    }
    /// Append one row (must have `cols` values).
    pub fn push(&mut self, row: &[f64]) -> io::Result<()> {
        debug_assert_eq!(row.len(), self.cols);
        for v in row {
            self.out.write_all(&v.to_le_bytes())?;
        }
        self.rows += 1;
        Ok(())
    }
    /// Rows written.
    pub fn rows(&self) -> u64 {
        self.rows
    }
    /// Write buffered rows and the current row count to disk.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()?;
        let f = self.out.get_mut();
        f.seek(SeekFrom::Start(0))?;
        f.write_all(&header(self.rows, self.cols))?;
        f.seek(SeekFrom::End(0))?;
        f.flush()
    }
}

impl Drop for NpyWriter {
    fn drop(&mut self) {
        let _ = self.flush();
    }
}

/// Read an NPY file written by `NpyWriter` back (rows, cols, data): for tests and reports.
pub fn read_npy(path: &Path) -> io::Result<(usize, usize, Vec<f64>)> {
    let bytes = std::fs::read(path)?;
    let bad = || io::Error::new(io::ErrorKind::InvalidData, "not an NPY file written by raceway");
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err(bad());
    }
    let hl = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let dict = std::str::from_utf8(&bytes[10..10 + hl]).map_err(|_| bad())?;
    let shape = dict.split("'shape': (").nth(1).and_then(|s| s.split(')').next()).ok_or_else(bad)?;
    let dims: Vec<usize> = shape.split(',').filter_map(|s| s.trim().parse().ok()).collect();
    let (rows, cols) = match dims.as_slice() {
        [r, c] => (*r, *c),
        _ => return Err(bad()),
    };
    let data = bytes[10 + hl..]
        .chunks_exact(8)
        .take(rows * cols)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect::<Vec<_>>();
    if data.len() != rows * cols {
        return Err(bad());
    }
    Ok((rows, cols, data))
}
