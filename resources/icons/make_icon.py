#!/usr/bin/env python3
"""Writes app.png (256x256): the application icon, drawn with the standard library only.
A planar object (grey), its stable grasp (red line) and the two parallel-jaw fingers (white)."""
import math, struct, zlib, os

N, SS = 256, 3  # size, supersampling

def inside_round_rect(x, y, r=40):
    cx = min(max(x, r), N - r); cy = min(max(y, r), N - r)
    return (x - cx) ** 2 + (y - cy) ** 2 <= r * r

def inside_object(x, y):
    # an elongated blob with a notch: ellipse minus a circle
    ex, ey = (x - 128) / 92.0, (y - 136) / 46.0
    a = math.radians(-20); u = ex * math.cos(a) - ey * math.sin(a) * 2; v = ex * math.sin(a) / 2 + ey * math.cos(a)
    return u * u + v * v <= 1.0 and (x - 200) ** 2 + (y - 100) ** 2 > 30 ** 2

def seg_dist(x, y, ax, ay, bx, by):
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(x - ax - t * dx, y - ay - t * dy)

P1, P2 = (102.6, 101.6), (139.0, 173.5)  # grasp points (on the contour)

def in_finger(x, y, p, d):
    ux, uy = d; nx, ny = -uy, ux
    rx, ry = x - p[0], y - p[1]
    a, b = rx * ux + ry * uy, rx * nx + ry * ny
    return 0 <= a <= 34 and abs(b) <= 14

def color(x, y):
    if not inside_round_rect(x, y):
        return (0, 0, 0, 0)
    c = (24, 44, 78, 255)
    if inside_object(x, y):
        c = (170, 178, 190, 255)
    L = math.hypot(P2[0] - P1[0], P2[1] - P1[1]); u = ((P2[0] - P1[0]) / L, (P2[1] - P1[1]) / L)
    if in_finger(x, y, P1, (-u[0], -u[1])) or in_finger(x, y, P2, u):
        c = (245, 245, 245, 255)
    if seg_dist(x, y, *P1, *P2) <= 6:
        c = (230, 40, 40, 255)
    return c

rows = []
for j in range(N):
    row = bytearray([0])
    for i in range(N):
        acc = [0, 0, 0, 0]
        for sj in range(SS):
            for si in range(SS):
                c = color(i + (si + 0.5) / SS, j + (sj + 0.5) / SS)
                for k in range(4): acc[k] += c[k]
        row += bytes(int(round(a / (SS * SS))) for a in acc)
    rows.append(bytes(row))

def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)

png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", N, N, 8, 6, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b"")
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "app.png")
with open(out + ".tmp", "wb") as f:
    f.write(png)
os.replace(out + ".tmp", out)
print(out)
