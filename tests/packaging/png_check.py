#!/usr/bin/env python3
"""png_check.py FILE [MIN_COVERAGE] — is FILE a rendered frame, not a blank one?

Decodes the PNG with the standard library only (8-bit greyscale, RGB or RGBA,
not interlaced: what Qt and VTK write), then takes the first pixel of each
row as that row's background (the viewer's background is a vertical
gradient) and measures the fraction of pixels that differ from it by more
than a small tolerance: what was drawn over the background. Exits 0 when that fraction is at least MIN_COVERAGE (default
0.02) and the frame has more than 16 distinct colours; otherwise prints why
and exits 1. A file that is not such a PNG exits 2.
"""
import struct
import sys
import zlib

CHANNELS = {0: 1, 2: 3, 6: 4}  # PNG colour type -> samples per pixel


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode(data):
    """Returns (width, height, channels, rows as bytearrays)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("no PNG signature")
    pos, idat, header = 8, bytearray(), None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + length
    if header is None:
        raise ValueError("no IHDR chunk")
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in CHANNELS or interlace != 0:
        raise ValueError(f"unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    ch = CHANNELS[colour]
    raw = zlib.decompress(bytes(idat))
    stride = width * ch
    if len(raw) != height * (stride + 1):
        raise ValueError("image data has the wrong size")
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], (prev[i - ch] if i >= ch else 0)
            if kind == 1:
                line[i] = (line[i] + a) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + b) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 0xFF
            elif kind == 4:
                line[i] = (line[i] + paeth(a, b, c)) & 0xFF
            elif kind != 0:
                raise ValueError(f"bad filter type {kind} in row {y}")
        rows.append(line)
        prev = line
    return width, height, ch, rows


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    min_coverage = float(argv[2]) if len(argv) == 3 else 0.02
    try:
        with open(argv[1], "rb") as f:
            width, height, ch, rows = decode(f.read())
    except (OSError, ValueError, zlib.error) as e:
        print(f"{argv[1]}: {e}", file=sys.stderr)
        return 2
    colour_ch = 1 if ch == 1 else 3  # alpha does not count
    tolerance = 24  # summed over the channels: dithering stays below
    differing, colours = 0, set()
    for line in rows:
        background = tuple(line[:colour_ch])
        for x in range(0, width * ch, ch):
            px = tuple(line[x:x + colour_ch])
            colours.add(px)
            if sum(abs(p - q) for p, q in zip(px, background)) > tolerance:
                differing += 1
    coverage = differing / float(width * height)
    print(f"{argv[1]}: {width}x{height}, {len(colours)} colours, "
          f"{100.0 * coverage:.1f}% of pixels differ from the background")
    if len(colours) <= 16 or coverage < min_coverage:
        print(f"{argv[1]}: looks blank (needs > 16 colours and >= {100.0 * min_coverage:.1f}% coverage)",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
