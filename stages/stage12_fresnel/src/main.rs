//! `stage12_fresnel`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage12_fresnel::Options>()
}
