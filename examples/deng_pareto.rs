//! Main job (placeholder until the facade workflow lands).
fn main() {}
