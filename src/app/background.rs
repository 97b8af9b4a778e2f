//! The app's one background worker: every job that would stall the window (a run, the
//! trials, a sensitivity sweep, a Monte Carlo study) goes to its own thread and reports
//! back over a channel. Jobs are keyed (the edited ship, the file values, ...); a newer
//! request of a key asks the older job to stop and makes its result stale, so dragging
//! a slider never queues up work the user has already moved past. A job sees its
//! [`Job`]: it reports its progress there and checks its cancel flag.

use std::collections::HashMap;
use std::hash::Hash;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread;
use std::time::{Duration, Instant};

use eframe::egui;
use thiserror::Error;

/// Called when a job progresses or finishes (the app asks egui for a repaint).
pub type Wake = Arc<dyn Fn() + Send + Sync>;

/// A wake that repaints `ctx`.
pub fn repaint(ctx: &egui::Context) -> Wake {
    let ctx = ctx.clone();
    Arc::new(move || ctx.request_repaint())
}

/// What a running job shares with the window: its progress and its cancel flag.
#[derive(Default)]
pub struct Job {
    done: AtomicUsize,
    total: AtomicUsize,
    cancel: AtomicBool,
    wake: Option<Wake>,
}

impl Job {
    /// Records that `done` of `total` steps are finished, and wakes the window.
    pub fn report(&self, done: usize, total: usize) {
        self.total.store(total, Ordering::Relaxed);
        self.done.store(done, Ordering::Relaxed);
        self.wake();
    }

    /// Set by Cancel, or by a newer request of the same key; a job that can stop early
    /// checks it between its steps.
    pub fn cancel_flag(&self) -> &AtomicBool {
        &self.cancel
    }

    /// (done, total) as last reported.
    pub fn progress(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }

    fn wake(&self) {
        if let Some(wake) = &self.wake {
            wake();
        }
    }
}

/// A job's thread panicked: it has no result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[error("the background worker failed")]
pub struct WorkerFailed;

struct Finished<K, T> {
    key: K,
    generation: u64,
    result: Result<T, WorkerFailed>,
}

/// The newest request of one key, and its job while that runs.
#[derive(Default)]
struct Slot {
    latest: u64,
    running: Option<Arc<Job>>,
}

pub struct Background<K, T> {
    sender: Sender<Finished<K, T>>,
    receiver: Receiver<Finished<K, T>>,
    slots: HashMap<K, Slot>,
    wake: Option<Wake>,
}

impl<K, T> Default for Background<K, T> {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            sender,
            receiver,
            slots: HashMap::new(),
            wake: None,
        }
    }
}

