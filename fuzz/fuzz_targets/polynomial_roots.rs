#![no_main]
use kendali::Polynomial;
use kendali_fuzz::{assert_finite, f64s};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let c = f64s(data, 24);
    if let Ok(p) = Polynomial::new(&c) {
        if let Ok(r) = p.roots() {
            assert_eq!(r.len(), p.degree());
            assert_finite("roots", r.iter().flat_map(|z| [z.re, z.im]));
        }
        if let Ok(m) = p.monic() {
            assert_finite("monic", m.coeffs().iter().copied());
        }
    }
});
