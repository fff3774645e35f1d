#!/usr/bin/env bash
# The test command of the README: the whole workspace's tests.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
