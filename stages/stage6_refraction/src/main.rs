//! `stage6_refraction`: the binary of its chapter. Its options are in `options.rs`.

/// Reports an allocation the system refuses as one line and exit code 1.
#[global_allocator]
static ALLOCATOR: common::allocator::Reporting = common::allocator::Reporting;

fn main() -> std::process::ExitCode {
    use common::cli::StageCommand;
    let options: stage6_refraction::Options = common::cli::parse();
    match options.check_functions {
        Some(count) => stage6_refraction::function_check::main(count),
        None => common::run::run(options.common(), &options.stage()),
    }
}
