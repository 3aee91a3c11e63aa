//! `stage14_bvh`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage14_bvh::Options>()
}
