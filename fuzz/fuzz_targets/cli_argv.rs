//! Whole command lines: the fuzzer's bytes split at NUL into arguments after a
//! subcommand the first byte picks, through clap and each command's GPU-free checks (presets,
//! `--set`, flags, ranges, frames, work estimates). Accepted, or refused in one line; never a
//! panic, a hang or an abort.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Some(argv) = pelage_cli::argv_from_fuzz_bytes(data) else { return };
    if let Err(message) = pelage_cli::check_command_line(&argv) {
        assert!(!message.trim().is_empty(), "{argv:?}: an empty refusal");
        assert!(!message.contains('\n'), "{argv:?}: {message}");
    }
});
