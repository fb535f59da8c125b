#![no_main]
use kendali::frequency::{bandwidth, margins, max_sensitivity, nyquist_stability};
use kendali::TransferFunction;
use kendali_fuzz::split;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (n, d) = split(data, 8);
    let Ok(g) = TransferFunction::new(&n, &d) else {
        return;
    };
    if let Ok(m) = margins(&g) {
        assert!(
            !m.gain_margin.is_nan() && !m.phase_margin_deg.is_nan(),
            "{m:?}"
        );
    }
    if let Ok(Some(w)) = bandwidth(&g) {
        assert!(w.is_finite() && w > 0.0);
    }
    if let Ok(m) = max_sensitivity(&g) {
        assert!(!m.ms.is_nan());
    }
    let _ = nyquist_stability(&g);
});