impl<K, T> Background<K, T>
where
    K: Eq + Hash + Copy + Send + 'static,
    T: Send + 'static,
{
    /// A worker that calls `wake` as its jobs progress and finish.
    pub fn new(wake: Wake) -> Self {
        Self {
            wake: Some(wake),
            ..Self::default()
        }
    }

    /// Wakes `wake` from now on (a view learns its window's context only when shown).
    pub fn set_wake(&mut self, wake: Wake) {
        self.wake = Some(wake);
    }

    /// Starts `work` on its own thread; an earlier job of `key` is asked to stop and
    /// its result will be dropped.
    pub fn request(&mut self, key: K, work: impl FnOnce(&Job) -> T + Send + 'static) {
        let slot = self.slots.entry(key).or_default();
        if let Some(older) = &slot.running {
            older.cancel.store(true, Ordering::Relaxed);
        }
        slot.latest += 1;
        let generation = slot.latest;
        let job = Arc::new(Job {
            wake: self.wake.clone(),
            ..Job::default()
        });
        slot.running = Some(Arc::clone(&job));
        let sender = self.sender.clone();
        thread::spawn(move || {
            // A panicking job still answers, so that its key is not busy for ever.
            let result = catch_unwind(AssertUnwindSafe(|| work(&job))).map_err(|_| WorkerFailed);
            let finished = Finished {
                key,
                generation,
                result,
            };
            // A failed send means the app has closed: nobody is left to wake.
            if sender.send(finished).is_ok() {
                job.wake();
            }
        });
    }

    /// Whether any job is running.
    pub fn is_busy(&self) -> bool {
        self.slots.values().any(|s| s.running.is_some())
    }

    /// Whether the newest job of `key` is running.
    pub fn is_running(&self, key: K) -> bool {
        self.slots.get(&key).is_some_and(|s| s.running.is_some())
    }

    /// (done, total) of the newest job of `key` while it runs.
    pub fn progress(&self, key: K) -> Option<(usize, usize)> {
        let job = self.slots.get(&key)?.running.as_ref()?;
        Some(job.progress())
    }

    /// Asks the running job of `key` to stop; it reports what it reports when
    /// cancelled.
    pub fn cancel(&self, key: K) {
        if let Some(job) = self.slots.get(&key).and_then(|s| s.running.as_ref()) {
            job.cancel.store(true, Ordering::Relaxed);
        }
    }

    /// The newest finished results, without blocking.
    pub fn poll(&mut self) -> Vec<(K, Result<T, WorkerFailed>)> {
        let mut out = Vec::new();
        while let Ok(finished) = self.receiver.try_recv() {
            self.accept(finished, &mut out);
        }
        out
    }

    /// Waits until no job runs, at most `timeout` (tests and screenshots).
    pub fn wait(&mut self, timeout: Duration) -> Vec<(K, Result<T, WorkerFailed>)> {
        let mut out = Vec::new();
        let deadline = Instant::now() + timeout;
        while self.is_busy() {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.receiver.recv_timeout(left) {
                Ok(finished) => self.accept(finished, &mut out),
                Err(_) => break,
            }
        }
        out
    }

    fn accept(&mut self, finished: Finished<K, T>, out: &mut Vec<(K, Result<T, WorkerFailed>)>) {
        if let Some(slot) = self.slots.get_mut(&finished.key)
            && finished.generation == slot.latest
        {
            slot.running = None;
            out.push((finished.key, finished.result));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A job that runs until it is cancelled, then answers `answer`.
    fn until_cancelled(answer: usize) -> impl FnOnce(&Job) -> usize + Send + 'static {
        move |job| {
            while !job.cancel_flag().load(Ordering::Relaxed) {
                thread::sleep(Duration::from_millis(1));
            }
            answer
        }
    }

    #[test]
    fn a_newer_request_cancels_the_older_and_only_its_result_arrives() {
        let mut worker: Background<u8, usize> = Background::default();
        worker.request(7, until_cancelled(1));
        worker.request(7, |_| 42);
        assert_eq!(worker.wait(Duration::from_secs(10)), vec![(7, Ok(42))]);
        assert!(!worker.is_busy());
        // The first job saw its flag and answered, too late: its answer is stale.
        thread::sleep(Duration::from_millis(50));
        assert!(worker.poll().is_empty());
    }

    #[test]
    fn cancel_reaches_the_job_and_a_panic_is_reported() {
        let mut worker: Background<u8, usize> = Background::default();
        worker.request(1, until_cancelled(5));
        assert!(worker.is_running(1));
        assert!(!worker.is_running(2));
        worker.cancel(1);
        assert_eq!(worker.wait(Duration::from_secs(10)), vec![(1, Ok(5))]);
        worker.request(2, |_| panic!("a job that fails"));
        assert_eq!(
            worker.wait(Duration::from_secs(10)),
            vec![(2, Err(WorkerFailed))]
        );
    }

    #[test]
    fn progress_shows_while_the_job_runs_and_wakes_the_window() {
        let woken = Arc::new(AtomicUsize::new(0));
        let counter = Arc::clone(&woken);
        let mut worker: Background<u8, usize> = Background::new(Arc::new(move || {
            counter.fetch_add(1, Ordering::Relaxed);
        }));
        let (tell, told) = std::sync::mpsc::channel();
        worker.request(3, move |job| {
            job.report(4, 10);
            tell.send(()).unwrap();
            until_cancelled(0)(job)
        });
        told.recv_timeout(Duration::from_secs(10)).unwrap();
        assert_eq!(worker.progress(3), Some((4, 10)));
        worker.cancel(3);
        assert_eq!(worker.wait(Duration::from_secs(10)).len(), 1);
        assert_eq!(worker.progress(3), None);
        // Once for the progress, once for the result (just after it was sent).
        for _ in 0..1000 {
            if woken.load(Ordering::Relaxed) == 2 {
                break;
            }
            thread::sleep(Duration::from_millis(1));
        }
        assert_eq!(woken.load(Ordering::Relaxed), 2);
    }
}
