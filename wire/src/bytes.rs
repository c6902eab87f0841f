//! The byte form of the two messages that cross hosts (through the zenoh gateway): a
//! shard's bits of one tick, and a shard's batch of estimates. Little-endian, field by
//! field, so the hosts need not share a compiler's struct layout.

use crate::messages::{
    EstimateBatchHeader, EstimateMsg, MAX_CELLS, REJECTION_REASONS, ShardBitsHeader,
};

/// Bytes of one encoded [`EstimateMsg`].
pub const ESTIMATE_LEN: usize = 4 * 3 + 2 * 2 + 4 * 2 + 2 * 2 + 4 + 8 * 2 + 4 * MAX_CELLS;
const BITS_HEADER_LEN: usize = 16;
const BATCH_HEADER_LEN: usize = 12 + 4 * REJECTION_REASONS;

/// Why bytes from the network could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct DecodeError(pub String);

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        out.copy_from_slice(&self.bytes[self.at..self.at + N]);
        self.at += N;
        out
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.take())
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    fn f32(&mut self) -> f32 {
        f32::from_le_bytes(self.take())
    }
}

/// `header` and the shard's bits (one byte per robot).
pub fn encode_bits(header: &ShardBitsHeader, bits: &[u8], out: &mut Vec<u8>) {
    out.clear();
    out.extend_from_slice(&header.tick.to_le_bytes());
    out.extend_from_slice(&header.first_robot.to_le_bytes());
    out.extend_from_slice(&header.published_ns.to_le_bytes());
    out.extend_from_slice(bits);
}

/// The header and the bits of an encoded bits message.
pub fn decode_bits(bytes: &[u8]) -> Result<(ShardBitsHeader, &[u8]), DecodeError> {
    if bytes.len() < BITS_HEADER_LEN {
        return Err(DecodeError(format!(
            "bits message of {} bytes, shorter than its header",
            bytes.len()
        )));
    }
    let mut r = Reader { bytes, at: 0 };
    let header = ShardBitsHeader {
        tick: r.u32(),
        first_robot: r.u32(),
        published_ns: r.u64(),
    };
    Ok((header, &bytes[BITS_HEADER_LEN..]))
}

/// `header` and its estimates.
pub fn encode_batch(header: &EstimateBatchHeader, batch: &[EstimateMsg], out: &mut Vec<u8>) {
    out.clear();
    out.reserve(BATCH_HEADER_LEN + batch.len() * ESTIMATE_LEN);
    for v in [header.tick, header.shard, header.delivered]
        .iter()
        .chain(&header.answered_nothing)
    {
        out.extend_from_slice(&v.to_le_bytes());
    }
    for m in batch {
        for v in [m.tick, m.robot, m.pid] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&m.estimate.to_le_bytes());
        out.extend_from_slice(&m.cells.to_le_bytes());
        out.extend_from_slice(&m.gap.to_le_bytes());
        out.extend_from_slice(&m.about.to_le_bytes());
        out.extend_from_slice(&m.stand_in.to_le_bytes());
        out.extend_from_slice(&m.action.to_le_bytes());
        out.extend_from_slice(&m.heading.to_le_bytes());
        out.extend_from_slice(&m.entropy.to_le_bytes());
        out.extend_from_slice(&m.observation_published_ns.to_le_bytes());
        for p in &m.posterior {
            out.extend_from_slice(&p.to_le_bytes());
        }
    }
}

/// Decodes a batch into `batch` and returns its header.
pub fn decode_batch(
    bytes: &[u8],
    batch: &mut Vec<EstimateMsg>,
) -> Result<EstimateBatchHeader, DecodeError> {
    let body = bytes.len().checked_sub(BATCH_HEADER_LEN);
    if body.is_none_or(|b| b % ESTIMATE_LEN != 0) {
        return Err(DecodeError(format!(
            "estimate batch of {} bytes is not a header plus whole estimates",
            bytes.len()
        )));
    }
    let mut r = Reader { bytes, at: 0 };
    let header = EstimateBatchHeader {
        tick: r.u32(),
        shard: r.u32(),
        delivered: r.u32(),
        answered_nothing: std::array::from_fn(|_| r.u32()),
    };
    batch.clear();
    while r.at < bytes.len() {
        let mut m = EstimateMsg::hello(0, 0);
        m.tick = r.u32();
        m.robot = r.u32();
        m.pid = r.u32();
        m.estimate = r.u16();
        m.cells = r.u16();
        m.gap = r.u32();
        m.about = r.u32();
        m.stand_in = r.u16();
        m.action = r.u16();
        m.heading = r.f32();
        m.entropy = r.f64();
        m.observation_published_ns = r.u64();
        for p in m.posterior.iter_mut() {
            *p = r.f32();
        }
        batch.push(m);
    }
    Ok(header)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_and_batches_survive_the_round_trip() {
        let header = ShardBitsHeader {
            tick: 7,
            first_robot: 23,
            published_ns: 123_456_789_012,
        };
        let mut buf = Vec::new();
        encode_bits(&header, &[1, 0, 1], &mut buf);
        let (h, bits) = decode_bits(&buf).unwrap();
        assert_eq!(
            (h.tick, h.first_robot, h.published_ns),
            (7, 23, 123_456_789_012)
        );
        assert_eq!(bits, &[1, 0, 1]);

        let mut m = EstimateMsg::hello(24, 999);
        m.tick = 7;
        m.about = 2;
        m.estimate = 3;
        m.cells = 10;
        m.gap = 1;
        m.entropy = 1.25;
        m.observation_published_ns = 42;
        m.posterior[3] = 0.75;
        (m.action, m.heading) = (3, -1.5);
        let mut bh = EstimateBatchHeader::new(7, 1, 22);
        bh.answered_nothing[2] = 5;
        bh.answered_nothing[REJECTION_REASONS - 1] = 70_000;
        encode_batch(
            &bh,
            &[m, EstimateMsg::missing(25, 7), EstimateMsg::late(26, 7)],
            &mut buf,
        );
        let mut batch = Vec::new();
        let got = decode_batch(&buf, &mut batch).unwrap();
        assert_eq!(got, bh);
        assert_eq!(batch.len(), 3);
        let back = batch[0];
        assert_eq!(
            (
                back.tick,
                back.robot,
                back.pid,
                back.about,
                back.estimate,
                back.cells
            ),
            (7, 24, 999, 2, 3, 10)
        );
        assert_eq!(
            (back.gap, back.entropy, back.observation_published_ns),
            (1, 1.25, 42)
        );
        assert_eq!(back.posterior, m.posterior);
        assert_eq!((back.action, back.heading), (3, -1.5));
        assert_eq!(buf.len(), 52 + 3 * std::mem::size_of::<EstimateMsg>());
        assert!(batch[1].is_missing() && !batch[1].is_late());
        assert!(batch[2].is_missing() && batch[2].is_late());
        assert_eq!(batch[2].robot, 26);
        assert!(decode_batch(&buf[..buf.len() - 1], &mut batch).is_err());
        assert!(decode_bits(&buf[..3]).is_err());
    }
}
