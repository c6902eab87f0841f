//! The monitor's ports.

use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::{EstimateBatchHeader, EstimateMsg, Progress, RobotTruth, TruthHeader, services};

use crate::channels::*;
use crate::{Ipc, Limits, Result, err, node};

/// The monitor's ports: one estimate-batch subscriber per shard, the truth subscriber,
/// its wake-up listener, and the progress publisher with the notifier that wakes the world.
pub struct MonitorPorts {
    _node: Node<Ipc>,
    batches: Vec<Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>>,
    truth: Subscriber<Ipc, [RobotTruth], TruthHeader>,
    wake: Listener<Ipc>,
    progress: Publisher<Ipc, Progress, ()>,
    world_wake: Notifier<Ipc>,
}

impl MonitorPorts {
    /// Creates the monitor's ports in run `run`.
    pub fn create(run: &str, limits: Limits) -> Result<Self> {
        let node = node(run, "monitor")?;
        let mut batches = Vec::new();
        for shard in 0..limits.shards() {
            batches.push(batch_subscriber(&node, run, shard, limits)?);
        }
        let truth = truth_service(&node, run, limits)?
            .subscriber_builder()
            .buffer_size(limits.upstream_channel().buffer)
            .create()
            .map_err(|e| err("truth subscriber", e))?;
        let wake = monitor_listener(&node, run, limits)?;
        let progress = progress_service(&node, run, limits)?
            .publisher_builder()
            .create()
            .map_err(|e| err("progress publisher", e))?;
        let world_wake = event_service(&node, &services::world_wake(run), limits.world_wake())?
            .notifier_builder()
            .create()
            .map_err(|e| err("world wake notifier", e))?;
        Ok(Self {
            _node: node,
            batches,
            truth,
            wake,
            progress,
            world_wake,
        })
    }

    /// Calls `f` for every batch of estimates waiting from any shard.
    pub fn drain_batches(
        &self,
        f: impl FnMut(&EstimateBatchHeader, &[EstimateMsg]),
    ) -> Result<usize> {
        drain_batches_on(&self.batches, 0, f)
    }

    /// Calls `f` for every truth sample waiting.
    pub fn drain_truth(&self, mut f: impl FnMut(&TruthHeader, &[RobotTruth])) -> Result<usize> {
        let mut count = 0;
        while let Some(sample) = self
            .truth
            .receive()
            .map_err(|e| err("receiving truth", e))?
        {
            f(sample.user_header(), sample.payload());
            count += 1;
        }
        Ok(count)
    }

    /// Publishes progress to the world and wakes it.
    pub fn publish_progress(&self, progress: Progress) -> Result<()> {
        self.progress
            .send_copy(progress)
            .map_err(|e| err("sending progress", e))?;
        self.world_wake
            .notify()
            .map_err(|e| err("waking world", e))?;
        Ok(())
    }

    /// The positions subscriber of the view.
    pub fn positions_in(&self, run: &str) -> Result<crate::PositionsIn> {
        crate::PositionsIn::create(&self._node, run)
    }

    /// The live-frame publisher, for up to `observers` observers.
    pub fn live_out(&self, run: &str, observers: usize) -> Result<crate::LiveOut> {
        crate::LiveOut::create(&self._node, run, observers)
    }

    /// Blocks until a shard or the world signals new input, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}
