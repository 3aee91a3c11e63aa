//! `stage3_colors`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage3_colors::Options>()
}
