#!/usr/bin/env bash
# Reproduction of Zhao, Evans & Zhou (2018) at the paper's size (~5000 particles), outside CI.
# Results go to ${OUT:-repro}/<group>/; compare them with reference/REPRODUCTION.md.
#
#   scripts/reproduce.sh            # all runs, one after the other
#   scripts/reproduce.sh G1         # one group
#   RESUME=1 scripts/reproduce.sh   # continue interrupted runs from their checkpoints
#   SCENE=reference/lab/prep-overlap.toml scripts/reproduce.sh G1   # the paper's step (a) taken
#                                   # literally (matches its G1 void ratios at 5000 spheres)
#
# Runs: G1, G2, G3 x (HM, LS1, LS2) in axisymmetric compression to 40 % axial strain
# (Figs 4-12, Table 3); G3 x (HM, LS1, LS2) in axisymmetric extension and constant-b (b = 0.5)
# compression (Fig. 13). Every other parameter is the paper's default (reference/lab/paper.toml).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-repro}
N=${PARTICLES:-5000}
SCENE=${SCENE:-reference/lab/paper.toml}
groups=("${@:-G1 G2 G3}")
resume=()
[ "${RESUME:-0}" = 1 ] && resume=(--resume)

cargo build --release --bin curvdem
bin=target/release/curvdem

for g in ${groups[*]}; do
  loadings=compression
  [ "$g" = G3 ] && loadings=compression,extension,constant-b
  /usr/bin/time -v "$bin" triaxial --scene "$SCENE" --group "$g" --particles "$N" \
    --model HM,LS1,LS2 --loading "$loadings" --out "$OUT/$g" "${resume[@]}" 2> >(tee "$OUT-$g.stderr.log" >&2)
done

# Figures of all groups together (Fig. 2, 4, 5, 9-13).
"$bin" plot "$OUT"/G1 "$OUT"/G2 "$OUT"/G3 --out "$OUT/plots" || true
echo "summaries: $OUT/*/summary.txt; figures: $OUT/plots"
