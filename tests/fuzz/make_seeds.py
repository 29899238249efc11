#!/usr/bin/env python3
"""Writes the seed corpus of each libFuzzer harness into tests/fuzz/corpus/<harness>/.

Each harness reads its family first (fuzz.h's fz_int: a little-endian 16-bit number modulo the
family count), so the seeds are, for every family, three inputs of 512 bytes: one of physical
reals only (selector bytes >= 24, see fuzz.h), one with a special value every 16 bytes, and one
of pseudo-random bytes. Deterministic (a fixed LCG), so the corpus is reproducible."""
import os
import sys

FAMILIES = {"walkmech": 12, "prosthesis": 4, "muscle": 6, "cmg": 3, "bodies": 4}


def lcg(seed):
    x = seed
    while True:
        x = (1103515245 * x + 12345) & 0x7FFFFFFF
        yield (x >> 16) & 0xFF


def seeds(n_families):
    for fam in range(n_families):
        for kind in range(3):
            rnd = lcg(1000 * fam + kind + 1)
            body = bytearray(next(rnd) for _ in range(510))
            if kind == 0:
                body = bytearray(b | 0x20 if b < 24 else b for b in body)
            elif kind == 1:
                for i in range(0, len(body), 16):
                    body[i] = i // 16 % 16
            yield fam, kind, bytes([fam & 0xFF, fam >> 8]) + bytes(body)


def main(root):
    for name, n in FAMILIES.items():
        d = os.path.join(root, name)
        os.makedirs(d, exist_ok=True)
        for fam, kind, data in seeds(n):
            with open(os.path.join(d, "seed-%02d-%d" % (fam, kind)), "wb") as f:
                f.write(data)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus"))
