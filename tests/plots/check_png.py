"""make test's plot check: every PNG of `make plots` exists and draws curves. A pixel counts as
a curve's when it is coloured (its channels differ by more than 80 of 255: the axes, grid and
text are grey or black); a figure needs at least 1500 of them (an empty frame with only its
legend's samples has about 400). Standard library only: decodes 8-bit RGB/RGBA PNGs.
usage: python3 check_png.py FILE...   ends with "N passed, M failed"."""
import struct
import sys
import zlib


def rgb_rows(path):
    """The image's rows, each a bytearray of R, G, B (, A) bytes: (width, bytes per pixel, rows)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise ValueError("unsupported PNG format")
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), width * bpp
    prev, i, rows = bytearray(stride), 0, []
    for _ in range(height):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):  # PNG's row filters
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, bpp, rows


def coloured_pixels(path):
    width, bpp, rows = rgb_rows(path)
    count = 0
    for line in rows:
        for x in range(0, width * bpp, bpp):
            r, g, bl = line[x], line[x + 1], line[x + 2]
            if max(r, g, bl) - min(r, g, bl) > 80:
                count += 1
    return count


def main():
    passed = failed = 0
    for path in sys.argv[1:]:
        try:
            n = coloured_pixels(path)
        except (OSError, ValueError, zlib.error) as e:
            print("plot %s: FAILED (%s)" % (path, e))
            failed += 1
            continue
        ok = n >= 1500
        print("plot %s: %d curve pixels%s" % (path, n, "" if ok else ": FAILED (blank)"))
        passed, failed = passed + ok, failed + (not ok)
    print("%d passed, %d failed" % (passed, failed))
    return failed != 0


if __name__ == "__main__":
    sys.exit(main())
