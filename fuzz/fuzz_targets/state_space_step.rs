#![no_main]
use kendali::StateSpace;
use kendali_fuzz::{assert_finite, f64s};
use libfuzzer_sys::fuzz_target;
use nalgebra::DMatrix;

fuzz_target!(|data: &[u8]| {
    let v = f64s(data, 16);
    // n states from the count of values: A (n×n), B (n×1), C (1×n), D (1×1)
    let n = (1..=3)
        .rev()
        .find(|n| n * n + 2 * n + 1 <= v.len())
        .unwrap_or(0);
    if n == 0 {
        return;
    }
    let a = DMatrix::from_row_slice(n, n, &v[..n * n]);
    let b = DMatrix::from_row_slice(n, 1, &v[n * n..n * n + n]);
    let c = DMatrix::from_row_slice(1, n, &v[n * n + n..n * n + 2 * n]);
    let d = DMatrix::from_element(1, 1, v[n * n + 2 * n]);
    let Ok(s) = StateSpace::new(a, b, c, d) else {
        return;
    };
    let _ = (s.controllability_rank(), s.observability_rank());
    if let Ok(p) = s.poles() {
        assert_finite("poles", p.iter().flat_map(|z| [z.re, z.im]));
    }
    if let Ok(r) = s.step_response(0, &[0.0, 0.1, 0.5, 1.0]) {
        assert_finite("step", r.y().iter().copied());
    }
    if let Ok(g) = s.to_transfer_function(0, 0) {
        assert_finite(
            "tf",
            g.num().coeffs().iter().chain(g.den().coeffs()).copied(),
        );
    }
});
