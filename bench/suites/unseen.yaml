# The unseen-seed suite: nine generated 300-frame loops at the network's 256x192, three scene
# families with three seeds each (101, 202, 303) that no default was tuned on. The defaults were
# chosen on seed 11 (bench/suites/speed.yaml's loops) and the TUM clip; this suite shows how far
# those choices carry (docs/slam.md, "Unseen seeds"). pho+rep, offline. No bounds: it measures
# how well defaults generalise (at reprojection sigma 1 px one living room diverged here; at 3.5 px
# the worst loop is at 0.54 % of its path), it does not guard a known value.
#   OMP_WAIT_POLICY=passive dfslam bench bench/suites/unseen.yaml --out bench_unseen
name: unseen
tables: {depth: pho+rep, trajectory: pho+rep}
sequences:
  - name: office_s101
    synth: {scene: office, motion: loop, frames: 300, seed: 101, size: 256x192}
  - name: office_s202
    synth: {scene: office, motion: loop, frames: 300, seed: 202, size: 256x192}
  - name: office_s303
    synth: {scene: office, motion: loop, frames: 300, seed: 303, size: 256x192}
  - name: living_room_s101
    synth: {scene: living_room, motion: loop, frames: 300, seed: 101, size: 256x192}
  - name: living_room_s202
    synth: {scene: living_room, motion: loop, frames: 300, seed: 202, size: 256x192}
  - name: living_room_s303
    synth: {scene: living_room, motion: loop, frames: 300, seed: 303, size: 256x192}
  - name: corridor_s101
    synth: {scene: corridor, motion: loop, frames: 300, seed: 101, size: 256x192}
  - name: corridor_s202
    synth: {scene: corridor, motion: loop, frames: 300, seed: 202, size: 256x192}
  - name: corridor_s303
    synth: {scene: corridor, motion: loop, frames: 300, seed: 303, size: 256x192}
configurations:
  - {name: pho+rep, factors: pho+rep}
