//! The standard trials off the UI thread, as [`super::worker`] runs single maneuvers:
//! each request runs on its own thread (the trials themselves spread over rayon's
//! pool), and a newer request of the same identity makes older results stale, so
//! dragging a slider never queues up trials the user has already moved past.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread;
use std::time::Duration;

use eframe::egui;

use super::run_identity::RunIdentity;
use crate::condition::Condition;
use crate::model::ship::Ship;
use crate::trials::{TrialsError, TrialsReport, run_trials};

pub type TrialsResult = Result<Arc<TrialsReport>, Arc<TrialsError>>;

struct Finished {
    identity: RunIdentity,
    generation: u64,
    result: TrialsResult,
}

#[derive(Default, Clone, Copy)]
struct Slot {
    latest: u64,
    pending: bool,
}

pub struct TrialsWorker {
    sender: Sender<Finished>,
    receiver: Receiver<Finished>,
    slots: HashMap<RunIdentity, Slot>,
}

impl Default for TrialsWorker {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            sender,
            receiver,
            slots: HashMap::new(),
        }
    }
}

impl TrialsWorker {
    /// Starts the trials of `ship`; any earlier request of `identity` becomes stale.
    /// `wake` is asked for a repaint when the result arrives.
    pub fn request(
        &mut self,
        identity: RunIdentity,
        ship: Ship,
        condition: Condition,
        speed_m_s: f64,
        wake: Option<egui::Context>,
    ) {
        let slot = self.slots.entry(identity).or_default();
        slot.latest += 1;
        slot.pending = true;
        let generation = slot.latest;
        let sender = self.sender.clone();
        thread::spawn(move || {
            let result = run_trials(&ship, condition, speed_m_s)
                .map(Arc::new)
                .map_err(Arc::new);
            let finished = Finished {
                identity,
                generation,
                result,
            };
            // A failed send means the app has closed: nobody is left to wake.
            if sender.send(finished).is_ok()
                && let Some(ctx) = wake
            {
                ctx.request_repaint();
            }
        });
    }

    pub fn is_busy(&self) -> bool {
        self.slots.values().any(|s| s.pending)
    }

    /// The newest finished results, without blocking.
    pub fn poll(&mut self) -> Vec<(RunIdentity, TrialsResult)> {
        let mut out = Vec::new();
        while let Ok(finished) = self.receiver.try_recv() {
            self.accept(finished, &mut out);
        }
        out
    }

    /// Waits until no request is pending (for tests).
    pub fn wait(&mut self, timeout: Duration) -> Vec<(RunIdentity, TrialsResult)> {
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

    fn accept(&mut self, finished: Finished, out: &mut Vec<(RunIdentity, TrialsResult)>) {
        if let Some(slot) = self.slots.get_mut(&finished.identity)
            && finished.generation == slot.latest
        {
            slot.pending = false;
            out.push((finished.identity, finished.result));
        }
    }
}
