#!/usr/bin/env python3
"""Writes models/objects/mug.obj, mug.stl and pencil.obj (reproducible).

Units metres; object frame O at the bottom centre, z up along the axis.
Every component is a closed, consistently oriented (CCW seen from outside)
triangle surface, so every edge has exactly two faces. Labels are OBJ groups:
mug: body (outer wall, bottom, inner wall, floor), rim (top annulus: its two
circles are label edges, paper Fig. 1), handle (a bent box: a torus segment
with a rectangular cross-section whose capped ends sit inside the wall).
pencil: body (hexagonal prism and its end cap), tip (hexagonal cone).
Usage: python3 scripts/make_mug_mesh.py [out_dir]
"""
import math
import os
import struct
import sys

# Mug dimensions, m.
R_OUT = 0.040      # outer radius
WALL = 0.004       # wall thickness
HEIGHT = 0.095     # total height
FLOOR = 0.006      # bottom thickness
N_AROUND = 64      # segments around the axis (chord sagitta 48 um)
N_HEIGHT = 4       # segments along the walls (silhouette midpoints every 24 mm)
# Handle: centre line an arc of radius H_R in the x-z plane around (H_X, 0, H_Z),
# from -90 to +90 degrees (angle from +x); its ends at x = H_X lie in the wall.
H_X = R_OUT - WALL / 2
H_Z = 0.0475
H_R = 0.030
H_THICK = 0.008    # radial extent of the cross-section
H_WIDTH = 0.012    # extent along y
H_SEGMENTS = 16

# Pencil dimensions, m.
P_RADIUS = 0.0035  # circumradius of the hexagon (7 mm across corners)
P_BODY = 0.160     # prism length
P_TIP = 0.020      # cone length (total 0.18 m)


class Mesh:
    def __init__(self):
        self.v = []
        self.groups = []  # (name, [faces])

    def vert(self, p):
        self.v.append(p)
        return len(self.v)  # OBJ indices are 1-based

    def group(self, name):
        self.groups.append((name, []))

    def tri(self, a, b, c):
        self.groups[-1][1].append((a, b, c))

    def quad(self, a, b, c, d):  # CCW a-b-c-d
        self.tri(a, b, c)
        self.tri(a, c, d)

    def write(self, path, header):
        with open(path, "w") as f:
            for line in header:
                f.write("# " + line + "\n")
            for p in self.v:
                f.write("v %.6f %.6f %.6f\n" % p)
            for name, faces in self.groups:
                f.write("g %s\n" % name)
                for a, b, c in faces:
                    f.write("f %d %d %d\n" % (a, b, c))
        return sum(len(fs) for _, fs in self.groups)

    def write_stl(self, path, header):
        """Binary STL of all groups (MuJoCo 2.2.2 reads only the first group of an OBJ)."""
        faces = [f for _, fs in self.groups for f in fs]
        with open(path, "wb") as f:
            f.write(header.encode("ascii")[:80].ljust(80, b" "))
            f.write(struct.pack("<I", len(faces)))
            for a, b, c in faces:
                pa, pb, pc = self.v[a - 1], self.v[b - 1], self.v[c - 1]
                u = [pb[i] - pa[i] for i in range(3)]
                w = [pc[i] - pa[i] for i in range(3)]
                n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
                ln = math.sqrt(sum(x * x for x in n)) or 1.0
                f.write(struct.pack("<3f", *[x / ln for x in n]))
                for p in (pa, pb, pc):
                    f.write(struct.pack("<3f", *p))
                f.write(struct.pack("<H", 0))
        return len(faces)


def ring(m, r, z, n):
    return [m.vert((r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n), z))
            for i in range(n)]


