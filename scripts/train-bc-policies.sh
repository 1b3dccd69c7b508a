#!/usr/bin/env bash
# Trains the shipped behaviour-cloning policies: every basic task of `domain-infer tasks` with each
# feature kind, on the task's training problems (30 oracle solves with 2-4 objects, seed 0, as for
# the relevance estimators), seed 0, with the hyperparameter search (`bc train --search`: the same
# four candidates for every task and kind, the lowest held-out loss kept), into
# data/models/bc/<task>-<features>.pt. Deterministic: the same build writes the same files. Two
# trainings run at a time.
#   scripts/train-bc-policies.sh [BINARY [OUTPUT_DIR]]
set -euo pipefail
bin=${1:-build/domain-infer}
out=${2:-data/models/bc}
mkdir -p "$out"
tasks=$("$bin" tasks | awk '$2 == "basic" { print $1 }')
pids=()
for task in $tasks; do
  for features in logical continuous hybrid; do
    "$bin" bc train --task "$task" --features "$features" --seed 0 --search -q \
      -o "$out/$task-$features.pt" &
    pids+=($!)
    if (( ${#pids[@]} >= 2 )); then
      wait "${pids[0]}"
      pids=("${pids[@]:1}")
    fi
  done
done
for pid in "${pids[@]}"; do
  wait "$pid"
done
