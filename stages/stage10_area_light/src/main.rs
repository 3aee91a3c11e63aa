//! `stage10_area_light`: the binary of its chapter. Its options are in
//! `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage10_area_light::Options>()
}
