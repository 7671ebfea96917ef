#!/usr/bin/env bash
# Install the optional FMI importer fmi-sim (Rust, crates.io) into $FMI_SIM_ROOT
# (default ~/.cache/gaitlab/fmi-sim).  It needs cargo (https://rustup.rs) and libclang
# (bindgen reads the FMI headers with it; Debian: libclang-dev).
#
# Idempotent: does nothing when the pinned version is installed.  Concurrent callers
# (pipeline job, test workers, two clones) wait on one lock instead of building twice.
#
# Exit status: 0 installed (last line: its version); 3 a prerequisite is missing (last
# line: "unavailable: <why>; <how to enable>"), nothing was attempted; 1 the build failed.
# With GAITLAB_REQUIRE_ALL_IMPORTERS=1 (CI), and as root or with password-less sudo, a
# missing libclang is installed with apt-get; without it, nothing outside $FMI_SIM_ROOT
# is ever changed.
set -euo pipefail
VERSION="${FMI_SIM_VERSION:-0.7.0}"
ROOT="${FMI_SIM_ROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/gaitlab/fmi-sim}"
BIN="$ROOT/bin/fmi-sim"

version_of() { "$BIN" --version 2>&1 | head -1 | sed 's/^Error: //' || true; }  # fmi-sim prints its version on stderr
installed() { [[ -x "$BIN" ]] && [[ "$(version_of)" == *"$VERSION"* ]]; }
unavailable() { echo "unavailable: $1"; exit 3; }

# libclang itself: libclang.so* or libclang-<version>.so* (as clang-sys, bindgen's loader,
# looks for it).  Matching any name containing "libclang" is wrong: libclang-cpp.so.14
# (a different library, installed with llvm) does not make bindgen work.
LIBCLANG_RE='/libclang(-[0-9][0-9.]*)?\.so(\.[0-9.]+)?$'
match_libclang() { grep -E "$LIBCLANG_RE" || true; }  # candidate paths in, libclang's out
find_libclang() {  # the first one found (no `head`: under pipefail its SIGPIPE would fail the search)
  local found
  found=$({ if [[ -n "${LIBCLANG_PATH:-}" ]]; then  # bindgen's own override: a directory (or the file)
      ls -d "$LIBCLANG_PATH" "$LIBCLANG_PATH"/libclang*.so* 2>/dev/null || true
    fi
    ldconfig -p 2>/dev/null | awk '{print $NF}'
    ls /usr/lib/llvm-*/lib/libclang*.so* /usr/lib*/libclang*.so* /usr/lib/*-linux-gnu/libclang*.so* \
       /usr/local/lib/libclang*.so* 2>/dev/null || true
  } | match_libclang)
  [[ -n "$found" ]] && echo "${found%%$'\n'*}"
}
install_libclang() {  # only under GAITLAB_REQUIRE_ALL_IMPORTERS=1, never with a password prompt
  command -v apt-get >/dev/null || return 0
  if [[ $(id -u) -eq 0 ]]; then
    apt-get update -qq && apt-get install -y -qq libclang-dev
  elif sudo -n true 2>/dev/null; then
    sudo -n apt-get update -qq && sudo -n apt-get install -y -qq libclang-dev
  fi
}

case "${1:-}" in  # for the tests and for a reader who wants to know what is found
  --find-libclang) find_libclang; exit ;;
  --match-libclang) shift; printf '%s\n' "$@" | match_libclang; exit 0 ;;
esac

mkdir -p "$ROOT"
exec 9>"$ROOT/.install.lock"
flock 9 2>/dev/null || true  # flock missing: no worse than before
if installed; then
    echo "fmi-sim $VERSION already installed at $BIN"; version_of; exit 0
fi
command -v cargo >/dev/null \
    || unavailable "cargo (Rust) is not on PATH; install Rust from https://rustup.rs"
if ! find_libclang >/dev/null; then
    [[ "${GAITLAB_REQUIRE_ALL_IMPORTERS:-0}" == 1 ]] && install_libclang
    find_libclang >/dev/null \
        || unavailable "libclang (for bindgen) not found: no libclang.so* or libclang-<version>.so*; install it (Debian/Ubuntu: apt-get install libclang-dev) or set LIBCLANG_PATH"
fi
cargo install fmi-sim --version "$VERSION" --locked --force --root "$ROOT" ${CARGO_BUILD_JOBS:+--jobs "$CARGO_BUILD_JOBS"}
installed || { echo "error: cargo finished but $BIN does not report version $VERSION" >&2; exit 1; }
echo "installed at $BIN"; version_of
