//! Progress of a long run: indicatif bars on a terminal, plain lines
//! otherwise (pipes, `nohup`, CI logs), where a bar would print nothing
//! useful for minutes.
//!
//! Without a terminal every stage prints one line when it starts, one when
//! it ends, and a line with its counts and elapsed time at least every
//! [`HEARTBEAT`] while it runs, whether or not work items finish in that time.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

/// Longest silence of a stage without a terminal.
pub const HEARTBEAT: Duration = Duration::from_secs(30);

/// Where progress goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProgressMode {
    /// Nothing.
    Hidden,
    /// Bars when stderr is a terminal, lines otherwise.
    Auto,
    /// Plain lines on stderr (what `Auto` does without a terminal).
    Lines,
}

impl ProgressMode {
    /// `Auto` when `show`, else `Hidden`.
    pub fn from_flag(show: bool) -> Self {
        if show { Self::Auto } else { Self::Hidden }
    }
}

#[derive(Debug)]
struct Shared {
    name: String,
    len: AtomicU64,
    pos: AtomicU64,
    done: AtomicBool,
    wake: (Mutex<()>, Condvar),
    start: Instant,
}

/// The observer of a workflow run that shows its stages as [`ProgressMode`]
/// says: pass it to [`flapmech::workflow::Workflow::observer`].
#[derive(Debug, Clone, Copy)]
pub struct Progress(pub ProgressMode);

impl Progress {
    /// Bars or lines when `show`, else nothing (the workflow settings'
    /// `progress` flag).
    pub fn from_flag(show: bool) -> Self {
        Self(ProgressMode::from_flag(show))
    }
}

impl flapmech::observe::Observer for Progress {
    fn stage(&self, name: &str, len: u64) -> Box<dyn flapmech::observe::StageObserver> {
        Box::new(Stage::start(self.0, name, len))
    }
}

impl flapmech::observe::StageObserver for Stage {
    fn set_position(&self, pos: u64) {
        Stage::set_position(self, pos);
    }
    fn inc(&self, n: u64) {
        Stage::inc(self, n);
    }
    fn set_length(&self, len: u64) {
        Stage::set_length(self, len);
    }
    fn set_message(&self, msg: String) {
        Stage::set_message(self, msg);
    }
    fn finish(&self) {
        Stage::finish(self);
    }
}

/// One stage's progress: a count of finished work items out of a total.
/// Cheap to clone; clones report into the same stage, from any thread.
#[derive(Debug, Clone)]
pub struct Stage {
    bar: Option<ProgressBar>,
    shared: Option<Arc<Shared>>,
}

impl Stage {
    /// Starts a stage of `len` items.
    pub fn start(mode: ProgressMode, name: &str, len: u64) -> Self {
        let lines = match mode {
            ProgressMode::Hidden => return Self::hidden(),
            ProgressMode::Lines => true,
            ProgressMode::Auto => !std::io::stderr().is_terminal(),
        };
        if !lines {
            let pb = ProgressBar::new(len);
            pb.set_style(
                ProgressStyle::with_template(
                    "{prefix:>14} [{bar:30}] {pos}/{len} {msg} ({elapsed})",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            pb.set_prefix(name.to_string());
            return Self {
                bar: Some(pb),
                shared: None,
            };
        }
        let shared = Arc::new(Shared {
            name: name.to_string(),
            len: AtomicU64::new(len),
            pos: AtomicU64::new(0),
            done: AtomicBool::new(false),
            wake: (Mutex::new(()), Condvar::new()),
            start: Instant::now(),
        });
        eprintln!("[{name}] started: {len} to do");
        let s = shared.clone();
        std::thread::spawn(move || heartbeat(&s));
        Self {
            bar: None,
            shared: Some(shared),
        }
    }

    /// A stage that shows nothing.
    pub fn hidden() -> Self {
        Self {
            bar: None,
            shared: None,
        }
    }

    /// Sets the count of finished items (e.g. after a resume).
    pub fn set_position(&self, pos: u64) {
        if let Some(b) = &self.bar {
            b.set_position(pos);
        }
        if let Some(s) = &self.shared {
            s.pos.store(pos, Ordering::Relaxed);
        }
    }

    /// Changes the total.
    pub fn set_length(&self, len: u64) {
        if let Some(b) = &self.bar {
            b.set_length(len);
        }
        if let Some(s) = &self.shared {
            s.len.store(len, Ordering::Relaxed);
        }
    }

    /// One more item finished.
    pub fn inc(&self, n: u64) {
        if let Some(b) = &self.bar {
            b.inc(n);
        }
        if let Some(s) = &self.shared {
            s.pos.fetch_add(n, Ordering::Relaxed);
        }
    }

    /// A short status after the counts (bars only; lines stay terse).
    pub fn set_message(&self, msg: String) {
        if let Some(b) = &self.bar {
            b.set_message(msg);
        }
    }

    /// Ends the stage: the bar is cleared, or a closing line is printed.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
        if let Some(s) = &self.shared
            && !s.done.swap(true, Ordering::SeqCst)
        {
            s.wake.1.notify_all();
            eprintln!(
                "[{}] done: {}/{} in {:.1} s",
                s.name,
                s.pos.load(Ordering::Relaxed),
                s.len.load(Ordering::Relaxed),
                s.start.elapsed().as_secs_f64()
            );
        }
    }
}

fn heartbeat(s: &Arc<Shared>) {
    let (lock, cv) = &s.wake;
    let Ok(mut guard) = lock.lock() else { return };
    loop {
        let next = Instant::now() + HEARTBEAT;
        while !s.done.load(Ordering::SeqCst) {
            let left = next.saturating_duration_since(Instant::now());
            if left.is_zero() {
                break;
            }
            match cv.wait_timeout(guard, left) {
                Ok((g, _)) => guard = g,
                Err(_) => return,
            }
        }
        // The last handle gone (a stage dropped without `finish`, e.g. on an
        // error) also ends the heartbeat: only this thread's clone is left.
        if s.done.load(Ordering::SeqCst) || Arc::strong_count(s) == 1 {
            return;
        }
        eprintln!(
            "[{}] {}/{} after {:.0} s",
            s.name,
            s.pos.load(Ordering::Relaxed),
            s.len.load(Ordering::Relaxed),
            s.start.elapsed().as_secs_f64()
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stages_count_across_clones_and_threads() {
        let st = Stage::start(ProgressMode::Lines, "test", 8);
        std::thread::scope(|sc| {
            for _ in 0..4 {
                let c = st.clone();
                sc.spawn(move || {
                    c.inc(1);
                    c.inc(1);
                });
            }
        });
        let s = st.shared.as_ref().unwrap();
        assert_eq!(s.pos.load(Ordering::Relaxed), 8);
        st.finish();
        assert!(s.done.load(Ordering::SeqCst));
        // Finishing twice prints once and is harmless.
        st.finish();
    }

    #[test]
    fn hidden_stages_do_nothing() {
        let st = Stage::start(ProgressMode::Hidden, "x", 3);
        st.inc(1);
        st.finish();
        assert!(st.bar.is_none() && st.shared.is_none());
    }
}
