//! The `sphwave` executable: the command line in `sphwave::cli`.

fn main() -> std::process::ExitCode {
    sphwave::cli::main()
}
