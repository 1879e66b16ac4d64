# The quick suite: a few minutes on a laptop CPU. Two generated sequences (320x240, the network
# camera's field of view) and the 37 shared TUM frames, under the four factor sets of Table I.
# Run: dfslam bench bench/suites/quick.yaml --out bench_quick
name: quick
data_root: ../../../shared/data   # relative to this file: the project's shared data folder
tables: {depth: all, trajectory: pho+rep}
sequences:
  - name: office_loop
    synth: {scene: office, motion: loop, frames: 120, seed: 1, size: 320x240}
  - name: textured_wall_xyz
    synth: {scene: textured_wall, motion: xyz, frames: 90, seed: 2, size: 320x240}
  # The first 37 frames of TUM fr1/xyz: too short to stand beside the paper's fr1/xyz row, so
  # it carries no `paper:` id.
  - name: tum_fr1_xyz_head
    dataset: tum_fr1_xyz_head
    kind: tum
configurations:
  - {name: pho, factors: pho}
  - {name: pho+rep, factors: pho+rep}
  - {name: pho+geo, factors: pho+geo}
  - {name: all, factors: all}
