//! `stage7_gamma`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage7_gamma::Options>()
}
