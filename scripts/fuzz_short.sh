#!/usr/bin/env bash
# Short fuzz run of the contact-geometry target (for CI): at most $1 seconds (default 60).
# Skips with a message when cargo-fuzz or the nightly toolchain is absent.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs="${1:-60}"
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "fuzz_short: cargo-fuzz not installed (cargo install cargo-fuzz); skipping"; exit 0
fi
if ! cargo +nightly --version >/dev/null 2>&1; then
  echo "fuzz_short: no nightly toolchain; skipping"; exit 0
fi
# Build time is not counted in the budget; the run itself is capped.
cargo +nightly fuzz build contact_geometry
cargo +nightly fuzz run contact_geometry corpus/contact_geometry -- -max_total_time="$secs" -max_len=128
