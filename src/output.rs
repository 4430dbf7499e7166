//! Run directories: JSON and CSV files written as results come, and
//! append-only JSON-lines journals that let a killed run resume.
//!
//! A run directory belongs to one run at a time and to one set of settings:
//! [`RunDir::create`] takes an exclusive lock (a second process on the same
//! directory is refused), and [`RunDir::claim`] compares the directory's
//! recorded [`Fingerprint`] with the run's, so results computed under other
//! settings are never silently reused.

use std::collections::BTreeMap;
use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::FlapError;

/// Name of the lock file inside a run directory.
pub const LOCK_FILE: &str = ".flapmech.lock";
/// Name of the fingerprint file inside a run directory.
pub const FINGERPRINT_FILE: &str = "fingerprint.json";

/// The output directory of one run, locked for this process while any clone
/// of it is alive.
#[derive(Debug, Clone)]
pub struct RunDir {
    root: PathBuf,
    fresh: bool,
    _lock: Arc<File>,
}

impl RunDir {
    /// Creates (if needed) and opens `root`, taking its lock. Fails with
    /// [`FlapError::Busy`] when another process holds it.
    pub fn create(root: impl Into<PathBuf>) -> Result<Self, FlapError> {
        let root = root.into();
        if root.as_os_str().is_empty() {
            return Err(FlapError::Usage(
                "the output directory is empty; give --out a directory name".into(),
            ));
        }
        fs::create_dir_all(&root).map_err(|e| FlapError::io(&root, e))?;
        let lock_path = root.join(LOCK_FILE);
        let mut lock = OpenOptions::new()
            .create(true)
            .truncate(false)
            .read(true)
            .write(true)
            .open(&lock_path)
            .map_err(|e| FlapError::io(&lock_path, e))?;
        // An OS lock, not the file's existence, marks ownership: it is
        // released when the process dies, so a killed run leaves no stale lock.
        match lock.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => {
                let holder = fs::read_to_string(&lock_path).unwrap_or_default();
                return Err(FlapError::Busy {
                    dir: root.display().to_string(),
                    holder: holder.trim().to_string(),
                });
            }
            Err(fs::TryLockError::Error(e)) => return Err(FlapError::io(&lock_path, e)),
        }
        lock.set_len(0).map_err(|e| FlapError::io(&lock_path, e))?;
        writeln!(lock, "pid {}", std::process::id()).map_err(|e| FlapError::io(&lock_path, e))?;
        Ok(Self {
            root,
            fresh: false,
            _lock: Arc::new(lock),
        })
    }

    /// With `true`, [`RunDir::claim`] discards the results of an earlier
    /// run instead of refusing a different fingerprint.
    #[must_use]
    pub fn fresh(mut self, fresh: bool) -> Self {
        self.fresh = fresh;
        self
    }

    /// Makes the directory hold the results of the run described by `fp`.
    ///
    /// - An empty directory (or one with only the lock) gets `fp` written.
    /// - A directory with the same fingerprint is resumed.
    /// - A different fingerprint is refused with [`FlapError::OtherRun`],
    ///   naming what differs, unless [`RunDir::fresh`] was set: then every
    ///   file of the earlier run is removed first.
    /// - A fingerprint that does not parse is refused with
    ///   [`FlapError::CorruptFingerprint`], unless [`RunDir::fresh`] was
    ///   set: then the directory is emptied as for a different one.
    /// - Files without a fingerprint (not written by this version of
    ///   flapmech) are refused in both cases, so `--fresh` never deletes
    ///   anything flapmech did not write.
    pub fn claim(&self, fp: &Fingerprint) -> Result<(), FlapError> {
        let path = self.file(FINGERPRINT_FILE);
        let others = self.entries_besides_lock()?;
        if !path.exists() {
            if !others.is_empty() {
                return Err(FlapError::Foreign {
                    dir: self.root.display().to_string(),
                    example: others[0].clone(),
                });
            }
            return self.write_json(FINGERPRINT_FILE, fp);
        }
        // A corrupt fingerprint still says flapmech wrote the directory, so
        // `--fresh` may discard it.
        match self.read_json::<Fingerprint>(FINGERPRINT_FILE) {
            Ok(old) if old.as_ref() == Some(fp) => return Ok(()),
            Ok(old) if !self.fresh => {
                return Err(FlapError::OtherRun {
                    dir: self.root.display().to_string(),
                    differences: old.unwrap_or_default().differences(fp),
                });
            }
            Err(FlapError::Checkpoint { detail, .. }) if !self.fresh => {
                return Err(FlapError::CorruptFingerprint {
                    dir: self.root.display().to_string(),
                    detail,
                });
            }
            Err(e @ FlapError::Io { .. }) => return Err(e),
            _ => {}
        }
        for name in others {
            let p = self.root.join(&name);
            let r = if p.is_dir() {
                fs::remove_dir_all(&p)
            } else {
                fs::remove_file(&p)
            };
            r.map_err(|e| FlapError::io(&p, e))?;
        }
        self.write_json(FINGERPRINT_FILE, fp)
    }

    fn entries_besides_lock(&self) -> Result<Vec<String>, FlapError> {
        let rd = fs::read_dir(&self.root).map_err(|e| FlapError::io(&self.root, e))?;
        let mut v = Vec::new();
        for e in rd {
            let e = e.map_err(|e| FlapError::io(&self.root, e))?;
            let name = e.file_name().to_string_lossy().into_owned();
            if name != LOCK_FILE {
                v.push(name);
            }
        }
        v.sort();
        Ok(v)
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

    /// Reads a JSON file written by [`RunDir::write_json`], if it exists. A
    /// file that does not parse is a [`FlapError::Checkpoint`] naming it.
    pub fn read_json<T: DeserializeOwned>(&self, name: &str) -> Result<Option<T>, FlapError> {
        let path = self.file(name);
        if !path.exists() {
            return Ok(None);
        }
        let text = fs::read_to_string(&path).map_err(|e| FlapError::io(&path, e))?;
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| FlapError::checkpoint(&path, e.to_string()))
    }

    /// Writes a text file atomically. The temporary file has a name unique
    /// to this process and write, and is removed if anything fails.
    pub fn write_text(&self, name: &str, text: &str) -> Result<(), FlapError> {
        self.write_bytes(name, text.as_bytes())
    }

    fn write_bytes(&self, name: &str, bytes: &[u8]) -> Result<(), FlapError> {
        static SEQ: AtomicU64 = AtomicU64::new(0);
        let path = self.file(name);
        let tmp = self.file(&format!(
            ".{name}.{}-{}.tmp",
            std::process::id(),
            SEQ.fetch_add(1, Ordering::Relaxed)
        ));
        let result = fs::write(&tmp, bytes)
            .map_err(|e| FlapError::io(&tmp, e))
            .and_then(|()| fs::rename(&tmp, &path).map_err(|e| FlapError::io(&path, e)));
        if result.is_err() {
            let _ = fs::remove_file(&tmp);
        }
        result
    }

    /// Writes serializable rows as CSV (header from the first row's field
    /// names), every fractional number as [`csv_float`] writes it, so no
    /// column carries round-off tails.
    pub fn write_csv<T: Serialize>(&self, name: &str, rows: &[T]) -> Result<(), FlapError> {
        let csv_err = |e: csv::Error| FlapError::Csv(e.to_string());
        let mut w = csv::Writer::from_writer(Vec::new());
        for r in rows {
            w.serialize(r).map_err(csv_err)?;
        }
        let raw = w.into_inner().map_err(|e| FlapError::Csv(e.to_string()))?;
        let mut table = Table {
            header: Vec::new(),
            rows: Vec::new(),
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(raw.as_slice());
        for (i, rec) in reader.records().enumerate() {
            let rec = rec.map_err(csv_err)?;
            if i == 0 {
                table.header = rec.iter().map(String::from).collect();
                continue;
            }
            table.rows.push(rec.iter().map(rounded_field).collect());
        }
        if table.header.is_empty() {
            // No rows, no header: an empty file, as before.
            return self.write_bytes(name, &[]);
        }
        self.write_table(name, &table)
    }

    /// Writes a [`Table`] as CSV.
    pub fn write_table(&self, name: &str, table: &Table) -> Result<(), FlapError> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&table.header)
            .map_err(|e| FlapError::Csv(e.to_string()))?;
        for r in &table.rows {
            w.write_record(r)
                .map_err(|e| FlapError::Csv(e.to_string()))?;
        }
        let bytes = w.into_inner().map_err(|e| FlapError::Csv(e.to_string()))?;
        self.write_bytes(name, &bytes)
    }

    /// Opens (or creates) an append-only journal of JSON lines.
    pub fn journal<T: Serialize + DeserializeOwned>(
        &self,
        name: &str,
    ) -> Result<Journal<T>, FlapError> {
        Journal::open(self.file(name))
    }
}

