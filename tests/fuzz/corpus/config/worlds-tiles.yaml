# wave function collapse tile rules (simple tiled model). SPEC §2: the tiles
# are flat, rough and obstructed surfaces.
#
# sockets: one string per edge, [north, east, south, west], each read
# clockwise around the tile (north edge west->east, east edge north->south,
# south edge east->west, west edge south->north). one letter per half edge:
# f = free, b = blocked. two tiles may touch when the socket of one equals the
# reversed socket of the other, so blocked halves always continue into the
# neighbour and obstructions join into longer shapes.
# rotations: quarter turns clockwise (degrees) that also exist as variants.
# geometry.blocks: [x0, y0, x1, y1] in tile units, (0, 0) = south-west corner.
tile_size: 2.0  # m; 10 x 10 tiles in a 20 x 20 m world
tiles:
  - name: flat
    weight: 4.0
    sockets: [ff, ff, ff, ff]
    geometry: {type: flat}
  - name: rough
    weight: 3.0
    sockets: [ff, ff, ff, ff]
    # bumps of a few centimetres, that a go1 walks over; they fade to zero on
    # the tile border so rough and flat tiles join without a step
    geometry: {type: rough, amplitude: 0.04, wavelength: 0.6}
  - name: half
    weight: 1.0
    rotations: [0, 90, 180, 270]
    sockets: [bb, bf, ff, fb]
    geometry: {type: obstructed, height: 0.6, blocks: [[0.0, 0.5, 1.0, 1.0]]}
  - name: corner
    weight: 1.0
    rotations: [0, 90, 180, 270]
    sockets: [fb, bf, ff, ff]
    geometry: {type: obstructed, height: 0.6, blocks: [[0.5, 0.5, 1.0, 1.0]]}
  - name: inner-corner
    weight: 0.5
    rotations: [0, 90, 180, 270]
    sockets: [bb, bb, bf, fb]
    geometry: {type: obstructed, height: 0.6, blocks: [[0.0, 0.5, 1.0, 1.0], [0.5, 0.0, 1.0, 0.5]]}
  - name: pillar
    weight: 0.5
    sockets: [ff, ff, ff, ff]
    geometry: {type: obstructed, height: 0.8, blocks: [[0.35, 0.35, 0.65, 0.65]]}
