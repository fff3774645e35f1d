#!/bin/sh
# Instructions per call of each special/HM kernel under callgrind (load-immune):
# (I(reps=100) - I(reps=0)) / (100 x inputs). Run from the workspace root after
#   cargo build --release --example icount_special
set -e
B=target/release/examples/icount_special
for k in hm-sphere elliptic-accurate elliptic-paper ratio-accurate ratio-paper hm-accurate hm-paper; do
  i0=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $B $k 0 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,)
  i1=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $B $k 100 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,)
  n=$($B $k 0 2>&1 | sed -n 's/inputs //p')
  echo "$k $(( (i1 - i0) / (100 * n) ))"
done
