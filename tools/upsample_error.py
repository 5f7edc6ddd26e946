#!/usr/bin/env python3
"""upsample_error.py [--image NAME] REF_PARTS_DIR PARTS_DIR...: the error that tracing the cones at a lower
resolution (svo render --indirect-scale N, with or without --no-edge-upsample) adds to the
final image, against a run at full resolution (--indirect-scale 1) of the same scene and
camera. Each folder is a `svo render --parts-dir` output (normal.png) holding the image compared,
NAME (default final.pfm: write it there with --pfm; the parts' indirect-diffuse.pfm is the cone
pass's texture resampled on the CPU, not the composite's upsampling). Prints, per folder, the relative RMS error and the mean relative error over all
pixels with light and over the edge pixels alone: those whose normal differs from a
neighbour's (4-neighbourhood) by more than 10 degrees in the reference's normal image, grown by
one pixel. Uses only the standard library."""
import math
import struct
import sys
import zlib


def read_pfm(path):
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        fmt = "<" if scale < 0 else ">"
        channels = 3 if kind == b"PF" else 1
        data = struct.unpack(fmt + "f" * (w * h * channels), f.read(4 * w * h * channels))
    rows = [[data[(y * w + x) * channels] for x in range(w)] for y in range(h)]  # red channel
    return w, h, rows[::-1]  # PFM stores the bottom row first


def read_png_rgb(path):
    with open(path, "rb") as f:
        raw = f.read()
    assert raw[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, w, h, colour = 8, b"", 0, 0, 0
    while pos < len(raw):
        length = struct.unpack(">I", raw[pos:pos + 4])[0]
        tag = raw[pos + 4:pos + 8]
        body = raw[pos + 8:pos + 8 + length]
        if tag == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8, path
        elif tag == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = {2: 3, 6: 4}[colour]
    data = zlib.decompress(idat)
    stride = w * bpp
    out, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        filt = data[i]
        line = bytearray(data[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if filt == 1:
                line[x] = (line[x] + a) & 255
            elif filt == 2:
                line[x] = (line[x] + b) & 255
            elif filt == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return w, h, out


def normal(rgb):
    v = [c / 127.5 - 1.0 for c in rgb]
    length = math.sqrt(sum(c * c for c in v)) or 1.0
    return [c / length for c in v]


def main():
    args = sys.argv[1:]
    name = "final.pfm"
    if args[:1] == ["--image"]:
        name, args = args[1], args[2:]
    ref_dir = args[0]
    w, h, ref = read_pfm(ref_dir + "/" + name)
    nw, nh, normals = read_png_rgb(ref_dir + "/normal.png")
    assert (nw, nh) == (w, h), "normal.png and " + name + " differ in size"
    n = [[normal(normals[y][x]) for x in range(w)] for y in range(h)]
    cos10 = math.cos(math.radians(10.0))
    crease = [[False] * w for _ in range(h)]
    for y in range(h):
        for x in range(w):
            for dx, dy in ((1, 0), (0, 1)):
                if x + dx < w and y + dy < h:
                    a, b = n[y][x], n[y + dy][x + dx]
                    if sum(p * q for p, q in zip(a, b)) < cos10:
                        crease[y][x] = crease[y + dy][x + dx] = True
    edge = [[any(crease[yy][xx] for yy in range(max(0, y - 1), min(h, y + 2))
                 for xx in range(max(0, x - 1), min(w, x + 2))) for x in range(w)] for y in range(h)]
    print("%-40s %10s %10s %10s %10s %7s" % ("parts", "rms all", "rms edges", "mre all", "mre edges", "edges"))
    for d in args[1:]:
        _, _, img = read_pfm(d + "/" + name)
        sums = {True: [0.0, 0.0, 0.0, 0], False: [0.0, 0.0, 0.0, 0]}
        for y in range(h):
            for x in range(w):
                r = ref[y][x]
                if r <= 1e-6:
                    continue
                for key in ((True, False) if edge[y][x] else (False,)):
                    s = sums[key]
                    s[0] += (img[y][x] - r) ** 2
                    s[1] += r * r
                    s[2] += abs(img[y][x] - r) / r
                    s[3] += 1
        allp = sums[False]  # every lit pixel (the edge pixels are added to both sums)
        e = sums[True]
        print("%-40s %9.2f%% %9.2f%% %9.2f%% %9.2f%% %7d" % (
            d, 100 * math.sqrt(allp[0] / allp[1]), 100 * math.sqrt(e[0] / max(e[1], 1e-30)),
            100 * allp[2] / allp[3], 100 * e[2] / max(e[3], 1), e[3]))


if __name__ == "__main__":
    main()
