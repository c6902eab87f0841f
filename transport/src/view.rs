//! The view's services: walk positions from the world to the monitor, and the live frames
//! the monitor publishes for any observer. Neither is ever opened by a robot.

use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::settings::ChannelSettings;
use swarm_wire::{LiveFrame, PositionsHeader, RobotPosition, services};

use crate::channels::{Channel, with_settings};
use crate::{Ipc, Result, err, service_name};

/// Positions samples a subscriber keeps; a monitor that falls behind loses the oldest
/// (the world never waits for the view).
const POSITIONS_BUFFER: usize = 8;

/// Live frames an observer keeps; the oldest go first, and a late observer gets the
/// newest one.
const LIVE_BUFFER: usize = 16;

fn positions_service(
    node: &Node<Ipc>,
    run: &str,
) -> Result<Channel<[RobotPosition], PositionsHeader>> {
    with_settings(
        node.service_builder(&service_name(&services::positions(run))?)
            .publish_subscribe::<[RobotPosition]>()
            .user_header::<PositionsHeader>(),
        ChannelSettings {
            max_publishers: 1,
            max_subscribers: 1,
            max_nodes: 2,
            history: 0,
            buffer: POSITIONS_BUFFER,
            overwrite_oldest: true,
        },
    )
    .open_or_create()
    .map_err(|e| err("positions service", e))
}

/// The world's end of the positions service.
pub struct PositionsOut(Publisher<Ipc, [RobotPosition], PositionsHeader>);

impl PositionsOut {
    /// Creates it on `node` for `robots` robots.
    pub(crate) fn create(node: &Node<Ipc>, run: &str, robots: usize) -> Result<Self> {
        positions_service(node, run)?
            .publisher_builder()
            .initial_max_slice_len(robots)
            .backpressure_strategy(BackpressureStrategy::DiscardData)
            .create()
            .map(Self)
            .map_err(|e| err("positions publisher", e))
    }

    /// Publishes every robot's position at `tick`.
    pub fn send(&self, tick: u32, positions: &[RobotPosition]) -> Result<()> {
        let mut sample = self
            .0
            .loan_slice_uninit(positions.len())
            .map_err(|e| err("loaning positions", e))?;
        *sample.user_header_mut() = PositionsHeader { tick, _reserved: 0 };
        sample
            .write_from_slice(positions)
            .send()
            .map_err(|e| err("sending positions", e))?;
        Ok(())
    }
}

/// The monitor's end of the positions service.
pub struct PositionsIn(Subscriber<Ipc, [RobotPosition], PositionsHeader>);

impl PositionsIn {
    pub(crate) fn create(node: &Node<Ipc>, run: &str) -> Result<Self> {
        positions_service(node, run)?
            .subscriber_builder()
            .buffer_size(POSITIONS_BUFFER)
            .create()
            .map(Self)
            .map_err(|e| err("positions subscriber", e))
    }

    /// Calls `f` for every positions sample waiting.
    pub fn drain(&self, mut f: impl FnMut(u32, &[RobotPosition])) -> Result<()> {
        while let Some(sample) = self
            .0
            .receive()
            .map_err(|e| err("receiving positions", e))?
        {
            f(sample.user_header().tick, sample.payload());
        }
        Ok(())
    }
}

/// The monitor's live-frame publisher.
pub struct LiveOut(Publisher<Ipc, LiveFrame, ()>);

impl LiveOut {
    pub(crate) fn create(node: &Node<Ipc>, run: &str, observers: usize) -> Result<Self> {
        with_settings(
            node.service_builder(&service_name(&services::live(run))?)
                .publish_subscribe::<LiveFrame>(),
            ChannelSettings {
                max_publishers: 1,
                max_subscribers: observers,
                max_nodes: observers + 1,
                history: 1,
                buffer: LIVE_BUFFER,
                overwrite_oldest: true,
            },
        )
        .open_or_create()
        .map_err(|e| err("live service", e))?
        .publisher_builder()
        .create()
        .map(Self)
        .map_err(|e| err("live publisher", e))
    }

    /// Publishes `frame` to whoever watches (nobody, often).
    pub fn send(&self, frame: LiveFrame) -> Result<()> {
        self.0
            .send_copy(frame)
            .map_err(|e| err("sending a live frame", e))?;
        Ok(())
    }
}
