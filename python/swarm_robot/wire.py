"""The messages of the robot protocol (docs/robot-protocol.md), as ctypes structures of the
exact layout and iceoryx2 type name of the Rust side (`swarm_wire`, protocol version 4)."""

import ctypes

PROTOCOL_VERSION = 4
MAX_CELLS = 32
MAX_PER_SAMPLE = 64

# Action codes of an Estimate's `action`.
ACTION_DEFAULT, ACTION_MOVE, ACTION_STAY, ACTION_HEADING = 0, 1, 2, 3

# Event ids a shard raises on a robot's wake-up service (STILL_HERE: nothing to hand on,
# but the shard is here, e.g. while a page holds the run).
READ_SAMPLES, NEXT_TICK_NO_CONTACT, NEXT_TICK_CONTACT, RUN_OVER, STILL_HERE = 0, 1, 2, 3, 5


class Observation(ctypes.Structure):
    """swarm::v4::Observation: the robot's own bit of one tick."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("collided", ctypes.c_uint8),
        ("_reserved", ctypes.c_uint8 * 3),
        ("published_ns", ctypes.c_uint64),
    ]

    @staticmethod
    def type_name() -> str:
        return f"swarm::v{PROTOCOL_VERSION}::Observation"


class Estimate(ctypes.Structure):
    """swarm::v4::Estimate: the robot's answer to one tick (tick 0: the hello)."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("robot", ctypes.c_uint32),
        ("pid", ctypes.c_uint32),
        ("estimate", ctypes.c_uint16),
        ("cells", ctypes.c_uint16),
        ("gap", ctypes.c_uint32),
        ("about", ctypes.c_uint32),
        ("stand_in", ctypes.c_uint16),
        ("action", ctypes.c_uint16),
        ("heading", ctypes.c_float),
        ("entropy", ctypes.c_double),
        ("observation_published_ns", ctypes.c_uint64),
        ("posterior", ctypes.c_float * MAX_CELLS),
    ]

    @staticmethod
    def type_name() -> str:
        return f"swarm::v{PROTOCOL_VERSION}::Estimate"


class LiveFrame(ctypes.Structure):
    """swarm::v4::LiveFrame: how a run stands at one finished tick (for observers)."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("ticks", ctypes.c_uint32),
        ("scored", ctypes.c_uint32),
        ("exact", ctypes.c_uint32),
        ("within_one", ctypes.c_uint32),
        ("at_target", ctypes.c_uint32),
        ("lost", ctypes.c_uint64),
        ("late", ctypes.c_uint64),
        ("rejected", ctypes.c_uint64),
        ("mean_entropy", ctypes.c_double),
    ]

    @staticmethod
    def type_name() -> str:
        return f"swarm::v{PROTOCOL_VERSION}::LiveFrame"


def observations_in(payload) -> int:
    """How many observations a received slice holds. iceoryx2 0.10.0's Python binding
    reports a slice's length in bytes, not elements: reading `number_of_elements` entries
    reads past what the shard sent, into stale observations of earlier samples."""
    size = ctypes.sizeof(Observation)
    if payload.number_of_elements % size:
        raise RuntimeError(
            f"a collision sample of {payload.number_of_elements} bytes is no whole number of observations"
        )
    return payload.number_of_elements // size
