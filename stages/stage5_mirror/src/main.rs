//! `stage5_mirror`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage5_mirror::Options>()
}
