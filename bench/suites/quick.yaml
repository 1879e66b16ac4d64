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
# Regression bounds, checked after the runs; CI runs this suite (the ctest bench_quick_suite) and
# fails when one is violated. They are loose on purpose, to catch a broken system (tracking lost, a
# diverging map, garbage depth) and not noise or a few millimetres of drift (`dfslam bench compare`
# is for those): each ATE bound is 3-5 times the worst value measured when it was set (in the
# comments; docs/results.md) and at most half of what a camera that never moves scores after the
# Sim(3) alignment (the path's RMS spread: office_loop 0.15 m, textured_wall_xyz 0.08 m, the TUM
# clip 0.12 m, which is why its bound is 0.06 m rather than 0.1 m). pc110 is a fraction here; its
# floors are far below the values measured, the TUM clip's (0.1) only catches depth that is far
# off. No frame was lost in any run; `lost` catches a system that tracks a few frames well.
bounds:
  - {metric: ate_rmse_m, sequence: office_loop, max: 0.05}         # measured 0.008-0.011 m
  - {metric: ate_rmse_m, sequence: textured_wall_xyz, max: 0.02}   # measured 0.002-0.004 m
  - {metric: ate_rmse_m, sequence: tum_fr1_xyz_head, max: 0.06}    # measured 0.015-0.021 m
  - {metric: depth_pc110, sequence: office_loop, min: 0.5}         # measured 0.88-0.94
  - {metric: depth_pc110, sequence: textured_wall_xyz, min: 0.8}   # measured 0.998-1.0
  - {metric: depth_pc110, sequence: tum_fr1_xyz_head, min: 0.1}    # measured 0.27-0.70
  - {metric: lost, max: 5}                                         # measured 0 everywhere
