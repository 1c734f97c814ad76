#!/usr/bin/env python3
"""Write examples/potato.obj: a small convex, egg-shaped asteroid mesh for the OBJ example.

The shape is a latitude-longitude ellipsoid (8 latitude bands x 12 longitudes) whose +x half is
longer than its -x half (semi-axes 6.0 km towards +x, 4.5 km towards -x, 4.0 km in y, 3.0 km in
z), so its centre of mass is not at the origin. It is then turned and shifted, so that
`tumble simulate` has a real principal-frame transformation to find (it records it in the
resolved scenario as shape.principal_rotation and shape.centre_of_mass_km).

The caps are triangles and the bands are quadrilaterals ("f a b c d"), which the OBJ reader
fan-triangulates: 24 + 2 * 72 = 168 facets, 86 vertices. Every quad is planar (an affine image of a
planar quad on a sphere), facets are counter-clockwise seen from outside, and the script checks
that the mesh is closed, outward and convex before writing it.

Standard library only:  python3 examples/make_mesh.py   (rewrites examples/potato.obj)
"""

import math
import os

N_LAT = 8  # latitude bands (pole to pole)
N_LON = 12  # longitudes; a multiple of 4, so that x = 0 is a meridian and every quad lies in one half
A_PLUS, A_MINUS, B, C = 6.0, 4.5, 4.0, 3.0  # km
TURN_DEG = (25.0, 10.0)  # about z, then about x
SHIFT_KM = (1.0, -0.5, 0.3)


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def main():
    # Vertices on the egg: north pole, rings, south pole.
    verts = [[0.0, 0.0, C]]
    for k in range(1, N_LAT):
        colat = math.pi * k / N_LAT
        for j in range(N_LON):
            lon = 2.0 * math.pi * j / N_LON
            ux, uy, uz = math.sin(colat) * math.cos(lon), math.sin(colat) * math.sin(lon), math.cos(colat)
            if abs(ux) < 1e-15:
                ux = 0.0
            verts.append([(A_PLUS if ux >= 0.0 else A_MINUS) * ux, B * uy, C * uz])
    verts.append([0.0, 0.0, -C])
    north, south = 0, len(verts) - 1

    def ring(k, j):  # k = 1..N_LAT-1
        return 1 + (k - 1) * N_LON + (j % N_LON)

    faces = []
    for j in range(N_LON):
        faces.append([north, ring(1, j), ring(1, j + 1)])
    for k in range(1, N_LAT - 1):
        for j in range(N_LON):
            faces.append([ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1)])
    for j in range(N_LON):
        faces.append([south, ring(N_LAT - 1, j + 1), ring(N_LAT - 1, j)])

    # Orient every polygon outward (the untransformed body contains the origin and is convex).
    for f in faces:
        n = cross(sub(verts[f[1]], verts[f[0]]), sub(verts[f[2]], verts[f[0]]))
        if dot(n, verts[f[0]]) < 0.0:
            f.reverse()

    # Turn (about z, then about x) and shift.
    gz, gx = (math.radians(a) for a in TURN_DEG)
    rz = [[math.cos(gz), -math.sin(gz), 0.0], [math.sin(gz), math.cos(gz), 0.0], [0.0, 0.0, 1.0]]
    rx = [[1.0, 0.0, 0.0], [0.0, math.cos(gx), -math.sin(gx)], [0.0, math.sin(gx), math.cos(gx)]]
    rot = [[sum(rx[i][m] * rz[m][j] for m in range(3)) for j in range(3)] for i in range(3)]
    verts = [[dot(rot[i], v) + SHIFT_KM[i] for i in range(3)] for v in verts]

    # Checks: closed with consistent orientation (every directed edge once, its reverse once),
    # planar polygons, positive volume, convex.
    tris = [[f[0], f[w], f[w + 1]] for f in faces for w in range(1, len(f) - 1)]
    edges = {}
    for t in tris:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            assert (a, b) not in edges, "inconsistent orientation"
            edges[(a, b)] = True
    assert all((b, a) in edges for (a, b) in edges), "mesh not closed"
    volume = sum(dot(verts[t[0]], cross(verts[t[1]], verts[t[2]])) for t in tris) / 6.0
    assert volume > 0.0, "mesh oriented inward"
    for t in tris:
        n = cross(sub(verts[t[1]], verts[t[0]]), sub(verts[t[2]], verts[t[0]]))
        nn = math.sqrt(dot(n, n))
        for v in verts:
            assert dot(n, sub(v, verts[t[0]])) / nn < 1e-9, "not convex (or a quad is not planar)"

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "potato.obj")
    with open(path, "w") as out:
        out.write("# potato.obj: written by examples/make_mesh.py (do not edit by hand)\n")
        out.write(
            f"# convex egg, semi-axes +x {A_PLUS} / -x {A_MINUS}, y {B}, z {C} km, turned "
            f"{TURN_DEG[0]} deg about z and {TURN_DEG[1]} deg about x, shifted by {list(SHIFT_KM)} km\n"
        )
        out.write(f"# {len(verts)} vertices, {len(faces)} polygons = {len(tris)} triangles, "
                  f"volume {volume:.4f} km^3; units km, counter-clockwise seen from outside\n")
        out.write("o potato\n")
        for v in verts:
            out.write("v {:.9f} {:.9f} {:.9f}\n".format(*v))
        for f in faces:
            out.write("f " + " ".join(str(i + 1) for i in f) + "\n")
    print(f"wrote {path}: {len(verts)} vertices, {len(tris)} facets, volume {volume:.4f} km^3")


if __name__ == "__main__":
    main()
