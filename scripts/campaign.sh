#!/usr/bin/env bash
# The long laboratory runs as a campaign whose state lives in the repository.
#
#   scripts/campaign.sh status  [CAMPAIGN]                 strain reached, CPU spent, CPU left
#   scripts/campaign.sh advance [CAMPAIGN] --budget SECONDS [--jobs N] [--only NAME]
#   scripts/campaign.sh advance [CAMPAIGN] --budget SECONDS --jobs N --only NAME --by-model
#                                 continues the models of one run at once, one per core
#                                 (`curvdem triaxial --only-model`): the HM part first (it
#                                 prepares), an LS part once the parts before it have
#                                 consolidated; the files are those of one process
#   scripts/campaign.sh stop    [CAMPAIGN]
#                                 stops the advances of CAMPAIGN under way cleanly: their parts get TERM
#                                 (a stop between checkpoints is safe), their CPU seconds are
#                                 logged and their runs packed, as at the end of a budget
#   scripts/campaign.sh pack    [CAMPAIGN] --only NAME [--cpu SECONDS]
#                                 packs target/campaign/NAME (a run continued by hand with
#                                 `curvdem triaxial ... --out target/campaign/NAME --resume`,
#                                 stopped at any point) into the store, logging its CPU seconds
#
# CAMPAIGN (default reference/lab/campaign/runs.txt) lists one run per line:
#   NAME  ARGUMENTS OF `curvdem triaxial` (without --out)
# Each run's state is kept in reference/lab/campaign/NAME/: the run directory's records,
# manifest and summary as they are, and its checkpoints gzip-compressed (`gzip -n`: the same
# bytes give the same file; the JSON is exact, so a resume from it is bit-identical). `advance`
# unpacks a run into target/campaign/NAME, continues it with `curvdem triaxial --resume` on one
# core per run (nice), stops it when the budget is spent — a kill between checkpoints is safe:
# the resume starts from the last checkpoint and truncates records written after it — and
# packs it back: checkpoints replaced, not accumulated. A finished run keeps its records,
# summary and final snapshot; its checkpoints are deleted. CPU seconds per advance are appended
# to NAME/cpu.log, with the wall seconds and the build's git commit.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
cmd=${1:-status}; shift || true
campaign=reference/lab/campaign/runs.txt
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then campaign=$1; shift; fi
budget=0; jobs=1; only=""; cpu_given=0; by_model=0
while [ $# -gt 0 ]; do
  case $1 in
    --budget) budget=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --cpu) cpu_given=$2; shift 2 ;;
    --by-model) by_model=1; shift ;;
    *) echo "campaign: unknown option $1" >&2; exit 2 ;;
  esac
done
store=$(dirname "$campaign")
bin=${CURVDEM:-$root/target/release/curvdem}
# the build's git commit, as `curvdem --version` prints it ("unknown" for a binary that does not)
build_of() { "$bin" --version 2>/dev/null | sed -n 's/.*(git \(.*\))$/\1/p' | grep . || echo unknown; }

runs() { grep -v '^\s*#' "$campaign" | grep -v '^\s*$'; }

# `stop`: an advance keeps its pid and its campaign file in target/campaign/advance.PID.pid. On TERM or INT it starts
# no further part, sends TERM to the `timeout` of each running part (which passes it on to
# curvdem, so that /usr/bin/time still writes the part's CPU seconds), and packs and logs as at
# the end of its budget.
stopping=0
# The descendants of process $1 whose command is `timeout` (from /proc, no procps needed).
timeouts_under() {
  local s pid comm state ppid rest kids=()
  for s in /proc/[0-9]*/stat; do
    read -r pid comm state ppid rest < "$s" 2>/dev/null || continue
    [ "$ppid" = "$1" ] && kids+=("$pid:$comm")
  done
  local k
  for k in "${kids[@]}"; do
    [ "${k#*:}" = "(timeout)" ] && echo "${k%%:*}"
    timeouts_under "${k%%:*}"
  done
  return 0
}
on_stop() {
  stopping=1
  local t
  for t in $(timeouts_under $$); do kill -TERM "$t" 2>/dev/null || true; done
}

