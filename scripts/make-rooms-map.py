#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws a map_server map of rooms and doors (a PGM and its YAML), for `twinmcs import-map` (docs/scenarios.md).

    /usr/bin/python3 scripts/make-rooms-map.py OUT_PREFIX [--cells N] [--size M]

writes OUT_PREFIX.pgm and OUT_PREFIX.yaml: a square map M metres wide (default 10) of N x N cells (default 200,
so 0.05 m cells), centred on the map frame's origin: outer walls, a corridor across the middle (y = -1..1 m),
four rooms off it with one door each, an unknown (grey) patch in the lower left room and a table (occupied) in
the upper right one. Only the resolution depends on N: N = 4000 draws the same rooms 20 times finer.
Standard library only; the same arguments give the same bytes.
"""
import argparse
import os

FREE, OCCUPIED, UNKNOWN = 254, 0, 205


def draw(n):
    grid = bytearray([FREE]) * (n * n)  # row 0 is the top of the image

    def box(x0, y0, x1, y1, value):
        """Fills the cells [x0, x1) x [y0, y1), in fractions of the side, y from the top."""
        c0, c1 = int(round(x0 * n)), int(round(x1 * n))
        r0, r1 = int(round(y0 * n)), int(round(y1 * n))
        for r in range(max(r0, 0), min(r1, n)):
            grid[r * n + max(c0, 0):r * n + min(c1, n)] = bytes([value]) * (min(c1, n) - max(c0, 0))

    wall = 0.0125
    # Outer walls.
    box(0, 0, 1, wall, OCCUPIED)
    box(0, 1 - wall, 1, 1, OCCUPIED)
    box(0, 0, wall, 1, OCCUPIED)
    box(1 - wall, 0, 1, 1, OCCUPIED)
    # The corridor is y in [0.4, 0.6]; walls along it with one door into each of the four rooms.
    for y in (0.4 - wall, 0.6):
        box(0, y, 1, y + wall, OCCUPIED)
    for x0, x1, y in ((0.15, 0.27, 0.4 - wall), (0.68, 0.80, 0.4 - wall), (0.20, 0.32, 0.6), (0.62, 0.74, 0.6)):
        box(x0, y, x1, y + wall, FREE)
    # The walls between the rooms on either side of the corridor.
    box(0.5 - wall / 2, 0, 0.5 + wall / 2, 0.4, OCCUPIED)
    box(0.5 - wall / 2, 0.6, 0.5 + wall / 2, 1, OCCUPIED)
    # A table in the upper right room, an unexplored patch in the lower left one.
    box(0.70, 0.12, 0.85, 0.22, OCCUPIED)
    box(0.08, 0.75, 0.22, 0.90, UNKNOWN)
    return grid


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("prefix")
    parser.add_argument("--cells", type=int, default=200)
    parser.add_argument("--size", type=float, default=10.0)
    args = parser.parse_args()
    n = args.cells
    resolution = args.size / n
    with open(args.prefix + ".pgm", "wb") as out:
        out.write(b"P5\n# rooms and doors, scripts/make-rooms-map.py\n%d %d\n255\n" % (n, n))
        out.write(draw(n))
    with open(args.prefix + ".yaml", "w") as out:
        out.write("image: %s.pgm\nresolution: %r\norigin: [%r, %r, 0.0]\nnegate: 0\n"
                  "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
                  % (os.path.basename(args.prefix), resolution, -args.size / 2, -args.size / 2))


if __name__ == "__main__":
    main()
