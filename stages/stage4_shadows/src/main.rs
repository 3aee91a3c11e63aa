//! `stage4_shadows`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage4_shadows::Options>()
}
