#!/usr/bin/env bash
# Fuzz runs of the targets in fuzz/fuzz_targets. Two modes:
#   scripts/fuzz_short.sh [TARGET...]          the CI gate: for each target, every committed
#                                              corpus input, then its share of seeded mutations
#                                              (table below, ~2 min in all on 2 cores), so the
#                                              same checkout always runs the same inputs;
#   scripts/fuzz_short.sh --time S [TARGET...] exploration: S seconds per target from a random
#                                              seed (default target: contact_geometry). Keep
#                                              what it finds: the crash input goes to
#                                              fuzz/corpus/TARGET and becomes a named test
#                                              (contact_geometry: decode it with
#                                              fuzz/src/bin/decode_case.rs into kernels/tests).
# TARGET is a name from the table, or `all`. Without targets the gate runs every target
# (checkpoint_json's corpus keeps the checkpoint whose `mass` is shorter than `pos`, which
# panicked in the step before the loader validated a restored world).
# FUZZ_RUNS=N replaces every target's mutation count, FUZZ_SEED=N the seed (default 1).
# Skips with a message when cargo-fuzz or the nightly toolchain is absent.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "fuzz_short: cargo-fuzz not installed (cargo install cargo-fuzz); skipping"; exit 0
fi
if ! cargo +nightly --version >/dev/null 2>&1; then
  echo "fuzz_short: no nightly toolchain; skipping"; exit 0
fi

# target: seeded mutations of the gate, and the longest input. The mutation counts split the
# gate's budget by each target's speed (measured exec/s on the loaded 2-core machine, in the
# commit that set them); the input lengths fit the seeds (a 12-column CSV of 8 bodies is
# 1.2 kB, a two-particle checkpoint 3 kB).
declare -A runs=([contact_geometry]=150000 [scene_toml]=20000 [lab_scene_toml]=20000 [particles_csv]=20000 [checkpoint_json]=10000)
declare -A max_len=([contact_geometry]=128 [scene_toml]=4096 [lab_scene_toml]=4096 [particles_csv]=2048 [checkpoint_json]=16384)
gate=(contact_geometry scene_toml lab_scene_toml particles_csv checkpoint_json)
all=(contact_geometry scene_toml lab_scene_toml particles_csv checkpoint_json)

explore=""
if [ "${1:-}" = "--time" ]; then
  explore="${2:?--time needs seconds}"
  shift 2
fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  if [ -n "$explore" ]; then targets=(contact_geometry); else targets=("${gate[@]}"); fi
elif [ "${targets[0]}" = "all" ]; then
  targets=("${all[@]}")
fi
for t in "${targets[@]}"; do
  if [ -z "${runs[$t]:-}" ]; then
    echo "fuzz_short: unknown target \`$t\` (one of: ${all[*]}, or all)" >&2; exit 2
  fi
done

# Build time is not counted in the budget. New inputs are written to a scratch corpus so that
# the committed one changes only by hand.
if [ ${#targets[@]} -eq 1 ]; then cargo +nightly fuzz build "${targets[0]}"; else cargo +nightly fuzz build; fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for t in "${targets[@]}"; do
  if [ -n "$explore" ]; then
    budget=(-max_total_time="$explore")
  else
    budget=(-runs="${FUZZ_RUNS:-${runs[$t]}}" -seed="${FUZZ_SEED:-1}")
  fi
  mkdir -p "$scratch/$t" "corpus/$t"
  echo "fuzz_short: $t ${budget[*]}"
  start=$SECONDS
  cargo +nightly fuzz run "$t" "$scratch/$t" "corpus/$t" -- "${budget[@]}" -max_len="${max_len[$t]}"
  echo "fuzz_short: $t done in $((SECONDS - start)) s"
done
