#!/bin/sh
# The shipped pose recipe trained with jitter seeds 1..5 and scored through the engine on the
# Penn-Fudan dev people, on the annotated boxes and on a detector's matched boxes; prints every
# seed and the mean and standard deviation over the seeds.
#   models/pose/pose_seeds.sh [UBD] [DETECTOR_BLOB] [DATA_DIR]
# (defaults: build/release/bin/ubd-offline, models/shipped/ubd_upperbody_b.ubm, ../shared/data)
set -eu
UBD=${1:-build/release/bin/ubd-offline}
DET=${2:-models/shipped/ubd_upperbody_b.ubm}
DATA=${3:-../shared/data}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for seed in 1 2 3 4 5; do
  "$UBD" train-pose --data "$DATA" --mix inria+viper+mit+peta --features ms-c --classifier linear --lambdas 3 \
    --jitter 2 --jitter-shift 0.14 --jitter-scale 0.22 --jitter-seed "$seed" --mirror-test --threads 1 \
    --out "$WORK/pose_$seed.ubm" > "$WORK/train_$seed.txt" 2> /dev/null
  "$UBD" eval-pose --data "$DATA" --pose-model "$WORK/pose_$seed.ubm" --detector "$DET" --out "$WORK/eval_$seed" \
    > /dev/null 2>&1
  # rows: | annotated | n | acc1 [lo, hi] | acc2 [lo, hi] |
  grep '^| annotated\|^| detected' "$WORK/eval_$seed/pose_model_eval.md" | \
    awk -v s="$seed" -F'|' '{split($4, a, " "); split($5, b, " ");
      kind = $2 ~ /annotated/ ? "annotated" : "detected";
      printf "seed %s %-10s n %s acc.1 %s acc.2 %s\n", s, kind, $3, a[1], b[1]}'
done | tee "$WORK/all.txt"
awk '{k=$3; n[k]++; s1[k]+=$7; q1[k]+=$7*$7; s2[k]+=$9; q2[k]+=$9*$9}
     END {for (k in n) {m1=s1[k]/n[k]; m2=s2[k]/n[k];
          printf "%-10s acc.1 %.3f ± %.3f  acc.2 %.3f ± %.3f  (%d seeds)\n", k, m1, sqrt((q1[k]-n[k]*m1*m1)/(n[k]-1)),
                 m2, sqrt((q2[k]-n[k]*m2*m2)/(n[k]-1)), n[k]}}' "$WORK/all.txt"
