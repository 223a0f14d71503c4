#!/bin/sh
# Runs PLAN with two builds of `tth` and says whether every record is the same, leaving out
# what may differ by design: the wall times (`seconds` of a run and of its stages) and the
# ids (`id`, `plan`: they hash the learner's settings, which a build may spell otherwise).
# Records are compared in plan order, one JSON line each (jq); exit 0 if all are the same.
#
#   scripts/same_records.sh OLD_TTH NEW_TTH PLAN [--threads N]
set -eu
[ $# -ge 3 ] || { echo "usage: $0 OLD_TTH NEW_TTH PLAN [sweep options]" >&2; exit 2; }
old=$1 new=$2 plan=$3
shift 3
# SAME_RECORDS_DIR keeps both folders of records there (else a temporary folder, removed).
if [ -n "${SAME_RECORDS_DIR:-}" ]; then
    work=$SAME_RECORDS_DIR
    mkdir -p "$work"
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
for side in old new; do
    eval bin=\$$side
    start=$(date +%s)
    "$bin" sweep "$plan" --out "$work/$side" "$@" >/dev/null
    echo "$side: $(($(date +%s) - start)) s of wall time, $(jq -s 'map(.seconds) | add' "$work/$side/runs.jsonl") run-seconds"
done
strip='del(.id, .plan, .seconds) | .stages |= map(del(.seconds))'
# Plan order: the records are appended as runs end, so sort by the entry itself.
for side in old new; do
    jq -c "$strip" "$work/$side/runs.jsonl" | sort >"$work/$side.txt"
done
if cmp -s "$work/old.txt" "$work/new.txt"; then
    echo "same: $(wc -l <"$work/new.txt") records"
else
    echo "records differ:" >&2
    diff "$work/old.txt" "$work/new.txt" | head -c 4000 >&2
    exit 1
fi
