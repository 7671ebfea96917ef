#!/usr/bin/env bash
# Regenerate environment.lock from pyproject.toml (plus the build backend, so that
# the package itself installs offline from the lock with --no-build-isolation), and
# environment-lab.lock: the same plus the optional extra `lab` (JupyterLab, for
# `./run lab`), constrained by environment.lock so that every package the two share
# keeps its pin -- installing the extra into .venv never changes what the pipeline runs.
set -euo pipefail
cd "$(dirname "$0")/.."
compile() {
  printf 'setuptools>=68\nwheel>=0.43\n' | uv pip compile pyproject.toml - \
    --python-version 3.11 --python-platform x86_64-manylinux_2_28 \
    --generate-hashes --no-header --annotation-style line "$@"
}
compile -o environment.lock
compile --extra lab --constraint environment.lock -o environment-lab.lock
