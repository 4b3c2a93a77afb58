#!/usr/bin/env bash
# experiments/configs/full_b_continue.yaml end to end and resumable (rerun it after any
# interruption): 6 more epochs from runs/full_b's weights into runs/full_b2, then its threshold
# calibrated on validation (runs/full_b2/calibrated.pt, results/full_b2/calibrate.md).
#   nohup experiments/full_b_continue.sh > runs/full_b_continue.log 2>&1 &
exec env PORT=29611 "$(dirname "$0")/continue_run.sh" experiments/configs/full_b_continue.yaml \
  runs/full_b/checkpoint.pt runs/full_b2
