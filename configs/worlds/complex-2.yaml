# Complex-2 (paper §V-A, Fig. 5): like Complex-1, denser and more intricate.
family: complex-2
description: denser clutter, more overhangs, dead ends and rooms
benchmark_seed: 4001
# held-out worlds of this family (SPEC Departures 11, issue #44): a recipe is checked and chosen on
# these, never on the benchmark's own seeds (benchmark_seed and the next 9, `eval nav --worlds`);
# scripts/eval-heldout with HIPAN_FAMILY=complex-2. tests/world/family_test.cc holds them apart
heldout_seeds: [4101, 4102, 4103, 4104, 4105, 4106]
size: [20, 20]
ground: {resolution: 0.1}
wfc:
  tiles: tiles.yaml
  weights: {flat: 3, rough: 3, half: 1.2, corner: 1.2, inner-corner: 0.5, pillar: 0.8}
placement:
  segments: {count: 12, length: [2.0, 5.0], axis_aligned_prob: 0.6}
  dead_ends: {count: 4, width: [1.0, 1.6], depth: [2.5, 5.0]}
  rooms: {count: 2, size: [4.0, 6.0], doors_min: 1, doors_max: 2}
  tables: {count: 8}
  floating: {count: 8}