# The last record's |εz| and the final strain of a run directory.
progress() {
  local dir=$1 args=$2 final
  final=$(echo "$args" | sed -n 's/.*--strain \([0-9.e+-]*\).*/\1/p'); final=${final:-0.40}
  local last="" f
  for f in "$dir"/*-compression.csv "$dir"/*-extension.csv "$dir"/*-constant-b.csv; do
    [ -s "$f" ] || continue
    last="$last $(basename "$f" .csv)=$(tail -n 1 "$f" | awk -F, 'NR==1{print $4}')"
  done
  echo "final $final;${last:- no shear yet}"
}

# Projected CPU seconds left for run directory $1 with $2 CPU seconds spent and final strain
# $3: the CPU spent per unit of shear strain so far (the preparation included, so that an
# early estimate is high) times the strain still to go over the scene's models × loadings;
# "?" before the first shear record.
cpu_left() {
  local dir=$1 cpu=$2 final=$3 n reached=0 f
  [ -f "$dir/scene.toml" ] || { echo "?"; return 0; }
  n=$(awk -F'[][]' '/^models *=/ {m = gsub(/"/, "", $2) / 2} /^loadings *=/ {l = gsub(/"/, "", $2) / 2} END {print m * l}' "$dir/scene.toml")
  for f in "$dir"/*-compression.csv "$dir"/*-extension.csv "$dir"/*-constant-b.csv; do
    [ -s "$f" ] || continue
    reached=$(tail -n 1 "$f" | awk -F, -v r="$reached" -v fin="$final" '{e = $4 < 0 ? -$4 : $4; if (e > fin) e = fin; print r + e}')
  done
  awk -v c="$cpu" -v r="$reached" -v n="$n" -v f="$final" 'BEGIN {if (r <= 0 || n <= 0) print "?"; else printf "%.0f\n", c * (n * f - r) / r}'
}

# `--group G --particles N` of a run's arguments: runs alike in cost.
kind() { echo "$1" | sed -n 's/.*--group \([^ ]*\).*--particles \([^ ]*\).*/\1-\2/p'; }

unpack() {
  local name=$1 work=target/campaign/$1
  rm -rf "$work"; mkdir -p "$work"
  [ -d "$store/$name" ] || return 0
  local f
  for f in "$store/$name"/*; do
    case $f in
      *.json.gz) gzip -dc "$f" > "$work/$(basename "$f" .gz)" ;;
      */cpu.log|*/README.md) ;;
      *) cp "$f" "$work/" ;;
    esac
  done
}

pack() {
  local name=$1 work=target/campaign/$1 dest=$store/$1
  mkdir -p "$dest"
  find "$dest" -maxdepth 1 -type f ! -name cpu.log ! -name README.md -delete
  local f finished=1
  for f in "$work"/*; do
    case $f in
      *.ckpt.json) finished=0; gzip -n -9 -c "$f" > "$dest/$(basename "$f").gz" ;;
      *.world.json|*.done.json) ;;
      *_end_particles.csv) gzip -n -9 -c "$f" > "$dest/$(basename "$f").gz" ;;
      *.vtk|*_contacts.csv|*_start_particles.csv) ;;
      *) [ -f "$f" ] && cp "$f" "$dest/" ;;
    esac
  done
  [ -f "$work/summary.csv" ] || finished=0
  if [ $finished = 0 ]; then
    # unfinished: the consolidated specimens and finished shears are needed to resume
    for f in "$work"/*.world.json "$work"/*.done.json; do
      [ -f "$f" ] && gzip -n -9 -c "$f" > "$dest/$(basename "$f").gz"
    done
  fi
  return 0
}

# The models of one run (its --model list, or the default), in order.
run_models() {
  local m; m=$(echo "$1" | sed -n 's/.*--model \([^ ]*\).*/\1/p')
  echo "${m:-HM,LS1,LS2}" | tr ',' ' '
}

