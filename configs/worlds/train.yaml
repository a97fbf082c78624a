# the training worlds (SPEC §2: six 20 x 20 m worlds; paper §IV-D): a mix of
# every feature the benchmarks test.
family: train
description: training worlds, a mix of rough ground, obstructed tiles, dead ends, rooms and overhangs
benchmark_seed: 11
training_seeds: [11, 12, 13, 14, 15, 16]
# held-out validation worlds (issue #44): recipes are chosen and training is watched on these, never
# trained on (scripts/eval-heldout); 101-102 took the v2f diagnostics. tests/world/family_test.cc
# holds them apart from the training seeds and every benchmark family's evaluated seeds
heldout_seeds: [201, 202, 203, 204, 205, 206]
size: [20, 20]  # m, SPEC §2
ground: {resolution: 0.1}
wfc:
  tiles: tiles.yaml
  weights: {flat: 4, rough: 3, half: 0.8, corner: 0.8, inner-corner: 0.3, pillar: 0.4}
placement:
  segments: {count: 5, length: [2.0, 5.0]}
  dead_ends: {count: 2, width: [1.0, 1.6], depth: [2.5, 5.0]}
  rooms: {count: 1, size: [4.0, 6.0], doors_min: 1, doors_max: 2}
  tables: {count: 4}
  floating: {count: 4}
