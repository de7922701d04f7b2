#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for a bounded time on a
# seed corpus made of the shipped networks and the test inputs. Fails on any crash, leak or hang.
#   scripts/fuzz.sh [SECONDS]      (default 60 per target)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCSF_BUILD_FUZZERS=ON -DCSF_SANITIZE=address,undefined -DCSF_BUILD_TESTS=OFF -DCSF_BUILD_BENCH=OFF \
  -DCSF_BUILD_EXAMPLES=OFF
cmake --build build/fuzz --target ebn_fuzzer

corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp fuzz/seeds/* "$corpus"/
find networks tests -name '*.ebn' -exec cp {} "$corpus"/ \; 2>/dev/null || true
mkdir -p build/fuzz/artifacts
build/fuzz/bin/ebn_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/ "$corpus"
echo "fuzz: ebn_fuzzer ran ${seconds}s without a crash, leak or hang"
