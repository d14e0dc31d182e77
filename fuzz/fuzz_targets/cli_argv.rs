//! Whole command lines (issue 30): the fuzzer's bytes split at NUL into arguments after a
//! subcommand the first byte picks, through clap and each command's GPU-free checks (presets,
//! `--set`, flags, ranges, frames, work estimates). Accepted, or refused in one line; never a
//! panic, a hang or an abort.
#![no_main]

const COMMANDS: [&str; 8] =
    ["render", "animate", "info", "compare", "unwrap", "export-shaders", "bench", "figures"];

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Some((&pick, rest)) = data.split_first() else { return };
    let mut argv = vec!["pelage".to_string(), COMMANDS[pick as usize % COMMANDS.len()].to_string()];
    argv.extend(rest.split(|&b| b == 0).map(|a| String::from_utf8_lossy(a).into_owned()));
    if let Err(message) = pelage_cli::check_command_line(&argv) {
        assert!(!message.trim().is_empty(), "{argv:?}: an empty refusal");
        assert!(!message.contains('\n'), "{argv:?}: {message}");
    }
});