/// What determines a run's results, recorded in `fingerprint.json`: named
/// JSON values (settings, model, design space, crate version).
#[derive(Debug, Clone, Default, PartialEq, Serialize, serde::Deserialize)]
pub struct Fingerprint {
    /// The recorded values by name.
    pub entries: BTreeMap<String, serde_json::Value>,
}

impl Fingerprint {
    /// An empty fingerprint.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds (or replaces) one named value.
    #[must_use]
    pub fn with(mut self, name: &str, value: impl Serialize) -> Self {
        let v = serde_json::to_value(value).unwrap_or(serde_json::Value::Null);
        self.entries.insert(name.to_string(), v);
        self
    }

    /// Human-readable list of what differs from `other`, one item per
    /// differing leaf (`config.pareto_evaluations: 120 → 3000`), at most 12.
    pub fn differences(&self, other: &Fingerprint) -> Vec<String> {
        let mut out = Vec::new();
        let null = serde_json::Value::Null;
        let keys: std::collections::BTreeSet<&String> =
            self.entries.keys().chain(other.entries.keys()).collect();
        for k in keys {
            let a = self.entries.get(k).unwrap_or(&null);
            let b = other.entries.get(k).unwrap_or(&null);
            diff_values(k, a, b, &mut out);
        }
        if out.len() > 12 {
            let more = out.len() - 12;
            out.truncate(12);
            out.push(format!("… and {more} more"));
        }
        out
    }
}

