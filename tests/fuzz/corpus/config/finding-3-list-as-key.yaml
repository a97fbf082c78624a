# Complex-2 (paper §V-A, Fig. 5): like Complex-1, denser and more intricate.
family: complex-2
description: denser clutter, more overhangs, dead ends and rooms
benchmark_seed: 4001
size: [20, 20]
ground: {resolution: 0.1}
wfc:
  tiles: tiles.yaml
  weights: {flat: 3,[2.5, 5.0]}
  rooms: {count: 2, size: [4.0, 6.0], doors_min: 1, doors_max: 2}
  tables: {count: 8}
  floating: {count: 8}
