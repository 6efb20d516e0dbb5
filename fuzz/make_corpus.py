#!/usr/bin/env python3
"""Writes the small seed files under fuzz/corpus/<target>/ (standard library only, no dataset files).
Run from anywhere: python3 fuzz/make_corpus.py"""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def npy(descr, shape, payload, fortran=False, version=1):
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': %s, }" % (
        descr, "True" if fortran else "False", "(" + "".join("%d, " % s for s in shape) + ")")
    pre = 12 if version >= 2 else 10
    header += " " * ((64 - (pre + len(header) + 1) % 64) % 64) + "\n"
    length = struct.pack("<I", len(header)) if version >= 2 else struct.pack("<H", len(header))
    return b"\x93NUMPY" + bytes([version, 0]) + length + header.encode() + payload


def png(width, height, bit_depth, colour_type, rows, extra=b"", interlace=0):
    """rows: the filtered scanlines' pixel bytes (filter 0 is prepended), of every Adam7 pass in
    order when interlace is 1; extra: chunks between IHDR and IDAT (png_chunk)."""
    raw = b"".join(b"\x00" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n"
            + png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, interlace))
            + extra + png_chunk(b"IDAT", zlib.compress(raw)) + png_chunk(b"IEND", b""))


def png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def tiff_gray8(width, height, pixels):
    # Little-endian baseline TIFF, one strip, 8-bit greyscale.
    entries = [(256, 3, 1, width), (257, 3, 1, height), (258, 3, 1, 8), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 0), (277, 3, 1, 1), (278, 3, 1, height), (279, 4, 1, len(pixels))]
    ifd_offset = 8
    data_offset = ifd_offset + 2 + 12 * len(entries) + 4
    out = b"II*\x00" + struct.pack("<I", ifd_offset) + struct.pack("<H", len(entries))
    for tag, kind, count, value in entries:
        if tag == 273:
            value = data_offset
        out += struct.pack("<HHI", tag, kind, count) + (struct.pack("<HH", value, 0) if kind == 3 else struct.pack("<I", value))
    return out + struct.pack("<I", 0) + pixels


def bmp_gray(width, height):
    row = bytes(3 * width) + bytes((4 - 3 * width % 4) % 4)
    pixels = row * height
    header = b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, width, height, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
    return header + info + pixels


# .npy reader
f4 = struct.pack("<4f", 0.0, 0.25, 0.5, 1.0)
put("npy", "f4_2x2.npy", npy("<f4", (2, 2), f4))
put("npy", "f8_fortran_2x3.npy", npy("<f8", (2, 3), struct.pack("<6d", 0, .1, .2, .3, .4, .5), fortran=True))
put("npy", "f4_bigendian.npy", npy(">f4", (2, 2), struct.pack(">4f", 0.0, 0.25, 0.5, 1.0)))
put("npy", "hw2.npy", npy("<f4", (1, 2, 2), struct.pack("<4f", 0.9, 0.1, 0.2, 0.8)))
put("npy", "u1_v2.npy", npy("|u1", (3,), b"\x00\x7f\xff", version=2))
put("npy", "i2_scalar.npy", npy("<i2", (), struct.pack("<h", -3)))

# problem CSV reader
header = "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n"
put("problems_csv", "two_rows.csv", header + "synthetic,test,scene_000,0,10,20,500,480,600,600,0\n"
    "synthetic,test,scene_000,1,5,5,590,590,600,600,1.5\n")
put("problems_csv", "reordered.csv", "problem,image,split,dataset,goal_y,goal_x,start_y,start_x,grid_height,grid_width,"
    "snap_distance\n0,a,test,mrd,3,4,1,2,8,8,0\n")
put("problems_csv", "duplicate.csv", header + "d,s,i,0,1,1,2,2,4,4,0\nd,s,i,0,1,1,2,2,4,4,0\n")
put("problems_csv", "crlf.csv", header.replace("\n", "\r\n") + "d,s,i,0,1,1,2,2,4,4,0\r\n")

