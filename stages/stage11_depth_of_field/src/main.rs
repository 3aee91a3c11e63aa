//! `stage11_depth_of_field`: the binary of its chapter. Its options are in
//! `options.rs`.

fn main() -> std::process::ExitCode {
    common::run::main::<stage11_depth_of_field::Options>()
}
