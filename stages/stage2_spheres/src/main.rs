//! `stage2_spheres`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage2_spheres::Options>()
}
