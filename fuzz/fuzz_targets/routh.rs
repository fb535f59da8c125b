#![no_main]
use kendali::stability::{is_hurwitz, RouthTable};
use kendali_fuzz::f64s;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let c = f64s(data, 24);
    let _ = is_hurwitz(&c);
    if let Ok(t) = RouthTable::from_coeffs(&c) {
        let d = t.root_distribution();
        assert_eq!(d.rhp + d.lhp + d.imaginary_axis, t.degree());
        let _ = t.to_string();
    }
});
