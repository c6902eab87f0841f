//! The trace as Parquet (`--trace-format parquet`): the columns and values of `trace.csv`,
//! buffered a row group at a time and written column by column as the run goes, so a
//! 15-million-row trace never sits in memory and is a fraction of the CSV's size.

use std::io::Write;
use std::sync::Arc;

use parquet::basic::Compression;
use parquet::data_type::{BoolType, DoubleType, Int32Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::parser::parse_message_type;

use crate::records::TruthRecord;

/// Rows per row group: about 7 MiB of buffered columns.
pub const ROW_GROUP_ROWS: usize = 1 << 18;

/// The columns ([`swarm_config::TRACE_COLUMNS`], the CSV's); a missing truth or estimate
/// is a null.
pub const SCHEMA: &str = "message trace {
    required int32 tick;
    required int32 robot;
    optional int32 true_cell;
    optional int32 estimate;
    optional boolean collided;
    optional double entropy;
}";

#[derive(Debug, Default)]
struct Columns {
    tick: Vec<i32>,
    robot: Vec<i32>,
    /// Present values only; `truth_def` says which rows have one (1) or not (0).
    true_cell: Vec<i32>,
    collided: Vec<bool>,
    truth_def: Vec<i16>,
    estimate: Vec<i32>,
    entropy: Vec<f64>,
    estimate_def: Vec<i16>,
}

impl Columns {
    fn rows(&self) -> usize {
        self.tick.len()
    }

    fn clear(&mut self) {
        self.tick.clear();
        self.robot.clear();
        self.true_cell.clear();
        self.collided.clear();
        self.truth_def.clear();
        self.estimate.clear();
        self.entropy.clear();
        self.estimate_def.clear();
    }
}

fn io(e: parquet::errors::ParquetError) -> std::io::Error {
    match e {
        parquet::errors::ParquetError::External(inner) => {
            match inner.downcast::<std::io::Error>() {
                Ok(io) => *io,
                Err(other) => std::io::Error::other(other),
            }
        }
        other => std::io::Error::other(other),
    }
}

/// `trace.parquet`, one row per `(tick, robot)`.
pub struct ParquetTrace<W: Write + Send> {
    writer: SerializedFileWriter<W>,
    columns: Columns,
}

impl<W: Write + Send> ParquetTrace<W> {
    /// A trace into `out` (its header written).
    pub fn new(out: W) -> std::io::Result<Self> {
        let schema = Arc::new(parse_message_type(SCHEMA).expect("the trace's schema parses"));
        let properties = WriterProperties::builder()
            .set_compression(Compression::SNAPPY)
            .build();
        let writer = SerializedFileWriter::new(out, schema, Arc::new(properties)).map_err(io)?;
        Ok(Self {
            writer,
            columns: Columns::default(),
        })
    }

    /// One row, as [`crate::stats::Trace::row`] writes it.
    pub fn row(
        &mut self,
        tick: u32,
        robot: usize,
        truth: Option<TruthRecord>,
        estimate: Option<(u16, f64)>,
    ) -> std::io::Result<()> {
        let c = &mut self.columns;
        c.tick.push(tick as i32);
        c.robot.push(robot as i32);
        match truth {
            Some(t) => {
                c.true_cell.push(i32::from(t.cell));
                c.collided.push(t.collided);
                c.truth_def.push(1);
            }
            None => c.truth_def.push(0),
        }
        match estimate {
            Some((cell, entropy)) => {
                c.estimate.push(i32::from(cell));
                c.entropy.push(entropy);
                c.estimate_def.push(1);
            }
            None => c.estimate_def.push(0),
        }
        if c.rows() >= ROW_GROUP_ROWS {
            self.write_group()?;
        }
        Ok(())
    }

    /// Writes the buffered rows as one row group, column by column.
    fn write_group(&mut self) -> std::io::Result<()> {
        if self.columns.rows() == 0 {
            return Ok(());
        }
        let c = &self.columns;
        let mut group = self.writer.next_row_group().map_err(io)?;
        let mut column = 0;
        while let Some(mut writer) = group.next_column().map_err(io)? {
            match column {
                0 => writer.typed::<Int32Type>().write_batch(&c.tick, None, None),
                1 => writer
                    .typed::<Int32Type>()
                    .write_batch(&c.robot, None, None),
                2 => {
                    writer
                        .typed::<Int32Type>()
                        .write_batch(&c.true_cell, Some(&c.truth_def), None)
                }
                3 => writer.typed::<Int32Type>().write_batch(
                    &c.estimate,
                    Some(&c.estimate_def),
                    None,
                ),
                4 => writer
                    .typed::<BoolType>()
                    .write_batch(&c.collided, Some(&c.truth_def), None),
                _ => writer.typed::<DoubleType>().write_batch(
                    &c.entropy,
                    Some(&c.estimate_def),
                    None,
                ),
            }
            .map_err(io)?;
            writer.close().map_err(io)?;
            column += 1;
        }
        group.close().map_err(io)?;
        self.columns.clear();
        Ok(())
    }

    /// Nothing to do: rows go out a row group at a time (a Parquet file is readable only
    /// once closed).
    pub fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }

    /// Writes what is buffered and the file's footer; returns the writer.
    pub fn into_inner(mut self) -> std::io::Result<W> {
        self.write_group()?;
        self.writer.into_inner().map_err(io)
    }
}
