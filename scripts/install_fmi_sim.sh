#!/usr/bin/env bash
# Install the independent FMI importer fmi-sim (Rust, crates.io) into .tools/fmi-sim.
# Needs cargo (rustup) and the Debian package libclang-dev (bindgen builds the
# FMI headers).  Idempotent: does nothing when the pinned version is installed.
set -euo pipefail
VERSION="${FMI_SIM_VERSION:-0.7.0}"
ROOT="${FMI_SIM_ROOT:-$(cd "$(dirname "$0")/.." && pwd)/.tools/fmi-sim}"
BIN="$ROOT/bin/fmi-sim"
version_of() { "$BIN" --version 2>&1 | head -1 | sed 's/^Error: //' || true; }  # fmi-sim prints its version on stderr
if [[ -x "$BIN" ]] && [[ "$(version_of)" == *"$VERSION"* ]]; then
    echo "fmi-sim $VERSION already installed at $BIN"; echo "$(version_of)"; exit 0
fi
if ! ls /usr/lib/llvm-*/lib/libclang.so* >/dev/null 2>&1 && ! ldconfig -p | grep -q libclang; then
    if [[ $(id -u) -eq 0 ]]; then
        apt-get update -qq && apt-get install -y -qq libclang-dev
    elif command -v sudo >/dev/null; then
        sudo apt-get update -qq && sudo apt-get install -y -qq libclang-dev
    else
        echo "error: libclang-dev is missing; install it (apt-get install libclang-dev)" >&2; exit 1
    fi
fi
if ! command -v cargo >/dev/null; then
    echo "error: cargo is missing; install Rust from https://rustup.rs" >&2; exit 1
fi
cargo install fmi-sim --version "$VERSION" --locked --force --root "$ROOT"
echo "installed at $BIN"; echo "$(version_of)"
