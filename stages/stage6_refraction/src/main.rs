//! `stage6_refraction`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage6_refraction::Options>()
}