# experiment files
problems = "datasets/problems/synthetic-test.csv"
put("config", "quick.toml", 'name = "quick"\nseed = 7\ngrid = 600\n[source]\ntype = "simulated"\n[[datasets]]\n'
    'name = "synthetic"\nsplit = "test"\nproblems = "%s"\nmax_images = 3\nmax_problems_per_image = 2\n'
    '[[planners]]\nname = "astar"\n[[planners]]\nname = "urastar"\nparams = { alpha = 0.5 }\n'
    '[[replanners]]\nname = "dstarlite"\nparams = { check_invariants = true }\n' % problems)
put("config", "files_source.toml", '[source]\ntype = "files"\ndir = "/nonexistent"\n[[datasets]]\nname = "mrd"\n'
    'problems = "%s"\n[[planners]]\nname = "astar30"\nlabel = "a"\n' % problems)
put("config", "quick.json", '{"name": "j", "datasets": [{"name": "synthetic", "problems": "%s"}], '
    '"planners": [{"name": "astar", "params": {"weight": 1.0}}], "simulation": {}}' % problems)

# map and mask loader: the first byte picks .png, .npy, .tif, .jpg or .bmp
grey = png(4, 2, 8, 0, [bytes([0, 64, 128, 255]), bytes([255, 128, 64, 0])])
put("map_loader", "grey8.png", b"\x00" + grey)
put("map_loader", "grey16.png", b"\x00" + png(2, 2, 16, 0, [b"\x00\x00\xff\xff", b"\x80\x00\x40\x00"]))
put("map_loader", "rgb.png", b"\x00" + png(2, 1, 8, 2, [bytes([10, 10, 10, 200, 200, 200])]))
put("map_loader", "grey_alpha.png", b"\x00" + png(2, 1, 8, 4, [bytes([10, 255, 200, 255])]))
put("map_loader", "f4.npy", b"\x01" + npy("<f4", (2, 2), f4))
put("map_loader", "grey8.tif", b"\x02" + tiff_gray8(2, 2, bytes([0, 255, 128, 7])))
put("map_loader", "bmp24.bmp", b"\x04" + bmp_gray(3, 2))

# PNG decoder, compared with OpenCV's (png_fuzzer.cpp): the first byte picks the imread flags
put("png", "grey8.png", b"\x00" + grey)
put("png", "grey16_colour.png", b"\x03" + png(2, 2, 16, 0, [b"\x00\x00\xff\xff", b"\x80\x00\x40\x00"]))
put("png", "rgba16.png", b"\x00" + png(1, 1, 16, 6, [bytes(range(8))]))
put("png", "grey1.png", b"\x02" + png(9, 1, 1, 0, [bytes([0b10110010, 0b10000000])]))
put("png", "palette_trns.png", b"\x00" + png(3, 1, 2, 3, [bytes([0b00011011])],
                                             png_chunk(b"PLTE", bytes(range(12))) + png_chunk(b"tRNS", bytes([0, 128]))))
put("png", "rgb_trns_grey.png", b"\x01" + png(2, 1, 8, 2, [bytes([1, 2, 3, 9, 9, 9])], png_chunk(b"tRNS", b"\x00\x01\x00\x02\x00\x03")))
# 2x2 Adam7: pass 1 holds (0,0), pass 6 (1,0), pass 7 the second row
put("png", "interlaced.png", b"\x00" + png(2, 2, 8, 0, [b"\x10", b"\x20", b"\x30\x40"], interlace=1))

# MovingAI maps and scenarios (the scenario target checks against a fixed 4x3 map named small.map)
put("movingai_map", "every_terrain.map", b"type octile\nheight 3\nwidth 4\nmap\n.G@S\nOTW.\n....\n")
put("movingai_map", "crlf.map", b"type octile\r\nheight 2\r\nwidth 2\r\nmap\r\n..\r\n.@\r\n")
put("movingai_map", "reordered.map", b"width 3\ntype octile\nheight 1\nmap\n...\n\n")
put("movingai_scen", "two.scen",
    b"version 1\n0\tmaps/x/small.map\t4\t3\t0\t0\t3\t2\t3.82842712\n1\tsmall.map\t4\t3\t3\t2\t0\t2\t3\n")
put("movingai_scen", "spaces.scen", b"version 1.0\n0 small.map 4 3 0 2 3 2 3.00000\n\n")
