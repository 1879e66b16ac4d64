# The speed suite: frames per second of the whole system at the network's 256x192 on the three
# generated 300-frame loops of docs/slam.md, offline with the default factors (pho+rep, issue 11's
# 30 frames/s target) and with all of them, and the frames the realtime mode drops. The machine's
# speed moves by +-20 % between minutes: run it with repeats, training and builds paused, and
# compare medians only within one run (`dfslam bench compare` knows the spread).
#   OMP_WAIT_POLICY=passive dfslam bench bench/suites/speed.yaml --out bench_speed --repeat 3
name: speed
tables: {depth: all, trajectory: pho+rep}
sequences:
  - name: office_loop_256
    synth: {scene: office, motion: loop, frames: 300, seed: 11, size: 256x192}
  - name: living_room_loop_256
    synth: {scene: living_room, motion: loop, frames: 300, seed: 11, size: 256x192}
  - name: corridor_loop_256
    synth: {scene: corridor, motion: loop, frames: 300, seed: 11, size: 256x192}
configurations:
  - {name: pho+rep, factors: pho+rep}
  - {name: all, factors: all}
  - {name: pho+rep-realtime, factors: pho+rep, realtime: true}