fn short(v: &serde_json::Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 60 {
        let head: String = s.chars().take(57).collect();
        format!("{head}…")
    } else {
        s
    }
}

fn diff_values(path: &str, a: &serde_json::Value, b: &serde_json::Value, out: &mut Vec<String>) {
    use serde_json::Value;
    if a == b {
        return;
    }
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            for k in keys {
                diff_values(
                    &format!("{path}.{k}"),
                    x.get(k).unwrap_or(&Value::Null),
                    y.get(k).unwrap_or(&Value::Null),
                    out,
                );
            }
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() && x.len() <= 8 => {
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                diff_values(&format!("{path}[{i}]"), p, q, out);
            }
        }
        _ => out.push(format!(
            "{path}: {} (this directory) → {} (this run)",
            short(a),
            short(b)
        )),
    }
}

/// A CSV table built row by row: a header and rows of already formatted
/// fields (see [`csv_float`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

/// A serialized CSV field with a fractional number rewritten by
/// [`csv_float`]; integers and text as they are.
fn rounded_field(field: &str) -> String {
    let fractional = field.contains(['.', 'e', 'E']);
    match field.parse::<f64>() {
        Ok(v) if fractional => csv_float(v),
        _ => field.to_string(),
    }
}

/// Formats a float for CSV: rounded to 15 significant digits (the precision
/// every decimal survives through f64 and back), then printed in the
/// shortest form that reads back as that rounded value. This drops
/// arithmetic noise such as `7.000000000000001`; the JSON files keep the
/// exact values. Non-finite values are written `NaN`, `inf`, `-inf`.
pub fn csv_float(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let rounded: f64 = format!("{v:.14e}").parse().unwrap_or(v);
    format!("{rounded}")
}

