//! Inputs that once broke lightrig, each named after how it was found. Fuzz crashes
//! (tests/fuzz/run.sh) land here as tests.

use lightrig::input::{load_bytes, Limits, LoadOptions};

/// Found by the pfm fuzz target: a header of 8016 × 7822200051766527 pixels overflowed
/// width × height in the size check (a panic with debug assertions, and in release a wrapped
/// product that could pass the limit and allocate).
#[test]
fn fuzz_pfm_size_product_overflow() {
    let bytes = [
        0x50, 0x46, 0x0a, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d,
        0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x0a, 0x38, 0x30, 0x31, 0x36, 0x20, 0x37, 0x38, 0x32, 0x32, 0x32, 0x30, 0x30, 0x30,
        0x35, 0x31, 0x37, 0x36, 0x36, 0x35, 0x32, 0x37, 0x0d, 0x0d, 0x0d, 0x0d, 0x0d, 0x31, 0x30, 0x37, 0x09, 0x0a, 0x20, 0x35, 0x0d, 0x46,
        0xa0,
    ];
    let err = load_bytes(&bytes, "crash.pfm", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("over the limit"), "{err}");
}

/// The same overflow at its root: 2³² × 2³² wraps to 0 in u64 and must still be refused.
#[test]
fn size_check_refuses_products_that_wrap() {
    assert!(Limits::default().check(1 << 32, 1 << 32).is_err());
    assert!(Limits::default().check(usize::MAX, 3).is_err());
}

/// Found by the exr fuzz target on a clean-clone CI run: a 16 × 8 DWAB file whose chunk claims
/// a DC count of 2⁴⁵. exr 1.74's DWA decoder allocated that many bytes up front, which aborts
/// the process (no panic to catch); the loader now checks DWA counters before decoding.
#[test]
fn fuzz_exr_dwa_counter_beyond_its_block() {
    let bytes = include_bytes!("fuzz/regressions/exr_dwa_dc_count.exr");
    let err = load_bytes(bytes, "crash.exr", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("DWA chunk declares more data"), "{err}");
    // The same file under the fuzz target's own limit, as it was found.
    let fuzz = LoadOptions { limits: Limits { max_pixels: 1 << 16 }, ..LoadOptions::default() };
    assert!(load_bytes(bytes, "crash.exr", &fuzz).is_err());
}
