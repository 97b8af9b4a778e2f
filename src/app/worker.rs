//! Simulations off the UI thread: each request runs on its own thread and reports back
//! over a channel; a newer request makes older results stale, so dragging a slider
//! never queues up work the user has already moved past.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread;
use std::time::Duration;

use super::run_identity::RunIdentity;
use crate::maneuver::{ManeuverError, ManeuverRun, RunSetup, simulate};
use crate::model::ship::Ship;

pub type RunResult = Result<Arc<ManeuverRun>, ManeuverError>;

struct Finished {
    identity: RunIdentity,
    generation: u64,
    result: RunResult,
}

/// The newest request of one identity and whether it is still running.
#[derive(Default, Clone, Copy)]
struct Slot {
    latest: u64,
    pending: bool,
}

pub struct Worker {
    sender: Sender<Finished>,
    receiver: Receiver<Finished>,
    slots: HashMap<RunIdentity, Slot>,
    /// Called when a result arrives (the app asks egui for a repaint).
    wake: Arc<dyn Fn() + Send + Sync>,
}

impl Worker {
    pub fn new(wake: Arc<dyn Fn() + Send + Sync>) -> Self {
        let (sender, receiver) = channel();
        Self {
            sender,
            receiver,
            slots: HashMap::new(),
            wake,
        }
    }

    /// Starts a run; any earlier run of the same identity becomes stale.
    pub fn request(&mut self, identity: RunIdentity, ship: Ship, setup: RunSetup) {
        let slot = self.slots.entry(identity).or_default();
        slot.latest += 1;
        slot.pending = true;
        let generation = slot.latest;
        let sender = self.sender.clone();
        let wake = Arc::clone(&self.wake);
        thread::spawn(move || {
            let result = simulate(&ship, &setup).map(Arc::new);
            let finished = Finished {
                identity,
                generation,
                result,
            };
            // A failed send means the app has closed: nobody is left to wake.
            if sender.send(finished).is_ok() {
                wake();
            }
        });
    }

    pub fn is_busy(&self) -> bool {
        self.slots.values().any(|s| s.pending)
    }

    /// The newest finished results, without blocking.
    pub fn poll(&mut self) -> Vec<(RunIdentity, RunResult)> {
        let mut out = Vec::new();
        while let Ok(finished) = self.receiver.try_recv() {
            self.accept(finished, &mut out);
        }
        out
    }

    /// Waits until no run is pending (for tests and the screenshot mode).
    pub fn wait(&mut self, timeout: Duration) -> Vec<(RunIdentity, RunResult)> {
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

    fn accept(&mut self, finished: Finished, out: &mut Vec<(RunIdentity, RunResult)>) {
        if let Some(slot) = self.slots.get_mut(&finished.identity)
            && finished.generation == slot.latest
        {
            slot.pending = false;
            out.push((finished.identity, finished.result));
        }
    }
}
