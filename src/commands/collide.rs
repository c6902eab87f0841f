//! `swarm collide`: the paper's Fig. 3, Monte Carlo collision rate against the Poisson model.

use comfy_table::{Table, presets::UTF8_BORDERS_ONLY};
use swarm_monitor::plots::{CollideRow, write_collide_plot};
use swarm_world::collide::{monte_carlo_collision_probability, poisson_collision_probability};

use crate::cli::CollideArgs;
use crate::error::{Error, Result};

/// Most robots one drop may hold (positions and a grid of them are kept in memory).
const MAX_ROBOTS: usize = 1_000_000;

/// Most drops per robot count.
const MAX_TRIALS: u64 = 100_000_000;

/// `swarm collide`.
pub fn run(args: CollideArgs) -> Result<()> {
    let robots = crate::cli::parse_counts(&args.robots)
        .map_err(|e| Error::bad_input(format!("--robots {}: {e}", args.robots)))?;
    for (name, v) in [("--radius", args.radius), ("--side", args.side)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::bad_input(format!(
                "{name}: must be a positive number of metres, got {v}"
            )));
        }
    }
    if args.radius * 2.0 >= args.side {
        return Err(Error::bad_input(format!(
            "--radius {}: a robot must fit in the {} m square (radius below {})",
            args.radius,
            args.side,
            args.side / 2.0
        )));
    }
    if let Some(n) = robots.iter().find(|n| **n > MAX_ROBOTS) {
        return Err(Error::bad_input(format!(
            "--robots {}: {n} robots, at most {MAX_ROBOTS} per drop",
            args.robots
        )));
    }
    if args.trials > MAX_TRIALS {
        return Err(Error::bad_input(format!(
            "--trials {}: at most {MAX_TRIALS} drops per robot count",
            args.trials
        )));
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| crate::output::default_out_dir("collide", args.seed));
    if let Err(e) = crate::output::check_out_dir(&out) {
        return Err(Error::bad_input(e));
    }

    let rows: Vec<CollideRow> = robots
        .iter()
        .map(|&n| CollideRow {
            robots: n,
            monte_carlo: monte_carlo_collision_probability(
                args.radius,
                args.side,
                n,
                args.trials as usize,
                args.seed ^ n as u64,
            ),
            poisson: poisson_collision_probability(args.radius, args.side, n),
        })
        .collect();
    let max_diff = rows
        .iter()
        .map(|r| (r.monte_carlo - r.poisson).abs())
        .fold(0.0, f64::max);

    write(&out, &rows, &args, max_diff).map_err(Error::failed)?;
    let mut table = Table::new();
    table.load_style(UTF8_BORDERS_ONLY);
    table.set_header(vec!["N", "Monte Carlo", "Poisson", "difference"]);
    for r in &rows {
        table.add_row(vec![
            r.robots.to_string(),
            format!("{:.4}", r.monte_carlo),
            format!("{:.4}", r.poisson),
            format!("{:+.4}", r.monte_carlo - r.poisson),
        ]);
    }
    say!(
        "robots of radius {} m dropped in a {} m square, {} drops per N; every robot scored \
         against its N-1 others; walls bound the square (no wrap-around)",
        args.radius,
        args.side,
        args.trials
    );
    say!("{table}");
    say!("max |Monte Carlo - Poisson| = {max_diff:.4}");
    say!("files: {}/collide.{{csv,json,svg,png}}", out.display());
    Ok(())
}

fn write(
    out: &std::path::Path,
    rows: &[CollideRow],
    args: &CollideArgs,
    max_diff: f64,
) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("--out {}: {e}", out.display()))?;
    let io = |e: std::io::Error| e.to_string();
    let mut csv = csv::Writer::from_writer(Vec::new());
    for r in rows {
        csv.serialize(r).map_err(|e| e.to_string())?;
    }
    let csv = csv.into_inner().map_err(|e| e.to_string())?;
    crate::output::write_atomic(&out.join("collide.csv"), &csv).map_err(io)?;
    let json = serde_json::json!({
        "radius": args.radius,
        "side": args.side,
        "trials": args.trials,
        "seed": args.seed,
        "convention": "all N robots dropped, each scored against its N-1 others: 1 - exp(-(N-1) A / |D|), A = pi (2r)^2",
        "walls": "bounded square, centres uniform, no wrap-around",
        "max_abs_difference": max_diff,
        "rows": rows,
    });
    std::fs::write(
        out.join("collide.json"),
        serde_json::to_string_pretty(&json).expect("json") + "\n",
    )
    .map_err(io)?;
    write_collide_plot(out, rows)?;
    Ok(())
}
