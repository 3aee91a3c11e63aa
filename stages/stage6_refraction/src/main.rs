//! `stage6_refraction`: the binary of its chapter. Its options are in `options.rs`.

/// Reports an allocation the system refuses as one line and exit code 1.
#[global_allocator]
static ALLOCATOR: common::allocator::Reporting = common::allocator::Reporting;

fn main() -> std::process::ExitCode {
    common::run::main::<stage6_refraction::Options>()
}
