//! `stage8_indirect`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage8_indirect::Options>()
}
