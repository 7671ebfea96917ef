#!/usr/bin/env bash
# Install Debian's Chromium, the browser the site's tests and its screenshot use
# (playwright drives it; playwright's own browser download is not used).
# Idempotent: does nothing when /usr/bin/chromium (or $GAITLAB_CHROMIUM) exists.
set -euo pipefail
BIN="${GAITLAB_CHROMIUM:-/usr/bin/chromium}"
if [[ -x "$BIN" ]]; then
    echo "chromium already installed at $BIN"; "$BIN" --version 2>/dev/null || true; exit 0
fi
if [[ $(id -u) -eq 0 ]]; then
    apt-get update -qq && apt-get install -y -qq chromium
elif command -v sudo >/dev/null; then
    sudo apt-get update -qq && sudo apt-get install -y -qq chromium
else
    echo "error: $BIN is missing; install Debian's chromium (apt-get install chromium) as root" >&2; exit 1
fi
"$BIN" --version