# advance --by-model: the run's model parts on up to $jobs cores, then its summary.
advance_by_model() {
  local name=$1 work=target/campaign/$1 args deadline start m i k part ok
  args=$(runs | awk -v n="$name" '$1==n {$1=""; print substr($0,2)}')
  local models=($(run_models "$args"))
  deadline=$(( $(date +%s) + budget )); start=$(date +%s)
  unpack "$name"
  rm -f "$work".*.time
  local pids=() started=()
  # part i may start once the specimen is prepared and every LS model before it has
  # consolidated (their worlds exist), so that prep.csv gains its rows in order
  ready() {
    local i=$1 k
    [ "$i" -eq 0 ] && return 0
    ls "$work"/*-HM.world.json >/dev/null 2>&1 || return 1
    for ((k = 1; k < i; k++)); do ls "$work"/*-"${models[$k]}".world.json >/dev/null 2>&1 || return 1; done
    return 0
  }
  i=0
  while :; do
    local now left; now=$(date +%s); left=$(( deadline - now ))
    # reap finished parts
    local alive=()
    for part in "${pids[@]}"; do kill -0 "$part" 2>/dev/null && alive+=("$part"); done
    pids=("${alive[@]}")
    if [ $stopping = 0 ] && [ $i -lt ${#models[@]} ] && [ ${#pids[@]} -lt "$jobs" ] && [ $left -gt 60 ] && ready $i; then
      m=${models[$i]}
      resume=""; [ -f "$work/manifest.json" ] && resume=--resume
      # shellcheck disable=SC2086
      /usr/bin/time -f "%U %S" -o "$work.$m.time" timeout -s TERM -k 30 "$left" nice -n 10 "$bin" triaxial $args --out "$work" $resume --only-model "$m" --quiet > "$work.$m.log" 2>&1 &
      pids+=($!); i=$((i + 1))
      [ "$i" -eq 1 ] && sleep 2   # the HM part writes the manifest first
      continue
    fi
    [ ${#pids[@]} -eq 0 ] && break
    sleep 5
  done
  # every part done: one run without --only-model writes the summary
  local all_done=1
  for m in "${models[@]}"; do ls "$work"/*-"$m"-*.done.json >/dev/null 2>&1 || all_done=0; done
  ls "$work"/*.ckpt.json >/dev/null 2>&1 && all_done=0
  if [ $stopping = 0 ] && [ $all_done = 1 ] && [ $(( deadline - $(date +%s) )) -gt 30 ]; then
    # shellcheck disable=SC2086
    /usr/bin/time -f "%U %S" -o "$work.summary.time" timeout -s TERM -k 30 $(( deadline - $(date +%s) )) nice -n 10 "$bin" triaxial $args --out "$work" --resume --quiet > "$work.summary.log" 2>&1 || true
  fi
  local cpu; cpu=$(cat "$work".*.time 2>/dev/null | awk 'NF==2 {s+=$1+$2} END{printf "%.2f", s+0}')
  pack "$name"
  echo "$(date -u +%FT%TZ) $cpu $(( $(date +%s) - start )) $(build_of)" >> "$store/$name/cpu.log"
  echo "campaign: $name: $(progress "$work" "$args"); CPU $cpu s (by model)"
}

case $cmd in
  status)
    # CPU left: projected from the run's own rate (cpu_left); for a run not started, the mean
    # CPU of the finished runs of its group and size, or "?" when there are none
    spent() { [ -f "$store/$1/cpu.log" ] && awk '!/^#/ {s+=$2} END{print s+0}' "$store/$1/cpu.log" || echo 0; }
    finished() { [ -f "$store/$1/summary.csv" ] && ! ls "$store/$1"/*.ckpt.json.gz >/dev/null 2>&1; }
    alike=$(runs | while read -r name args; do if finished "$name"; then echo "$(kind "$args") $(spent "$name")"; fi; done)
    printf '%-18s %-10s %-12s %s\n' run cpu_s cpu_left_s progress
    runs | while read -r name args; do
      [ -n "$only" ] && [ "$name" != "$only" ] && continue
      cpu=$(spent "$name")
      final=$(echo "$args" | sed -n 's/.*--strain \([0-9.e+-]*\).*/\1/p'); final=${final:-0.40}
      state="not started"
      left=$(echo "$alike" | awk -v k="$(kind "$args")" '$1 == k {s += $2; n++} END {if (n) printf "%.0f\n", s / n; else print "?"}')
      if [ -d "$store/$name" ]; then
        d=$(mktemp -d); for f in "$store/$name"/*.csv "$store/$name"/scene.toml; do [ -f "$f" ] && cp "$f" "$d/"; done
        state=$(progress "$d" "$args"); left=$(cpu_left "$d" "$cpu" "$final"); rm -rf "$d"
        if finished "$name"; then state="finished; $state"; left=0; fi
      fi
      printf '%-18s %-10s %-12s %s\n' "$name" "$cpu" "$left" "$state"
    done ;;
  advance)
    [ "$budget" -gt 0 ] || { echo "campaign: advance needs --budget SECONDS" >&2; exit 2; }
    [ -x "$bin" ] || { echo "campaign: $bin missing (cargo build --release)" >&2; exit 2; }
    mkdir -p target/campaign
    echo "$$ $(realpath "$campaign")" > "target/campaign/advance.$$.pid"
    trap 'rm -f "target/campaign/advance.$$.pid"' EXIT
    trap on_stop TERM INT
    pending=()
    while read -r name args; do
      [ -n "$only" ] && [ "$name" != "$only" ] && continue
      if [ -f "$store/$name/summary.csv" ] && ! ls "$store/$name"/*.ckpt.json.gz >/dev/null 2>&1; then continue; fi
      pending+=("$name")
    done < <(runs)
    if [ $by_model = 1 ]; then
      [ -n "$only" ] || { echo "campaign: --by-model needs --only NAME" >&2; exit 2; }
      [ ${#pending[@]} -gt 0 ] || exit 0
      advance_by_model "$only"
      exit 0
    fi
    running=0
    for name in "${pending[@]}"; do
      [ $stopping = 1 ] && break
      args=$(runs | awk -v n="$name" '$1==n {$1=""; print substr($0,2)}')
      unpack "$name"
      resume=""; [ -f "target/campaign/$name/manifest.json" ] && resume=--resume
      (
        start=$(date +%s)
        # shellcheck disable=SC2086
        /usr/bin/time -f "%U %S" -o "target/campaign/$name.time" timeout -s TERM -k 30 "$budget" nice -n 10 "$bin" triaxial $args --out "target/campaign/$name" $resume --quiet > "target/campaign/$name.log" 2>&1 || true
        cpu=$(awk 'END{print $1+$2}' "target/campaign/$name.time" 2>/dev/null || echo 0)
        pack "$name"
        echo "$(date -u +%FT%TZ) $cpu $(( $(date +%s) - start )) $(build_of)" >> "$store/$name/cpu.log"
        echo "campaign: $name: $(progress "target/campaign/$name" "$args"); CPU $cpu s"
      ) &
      running=$((running + 1))
      if [ $running -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
    done
    # `wait` returns early when a stop's trap runs: wait again for the runs to pack
    while [ -n "$(jobs -p)" ]; do wait || true; done ;;
  stop)
    found=0
    for f in target/campaign/advance.*.pid; do
      [ -f "$f" ] || continue
      read -r pid of < "$f" || continue
      [ "$of" = "$(realpath "$campaign")" ] || continue
      kill -0 "$pid" 2>/dev/null || { rm -f "$f"; continue; }
      found=1
      kill -TERM "$pid"
      # the parts end within seconds (TERM), then the runs are packed (gzip of the checkpoints);
      # the advance removes its pid file as it exits (a zombie still answers `kill -0`)
      for _ in $(seq 1 600); do [ -f "$f" ] && kill -0 "$pid" 2>/dev/null || break; sleep 1; done
      if [ -f "$f" ] && kill -0 "$pid" 2>/dev/null; then echo "campaign: advance $pid still running after 600 s" >&2; exit 1; fi
      echo "campaign: advance $pid stopped"
    done
    [ $found = 1 ] || echo "campaign: no advance under way" ;;
  pack)
    [ -n "$only" ] && [ -d "target/campaign/$only" ] || { echo "campaign: pack needs --only NAME with target/campaign/NAME" >&2; exit 2; }
    pack "$only"
    echo "$(date -u +%FT%TZ) $cpu_given 0" >> "$store/$only/cpu.log" ;;
  *) echo "campaign: status, advance, stop or pack" >&2; exit 2 ;;
esac
