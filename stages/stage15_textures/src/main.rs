//! `stage15_textures`: the binary of its chapter. Its options are in `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage15_textures::Options>()
}
