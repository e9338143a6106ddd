//! Links the `fracosc` binary as a position-dependent executable: its code is
//! position-independent anyway, but a PIE's ~18,000 relative relocations are applied by the
//! dynamic loader at every start, touching about a hundred pages — a millisecond of each
//! process's CPU that a command over a few thousand points notices.
fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-link-arg-bin=fracosc=-no-pie");
    }
}
