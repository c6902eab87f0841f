//! An estimate blackboard: an iceoryx2 blackboard with one entry, a robot's newest
//! estimate, which the robot writes and its shard reads ([`swarm_wire::services::estimate_board`]).
//! `swarm bench`'s floors answer on one; a run's robots answer in their bell's answer slot
//! (`crate::answer`), which needs no service of its own and whose reader never retries.

use iceoryx2::port::reader::{EntryHandle, Reader};
use iceoryx2::port::writer::{EntryHandleMut, Writer};
use iceoryx2::prelude::*;
use iceoryx2::service::service_name::ServiceName;
use swarm_wire::EstimateMsg;

use crate::{Ipc, Result, err};

/// An estimate blackboard service.
pub type Board = iceoryx2::service::port_factory::blackboard::PortFactory<Ipc, u8>;

/// The one key of an estimate blackboard.
const KEY: u8 = 0;

/// Creates blackboard `name` for one reader and up to `nodes` nodes, its entry at
/// `initial`, or opens it if it is there already.
pub fn create(
    node: &Node<Ipc>,
    name: &ServiceName,
    nodes: usize,
    initial: EstimateMsg,
) -> Result<Board> {
    match node
        .service_builder(name)
        .blackboard_creator::<u8>()
        .max_readers(1)
        .max_nodes(nodes)
        .add::<EstimateMsg>(KEY, initial)
        .create()
    {
        Ok(board) => Ok(board),
        Err(_) => open(node, name, nodes),
    }
}

/// Opens blackboard `name`; fails if nobody made it.
pub fn open(node: &Node<Ipc>, name: &ServiceName, nodes: usize) -> Result<Board> {
    node.service_builder(name)
        .blackboard_opener::<u8>()
        .max_readers(1)
        .max_nodes(nodes)
        .open()
        .map_err(|e| err(format!("estimate board {name}"), e))
}

/// The writer's side of a board (the entry first: it is dropped before the writer and the
/// service it writes to).
pub struct BoardWriter {
    entry: EntryHandleMut<Ipc, u8, EstimateMsg>,
    _writer: Writer<Ipc, u8>,
    _service: Board,
}

impl BoardWriter {
    /// The writer of board `service`. It fails if the board has had a writer: a restarted
    /// robot's old process, whose entry handle iceoryx2 0.10 keeps even once the dead
    /// process is cleaned up (`HandleAlreadyExists`).
    pub fn new(service: Board) -> Result<Self> {
        let writer = service
            .writer_builder()
            .create()
            .map_err(|e| err("estimate board writer", e))?;
        let entry = writer
            .entry::<EstimateMsg>(&KEY)
            .map_err(|e| err("estimate board entry", e))?;
        Ok(Self {
            entry,
            _writer: writer,
            _service: service,
        })
    }

    /// Replaces the board's estimate.
    pub fn write(&self, estimate: EstimateMsg) {
        self.entry.update_with_copy(estimate);
    }
}

/// The reader's side of a board (the entry first: it is dropped before the reader and the
/// service it reads from).
pub struct BoardReader {
    entry: EntryHandle<Ipc, u8, EstimateMsg>,
    _reader: Reader<Ipc, u8>,
    _service: Board,
}

impl BoardReader {
    /// The reader of board `service`.
    pub fn new(service: Board) -> Result<Self> {
        let reader = service
            .reader_builder()
            .create()
            .map_err(|e| err("estimate board reader", e))?;
        let entry = reader
            .entry::<EstimateMsg>(&KEY)
            .map_err(|e| err("estimate board entry", e))?;
        Ok(Self {
            entry,
            _reader: reader,
            _service: service,
        })
    }

    /// The board's estimate now, read or not.
    pub fn peek(&self) -> EstimateMsg {
        *self.entry.get()
    }
}
