#!/usr/bin/env python3
"""Writes small, valid PNGs covering what stb_image's PNG reader decodes, as seeds for the png
fuzz target (scripts/fuzz.sh png): every colour type and bit depth PNG allows, Adam7 interlacing,
all five row filters, tRNS, a palette, an image split over several IDAT chunks, ancillary chunks,
and Apple's CgBI variant. Deterministic: rerunning it writes the same bytes.

    python3 fuzz/make_png_seeds.py fuzz/png_seeds
"""
import struct
import sys
import zlib
from pathlib import Path

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}  # colour type -> samples per pixel
ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def sample(x: int, y: int, c: int, depth: int) -> int:
    return (x * 37 + y * 11 + c * 5 + x * y) % (1 << depth)


def pack_row(values, depth: int) -> bytes:
    if depth == 16:
        return b"".join(struct.pack(">H", v) for v in values)
    if depth == 8:
        return bytes(values)
    out, acc, bits = bytearray(), 0, 0
    for v in values:
        acc, bits = (acc << depth) | v, bits + depth
        if bits == 8:
            out.append(acc)
            acc, bits = 0, 0
    if bits:
        out.append(acc << (8 - bits))
    return bytes(out)


def paeth(a: int, b: int, c: int) -> int:
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def filter_row(kind: int, row: bytes, prior: bytes, bpp: int) -> bytes:
    out = bytearray([kind])
    for i, x in enumerate(row):
        a = row[i - bpp] if i >= bpp else 0
        b = prior[i] if prior else 0
        c = prior[i - bpp] if prior and i >= bpp else 0
        predictor = [0, a, b, (a + b) // 2, paeth(a, b, c)][kind]
        out.append((x - predictor) & 0xFF)
    return bytes(out)


def scanlines(width, height, colour, depth, xs, ys) -> bytes:
    n = CHANNELS[colour]
    bpp = max(1, n * depth // 8)
    raw, prior = bytearray(), b""
    for row_index, y in enumerate(ys):
        values = [sample(x, y, c, depth if colour != 3 else min(depth, 8)) for x in xs for c in range(n)]
        row = pack_row(values, depth)
        raw += filter_row(row_index % 5, row, prior, bpp)  # every filter type in turn
        prior = row
    return bytes(raw)


def image_data(width, height, colour, depth, interlace) -> bytes:
    if not interlace:
        return scanlines(width, height, colour, depth, range(width), range(height))
    data = b""
    for x0, y0, dx, dy in ADAM7:
        xs, ys = range(x0, width, dx), range(y0, height, dy)
        if len(xs) and len(ys):
            data += scanlines(width, height, colour, depth, xs, ys)
    return data


def png(width, height, colour, depth, interlace=0, extra=b"", split=0, cgbi=False) -> bytes:
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    body = image_data(width, height, colour, depth, interlace)
    if cgbi:  # Apple's variant: raw deflate, no zlib header, and a CgBI chunk first
        comp = zlib.compressobj(9, zlib.DEFLATED, -15)
        packed = comp.compress(body) + comp.flush()
    else:
        packed = zlib.compress(body, 9)
    out = SIGNATURE + (chunk(b"CgBI", b"\x50\x00\x20\x06") if cgbi else b"") + chunk(b"IHDR", ihdr)
    if colour == 3:
        entries = 1 << min(depth, 8)
        out += chunk(b"PLTE", bytes((i * 53 + c * 91) % 256 for i in range(entries) for c in range(3)))
    out += extra
    pieces = [packed] if not split else [packed[i : i + split] for i in range(0, len(packed), split)]
    for piece in pieces:
        out += chunk(b"IDAT", piece)
    return out + chunk(b"IEND", b"")


def main() -> None:
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "fuzz/png_seeds")
    folder.mkdir(parents=True, exist_ok=True)
    seeds = {}
    for colour, depths in {0: [1, 2, 4, 8, 16], 2: [8, 16], 3: [1, 2, 4, 8], 4: [8, 16], 6: [8, 16]}.items():
        for depth in depths:
            for interlace in (0, 1):
                seeds[f"c{colour}_d{depth}_i{interlace}.png"] = png(11, 7, colour, depth, interlace)
    seeds["one_pixel.png"] = png(1, 1, 6, 8)
    seeds["tall.png"] = png(1, 40, 0, 8, 1)
    seeds["wide.png"] = png(40, 1, 2, 8, 1)
    seeds["grey_trns.png"] = png(9, 5, 0, 8, extra=chunk(b"tRNS", b"\x00\x05"))
    seeds["grey16_trns.png"] = png(9, 5, 0, 16, extra=chunk(b"tRNS", b"\x01\x05"))
    seeds["rgb_trns.png"] = png(9, 5, 2, 8, extra=chunk(b"tRNS", b"\x00\x05\x00\x0a\x00\x0f"))
    seeds["palette_trns.png"] = png(9, 5, 3, 4, extra=chunk(b"tRNS", bytes(range(0, 256, 17))))
    seeds["split_idat.png"] = png(16, 16, 6, 8, split=7)
    seeds["ancillary.png"] = png(
        6, 6, 2, 8, extra=chunk(b"gAMA", struct.pack(">I", 45455)) + chunk(b"tEXt", b"Title\x00seed"))
    seeds["cgbi.png"] = png(8, 4, 6, 8, cgbi=True)
    for name, data in seeds.items():
        (folder / name).write_bytes(data)
    print(f"{len(seeds)} seeds, {sum(map(len, seeds.values()))} bytes in {folder}")


if __name__ == "__main__":
    main()
