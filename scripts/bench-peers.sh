#!/bin/sh
# Compiles the C reference kernels of ../shared/peers into a temporary folder and runs
# the value-iteration benchmark (`io.github.qualmdp.bench.BenchMain vi`) beside them: bandwidth
# probe and CSR value iteration on the same matrix, in the same run.
# Usage: scripts/bench-peers.sh [PEERS_DIR] [BenchMain vi options...]
# (the jar: target/qualmdp.jar, built with `mvn -B -ntp package -DskipTests`).
set -eu
peers=${1:-../shared/peers}
[ $# -gt 0 ] && shift
tmp=$(mktemp -d "${TMPDIR:-/tmp}/qualmdp-peers.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
gcc -O3 -march=native -fopenmp -o "$tmp/stream" "$peers/stream.c"
gcc -O3 -march=native -fopenmp -o "$tmp/csr_vi" "$peers/csr_vi.c" -lm
java -cp target/qualmdp.jar io.github.qualmdp.bench.BenchMain vi --peer-stream "$tmp/stream" --peer-csr "$tmp/csr_vi" "$@"
