//! `stage14_bvh`: the binary of its chapter. Its options are in `options.rs`.

/// Reports an allocation the system refuses as one line and exit code 1.
#[global_allocator]
static ALLOCATOR: common::allocator::Reporting = common::allocator::Reporting;

fn main() -> std::process::ExitCode {
    use common::Stage;
    use common::cli::StageCommand;
    let options: stage14_bvh::Options = common::cli::parse();
    let stage = options.stage();
    match options.check_tree {
        Some(rays) => stage14_bvh::tree_check::main(&stage, &stage.scene(), rays),
        None => common::run::run_command(&options),
    }
}
