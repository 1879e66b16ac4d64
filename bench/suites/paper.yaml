# The paper's evaluation (DeepFactors, RA-L 2020, Tables I-III) on the public datasets, plus
# generated stand-ins that run without any download. docs/bench.md says where each dataset comes
# from and how to lay it out under the data root:
#   dfslam bench bench/suites/paper.yaml --data-root /data/datasets --out bench_paper
# Sequences whose folder is absent are listed as "not present" with the path looked for.
name: paper
data_root: /data/datasets
# Table II: the full system. Table III: the paper disabled the geometric factor there.
tables: {depth: all, trajectory: pho+rep}
sequences:
  # Table I (factor ablation): ScanNet validation scenes, SensReader exports.
  - {name: scannet_0565_00, dataset: scannet/scene0565_00, kind: scannet, paper: scannet/scene0565_00}
  - {name: scannet_0084_00, dataset: scannet/scene0084_00, kind: scannet, paper: scannet/scene0084_00}
  - {name: scannet_0606_02, dataset: scannet/scene0606_02, kind: scannet, paper: scannet/scene0606_02}
  # Table II (keyframe depth): ICL-NUIM (TUM-compatible release) and TUM fr3.
  - {name: icl_office0, dataset: icl/office_room_traj0_frei_png, kind: icl, paper: icl/office0}
  - {name: icl_office1, dataset: icl/office_room_traj1_frei_png, kind: icl, paper: icl/office1}
  - {name: icl_living0, dataset: icl/living_room_traj0_frei_png, kind: icl, paper: icl/living0}
  - {name: icl_living1, dataset: icl/living_room_traj1_frei_png, kind: icl, paper: icl/living1}
  - {name: fr3_long_office, dataset: tum/rgbd_dataset_freiburg3_long_office_household, kind: tum,
     paper: tum/fr3_long_office_household}
  - {name: fr3_nostructure_near_loop, dataset: tum/rgbd_dataset_freiburg3_nostructure_texture_near_withloop,
     kind: tum, paper: tum/fr3_nostructure_texture_near_withloop}
  - {name: fr3_structure_far, dataset: tum/rgbd_dataset_freiburg3_structure_texture_far, kind: tum,
     paper: tum/fr3_structure_texture_far}
  # Table III (trajectory): TUM fr1 validation sequences.
  - {name: fr1_360, dataset: tum/rgbd_dataset_freiburg1_360, kind: tum, paper: tum/fr1_360}
  - {name: fr1_desk, dataset: tum/rgbd_dataset_freiburg1_desk, kind: tum, paper: tum/fr1_desk}
  - {name: fr1_desk2, dataset: tum/rgbd_dataset_freiburg1_desk2, kind: tum, paper: tum/fr1_desk2}
  - {name: fr1_rpy, dataset: tum/rgbd_dataset_freiburg1_rpy, kind: tum, paper: tum/fr1_rpy}
  - {name: fr1_xyz, dataset: tum/rgbd_dataset_freiburg1_xyz, kind: tum, paper: tum/fr1_xyz}
  # Generated stand-ins (no paper numbers: different scenes): ICL-like room loops, the flat
  # textured wall of fr3 nostructure_texture_near, a structured scene seen from afar.
  - name: synth_living_room_loop
    synth: {scene: living_room, motion: loop, frames: 300, seed: 11, size: 320x240}
  - name: synth_office_loop
    synth: {scene: office, motion: loop, frames: 300, seed: 12, size: 320x240}
  - name: synth_textured_wall
    synth: {scene: textured_wall, motion: xyz, frames: 300, seed: 13, size: 320x240}
  - name: synth_corridor_far
    synth: {scene: corridor, motion: tour, frames: 300, seed: 14, size: 320x240}
configurations:
  - {name: pho, factors: pho}
  - {name: pho+rep, factors: pho+rep}
  - {name: pho+geo, factors: pho+geo}
  - {name: all, factors: all}
