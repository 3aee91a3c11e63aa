//! `stage11_depth_of_field`: the binary of its chapter. Its options are in
//! `options.rs`.

/// Reports an allocation the system refuses as one line and exit code 1.
#[global_allocator]
static ALLOCATOR: common::allocator::Reporting = common::allocator::Reporting;

fn main() -> std::process::ExitCode {
    let options: stage11_depth_of_field::Options = common::cli::parse();
    match options.check_sampler {
        Some(draws) => stage11_depth_of_field::sampler_check::main(draws),
        None => common::run::run_command(&options),
    }
}
