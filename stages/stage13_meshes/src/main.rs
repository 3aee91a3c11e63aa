//! `stage13_meshes`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage13_meshes::Options>()
}
