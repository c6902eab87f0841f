//! The world's ports.

use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::{
    EstimateBatchHeader, EstimateMsg, Progress, RobotTruth, ShardBitsHeader, TruthHeader, services,
};

use crate::channels::*;
use crate::{Ipc, Limits, Result, err, node};

/// The world's ports: one bits publisher and one wake-up notifier per shard, the truth
/// publisher, and the progress subscriber with its wake-up listener. Nothing per robot.
pub struct WorldPorts {
    _node: Node<Ipc>,
    shards: Vec<ShardOutbox>,
    truth: Publisher<Ipc, [RobotTruth], TruthHeader>,
    monitor_wake: Notifier<Ipc>,
    progress: Subscriber<Ipc, Progress, ()>,
    wake: Listener<Ipc>,
    /// Every shard's estimate batches, for the robots' actions (only when robots act).
    actions: Vec<Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>>,
}

impl WorldPorts {
    /// Creates the world's ports in run `run`.
    pub fn create(run: &str, limits: Limits) -> Result<Self> {
        let node = node(run, "world")?;
        let shards = (0..limits.shards())
            .map(|shard| ShardOutbox::create(&node, run, shard, limits))
            .collect::<Result<_>>()?;
        let truth = truth_service(&node, run, limits)?
            .publisher_builder()
            .initial_max_slice_len(limits.robots as usize)
            .backpressure_strategy(BackpressureStrategy::DiscardData)
            .create()
            .map_err(|e| err("truth publisher", e))?;
        let monitor_wake = monitor_notifier(&node, run, limits)?;
        let progress = progress_service(&node, run, limits)?
            .subscriber_builder()
            .create()
            .map_err(|e| err("progress subscriber", e))?;
        let wake = event_service(&node, &services::world_wake(run), limits.world_wake())?
            .listener_builder()
            .create()
            .map_err(|e| err("world wake listener", e))?;
        let actions = if limits.robots_act {
            (0..limits.shards())
                .map(|shard| batch_subscriber(&node, run, shard, limits))
                .collect::<Result<_>>()?
        } else {
            Vec::new()
        };
        Ok(Self {
            _node: node,
            shards,
            truth,
            monitor_wake,
            progress,
            wake,
            actions,
        })
    }

    /// Sends shard `shard` the bits of its robots for one tick; `Ok(false)` if it reached
    /// no shard process.
    pub fn send_bits(&self, shard: u32, header: ShardBitsHeader, bits: &[u8]) -> Result<bool> {
        self.shards[shard as usize].send(header, bits)
    }

    /// Wakes shard `shard` to read what it was sent.
    pub fn wake_shard(&self, shard: u32) -> Result<()> {
        self.shards[shard as usize].wake()
    }

    /// Publishes the truth of a tick to the monitor and wakes it.
    pub fn publish_truth(&self, header: TruthHeader, truth: &[RobotTruth]) -> Result<()> {
        let mut sample = self
            .truth
            .loan_slice_uninit(truth.len())
            .map_err(|e| err("loaning truth sample", e))?;
        *sample.user_header_mut() = header;
        let sample = sample.write_from_slice(truth);
        let reached = sample.send().map_err(|e| err("sending truth", e))?;
        if reached == 0 {
            return Err(format!("truth of tick {} reached no monitor", header.tick).into());
        }
        self.monitor_wake
            .notify()
            .map_err(|e| err("waking monitor", e))?;
        Ok(())
    }

    /// The newest progress the monitor published, if any arrived since the last call.
    pub fn latest_progress(&self) -> Result<Option<Progress>> {
        let mut latest = None;
        while let Some(sample) = self
            .progress
            .receive()
            .map_err(|e| err("receiving progress", e))?
        {
            latest = Some(*sample);
        }
        Ok(latest)
    }

    /// The positions publisher of the view (walk worlds with positions recorded).
    pub fn positions_out(&self, run: &str, robots: usize) -> Result<crate::PositionsOut> {
        crate::PositionsOut::create(&self._node, run, robots)
    }

    /// Calls `f` for every estimate batch waiting (robots that act: the world reads their
    /// actions from the batches their shards send the monitor).
    pub fn drain_actions(
        &self,
        f: impl FnMut(&EstimateBatchHeader, &[EstimateMsg]),
    ) -> Result<usize> {
        drain_batches_on(&self.actions, 0, f)
    }

    /// Blocks until the monitor signals progress or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}
