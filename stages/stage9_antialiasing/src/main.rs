//! `stage9_antialiasing`: the binary of its chapter. Its options are in
//! `options.rs`.

/// Reports an allocation the system refuses as one line and exit code 1.
#[global_allocator]
static ALLOCATOR: common::allocator::Reporting = common::allocator::Reporting;

fn main() -> std::process::ExitCode {
    let options: stage9_antialiasing::Options = common::cli::parse();
    match options.check_sampler {
        Some(draws) => stage9_antialiasing::sampler_check::main(draws),
        None => common::run::run_command(&options),
    }
}
