#!/usr/bin/env bash
# Fuzz run of the contact-geometry target. Two modes:
#   scripts/fuzz_short.sh              the CI gate: every committed corpus input, then RUNS
#                                      mutations (default 300 000, ~30 s) from a fixed seed,
#                                      so the same checkout always runs the same inputs;
#   scripts/fuzz_short.sh --time S     exploration: S seconds from a random seed. Keep what it
#                                      finds: the crash input goes to fuzz/corpus/contact_geometry
#                                      and its decoded case (fuzz/src/bin/decode_case.rs) becomes
#                                      a test in kernels/tests.
# Skips with a message when cargo-fuzz or the nightly toolchain is absent.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "fuzz_short: cargo-fuzz not installed (cargo install cargo-fuzz); skipping"; exit 0
fi
if ! cargo +nightly --version >/dev/null 2>&1; then
  echo "fuzz_short: no nightly toolchain; skipping"; exit 0
fi
if [ "${1:-}" = "--time" ]; then
  budget=(-max_total_time="${2:?--time needs seconds}")
else
  budget=(-runs="${FUZZ_RUNS:-300000}" -seed="${FUZZ_SEED:-1}")
fi
# Build time is not counted in the budget. New inputs are written to a scratch corpus so that
# the committed one changes only by hand.
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cargo +nightly fuzz build contact_geometry
cargo +nightly fuzz run contact_geometry "$scratch" corpus/contact_geometry -- "${budget[@]}" -max_len=128
