#!/usr/bin/env python3
"""Prints the shortest hex edge of a Medit .mesh file, in units of H.

    scripts/hex_shortest_edge.py MESH H      e.g. H = 1/20 = 0.05 for a 20^3 grid
"""
import sys

EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def main():
    path, h = sys.argv[1], float(sys.argv[2])
    words = open(path).read().split()
    k = words.index("Vertices")
    n = int(words[k + 1])
    points = [tuple(map(float, words[k + 2 + 4 * i:k + 5 + 4 * i])) for i in range(n)]
    k = words.index("Hexahedra")
    m = int(words[k + 1])
    shortest = float("inf")
    for i in range(m):
        hexa = [int(w) - 1 for w in words[k + 2 + 9 * i:k + 10 + 9 * i]]
        for a, b in EDGES:
            p, q = points[hexa[a]], points[hexa[b]]
            shortest = min(shortest, sum((p[j] - q[j]) ** 2 for j in range(3)) ** 0.5)
    print(f"{path}: shortest hex edge {shortest / h:.4g} h")


if __name__ == "__main__":
    main()