/// An append-only file of one JSON record per line. Records are flushed as
/// they are written; on reopening, every complete line is read back and a
/// torn last line (from a kill mid-write) is dropped. A complete line that
/// does not parse is not a kill artefact: opening fails with
/// [`FlapError::Checkpoint`] naming the file and the line.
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
            let mut number = 0_usize;
            loop {
                line.clear();
                let n = reader
                    .read_line(&mut line)
                    .map_err(|e| FlapError::io(&path, e))?;
                number += 1;
                if n == 0 || !line.ends_with('\n') {
                    break;
                }
                match serde_json::from_str::<T>(line.trim_end()) {
                    Ok(r) => {
                        records.push(r);
                        good_len += n as u64;
                    }
                    Err(e) => {
                        return Err(FlapError::checkpoint(
                            &path,
                            format!("line {number} is not a valid record ({e})"),
                        ));
                    }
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
    fn a_corrupt_fingerprint_is_refused_with_a_way_out_and_fresh_clears_it() {
        let root = tmpdir("corrupt-fp");
        let fp = Fingerprint::new().with("config", 1);
        {
            let dir = RunDir::create(&root).unwrap();
            dir.claim(&fp).unwrap();
            dir.write_json("baseline.json", &3).unwrap();
        }
        fs::write(root.join(FINGERPRINT_FILE), "{\"config\": ").unwrap();
        let dir = RunDir::create(&root).unwrap();
        match dir.claim(&fp) {
            Err(e @ FlapError::CorruptFingerprint { .. }) => {
                assert!(e.to_string().contains("--fresh"), "{e}");
            }
            other => panic!("{other:?}"),
        }
        // The other run's files are still there; --fresh discards them.
        assert!(root.join("baseline.json").exists());
        drop(dir);
        let dir = RunDir::create(&root).unwrap().fresh(true);
        dir.claim(&fp).unwrap();
        assert!(!root.join("baseline.json").exists());
        assert_eq!(
            dir.read_json::<Fingerprint>(FINGERPRINT_FILE).unwrap(),
            Some(fp.clone())
        );
        // And the directory resumes normally from then on.
        drop(dir);
        RunDir::create(&root).unwrap().claim(&fp).unwrap();
        let _ = fs::remove_dir_all(&root);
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
    fn a_garbage_line_inside_a_journal_is_reported_with_its_number() {
        let dir = RunDir::create(tmpdir("garbage")).unwrap();
        fs::write(dir.file("j.jsonl"), "[1,0.5]\nnot json\n[2,1.5]\n").unwrap();
        let err = dir.journal::<(u32, f64)>("j.jsonl").unwrap_err();
        let msg = err.to_string();
        assert!(matches!(err, FlapError::Checkpoint { .. }), "{msg}");
        assert!(msg.contains("j.jsonl") && msg.contains("line 2"), "{msg}");
        assert!(msg.contains("--fresh"), "{msg}");
        // Nothing was truncated: the user can still repair the file.
        let text = fs::read_to_string(dir.file("j.jsonl")).unwrap();
        assert!(text.ends_with("[2,1.5]\n"));
        let _ = fs::remove_dir_all(dir.path());
    }

    #[test]
    fn a_truncated_checkpoint_names_the_file_and_the_remedy() {
        let dir = RunDir::create(tmpdir("trunc")).unwrap();
        fs::write(dir.file("state.json"), "{\"a\": [1, 2").unwrap();
        let err = dir
            .read_json::<serde_json::Value>("state.json")
            .unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("state.json") && msg.contains("--fresh"),
            "{msg}"
        );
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
        let rows = vec![Row { a: 1, b: 2.0 }, Row { a: 3, b: 0.1 + 0.2 }];
        dir.write_json("r.json", &rows).unwrap();
        let back: Vec<Row> = dir.read_json("r.json").unwrap().unwrap();
        assert_eq!(back, rows);
        dir.write_csv("r.csv", &rows).unwrap();
        let text = fs::read_to_string(dir.file("r.csv")).unwrap();
        // Fractional values as `csv_float` writes them: no round-off tail.
        assert_eq!(text, "a,b\n1,2\n3,0.3\n");
        assert!(dir.read_json::<Vec<Row>>("missing.json").unwrap().is_none());
        // No temporary file is left behind.
        let leftovers: Vec<_> = fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty());
        let _ = fs::remove_dir_all(dir.path());
    }

    #[test]
    fn a_failed_write_removes_its_temporary_file() {
        let dir = RunDir::create(tmpdir("tmpfail")).unwrap();
        // The target is a directory, so the rename fails after the write.
        fs::create_dir_all(dir.file("taken/inner")).unwrap();
        assert!(dir.write_text("taken", "x").is_err());
        let names: Vec<String> = fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
        let _ = fs::remove_dir_all(dir.path());
    }

    #[test]
    fn a_second_holder_of_the_directory_is_refused() {
        let path = tmpdir("lock");
        let first = RunDir::create(&path).unwrap();
        // The OS lock is per open file description, so a second open in the
        // same process conflicts exactly as a second process would.
        let err = RunDir::create(&path).unwrap_err();
        assert!(matches!(err, FlapError::Busy { .. }), "{err}");
        assert!(err.to_string().contains("another flapmech run"), "{err}");
        drop(first);
        let again = RunDir::create(&path).unwrap();
        drop(again);
        let _ = fs::remove_dir_all(&path);
    }

    #[test]
    fn fingerprints_refuse_other_settings_and_fresh_discards_them() {
        let path = tmpdir("fp");
        let a = Fingerprint::new().with("config", serde_json::json!({"n": 120, "m": 1}));
        let b = Fingerprint::new().with("config", serde_json::json!({"n": 3000, "m": 1}));
        {
            let dir = RunDir::create(&path).unwrap();
            dir.claim(&a).unwrap();
            dir.write_text("result.txt", "quick").unwrap();
            // Same settings: resume.
            dir.claim(&a).unwrap();
            let err = dir.claim(&b).unwrap_err();
            let msg = err.to_string();
            assert!(matches!(err, FlapError::OtherRun { .. }), "{msg}");
            assert!(
                msg.contains("config.n: 120 (this directory) → 3000"),
                "{msg}"
            );
            assert!(msg.contains("--fresh") && msg.contains("--out"), "{msg}");
            assert!(dir.file("result.txt").exists());
        }
        let dir = RunDir::create(&path).unwrap().fresh(true);
        dir.claim(&b).unwrap();
        assert!(!dir.file("result.txt").exists());
        let back: Fingerprint = dir.read_json(FINGERPRINT_FILE).unwrap().unwrap();
        assert_eq!(back, b);
        drop(dir);
        let _ = fs::remove_dir_all(&path);
    }

    #[test]
    fn files_without_a_fingerprint_are_never_deleted() {
        let path = tmpdir("foreign");
        fs::create_dir_all(&path).unwrap();
        fs::write(path.join("thesis.tex"), "precious").unwrap();
        let dir = RunDir::create(&path).unwrap().fresh(true);
        let err = dir.claim(&Fingerprint::new().with("x", 1)).unwrap_err();
        assert!(matches!(err, FlapError::Foreign { .. }), "{err}");
        assert!(path.join("thesis.tex").exists());
        drop(dir);
        let _ = fs::remove_dir_all(&path);
    }

    #[test]
    fn an_empty_output_path_is_refused() {
        assert!(matches!(RunDir::create(""), Err(FlapError::Usage(_))));
    }

    #[test]
    fn csv_floats_drop_round_off_noise() {
        assert_eq!(csv_float(7.000000000000001), "7");
        assert_eq!(csv_float(0.1 + 0.2), "0.3");
        assert_eq!(csv_float(2.5), "2.5");
        assert_eq!(csv_float(-1.234_567_890_123e-7), "-0.0000001234567890123");
        assert_eq!(csv_float(f64::NAN), "NaN");
        // 15 significant digits survive.
        let v = 1.234_567_890_123_45;
        assert_eq!(csv_float(v).parse::<f64>().unwrap(), v);
    }
}
