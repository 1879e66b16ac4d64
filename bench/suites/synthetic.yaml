# Every generated scene family x motion family (6 x 7 = 42 sequences of 150 frames at 320x240),
# one configuration (the default factors): where the system is strong and where it breaks.
#   dfslam bench bench/suites/synthetic.yaml --out bench_synthetic
name: synthetic
sequences:
  - {name: office_xyz, synth: {scene: office, motion: xyz, frames: 150, seed: 101, size: 320x240}}
  - {name: office_rpy, synth: {scene: office, motion: rpy, frames: 150, seed: 102, size: 320x240}}
  - {name: office_360, synth: {scene: office, motion: 360, frames: 150, seed: 103, size: 320x240}}
  - {name: office_desk, synth: {scene: office, motion: desk, frames: 150, seed: 104, size: 320x240}}
  - {name: office_loop, synth: {scene: office, motion: loop, frames: 150, seed: 105, size: 320x240}}
  - {name: office_fast, synth: {scene: office, motion: fast, frames: 150, seed: 106, size: 320x240}}
  - {name: office_tour, synth: {scene: office, motion: tour, frames: 150, seed: 107, size: 320x240}}
  - {name: living_room_xyz, synth: {scene: living_room, motion: xyz, frames: 150, seed: 108, size: 320x240}}
  - {name: living_room_rpy, synth: {scene: living_room, motion: rpy, frames: 150, seed: 109, size: 320x240}}
  - {name: living_room_360, synth: {scene: living_room, motion: 360, frames: 150, seed: 110, size: 320x240}}
  - {name: living_room_desk, synth: {scene: living_room, motion: desk, frames: 150, seed: 111, size: 320x240}}
  - {name: living_room_loop, synth: {scene: living_room, motion: loop, frames: 150, seed: 112, size: 320x240}}
  - {name: living_room_fast, synth: {scene: living_room, motion: fast, frames: 150, seed: 113, size: 320x240}}
  - {name: living_room_tour, synth: {scene: living_room, motion: tour, frames: 150, seed: 114, size: 320x240}}
  - {name: corridor_xyz, synth: {scene: corridor, motion: xyz, frames: 150, seed: 115, size: 320x240}}
  - {name: corridor_rpy, synth: {scene: corridor, motion: rpy, frames: 150, seed: 116, size: 320x240}}
  - {name: corridor_360, synth: {scene: corridor, motion: 360, frames: 150, seed: 117, size: 320x240}}
  - {name: corridor_desk, synth: {scene: corridor, motion: desk, frames: 150, seed: 118, size: 320x240}}
  - {name: corridor_loop, synth: {scene: corridor, motion: loop, frames: 150, seed: 119, size: 320x240}}
  - {name: corridor_fast, synth: {scene: corridor, motion: fast, frames: 150, seed: 120, size: 320x240}}
  - {name: corridor_tour, synth: {scene: corridor, motion: tour, frames: 150, seed: 121, size: 320x240}}
  - {name: tabletop_xyz, synth: {scene: tabletop, motion: xyz, frames: 150, seed: 122, size: 320x240}}
  - {name: tabletop_rpy, synth: {scene: tabletop, motion: rpy, frames: 150, seed: 123, size: 320x240}}
  - {name: tabletop_360, synth: {scene: tabletop, motion: 360, frames: 150, seed: 124, size: 320x240}}
  - {name: tabletop_desk, synth: {scene: tabletop, motion: desk, frames: 150, seed: 125, size: 320x240}}
  - {name: tabletop_loop, synth: {scene: tabletop, motion: loop, frames: 150, seed: 126, size: 320x240}}
  - {name: tabletop_fast, synth: {scene: tabletop, motion: fast, frames: 150, seed: 127, size: 320x240}}
  - {name: tabletop_tour, synth: {scene: tabletop, motion: tour, frames: 150, seed: 128, size: 320x240}}
  - {name: textured_wall_xyz, synth: {scene: textured_wall, motion: xyz, frames: 150, seed: 129, size: 320x240}}
  - {name: textured_wall_rpy, synth: {scene: textured_wall, motion: rpy, frames: 150, seed: 130, size: 320x240}}
  - {name: textured_wall_360, synth: {scene: textured_wall, motion: 360, frames: 150, seed: 131, size: 320x240}}
  - {name: textured_wall_desk, synth: {scene: textured_wall, motion: desk, frames: 150, seed: 132, size: 320x240}}
  - {name: textured_wall_loop, synth: {scene: textured_wall, motion: loop, frames: 150, seed: 133, size: 320x240}}
  - {name: textured_wall_fast, synth: {scene: textured_wall, motion: fast, frames: 150, seed: 134, size: 320x240}}
  - {name: textured_wall_tour, synth: {scene: textured_wall, motion: tour, frames: 150, seed: 135, size: 320x240}}
  - {name: low_texture_xyz, synth: {scene: low_texture, motion: xyz, frames: 150, seed: 136, size: 320x240}}
  - {name: low_texture_rpy, synth: {scene: low_texture, motion: rpy, frames: 150, seed: 137, size: 320x240}}
  - {name: low_texture_360, synth: {scene: low_texture, motion: 360, frames: 150, seed: 138, size: 320x240}}
  - {name: low_texture_desk, synth: {scene: low_texture, motion: desk, frames: 150, seed: 139, size: 320x240}}
  - {name: low_texture_loop, synth: {scene: low_texture, motion: loop, frames: 150, seed: 140, size: 320x240}}
  - {name: low_texture_fast, synth: {scene: low_texture, motion: fast, frames: 150, seed: 141, size: 320x240}}
  - {name: low_texture_tour, synth: {scene: low_texture, motion: tour, frames: 150, seed: 142, size: 320x240}}
configurations:
  - {name: pho+rep, factors: pho+rep}
