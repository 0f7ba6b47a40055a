#!/usr/bin/env python3
"""Writes the byte files of the LabComm hostile cases (cases.yaml), one per case.

Each stream is spelled out from the wire formats of the LabComm facts (labcomm.md):
varints (2013/2014: 7-bit groups, most significant first), int32 (2006), strings as
length + bytes. Run it from this folder; the .bin files are committed beside it.
"""
import struct


def varint(v):
    groups = [v & 0x7F]
    v >>= 7
    while v:
        groups.append(0x80 | (v & 0x7F))
        v >>= 7
    return bytes(reversed(groups))


def s13(text):  # 2013/2014 string
    return varint(len(text)) + text.encode()


def i32(v):
    return struct.pack(">I", v)


def s06(text):  # 2006 string
    return i32(len(text)) + text.encode()


DOUBLES = b"".join(struct.pack(">d", x) for x in range(1, 8))
SIG = bytes([0x11, 0x02]) + s13("data") + bytes([0x10, 0x01, 0x07, 0x26]) + s13("jogbyjoint") + bytes([0x23])
SIG06 = (i32(0x11) + i32(2) + s06("data") + i32(0x10) + i32(1) + i32(7) + i32(0x26) +
         s06("jogbyjoint") + i32(0x23))

V14 = bytes([0x01, 0x0F]) + s13("LabComm2014.v1")
DECL14 = bytes([0x02, 0x26, 0x40]) + s13("leap2extctrl") + bytes([0x17]) + SIG
DATA14 = bytes([0x40, 0x3C]) + DOUBLES + i32(3)

V13 = s13("LabComm2013")
DECL13 = bytes([0x02, 0x40]) + s13("leap2extctrl") + SIG
DATA13 = bytes([0x40]) + DOUBLES + i32(3)

DECL06 = i32(2) + i32(0x40) + s06("leap2extctrl") + SIG06
DATA06 = i32(0x40) + DOUBLES + i32(3)


def nested_structs(depth):
    sig = bytes([0x23])
    for _ in range(depth):
        sig = bytes([0x11, 0x01]) + s13("f") + sig
    return sig


def nested_arrays06(depth):
    sig = i32(0x23)
    for _ in range(depth):
        sig = i32(0x10) + i32(1) + i32(1) + sig
    return sig


deep14 = nested_structs(20)
cases = {
    # cut streams, each version: the end of the file falls inside a packet
    "cut_2014.bin": V14 + DECL14 + DATA14[:-20],
    "cut_2013.bin": V13 + DECL13 + DATA13[:-20],
    "cut_2006.bin": DECL06[:-10],
    "cut_2014pre_header.bin": bytes([0x01, 0x0C]) + b"\x0bLabCom",
    # wrong version strings
    "version_2014_v9.bin": bytes([0x01, 0x0F]) + s13("LabComm2014.v9") + DECL14,
    "version_2012.bin": s13("LabComm2012") + DECL13,
    # unknown tags where the version cannot skip them
    "unknown_tag_2013.bin": V13 + DECL13 + bytes([0x07, 0x40]),
    "unknown_tag_2006.bin": DECL06 + i32(7) + i32(0x40),
    # a length prefix of 2^31
    "length_2pow31_2014.bin": V14 + bytes([0x40]) + varint(1 << 31),
    "length_2pow31_2006.bin": i32(2) + i32(0x40) + i32(1 << 31) + b"leap2extctrl",
    "length_2pow31_2013.bin": V13 + bytes([0x02, 0x40]) + s13("v") + bytes([0x10, 0x01, 0x00, 0x23]) +
                              bytes([0x40]) + varint(1 << 31),
    # samples before their declaration
    "sample_first_2014.bin": V14 + DATA14 + DECL14,
    "sample_first_2006.bin": DATA06 + DECL06,
    # types that refer to themselves
    "self_ref_typedef_2013.bin": V13 + bytes([0x01, 0x40]) + s13("t") + bytes([0x11, 0x01]) + s13("a") + bytes([0x40]),
    "self_ref_2014.bin": V14 + bytes([0x02, 3 + 1 + 2 + 2 + 1, 0x40]) + s13("t") +
                         bytes([2 + 2 + 1, 0x11, 0x01]) + s13("a") + bytes([0x40]),
    # deep nesting
    "deep_2014.bin": V14 + bytes([0x02, 3 + 1 + len(deep14), 0x40]) + s13("t") + varint(len(deep14)) + deep14,
    "deep_2006.bin": i32(2) + i32(0x40) + s06("t") + nested_arrays06(20),
    # a 2013 TYPEDEF (tag 0x01) and a sample of a struct that uses it: decodes
    "typedef_2013.bin": V13 + bytes([0x01, 0x40]) + s13("pose") + bytes([0x10, 0x01, 0x03, 0x26]) +
                        bytes([0x02, 0x41]) + s13("state") + bytes([0x11, 0x02]) + s13("p") + bytes([0x40]) +
                        s13("n") + bytes([0x21]) +
                        bytes([0x41]) + struct.pack(">3d", 1, 2, 3) + bytes([0xFF]),
    # a byte field with the value 255
    "byte_255_2014.bin": V14 + bytes([0x02, 0x05, 0x40]) + s13("b") + bytes([0x01, 0x21]) + bytes([0x40, 0x01, 0xFF]),
    # a sample with a trailing byte inside its length
    "trailing_2014.bin": V14 + DECL14 + bytes([0x40, 0x3D]) + DOUBLES + i32(3) + b"\x00",
    # not LabComm at all
    "http.bin": b"GET / HTTP/1.1\r\n\r\n",
    "empty.bin": b"",
}
for name, data in cases.items():
    with open(name, "wb") as f:
        f.write(data)
