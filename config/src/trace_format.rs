//! The file a run's trace is written to: CSV (the default) or Parquet.

use serde::{Deserialize, Serialize};

/// The trace's columns, in order, in either format: one row per `(tick, robot)`.
pub const TRACE_COLUMNS: [&str; 6] = [
    "tick",
    "robot",
    "true_cell",
    "estimate",
    "collided",
    "entropy",
];

/// How a run writes its trace (`swarm run --trace-format`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TraceFormat {
    /// `trace.csv`: text, one line a row, readable while the run goes and after a crash up
    /// to its last whole row.
    #[default]
    Csv,
    /// `trace.parquet`: the same columns and values, compressed column by column a row
    /// group at a time; readable once the run has ended (its footer is written last).
    Parquet,
}

impl TraceFormat {
    /// Every format, the default first.
    pub const ALL: [TraceFormat; 2] = [TraceFormat::Csv, TraceFormat::Parquet];

    /// The trace's file name in a run's directory.
    pub const fn file_name(self) -> &'static str {
        match self {
            TraceFormat::Csv => "trace.csv",
            TraceFormat::Parquet => "trace.parquet",
        }
    }

    /// The trace a run directory holds: the first format whose file is there.
    pub fn found_in(dir: &std::path::Path) -> Option<TraceFormat> {
        Self::ALL
            .into_iter()
            .find(|f| dir.join(f.file_name()).is_file())
    }
}
