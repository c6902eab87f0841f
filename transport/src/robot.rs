//! A robot's ports.

use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::{EstimateMsg, Observation, services};

use crate::channels::*;
use crate::{Ipc, Limits, Result, err, node};

/// A robot's ports: its own collision subscriber and wake-up listener, its own estimate
/// publisher, and a notifier to wake its shard. Nothing that reaches another robot.
pub struct RobotPorts {
    _node: Node<Ipc>,
    collision_service: Channel<[Observation]>,
    collision: Subscriber<Ipc, [Observation], ()>,
    wake: Listener<Ipc>,
    estimate: Publisher<Ipc, [EstimateMsg], ()>,
    estimates_per_sample: usize,
    shard_wake: Notifier<Ipc>,
    /// This robot's index in its shard: the event id it wakes the shard with.
    index_in_shard: usize,
}

impl RobotPorts {
    /// Opens robot `robot`'s ports in run `run`.
    pub fn open(run: &str, robot: u32, limits: Limits) -> Result<Self> {
        let node = node(run, &format!("robot-{robot}"))?;
        let service = collision_service(&node, run, robot, limits)?;
        let collision = service
            .subscriber_builder()
            .buffer_size(limits.downstream_channel().buffer)
            .create()
            .map_err(|e| err("collision subscriber", e))?;
        let wake = event_service(
            &node,
            &services::robot_wake(run, robot),
            limits.single_wake(),
        )?
        .listener_builder()
        .create()
        .map_err(|e| err("robot wake listener", e))?;
        let estimate = slice_publisher(
            &estimate_service(&node, run, robot, limits)?,
            limits.estimates_per_sample(),
        )?;
        let shard_wake = shard_wake_service(&node, run, limits.shard_of(robot), limits)?
            .notifier_builder()
            .create()
            .map_err(|e| err("shard wake notifier", e))?;
        Ok(Self {
            _node: node,
            collision_service: service,
            collision,
            wake,
            estimate,
            estimates_per_sample: limits.estimates_per_sample(),
            shard_wake,
            index_in_shard: limits.robot_event_id(robot),
        })
    }

    /// Appends every unread observation to `into`, in tick order.
    pub fn receive(&self, into: &mut Vec<Observation>) -> Result<()> {
        while let Some(sample) = self
            .collision
            .receive()
            .map_err(|e| err("receiving observations", e))?
        {
            into.extend_from_slice(sample.payload());
        }
        Ok(())
    }

    /// Publishes estimates, a few per sample; `Ok(false)` if one reached no shard.
    pub fn publish(&self, estimates: &[EstimateMsg]) -> Result<bool> {
        send_in_slices(&self.estimate, estimates, self.estimates_per_sample, || {
            "estimates".to_string()
        })
    }

    /// Wakes the robot's shard to collect what it published.
    pub fn wake_shard(&self) -> Result<()> {
        self.shard_wake
            .notify_with_custom_event_id(EventId::new(self.index_in_shard))
            .map_err(|e| err("waking shard", e))?;
        Ok(())
    }

    /// Process ids of what publishes this robot's observations: its shard's process (or, on
    /// a robots' host, whatever stands in for it). Empty once that process has removed its
    /// publisher; a process that died keeps its entry until its resources are cleaned up,
    /// so the caller checks whether the process is alive.
    pub fn observation_sources(&self) -> Vec<u32> {
        use iceoryx2::service::port_factory::PortFactory;
        let mut pids = Vec::new();
        self.collision_service
            .dynamic_config()
            .list_publishers(|details| {
                if let Ok(pid) = details.node_id.pid::<Ipc>() {
                    pids.push(pid.value() as u32);
                }
                CallbackProgression::Continue
            });
        pids
    }

    /// Blocks in the OS until its shard wakes this robot or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}
