//! `stage9_antialiasing`: the binary of its chapter. Its options are in
//! `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage9_antialiasing::Options>()
}
