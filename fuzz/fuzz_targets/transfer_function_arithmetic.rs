#![no_main]
use kendali::TransferFunction;
use kendali_fuzz::{assert_finite, split};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (n, d) = split(data, 12);
    let Ok(g) = TransferFunction::new(&n, &d) else {
        return;
    };
    let finite = |h: &TransferFunction| {
        assert_finite(
            "tf",
            h.num().coeffs().iter().chain(h.den().coeffs()).copied(),
        )
    };
    finite(&g);
    for h in [
        g.try_add(&g),
        g.try_sub(&g),
        g.try_mul(&g),
        g.try_div(&g),
        g.feedback_unity(),
        g.minreal(1e-8),
    ]
    .into_iter()
    .flatten()
    {
        finite(&h);
    }
    if let Ok(p) = g.poles() {
        assert_finite("poles", p.iter().flat_map(|z| [z.re, z.im]));
    }
    let _ = g.to_string();
});
