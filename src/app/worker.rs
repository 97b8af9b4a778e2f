//! Simulations off the UI thread: each request runs on its own thread and reports back
//! over a channel; a newer request makes older results stale, so dragging a slider
//! never queues up work the user has already moved past.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread;
use std::time::Duration;

use crate::maneuver::{ManeuverRun, RunSetup, simulate};
use crate::model::ship::Ship;

/// Which of the two runs a result belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunRole {
    /// The edited coefficients.
    Current,
    /// The ship file's unmodified values, drawn as a ghost.
    Ghost,
}

pub type RunResult = Result<Arc<ManeuverRun>, String>;

struct Finished {
    role: RunRole,
    generation: u64,
    result: RunResult,
}

pub struct Worker {
    sender: Sender<Finished>,
    receiver: Receiver<Finished>,
    latest: [u64; 2],
    pending: [bool; 2],
    /// Called when a result arrives (the app asks egui for a repaint).
    wake: Arc<dyn Fn() + Send + Sync>,
}

fn index(role: RunRole) -> usize {
    match role {
        RunRole::Current => 0,
        RunRole::Ghost => 1,
    }
}

impl Worker {
    pub fn new(wake: Arc<dyn Fn() + Send + Sync>) -> Self {
        let (sender, receiver) = channel();
        Self {
            sender,
            receiver,
            latest: [0; 2],
            pending: [false; 2],
            wake,
        }
    }

    /// Starts a run; any earlier run of the same role becomes stale.
    pub fn request(&mut self, role: RunRole, ship: Ship, setup: RunSetup) {
        let i = index(role);
        self.latest[i] += 1;
        self.pending[i] = true;
        let generation = self.latest[i];
        let sender = self.sender.clone();
        let wake = Arc::clone(&self.wake);
        thread::spawn(move || {
            let result = simulate(&ship, &setup)
                .map(Arc::new)
                .map_err(|e| e.to_string());
            // The app may have closed; then nobody needs the result.
            let _ = sender.send(Finished {
                role,
                generation,
                result,
            });
            wake();
        });
    }

    pub fn is_busy(&self) -> bool {
        self.pending.iter().any(|p| *p)
    }

    /// The newest finished results, without blocking.
    pub fn poll(&mut self) -> Vec<(RunRole, RunResult)> {
        let mut out = Vec::new();
        while let Ok(finished) = self.receiver.try_recv() {
            self.accept(finished, &mut out);
        }
        out
    }

    /// Waits until no run is pending (for tests and the screenshot mode).
    pub fn wait(&mut self, timeout: Duration) -> Vec<(RunRole, RunResult)> {
        let mut out = Vec::new();
        let deadline = std::time::Instant::now() + timeout;
        while self.is_busy() {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            match self.receiver.recv_timeout(left) {
                Ok(finished) => self.accept(finished, &mut out),
                Err(_) => break,
            }
        }
        out
    }

    fn accept(&mut self, finished: Finished, out: &mut Vec<(RunRole, RunResult)>) {
        let i = index(finished.role);
        if finished.generation == self.latest[i] {
            self.pending[i] = false;
            out.push((finished.role, finished.result));
        }
    }
}
