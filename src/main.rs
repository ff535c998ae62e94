fn main() -> std::process::ExitCode {
    sphwave::cli::main()
}
