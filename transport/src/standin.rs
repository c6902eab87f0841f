//! What a zenoh gateway holds to stand in for processes on the other host: for remote
//! shards on the run's host, for the world and the monitor on a robots' host.

use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::{EstimateBatchHeader, EstimateMsg, ShardBitsHeader};

use crate::channels::*;
use crate::{Ipc, Limits, Result, node};

/// What a gateway on the run's own host holds for shard `k` whose robots live on another
/// host, facing the world: shard `k`'s bits subscriber and wake-up listener. With
/// [`StandInBatches`] the gateway takes shard `k`'s place, so world and monitor need not
/// know the shard is remote.
pub struct StandInBits {
    _node: Node<Ipc>,
    shard: u32,
    bits: Subscriber<Ipc, [u8], ShardBitsHeader>,
    wake: Listener<Ipc>,
}

impl StandInBits {
    /// Stands in for shard `shard` toward the world of run `run`.
    pub fn create(run: &str, shard: u32, limits: Limits) -> Result<Self> {
        let node = node(run, &format!("gateway-bits-{shard}"))?;
        let (_, bits, wake) = shard_inbox(&node, run, shard, limits)?;
        Ok(Self {
            _node: node,
            shard,
            bits,
            wake,
        })
    }

    /// The shard it stands in for.
    pub fn shard(&self) -> u32 {
        self.shard
    }

    /// Blocks until the world sends, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }

    /// Calls `f` for every tick of bits waiting from the world.
    pub fn drain_bits(&self, f: impl FnMut(&ShardBitsHeader, &[u8])) -> Result<usize> {
        drain_bits_on(&self.bits, f)
    }
}

/// The estimate side of the stand-in for remote shards: their batch publishers toward the
/// monitor, and the monitor's wake-up notifier.
pub struct StandInBatches {
    _node: Node<Ipc>,
    shards: Vec<u32>,
    batches: Vec<Publisher<Ipc, [EstimateMsg], EstimateBatchHeader>>,
    monitor_wake: Notifier<Ipc>,
}

impl StandInBatches {
    /// Stands in for `shards` (of every robots' host) toward the monitor of run `run`.
    pub fn create(run: &str, shards: &[u32], limits: Limits) -> Result<Self> {
        let node = node(run, "gateway-batches")?;
        let mut batches = Vec::new();
        for shard in shards {
            batches.push(batch_publisher(&node, run, *shard, limits)?);
        }
        let monitor_wake = monitor_notifier(&node, run, limits)?;
        Ok(Self {
            _node: node,
            shards: shards.to_vec(),
            batches,
            monitor_wake,
        })
    }

    /// Publishes shard `header.shard`'s batch to the monitor and wakes it.
    pub fn publish(&self, header: EstimateBatchHeader, batch: &[EstimateMsg]) -> Result<()> {
        let publisher = self
            .shards
            .iter()
            .position(|k| *k == header.shard)
            .map(|i| &self.batches[i])
            .ok_or_else(|| format!("a batch of shard {}, which is not remote", header.shard))?;
        publish_batch_on(publisher, &self.monitor_wake, header, batch)
    }
}

/// What a gateway on a robots' host holds facing its local shards, in the host's own
/// namespace: it stands in for the world, with each shard's bits publisher and wake-up
/// notifier.
pub struct HostBits {
    _node: Node<Ipc>,
    first_shard: u32,
    shards: Vec<ShardOutbox>,
}

impl HostBits {
    /// Stands in for the world toward the local `shards` of this host's namespace `run`.
    pub fn create(run: &str, shards: std::ops::Range<u32>, limits: Limits) -> Result<Self> {
        let node = node(run, "gateway-world")?;
        let outboxes = shards
            .clone()
            .map(|shard| ShardOutbox::create(&node, run, shard, limits))
            .collect::<Result<_>>()?;
        Ok(Self {
            _node: node,
            first_shard: shards.start,
            shards: outboxes,
        })
    }

    /// Hands local shard `header`'s shard the bits of one tick and wakes it; `Ok(false)`
    /// if no shard process received them.
    pub fn send(&self, shard: u32, header: ShardBitsHeader, bits: &[u8]) -> Result<bool> {
        let outbox = of_shard(&self.shards, self.first_shard, shard)
            .ok_or_else(|| format!("bits of shard {shard}, which is not on this host"))?;
        let reached = outbox.send(header, bits)?;
        outbox.wake()?;
        Ok(reached)
    }
}

/// The estimate side on a robots' host: the local shards' batch subscribers and the
/// wake-up listener they notify (the gateway stands in for the monitor).
pub struct HostBatches {
    _node: Node<Ipc>,
    first_shard: u32,
    batches: Vec<Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>>,
    wake: Listener<Ipc>,
}

impl HostBatches {
    /// Stands in for the monitor toward the local `shards` of this host's namespace `run`.
    pub fn create(run: &str, shards: std::ops::Range<u32>, limits: Limits) -> Result<Self> {
        let node = node(run, "gateway-monitor")?;
        let mut batches = Vec::new();
        for shard in shards.clone() {
            batches.push(batch_subscriber(&node, run, shard, limits)?);
        }
        let wake = monitor_listener(&node, run, limits)?;
        Ok(Self {
            _node: node,
            first_shard: shards.start,
            batches,
            wake,
        })
    }

    /// Blocks until a local shard publishes, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }

    /// Calls `f` for every batch waiting from any local shard, shard by shard in order.
    pub fn drain(&self, f: impl FnMut(&EstimateBatchHeader, &[EstimateMsg])) -> Result<usize> {
        drain_batches_on(&self.batches, self.first_shard, f)
    }
}
