# Complex-1 (paper §V-A, Fig. 5): dense clutter, overhangs and intricate
# layouts; needs posture adaptation and long-horizon traversal.
family: complex-1
description: dense clutter, overhangs, dead ends and rooms
benchmark_seed: 3001
# held-out worlds of this family (SPEC Departures 11, issue #44): a recipe is checked and chosen on
# these, never on the benchmark's own seeds (benchmark_seed and the next 9, `eval nav --worlds`);
# scripts/eval-heldout with HIPAN_FAMILY=complex-1. tests/world/family_test.cc holds them apart
heldout_seeds: [3101, 3102, 3103, 3104, 3105, 3106]
size: [20, 20]
ground: {resolution: 0.1}
wfc:
  tiles: tiles.yaml
  weights: {flat: 3, rough: 3, half: 1.0, corner: 1.0, inner-corner: 0.4, pillar: 0.6}
placement:
  segments: {count: 8, length: [2.0, 5.0], axis_aligned_prob: 0.7}
  dead_ends: {count: 3, width: [1.0, 1.6], depth: [2.5, 5.0]}
  rooms: {count: 1, size: [4.0, 6.0], doors_min: 1, doors_max: 2}
  tables: {count: 6}
  floating: {count: 6}
