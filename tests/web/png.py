"""Minimal PNG reader for screenshots (8-bit RGB/RGBA, not interlaced), stdlib only."""
import struct
import zlib


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def decode(data):
    """(width, height, channels, rows) where rows[y] is a bytes object of width*channels."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        raise ValueError(f"PNG depth {depth}, colour type {colour}, interlace {interlace} not supported")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            line[x] = (line[x] + (0, a, b, (a + b) // 2, _paeth(a, b, c))[kind]) & 0xFF
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def fraction_unlike(data, rgb, tolerance=12, step=4):
    """Share of sampled pixels (every `step`-th in x and y) farther than `tolerance` from `rgb`."""
    width, height, channels, rows = decode(data)
    differ = total = 0
    for y in range(0, height, step):
        row = rows[y]
        for x in range(0, width, step):
            p = row[x * channels:x * channels + 3]
            total += 1
            differ += max(abs(p[c] - rgb[c]) for c in range(3)) > tolerance
    return differ / total if total else 0.0
