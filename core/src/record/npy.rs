//! A streaming writer of 2-D little-endian f64 NPY files (format 1.0). Rows are appended as they
//! come; on every `flush` the rows go to disk and the header's row count is rewritten in place
//! (the header has a fixed size, so that needs no new space). If a write fails part-way (a full
//! disk), the file is cut back to its last whole row and the header says exactly that many, so
//! whatever is on disk always loads with numpy.

use super::fault;
use std::fs::File;
use std::io::{self, Seek, SeekFrom, Write};
use std::path::Path;

const HEADER_LEN: usize = 128;
/// Rows are buffered up to this many bytes between writes.
const BUFFER_BYTES: usize = 1 << 20;

/// Streams rows of `cols` f64 values to an NPY file.
#[derive(Debug)]
pub struct NpyWriter {
    file: File,
    buf: Vec<u8>,
    cols: usize,
    rows: u64,
    /// bytes of row data in the file (the fault-injection budget counts these)
    written: u64,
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
    /// Start a new file in `file` (empty, opened for writing).
    pub fn create(mut file: File, cols: usize) -> io::Result<Self> {
        file.write_all(&header(0, cols))?;
        Ok(NpyWriter { file, buf: Vec::new(), cols, rows: 0, written: 0 })
    }

    /// Continue the file in `file` after its first `rows` rows (a resume): later rows, written
    /// after the checkpoint that counted `rows`, are cut off.
    ///
    /// # Errors
    /// The file holds fewer than `rows` whole rows of `cols` columns.
    pub fn resume(mut file: File, cols: usize, rows: u64) -> io::Result<Self> {
        let row_bytes = 8 * cols as u64;
        let len = file.metadata()?.len();
        let have = len.saturating_sub(HEADER_LEN as u64) / row_bytes;
        if len < HEADER_LEN as u64 || have < rows {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                format!("it holds {have} rows of {cols} columns, the checkpoint counts {rows}"),
            ));
        }
        file.set_len(HEADER_LEN as u64 + rows * row_bytes)?;
        file.seek(SeekFrom::Start(0))?;
        file.write_all(&header(rows, cols))?;
        file.seek(SeekFrom::End(0))?;
        Ok(NpyWriter { file, buf: Vec::new(), cols, rows, written: rows * row_bytes })
    }

    /// Append one row (must have `cols` values).
    pub fn push(&mut self, row: &[f64]) -> io::Result<()> {
        debug_assert_eq!(row.len(), self.cols);
        for v in row {
            self.buf.extend_from_slice(&v.to_le_bytes());
        }
        self.rows += 1;
        if self.buf.len() >= BUFFER_BYTES { self.write_buffer() } else { Ok(()) }
    }

    /// Rows pushed (on disk after the next `flush`).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    fn write_buffer(&mut self) -> io::Result<()> {
        if self.buf.is_empty() {
            return Ok(());
        }
        let result = match fault::write_budget() {
            Some(budget) if self.written + self.buf.len() as u64 > budget => {
                // as a full disk does: part of the data lands, then the write fails
                let part = budget.saturating_sub(self.written) as usize;
                self.file.write_all(&self.buf[..part]).and(Err(io::Error::from(io::ErrorKind::StorageFull)))
            }
            _ => self.file.write_all(&self.buf),
        };
        match result {
            Ok(()) => {
                self.written += self.buf.len() as u64;
                self.buf.clear();
                Ok(())
            }
            Err(e) => {
                self.cut_to_whole_rows();
                Err(e)
            }
        }
    }

    /// After a failed write: cut the file back to its whole rows, say so in the header, and
    /// drop what did not land.
    fn cut_to_whole_rows(&mut self) {
        let row_bytes = 8 * self.cols as u64;
        let len = self.file.metadata().map_or(HEADER_LEN as u64, |m| m.len());
        let rows = (len.saturating_sub(HEADER_LEN as u64) / row_bytes).min(self.rows);
        self.buf.clear();
        self.rows = rows;
        self.written = rows * row_bytes;
        let _ = self.file.set_len(HEADER_LEN as u64 + self.written);
        let _ = self.rewrite_header();
    }

    fn rewrite_header(&mut self) -> io::Result<()> {
        self.file.seek(SeekFrom::Start(0))?;
        self.file.write_all(&header(self.rows, self.cols))?;
        self.file.seek(SeekFrom::End(0))?;
        Ok(())
    }

    /// Write buffered rows and the current row count to disk. On a failed write the file keeps
    /// its whole rows (and says so) and [`NpyWriter::rows`] drops to them.
    pub fn flush(&mut self) -> io::Result<()> {
        self.write_buffer()?;
        self.rewrite_header()?;
        self.file.flush()
    }

    /// [`NpyWriter::flush`], then make it durable (fsync): before a checkpoint counts the rows.
    pub fn sync(&mut self) -> io::Result<()> {
        self.flush()?;
        self.file.sync_data()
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
