//! Empty: this package only holds the criterion benches of kendali (see Cargo.toml).
