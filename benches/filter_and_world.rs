//! The per-robot costs that bound the runtime, without any IPC: one filter update, and one
//! world tick at swarm sizes from ring10's 45 to 100,000 (cells deepened with N so the
//! density stays ring10's). The world's cost per robot should stay flat: contact detection
//! is a uniform grid, O(N) per tick.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use swarm_config::{Overrides, Scenario, ScenarioSource};
use swarm_robot::{Localizer, SwarmFilters};
use swarm_world::World;

const RING10: &str = include_str!("../config/scenarios/ring10.toml");

fn ring10_with(robots: usize) -> Scenario {
    let depth = 0.2 * robots as f64 / 45.0;
    let text = RING10
        .replace("length = 0.2\n", &format!("length = {depth}\n"))
        .replace("robots = 45\n", &format!("robots = {robots}\n"));
    Scenario::from_toml(
        &text,
        ScenarioSource::File("bench.toml".into()),
        Overrides::default(),
    )
    .expect("scaled ring10 is valid")
}

fn filter(c: &mut Criterion) {
    let scenario = ring10_with(45);
    let mut group = c.benchmark_group("filter");
    group.throughput(Throughput::Elements(1));
    group.bench_function("one robot, one tick (own emission model)", |b| {
        let mut loc = Localizer::new(&scenario.model, swarm_config::Estimator::Forward);
        let mut tick = 0u32;
        b.iter(|| {
            tick += 1;
            black_box(loc.observe(tick, tick.is_multiple_of(3)))
        })
    });
    for n in [1_000usize, 10_000] {
        let scenario = ring10_with(n);
        let bits: Vec<bool> = (0..n).map(|i| i % 4 == 0).collect();
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(
            BenchmarkId::new("swarm in one process, per tick", n),
            &n,
            |b, _| {
                let mut filters =
                    SwarmFilters::new(&scenario.model, swarm_config::Estimator::Forward);
                let mut tick = 0u32;
                b.iter(|| {
                    tick += 1;
                    let mut sum = 0usize;
                    filters.observe(tick, &bits, |_, e, _| sum += e.cell);
                    black_box(sum)
                })
            },
        );
    }
    group.finish();
}

fn world(c: &mut Criterion) {
    let mut group = c.benchmark_group("world tick");
    for n in [45usize, 1_000, 10_000, 100_000] {
        let scenario = ring10_with(n);
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            let mut world = World::new(&scenario, 1);
            b.iter(|| {
                let t = world.step();
                black_box(t.collided.len())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, filter, world);
criterion_main!(benches);
