//! Solving the validation case: 5 occupants × 8 corners, every root.
//! Target: under 5 ms on one core. And the terrain example (2 occupants ×
//! 8 corners on an embankment), whose search also locates where the
//! residual steps.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn solve(c: &mut Criterion) {
    let text = include_str!("../cases/expedition-dolly.yaml");
    let case =
        ejreport::case::parse(text, "expedition-dolly.yaml").expect("validation case parses");
    c.bench_function("analyse expedition-dolly (5 occupants, 8 corners)", |b| {
        b.iter(|| ejreport::analysis::analyse(black_box(&case)))
    });
    let text_terrain = include_str!("../cases/embankment.yaml");
    let terrain =
        ejreport::case::parse(text_terrain, "embankment.yaml").expect("terrain case parses");
    c.bench_function(
        "analyse embankment (2 occupants, 8 corners, terrain)",
        |b| b.iter(|| ejreport::analysis::analyse(black_box(&terrain))),
    );
    c.bench_function("parse expedition-dolly", |b| {
        b.iter(|| ejreport::case::parse(black_box(text), "expedition-dolly.yaml"))
    });
}

criterion_group!(benches, solve);
criterion_main!(benches);
