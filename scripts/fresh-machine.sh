#!/usr/bin/env bash
# The README's quick start (and, with --tests, its test command) exactly as written, on a machine as a
# newcomer has it: a clean rustup home and cargo home (no toolchain but their stable Rust, no crates
# downloaded), rustup's auto-install off (RUSTUP_AUTO_INSTALL=0), and a copy of the tracked files with
# nothing beside it. CI cannot run this (it needs a fresh rustup); run it by hand before a release.
#
#   scripts/fresh-machine.sh            # quick start: a cold release build of the CLI, then a render
#   scripts/fresh-machine.sh --tests    # then the test section's "first, once" toolchain and its command
#
# STABLE (default 1.95.0, the oldest Rust the CLI builds with) is the newcomer's default toolchain.
# Needs network access to rustup's and crates.io's servers; keeps everything in one temporary folder.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
stable="${STABLE:-1.95.0}"
home="$(mktemp -d)"
export RUSTUP_HOME="$home/rustup" CARGO_HOME="$home/cargo" RUSTUP_AUTO_INSTALL=0
unset RUSTUP_TOOLCHAIN CARGO_TARGET_DIR
# rustup as its installer leaves it: the binary in the cargo home's bin, cargo and rustc its proxies.
mkdir -p "$CARGO_HOME/bin"
cp "$(command -v rustup)" "$CARGO_HOME/bin/rustup"
for proxy in cargo rustc rustdoc rustfmt; do ln -s rustup "$CARGO_HOME/bin/$proxy"; done
export PATH="$CARGO_HOME/bin:$PATH"
rustup set auto-self-update disable >/dev/null
rustup toolchain install "$stable" --profile minimal >/dev/null
rustup default "$stable" >/dev/null
clone="$home/clone/pelage"
mkdir -p "$clone"
(cd "$repo" && git ls-files -z | xargs -0 cp --parents -t "$clone")
cd "$clone"

# The first ```sh block after a heading, its lines as the README writes them (comments dropped).
block() {
    awk -v heading="$1" '$0 == heading {found = 1} found && /^```sh/ {inside = 1; next}
        inside && /^```/ {exit} inside {sub(/[ ]+#.*/, ""); print}' README.md
}
say() { printf '\n== %s\n' "$*"; }

say "quick start, on Rust $stable with auto-install off"
while IFS= read -r line; do
    case "$line" in
        *apt-get*) say "skipped (needs root; install it yourself): $line" ;;
        cargo*) say "$line"; start=$SECONDS; eval "$line"; say "took $((SECONDS - start)) s" ;;
    esac
done < <(block "## Quick start")
test -s pelage.png && say "pelage.png written ($(stat -c %s pelage.png) bytes)"

if [ "${1:-}" = "--tests" ]; then
    # The test section's "first, once" toolchain lines (install, then this folder's override),
    # then its command.
    for line in 'rustup toolchain install [^`]*' 'rustup override set [^`]*'; do
        first="$(tr '\n' ' ' < README.md | grep -o "$line" | head -n 1 | tr -s ' ')"
        say "$first"
        eval "$first"
    done
    command="$(awk '/^Run the tests/ {found = 1} found && /^```sh/ {getline; print; exit}' README.md)"
    say "$command"
    eval "$command"
fi
say "done; $home holds the homes and the clone (remove it when you are done)"
