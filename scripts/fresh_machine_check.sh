#!/usr/bin/env bash
# The README's two commands as a new user runs them: in a fresh clone, with an empty HOME
# (so no pip or fmi-sim cache, no ~/.cache/gaitlab) and, by default, a PATH without cargo
# (a machine with only python3 and a C compiler).  Prints the wall time of each command.
#
#   scripts/fresh_machine_check.sh [--with-cargo] [--repo DIR|URL] [--ref REF] [--json FILE] [--keep]
#
#   --with-cargo  keep cargo on PATH (and the installed Rust toolchain): fmi-sim is then built
#                 by the pipeline's own job, ~10 min on 2 cores, beside the rest of the DAG
#   --repo, --ref what to clone (default: this repository, its HEAD; commit first)
#   --json FILE   also write the times there (benchmarks/fresh_machine.py reads it)
#   --keep        keep the temporary folder (the clone, its results and logs) for a look
#
# Exit status: 0 when both commands succeeded.  The machine's other settings (pip's
# configuration, proxies, compilers) are left as they are: only HOME, the caches and PATH change.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
mode=no-cargo repo=$here ref=HEAD json= keep=0
while [[ $# -gt 0 ]]; do
    case "$1" in
        --with-cargo) mode=with-cargo ;;
        --repo) repo=$2; shift ;;
        --ref) ref=$2; shift ;;
        --json) json=$(realpath -m "$2"); shift ;;
        --keep) keep=1 ;;
        -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
        *) echo "fresh_machine_check.sh: unknown argument '$1' (valid: --with-cargo, --repo DIR|URL, --ref REF, --json FILE, --keep)" >&2; exit 2 ;;
    esac
    shift
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/gaitlab-fresh.XXXXXX")
cleanup() { if [[ $keep == 1 ]]; then echo "kept $tmp" >&2; else rm -rf "$tmp"; fi; }
trap cleanup EXIT

git clone --quiet "$repo" "$tmp/gaitlab"
git -C "$tmp/gaitlab" checkout --quiet "$(git -C "$repo" rev-parse "$ref" 2>/dev/null || echo "$ref")"
commit=$(git -C "$tmp/gaitlab" rev-parse --short HEAD)
mkdir -p "$tmp/home"

# the environment of the fresh machine: empty HOME and caches; no cargo unless asked
path=$PATH
if [[ $mode == no-cargo ]]; then
    path=$(tr ':' '\n' <<<"$PATH" | while read -r d; do [[ -n $d && ! -x $d/cargo ]] && echo "$d"; done | paste -sd:)
fi
run_env=(env -u XDG_CACHE_HOME -u GAITLAB_CACHE_DIR -u GAITLAB_CACHE -u FMI_SIM -u FMI_SIM_ROOT -u PYTHONPATH -u VIRTUAL_ENV -u PIP_CACHE_DIR
         -u GAITLAB_REQUIRE_ALL_IMPORTERS HOME="$tmp/home" PATH="$path")
if [[ $mode == with-cargo ]]; then  # the Rust toolchain as installed on this machine, not under the empty HOME
    run_env+=(RUSTUP_HOME="${RUSTUP_HOME:-$HOME/.rustup}" CARGO_HOME="${CARGO_HOME:-$HOME/.cargo}")
fi
if [[ $mode == no-cargo ]] && (cd "$tmp/gaitlab" && "${run_env[@]}" bash -c 'command -v cargo' >/dev/null); then
    echo "fresh_machine_check.sh: cargo is still on PATH" >&2; exit 1
fi

timed() {  # timed NAME CMD...: run CMD in the clone, log it, print and record its wall time
    local name=$1; shift
    local t0 t1 rc=0
    t0=$(date +%s.%N)
    (cd "$tmp/gaitlab" && "${run_env[@]}" "$@") > "$tmp/$name.log" 2>&1 || rc=$?
    t1=$(date +%s.%N)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    printf '%-22s %8s s  exit %d  (log: %s)\n' "$*" "$secs" "$rc" "$tmp/$name.log"
    [[ $rc == 0 ]] || tail -25 "$tmp/$name.log" | sed 's/^/    /'
    results+=("\"$name\": {\"seconds\": $secs, \"exit\": $rc}")
    return $rc
}

echo "fresh-machine check ($mode) of gaitlab $commit in $tmp"
results=()
status=0
timed pipeline ./run pipeline || status=1
timed test ./run test || status=1
fmisim=$(cat "$tmp/gaitlab/results/fmu/fmi-sim.json" 2>/dev/null | tr -d '\n' || true)
echo "fmi-sim: ${fmisim:-no status written}"
if [[ -n $json ]]; then
    mkdir -p "$(dirname "$json")"
    printf '{"mode": "%s", "commit": "%s", %s, "fmi_sim": %s}\n' "$mode" "$commit" \
        "$(IFS=,; echo "${results[*]}")" "${fmisim:-null}" > "$json.tmp" && mv "$json.tmp" "$json"
fi
exit $status
