//! `pelage`: the command-line program (the crate's library holds the commands).

fn main() -> std::process::ExitCode {
    pelage_cli::run_cli()
}
