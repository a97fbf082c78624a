# Room (paper §V-A, Fig. 5): semi-enclosed rooms, with overhanging obstacles
# in the middle of the map; going under them is the efficient path.
family: room
description: semi-enclosed rooms and overhangs in the middle of the map
benchmark_seed: 2001
# held-out worlds of this family (SPEC Departures 11, issue #44): a recipe is checked and chosen on
# these, never on the benchmark's own seeds (benchmark_seed and the next 9, `eval nav --worlds`);
# scripts/eval-heldout with HIPAN_FAMILY=room. tests/world/family_test.cc holds them apart
heldout_seeds: [2101, 2102, 2103, 2104, 2105, 2106]
size: [20, 20]
ground: {resolution: 0.1}
wfc:
  tiles: tiles.yaml
  weights: {flat: 6, rough: 2, half: 0.1, corner: 0.1, inner-corner: 0.0, pillar: 0.1}
placement:
  wall_spacing: 1.5                # rooms apart, no shared or crossing walls (calibration, docs/RESULTS.md)
  segments: {count: 2, length: [2.0, 4.0], axis_aligned_prob: 1.0}
  dead_ends: {count: 0}
  rooms: {count: 4, size: [4.0, 7.0], doors_min: 2, doors_max: 2, door_width: [1.4, 2.0]}
  tables: {count: 4, length: [1.4, 2.2], width: [1.0, 1.4]}
  floating: {count: 4, size: [1.0, 1.8]}
  overhang_region: [0.25, 0.25, 0.75, 0.75]
  overhang_spacing: 0.7            # passable between the overhangs in the nominal posture (calibration)
