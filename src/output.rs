//! Run directories: JSON and CSV files written as results come, and
//! append-only JSON-lines journals that let a killed run resume.

use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::FlapError;

/// The output directory of one run.
#[derive(Debug, Clone)]
pub struct RunDir {
    root: PathBuf,
}

impl RunDir {
    /// Creates (if needed) and opens `root`.
    pub fn create(root: impl Into<PathBuf>) -> Result<Self, FlapError> {
        let root = root.into();
        fs::create_dir_all(&root).map_err(|e| FlapError::io(&root, e))?;
        Ok(Self { root })
    }

    /// The directory itself.
    pub fn path(&self) -> &Path {
        &self.root
    }

    /// Path of a file inside the run directory.
    pub fn file(&self, name: &str) -> PathBuf {
        self.root.join(name)
    }

    /// Writes `value` as pretty JSON, atomically (temporary file, then rename),
    /// so a kill never leaves a half-written file behind.
    pub fn write_json<T: Serialize + ?Sized>(
        &self,
        name: &str,
        value: &T,
    ) -> Result<(), FlapError> {
        let text = serde_json::to_string_pretty(value)?;
        self.write_text(name, &text)
    }

    /// Reads a JSON file written by [`RunDir::write_json`], if it exists.
    pub fn read_json<T: DeserializeOwned>(&self, name: &str) -> Result<Option<T>, FlapError> {
        let path = self.file(name);
        if !path.exists() {
            return Ok(None);
        }
        let text = fs::read_to_string(&path).map_err(|e| FlapError::io(&path, e))?;
        Ok(Some(serde_json::from_str(&text)?))
    }

    /// Writes a text file atomically.
    pub fn write_text(&self, name: &str, text: &str) -> Result<(), FlapError> {
        let path = self.file(name);
        let tmp = self.file(&format!(".{name}.tmp"));
        fs::write(&tmp, text).map_err(|e| FlapError::io(&tmp, e))?;
        fs::rename(&tmp, &path).map_err(|e| FlapError::io(&path, e))?;
        Ok(())
    }

    /// Writes serializable rows as CSV (header from the first row's field names).
    pub fn write_csv<T: Serialize>(&self, name: &str, rows: &[T]) -> Result<(), FlapError> {
        let path = self.file(name);
        let mut w = csv::Writer::from_path(&path).map_err(|e| FlapError::Csv(e.to_string()))?;
        for r in rows {
            w.serialize(r).map_err(|e| FlapError::Csv(e.to_string()))?;
        }
        w.flush().map_err(|e| FlapError::io(&path, e))?;
        Ok(())
    }

    /// Opens (or creates) an append-only journal of JSON lines.
    pub fn journal<T: Serialize + DeserializeOwned>(
        &self,
        name: &str,
    ) -> Result<Journal<T>, FlapError> {
        Journal::open(self.file(name))
    }
}

/// An append-only file of one JSON record per line. Records are flushed as
/// they are written; on reopening, every complete line is read back and a
/// torn last line (from a kill mid-write) is dropped.
#[derive(Debug)]
pub struct Journal<T> {
    path: PathBuf,
    records: Vec<T>,
    writer: BufWriter<File>,
}

impl<T: Serialize + DeserializeOwned> Journal<T> {
    /// Opens `path`, reading back the records already there.
    pub fn open(path: impl Into<PathBuf>) -> Result<Self, FlapError> {
        let path = path.into();
        let mut records = Vec::new();
        let mut good_len = 0_u64;
        if path.exists() {
            let f = File::open(&path).map_err(|e| FlapError::io(&path, e))?;
            let mut reader = BufReader::new(f);
            let mut line = String::new();
            loop {
                line.clear();
                let n = reader
                    .read_line(&mut line)
                    .map_err(|e| FlapError::io(&path, e))?;
                if n == 0 || !line.ends_with('\n') {
                    break;
                }
                match serde_json::from_str::<T>(line.trim_end()) {
                    Ok(r) => {
                        records.push(r);
                        good_len += n as u64;
                    }
                    Err(_) => break,
                }
            }
        }
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| FlapError::io(&path, e))?;
        // Drop a torn tail so the next append starts on a clean line.
        file.set_len(good_len)
            .map_err(|e| FlapError::io(&path, e))?;
        let mut writer = BufWriter::new(file);
        use std::io::Seek;
        writer
            .seek(std::io::SeekFrom::End(0))
            .map_err(|e| FlapError::io(&path, e))?;
        Ok(Self {
            path,
            records,
            writer,
        })
    }

    /// Records read back or appended so far, in order.
    pub fn records(&self) -> &[T] {
        &self.records
    }

    /// Appends one record and flushes it to disk.
    pub fn append(&mut self, record: T) -> Result<(), FlapError> {
        let line = serde_json::to_string(&record)?;
        writeln!(self.writer, "{line}").map_err(|e| FlapError::io(&self.path, e))?;
        self.writer
            .flush()
            .map_err(|e| FlapError::io(&self.path, e))?;
        self.records.push(record);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmpdir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("flapmech-test-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        d
    }

    #[test]
    fn journal_resumes_and_drops_torn_tail() {
        let dir = RunDir::create(tmpdir("journal")).unwrap();
        {
            let mut j = dir.journal::<(u32, f64)>("j.jsonl").unwrap();
            j.append((1, 0.5)).unwrap();
            j.append((2, 1.5)).unwrap();
        }
        // Simulate a kill in the middle of a write.
        let mut f = OpenOptions::new()
            .append(true)
            .open(dir.file("j.jsonl"))
            .unwrap();
        write!(f, "[3, 2.").unwrap();
        drop(f);
        let mut j = dir.journal::<(u32, f64)>("j.jsonl").unwrap();
        assert_eq!(j.records(), &[(1, 0.5), (2, 1.5)]);
        j.append((3, 2.5)).unwrap();
        drop(j);
        let j = dir.journal::<(u32, f64)>("j.jsonl").unwrap();
        assert_eq!(j.records(), &[(1, 0.5), (2, 1.5), (3, 2.5)]);
        let _ = fs::remove_dir_all(dir.path());
    }

    #[test]
    fn json_and_csv_round_trip() {
        #[derive(Serialize, serde::Deserialize, PartialEq, Debug)]
        struct Row {
            a: u32,
            b: f64,
        }
        let dir = RunDir::create(tmpdir("json")).unwrap();
        let rows = vec![Row { a: 1, b: 2.0 }, Row { a: 3, b: 4.5 }];
        dir.write_json("r.json", &rows).unwrap();
        let back: Vec<Row> = dir.read_json("r.json").unwrap().unwrap();
        assert_eq!(back, rows);
        dir.write_csv("r.csv", &rows).unwrap();
        let text = fs::read_to_string(dir.file("r.csv")).unwrap();
        assert_eq!(text, "a,b\n1,2.0\n3,4.5\n");
        assert!(dir.read_json::<Vec<Row>>("missing.json").unwrap().is_none());
        let _ = fs::remove_dir_all(dir.path());
    }
}
