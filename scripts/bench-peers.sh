#!/bin/sh
# Compiles the C reference kernels of ../shared/peers into a temporary folder and runs
# `qualmdp bench vi` beside them: bandwidth probe and CSR value iteration on the same matrix,
# the same run. Usage: scripts/bench-peers.sh [PEERS_DIR] [bench vi options...]
# (the jar: target/qualmdp.jar, built with `mvn -B -ntp package -DskipTests`).
set -eu
peers=${1:-../shared/peers}
[ $# -gt 0 ] && shift
tmp=$(mktemp -d "${TMPDIR:-/tmp}/qualmdp-peers.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
gcc -O3 -march=native -fopenmp -o "$tmp/stream" "$peers/stream.c"
gcc -O3 -march=native -fopenmp -o "$tmp/csr_vi" "$peers/csr_vi.c" -lm
java -jar target/qualmdp.jar bench vi --peer-stream "$tmp/stream" --peer-csr "$tmp/csr_vi" "$@"
