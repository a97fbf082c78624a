# Corridor (paper §V-A, Fig. 5): the direct path is blocked by walls, with
# dead-end corridors. few obstructed tiles and no overhangs. two long barriers
# across the world, open at both ends, obstruct the direct path on every seed
# (issue #24: mean l / straight 1.26-1.43 over seeds 1001-1010, against 1.07-1.13
# without them; docs/RESULTS.md).
family: corridor
description: walls across the direct path and dead-end corridors
benchmark_seed: 1001
# held-out worlds of this family (SPEC Departures 11, issue #44): a recipe is checked and chosen on
# these, never on the benchmark's own seeds (benchmark_seed and the next 9, `eval nav --worlds`);
# scripts/eval-heldout with HIPAN_FAMILY=corridor. tests/world/family_test.cc holds them apart
heldout_seeds: [1101, 1102, 1103, 1104, 1105, 1106]
size: [20, 20]
ground: {resolution: 0.1}
wfc:
  tiles: tiles.yaml
  weights: {flat: 6, rough: 2, half: 0.15, corner: 0.15, inner-corner: 0.0, pillar: 0.1}
placement:
  barriers: {count: 2, coverage: [0.75, 0.8], anchor: centre, pockets: 0}  # across the world, centred (issue #24)
  wall_spacing: 1.5                # no crossing or nested walls (calibration, docs/RESULTS.md)
  segments: {count: 8, length: [4.0, 8.0], axis_aligned_prob: 1.0}
  dead_ends: {count: 5, width: [1.2, 1.8], depth: [3.0, 6.0]}
  rooms: {count: 0}
  tables: {count: 0}
  floating: {count: 0}
