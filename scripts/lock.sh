#!/usr/bin/env bash
# Regenerate environment.lock from pyproject.toml (plus the build backend, so that
# the package itself installs offline from the lock with --no-build-isolation).
set -euo pipefail
cd "$(dirname "$0")/.."
printf 'setuptools>=68\nwheel>=0.43\n' | uv pip compile pyproject.toml - \
  --python-version 3.11 --python-platform x86_64-manylinux_2_28 \
  --generate-hashes --no-header --annotation-style line -o environment.lock
