//! What a running workflow tells the outside: each stage's start, its count
//! of finished work items, its end, and notes worth a reader's attention.
//!
//! The library draws nothing. A program passes an [`Observer`] to
//! [`crate::workflow::Workflow::observer`]; the application crate
//! (`flapmech-app`) renders the events as progress bars on a terminal or as
//! plain lines in a log. Without one the run is silent ([`Silent`]) except
//! for [`Observer::note`], whose default prints to stderr so that a
//! left-out design is never lost without a word.
//!
//! ```
//! use std::sync::atomic::{AtomicU64, Ordering};
//! use flapmech::observe::{Observer, Stage, StageObserver};
//!
//! /// Counts every finished item of every stage.
//! #[derive(Default)]
//! struct Count(std::sync::Arc<AtomicU64>);
//! struct CountStage(std::sync::Arc<AtomicU64>);
//! impl StageObserver for CountStage {
//!     fn inc(&self, n: u64) {
//!         self.0.fetch_add(n, Ordering::Relaxed);
//!     }
//! }
//! impl Observer for Count {
//!     fn stage(&self, _name: &str, _len: u64) -> Box<dyn StageObserver> {
//!         Box::new(CountStage(self.0.clone()))
//!     }
//! }
//!
//! let count = Count::default();
//! let st = Stage::start(&count, "demo", 3);
//! st.inc(2);
//! st.finish();
//! assert_eq!(count.0.load(Ordering::Relaxed), 2);
//! ```

use std::sync::Arc;

/// Receives a workflow's events. Implementations must be cheap: the counts
/// arrive from the search's worker threads.
pub trait Observer: Send + Sync {
    /// A stage named `name` with `len` work items starts; the returned
    /// handle receives its counts until [`StageObserver::finish`].
    fn stage(&self, name: &str, len: u64) -> Box<dyn StageObserver>;

    /// Something the reader should know that is not an error (a front
    /// design left out, a study made at full fidelity). Prints to stderr
    /// unless overridden.
    fn note(&self, text: &str) {
        eprintln!("{text}");
    }
}

/// One stage's counts, from any thread. Every method does nothing unless
/// overridden.
pub trait StageObserver: Send + Sync {
    /// The count of finished items (e.g. after a resume).
    fn set_position(&self, _pos: u64) {}
    /// `n` more items finished.
    fn inc(&self, _n: u64) {}
    /// The total changed.
    fn set_length(&self, _len: u64) {}
    /// A short status (e.g. the front's size).
    fn set_message(&self, _msg: String) {}
    /// The stage ended; called once.
    fn finish(&self) {}
}

/// An observer that shows nothing (notes still go to stderr).
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

struct Nothing;
impl StageObserver for Nothing {}

impl Observer for Silent {
    fn stage(&self, _name: &str, _len: u64) -> Box<dyn StageObserver> {
        Box::new(Nothing)
    }
}

/// A stage's handle as the workflow holds it: cheap to clone, every clone
/// reporting into the same stage, [`Stage::finish`] passed on once.
#[derive(Clone)]
pub struct Stage {
    inner: Arc<Inner>,
}

struct Inner {
    observer: Box<dyn StageObserver>,
    finished: std::sync::atomic::AtomicBool,
}

impl std::fmt::Debug for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Stage").finish_non_exhaustive()
    }
}

impl Stage {
    /// Starts stage `name` of `len` items on `observer`.
    pub fn start(observer: &dyn Observer, name: &str, len: u64) -> Self {
        Self::wrap(observer.stage(name, len))
    }

    /// A stage that reports nowhere.
    pub fn hidden() -> Self {
        Self::wrap(Box::new(Nothing))
    }

    fn wrap(observer: Box<dyn StageObserver>) -> Self {
        Self {
            inner: Arc::new(Inner {
                observer,
                finished: std::sync::atomic::AtomicBool::new(false),
            }),
        }
    }

    /// Sets the count of finished items.
    pub fn set_position(&self, pos: u64) {
        self.inner.observer.set_position(pos);
    }

    /// `n` more items finished.
    pub fn inc(&self, n: u64) {
        self.inner.observer.inc(n);
    }

    /// Changes the total.
    pub fn set_length(&self, len: u64) {
        self.inner.observer.set_length(len);
    }

    /// A short status after the counts.
    pub fn set_message(&self, msg: String) {
        self.inner.observer.set_message(msg);
    }

    /// Ends the stage; a second call (from any clone) does nothing.
    pub fn finish(&self) {
        use std::sync::atomic::Ordering;
        if !self.inner.finished.swap(true, Ordering::SeqCst) {
            self.inner.observer.finish();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[derive(Default)]
    struct Log(Arc<Mutex<Vec<String>>>);
    struct LogStage(Arc<Mutex<Vec<String>>>, String);
    impl StageObserver for LogStage {
        fn inc(&self, n: u64) {
            self.0.lock().unwrap().push(format!("{} +{n}", self.1));
        }
        fn finish(&self) {
            self.0.lock().unwrap().push(format!("{} done", self.1));
        }
    }
    impl Observer for Log {
        fn stage(&self, name: &str, len: u64) -> Box<dyn StageObserver> {
            self.0.lock().unwrap().push(format!("{name} of {len}"));
            Box::new(LogStage(self.0.clone(), name.to_string()))
        }
    }

    #[test]
    fn clones_report_into_one_stage_and_finish_once() {
        let log = Log::default();
        let st = Stage::start(&log, "s", 4);
        std::thread::scope(|sc| {
            for _ in 0..4 {
                let c = st.clone();
                sc.spawn(move || c.inc(1));
            }
        });
        st.finish();
        st.clone().finish();
        let l = log.0.lock().unwrap();
        assert_eq!(l[0], "s of 4");
        assert_eq!(l.iter().filter(|e| *e == "s +1").count(), 4);
        assert_eq!(l.iter().filter(|e| *e == "s done").count(), 1);
        assert_eq!(l.len(), 6);
    }
}
