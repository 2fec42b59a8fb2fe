#!/usr/bin/env python3
"""Writes firmware/test-vectors.txt from docs/protocol.md, independently of the C code:
CRC-16/CCITT-FALSE by binascii.crc_hqx, fields by struct, SipHash-2-4 written here from the
paper (Aumasson & Bernstein 2012) and checked against its published vector. Run it after a
change of the specification; the C test and the C++ tests check every line it writes."""
import binascii
import struct
import sys

MASK = (1 << 64) - 1


def rotl(x, b):
    return ((x << b) | (x >> (64 - b))) & MASK


def siphash24(key, data):
    k0, k1 = struct.unpack("<QQ", key)
    v = [k0 ^ 0x736F6D6570736575, k1 ^ 0x646F72616E646F6D,
         k0 ^ 0x6C7967656E657261, k1 ^ 0x7465646279746573]

    def rounds(n):
        for _ in range(n):
            v[0] = (v[0] + v[1]) & MASK; v[1] = rotl(v[1], 13); v[1] ^= v[0]; v[0] = rotl(v[0], 32)
            v[2] = (v[2] + v[3]) & MASK; v[3] = rotl(v[3], 16); v[3] ^= v[2]
            v[0] = (v[0] + v[3]) & MASK; v[3] = rotl(v[3], 21); v[3] ^= v[0]
            v[2] = (v[2] + v[1]) & MASK; v[1] = rotl(v[1], 17); v[1] ^= v[2]; v[2] = rotl(v[2], 32)

    tail = len(data) % 8
    for i in range(0, len(data) - tail, 8):
        (m,) = struct.unpack("<Q", data[i:i + 8])
        v[3] ^= m; rounds(2); v[0] ^= m
    last = data[len(data) - tail:] + bytes(7 - tail) + bytes([len(data) & 0xFF])
    (m,) = struct.unpack("<Q", last)
    v[3] ^= m; rounds(2); v[0] ^= m
    v[2] ^= 0xFF
    rounds(4)
    return v[0] ^ v[1] ^ v[2] ^ v[3]


# The paper's Appendix A vector: key 00..0f, message 00..0e.
assert siphash24(bytes(range(16)), bytes(range(15))) == 0xA129CA6149BE45E5

TYPES = {"sensor": 1, "command": 2, "status": 3, "heartbeat": 4, "hello": 5, "welcome": 6}
KEY = bytes(range(16))  # the vectors' pre-shared key


def frame(kind, seq, ack, payload, session, key=None):
    t = TYPES[kind] | (0x80 if key else 0)
    head = struct.pack("<BBIBBB", 2, t, session, seq, ack, len(payload)) + payload
    if key:
        head += struct.pack("<Q", siphash24(key, head))
    crc = binascii.crc_hqx(head, 0xFFFF)
    return b"\xA5\x5A" + head + struct.pack(">H", crc)


def line(text, data):
    return text + " = " + data.hex().upper()


def main():
    out = ["# Test vectors of the pfnav link protocol (docs/protocol.md), written independently of",
           "# the C code by firmware/tools/write-test-vectors.py (binascii.crc_hqx, struct, SipHash",
           "# from its paper). Both the firmware's C test and the C++ tests encode and decode every",
           "# line. Format: KIND FIELD=VALUE ... = HEX; key=1: authenticated with the key 00..0F."]
    out.append(line("crc16 data=313233343536373839", struct.pack(">H", binascii.crc_hqx(b"123456789", 0xFFFF))))
    out.append(line("siphash data=000102030405060708090A0B0C0D0E", struct.pack("<Q", siphash24(KEY, bytes(range(15))))))
    out.append(line("siphash data=", struct.pack("<Q", siphash24(KEY, b""))))
    for v in (0x1234, 0, 65):
        lo, hi = v & 0xFF, v >> 8
        out.append(line(f"rc100 value={v}", bytes([0xFF, 0x55, lo, lo ^ 0xFF, hi, hi ^ 0xFF])))

    def command(seq, ack, session, motion, angle, key=None):
        p = struct.pack("<BhB", motion, angle, 0)
        tail = " key=1" if key else ""
        out.append(line(f"command session={session} seq={seq} ack={ack} motion={motion} angle_cdeg={angle}{tail}",
                        frame("command", seq, ack, p, session, key)))

    command(7, 3, 305419896, 3, 3000)
    command(255, 0, 1, 6, -4000)
    command(0, 200, 4294967295, 5, 18000)
    command(7, 3, 305419896, 3, 3000, KEY)

    def status(seq, ack, session, cs, state, dur, mm, steps, outc, key=None):
        p = struct.pack("<BBIHBB", cs, state, dur, mm, steps, outc)
        tail = " key=1" if key else ""
        out.append(line(f"status session={session} seq={seq} ack={ack} command_seq={cs} state={state} "
                        f"duration_ms={dur} moved_mm={mm} steps={steps} outcome={outc}{tail}",
                        frame("status", seq, ack, p, session, key)))

    status(9, 7, 305419896, 7, 2, 3200, 148, 4, 2)
    status(10, 8, 2, 8, 1, 0, 0, 0, 0)
    status(9, 7, 305419896, 7, 2, 3200, 148, 4, 2, KEY)
    out.append(line("heartbeat session=305419896 seq=1 ack=0 time_ms=123456",
                    frame("heartbeat", 1, 0, struct.pack("<I", 123456), 305419896)))
    out.append(line("hello session=0 seq=0 ack=0 nonce=3735928559",
                    frame("hello", 0, 0, struct.pack("<I", 3735928559), 0)))
    out.append(line("hello session=0 seq=0 ack=0 nonce=3735928559 key=1",
                    frame("hello", 0, 0, struct.pack("<I", 3735928559), 0, KEY)))
    out.append(line("welcome session=305419896 seq=0 ack=0 nonce=3735928559",
                    frame("welcome", 0, 0, struct.pack("<I", 3735928559), 305419896)))

    def sensor(seq, ack, session, t, ir, pan, flags, regions):
        p = struct.pack("<I3HhBB", t, *ir, pan, flags, len(regions))
        for r in regions:
            p += struct.pack("<BHHHBBBB", *r)
        text = ";".join(":".join(str(x) for x in r) for r in regions) or "-"
        out.append(line(f"sensor session={session} seq={seq} ack={ack} time_ms={t} ir={ir[0]},{ir[1]},{ir[2]} "
                        f"pan_cdeg={pan} flags={flags} regions={text}", frame("sensor", seq, ack, p, session)))

    sensor(2, 7, 305419896, 141200, (286, 458, 466), -4000, 0, [(1, 654, 1280, 960, 70, 90, 50, 70)])
    sensor(3, 7, 305419896, 5, (0, 1023, 17), 0, 1, [])
    sensor(4, 9, 7, 99, (300, 301, 302), 9000, 2,
           [(1, 4000, 2560, 1920, 60, 100, 40, 80), (2, 12, 160, 160, 9, 11, 9, 11)])
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
