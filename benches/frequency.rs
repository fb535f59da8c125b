//! Frequency-domain analysis, each against a baseline measured in the same run so the report
//! reads as a ratio:
//! * `margins/all_100_loops`: `frequency::margins` of the 100 random loops (orders 2–10) of
//!   tests/fixtures/margins.json, against evaluating the same loops' frequency responses at
//!   1 000 frequencies (`baseline_response_1000w`) — the work an FRD-based method starts from.
//! * `bode/10_states_1000w`: `frequency::bode` (magnitude, dB, unwrapped phase) of a
//!   10-state system at 1 000 log-spaced ω, against the raw `frequency_response` (complex
//!   values only) on the same grid.
//!
//! The python-control side of both comparisons is tools/bench_pythoncontrol_frequency.py
//! (run it with OPENBLAS_NUM_THREADS=1, interleaved with this bench).

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use kendali::frequency::{bode, frequency_response, logspace, margins};
use kendali::{Polynomial, TransferFunction};
use num_complex::Complex64;

fn loops() -> Vec<TransferFunction> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/margins.json"
    ))
    .expect("tests/fixtures/margins.json");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["continuous"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let f = |k: &str| -> Vec<f64> {
                c[k].as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            };
            TransferFunction::new(&f("num"), &f("den")).unwrap()
        })
        .collect()
}

/// The 10-state system of the Bode comparison: poles spread on [−0.5, −5] with complex pairs,
/// numerator s² + 2 s + 3 (same construction as benches/step_response.rs and the Python side).
pub fn ten_states() -> TransferFunction {
    let mut poles = Vec::new();
    let mut k = 0;
    while poles.len() < 10 {
        let re = -0.5 - 4.5 * (k as f64) / 10.0;
        if poles.len() + 2 <= 10 && k % 2 == 0 {
            poles.push(Complex64::new(re, 1.0 + k as f64));
            poles.push(Complex64::new(re, -1.0 - k as f64));
        } else {
            poles.push(Complex64::new(re, 0.0));
        }
        k += 1;
    }
    let den = Polynomial::from_roots(&poles).unwrap();
    let num = Polynomial::new(&[1.0, 2.0, 3.0]).unwrap();
    TransferFunction::from_polynomials(num, den, None).unwrap()
}

fn bench(c: &mut Criterion) {
    let ls = loops();
    let w = logspace(-2.0, 2.0, 1000).unwrap();
    let mut g = c.benchmark_group("margins");
    g.throughput(Throughput::Elements(ls.len() as u64));
    g.bench_function("all_100_loops", |b| {
        b.iter(|| {
            for l in &ls {
                black_box(margins(black_box(l)).unwrap());
            }
        })
    });
    g.bench_function("baseline_response_1000w", |b| {
        b.iter(|| {
            for l in &ls {
                black_box(frequency_response(black_box(l), &w));
            }
        })
    });
    g.finish();

    let sys = ten_states();
    let mut g = c.benchmark_group("bode");
    g.throughput(Throughput::Elements(w.len() as u64));
    g.bench_function("10_states_1000w", |b| {
        b.iter(|| black_box(bode(black_box(&sys), &w).unwrap()))
    });
    g.bench_function("baseline_response_10_states_1000w", |b| {
        b.iter(|| black_box(frequency_response(black_box(&sys), &w)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
