#!/usr/bin/env bash
# Long training of the depth-code network on streamed synthetic data, in the background:
# generates the training set chunk by chunk (each chunk new scenes with real furniture from
# Debian's sweethome3d-furniture when installed) and trains a round after each chunk, resuming
# from the checkpoint, on every chunk made so far (read from disk per batch). Validates on held-out
# generated scenes and on the real TUM clip every train.validate_every iterations; the weights with
# the best real-clip prediction are kept in ROOT/model/best. A learning-curve PNG is rewritten
# after every round. Safe to kill and run again: finished chunks are kept, training resumes.
#
#   setsid nohup nice -n 19 scripts/train_long.sh ROOT [CHUNKS] >> ROOT/run.log 2>&1 &
#
# 100 chunks (default) are 5,000 scenes and 100,000 frames (about 12 GB).
#
# ROOT (outside the repository) gets data/chunk_NNN, val/, model/, learning_curve.png, run.log.
# A ROOT without a checkpoint starts from the state kept in the repository (models/training, written
# by scripts/keep_training.sh ROOT), so a training survives the loss of ROOT with a session's machine.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
root=${1:?usage: train_long.sh ROOT [CHUNKS]}
chunks=${2:-100}
bin=${DFSLAM_BIN:-$here/build/apps/dfslam}
real=${DFSLAM_REAL_CLIP:-$here/../shared/data/tum_fr1_xyz_head}
frames_per_chunk=${FRAMES_PER_CHUNK:-1000}   # 50 scenes x 2 clips x 10 frames
iters_per_chunk=${ITERS_PER_CHUNK:-1000}
# LEARNING_RATE (default 0.002) changes Adam's rate from the next round on; the checkpoint resumes.
# WEIGHT_AVERAGE (default 0.998) is the decay of the moving average of the weights that is
# validated and saved (train.weight_average; 0: off); a checkpoint without one starts it.
# Debian's python3 has matplotlib (python3-matplotlib); a pyenv python3 first in PATH may not.
python=${PYTHON:-$( [ -x /usr/bin/python3 ] && echo /usr/bin/python3 || echo python3 )}
mkdir -p "$root/data"
# `nice` alone does not yield to other sessions where the kernel groups processes by session
# (autogroup: a job started with setsid or nohup from another shell gets an equal share of the
# CPU, whatever its nice value); lowering the group's own priority does. Only when this script
# leads its own session (setsid), so that a terminal it was started from keeps its priority.
if [ -w /proc/self/autogroup ] && [ "$(ps -o sid= -p $$ | tr -d ' ')" = "$$" ]; then
  echo 19 > /proc/self/autogroup 2>/dev/null || true
fi
kept=$here/models/training
if [ ! -f "$root/model/checkpoint.pt" ] && [ -f "$kept/checkpoint.pt" ]; then
  mkdir -p "$root/model"
  cp -r "$kept"/. "$root/model/"
  echo "$(date -u +%FT%TZ) starting from the state kept in $kept (the trainer logs the iteration it resumes at)"
fi
export OMP_WAIT_POLICY=passive
cfg=$root/config.yaml
cat > "$cfg" <<YAML
synth:
  scene:
    furniture_folder: auto
    furniture_max_obj_kb: 1500
    texture_folder: auto
train:
  batch_size: 8
  learning_rate: ${LEARNING_RATE:-0.002}
  lr_decay_start: 1.0
  weight_average: ${WEIGHT_AVERAGE:-0.998}
  validate_every: 500
  checkpoint_every: 100
  in_memory_frames: 0
YAML
gen() {  # gen OUT FRAMES SEED
  if [ ! -f "$1/clips.txt" ]; then
    "$bin" --config "$cfg" synth training --frames "$2" --clip-frames 10 --clips-per-scene 2 --seed "$3" \
      --out "$1" --force --quiet
  fi
}
gen "$root/val" 400 999999
eval_args=()
[ -d "$real" ] && eval_args=(--eval "$real")
for ((k = 0; k < chunks; ++k)); do
  chunk=$(printf '%s/data/chunk_%03d' "$root" "$k")
  echo "$(date -u +%FT%TZ) chunk $k: generating $chunk"
  gen "$chunk" "$frames_per_chunk" $((1000 + k))
  target=$(( (k + 1) * iters_per_chunk ))
  done_it=$(grep -o '^it [0-9]*' "$root/model/training_log.txt" 2>/dev/null | tail -1 | cut -d' ' -f2 || true)
  if [ -n "$done_it" ] && [ "$done_it" -ge "$target" ]; then continue; fi
  echo "$(date -u +%FT%TZ) chunk $k: training to iteration $target on $((k + 1)) chunks"
  "$bin" --config "$cfg" train "$root"/data/chunk_* --val "$root/val" "${eval_args[@]}" --out "$root/model" \
    --iterations "$target" || echo "$(date -u +%FT%TZ) training round failed (rc $?)"
  "$python" "$here/scripts/plot_training.py" "$root/model/training_log.txt" "$root/learning_curve.png" || true
done
echo "$(date -u +%FT%TZ) all $chunks chunks done"
