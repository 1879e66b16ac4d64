#!/usr/bin/env bash
# Saves the state of a long training (scripts/train_long.sh ROOT) into the repository, in
# models/training: the checkpoint (weights, Adam state, iteration), the training log, the network
# configuration and the best weights on the real clip (best/). ROOT lives outside the repository and
# is lost when a session's machine is replaced; the training data is not saved because train_long.sh
# regenerates it from fixed seeds. A later train_long.sh with a ROOT that has no checkpoint resumes
# from models/training. Commit models/training afterwards.
#
#   scripts/keep_training.sh ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
root=${1:?usage: keep_training.sh ROOT}
model=$root/model
for f in checkpoint.pt training_log.txt config.json; do
  [ -f "$model/$f" ] || { echo "keep_training.sh: $model/$f is missing: not a training folder" >&2; exit 1; }
done
dest=$here/models/training
tmp=$dest.tmp
rm -rf "$tmp"
mkdir -p "$tmp"
cp "$model/checkpoint.pt" "$model/training_log.txt" "$model/config.json" "$tmp/"
[ -d "$model/best" ] && cp -r "$model/best" "$tmp/best"
[ -f "$root/learning_curve.png" ] && cp "$root/learning_curve.png" "$tmp/"
rm -rf "$dest"
mv "$tmp" "$dest"
echo "kept the checkpoint of $root in $dest"