def make_mug():
    m = Mesh()
    n = N_AROUND
    r_in = R_OUT - WALL
    outer = [ring(m, R_OUT, HEIGHT * k / N_HEIGHT, n) for k in range(N_HEIGHT + 1)]
    inner = [ring(m, r_in, FLOOR + (HEIGHT - FLOOR) * k / N_HEIGHT, n) for k in range(N_HEIGHT + 1)]
    c_bottom = m.vert((0.0, 0.0, 0.0))
    c_floor = m.vert((0.0, 0.0, FLOOR))
    m.group("body")
    for k in range(N_HEIGHT):  # outer wall, normals outward
        lo, hi = outer[k], outer[k + 1]
        for i in range(n):
            j = (i + 1) % n
            m.quad(lo[i], lo[j], hi[j], hi[i])
    for k in range(N_HEIGHT):  # inner wall, normals towards the axis
        lo, hi = inner[k], inner[k + 1]
        for i in range(n):
            j = (i + 1) % n
            m.quad(lo[i], hi[i], hi[j], lo[j])
    for i in range(n):  # bottom, normal -z
        j = (i + 1) % n
        m.tri(c_bottom, outer[0][j], outer[0][i])
    for i in range(n):  # floor of the cavity, normal +z
        j = (i + 1) % n
        m.tri(c_floor, inner[0][i], inner[0][j])
    m.group("rim")  # top annulus, normal +z
    top_o, top_i = outer[N_HEIGHT], inner[N_HEIGHT]
    for i in range(n):
        j = (i + 1) % n
        m.quad(top_i[i], top_o[i], top_o[j], top_i[j])
    m.group("handle")
    # Cross-section corners in (radial offset, y) around the centre line.
    corners = [(-H_THICK / 2, -H_WIDTH / 2), (H_THICK / 2, -H_WIDTH / 2),
               (H_THICK / 2, H_WIDTH / 2), (-H_THICK / 2, H_WIDTH / 2)]
    sections = []
    for s in range(H_SEGMENTS + 1):
        a = -math.pi / 2 + math.pi * s / H_SEGMENTS
        ca, sa = math.cos(a), math.sin(a)
        sections.append([m.vert((H_X + (H_R + dr) * ca, dy, H_Z + (H_R + dr) * sa))
                         for dr, dy in corners])
    for s in range(H_SEGMENTS):
        p, q = sections[s], sections[s + 1]
        for c in range(4):
            d = (c + 1) % 4
            m.quad(p[c], p[d], q[d], q[c])
    first, last = sections[0], sections[-1]
    m.quad(first[0], first[3], first[2], first[1])  # start cap, normal along -tangent
    m.quad(last[0], last[1], last[2], last[3])      # end cap
    return m


def make_pencil():
    m = Mesh()
    n = 6
    bottom = ring(m, P_RADIUS, 0.0, n)
    top = ring(m, P_RADIUS, P_BODY, n)
    c_bottom = m.vert((0.0, 0.0, 0.0))
    apex = m.vert((0.0, 0.0, P_BODY + P_TIP))
    m.group("body")
    for i in range(n):
        j = (i + 1) % n
        m.quad(bottom[i], bottom[j], top[j], top[i])
        m.tri(c_bottom, bottom[j], bottom[i])
    m.group("tip")
    for i in range(n):
        j = (i + 1) % n
        m.tri(top[i], top[j], apex)
    return m


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "models", "objects")
    gen = "generated by scripts/make_mug_mesh.py; metres, frame O at the bottom centre, z up"
    mug = make_mug()
    nm = mug.write(os.path.join(out, "mug.obj"), [
        "mug: outer radius %.3f m, height %.3f m, wall %.3f m, handle; groups body/rim/handle"
        % (R_OUT, HEIGHT, WALL), gen])
    # For MuJoCo scenes (models/scenes/mug_stereo.xml): the same triangles in one piece.
    mug.write_stl(os.path.join(out, "mug.stl"), "mug, metres, frame O at the bottom centre, z up")
    pencil = make_pencil()
    npn = pencil.write(os.path.join(out, "pencil.obj"), [
        "pencil: hexagonal prism, circumradius %.4f m, %.3f m long with a %.3f m cone tip; "
        "groups body/tip" % (P_RADIUS, P_BODY + P_TIP, P_TIP), gen])
    pencil.write_stl(os.path.join(out, "pencil.stl"),
                     "pencil, metres, frame O at the bottom centre, z up")
    print("mug.obj: %d triangles, pencil.obj: %d triangles" % (nm, npn))


if __name__ == "__main__":
    main()
