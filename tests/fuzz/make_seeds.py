#!/usr/bin/env python3
"""Writes the small hand-made seeds and reproducers of tests/fuzz (standard library only).

The corpus also holds cuts of sample_logs made with `skillscope cut`; see README.md here.
"""
import gzip
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
T0 = 1_700_000_000_000_000_000


def header(version=1):
    return b"SSL_LOG_FILE" + struct.pack(">i", version)


def record(ts, type_, payload=b""):
    return struct.pack(">qii", ts, type_, len(payload)) + payload


def varint(v):
    out = bytearray()
    while True:
        b = v & 0x7F
        v >>= 7
        if v:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def field(num, wire, value):
    key = varint((num << 3) | wire)
    if wire == 0:
        return key + varint(value)
    return key + varint(len(value)) + value


def team_info(name):
    # name, score, red_cards, yellow_cards, timeouts, timeout_time, goalkeeper (all required)
    return (field(1, 2, name) + field(2, 0, 0) + field(3, 0, 0) + field(5, 0, 0) + field(6, 0, 4) +
            field(7, 0, 300_000_000) + field(8, 0, 0))


def referee(packet_us, command_us, counter=1, command=2):
    # packet_timestamp, stage (NORMAL_FIRST_HALF=1), command, counter, command_timestamp, yellow, blue
    return (field(1, 0, packet_us) + field(2, 0, 1) + field(4, 0, command) + field(5, 0, counter) +
            field(6, 0, command_us) + field(7, 2, team_info(b"Y")) + field(8, 2, team_info(b"B")))


def write(rel, data):
    path = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def main():
    small = header() + record(T0, 3, referee(T0 // 1000, T0 // 1000)) + record(T0 + 10**6, 4, b"") + \
        record(T0 + 2 * 10**6, 5, b"\x0a\x00")
    for target in ("log_reader", "world_builder"):
        prefix = b"" if target == "log_reader" else b"\x00"
        write(f"corpus/{target}/small.log", prefix + small)
        write(f"corpus/{target}/small.log.gz", prefix + gzip.compress(small, 1, mtime=0))
        write(f"corpus/{target}/truncated.log", prefix + small[:-3])
        write(f"corpus/{target}/empty_records.log", prefix + header() + record(T0, 0) + record(T0, 1) + record(T0, 6))
    # Defect reproducers (issue 16): extreme timestamps; concatenated logs; huge referee times.
    extreme = header() + record(-(2**63) + 1, 4) + record(2**63 - 1, 4)
    twice = gzip.compress(small, 1, mtime=0) + gzip.compress(small, 1, mtime=0)
    huge_ref = header() + record(T0, 3, referee(2**64 - 1, 2**64 - 1))
    backwards = header() + record(T0 + 300 * 10**9, 4) + record(T0, 4) + record(T0 + 300 * 10**9, 4) + record(T0, 4)
    for target in ("log_reader", "world_builder"):
        prefix = b"" if target == "log_reader" else b"\x00"
        write(f"reproducers/{target}/extreme_timestamps.log", prefix + extreme)
        write(f"reproducers/{target}/two_gzip_members.log.gz", prefix + twice)
        write(f"reproducers/{target}/concatenated_plain.log", prefix + small + small)
        write(f"reproducers/{target}/referee_time_overflow.log", prefix + huge_ref)
        write(f"reproducers/{target}/time_goes_back.log", prefix + backwards)
    write("reproducers/world_builder/tracked_referee_overflow.log", b"\x01" + huge_ref)
    # Config texts.
    write("corpus/config/empty.pbtxt", b"")
    write("corpus/config/sda.pbtxt", b"skills { sda { delta: 0.2 m_enter: 3 } }\n")
    write("corpus/config/analyzers.pbtxt", b"analyzers { kick { min_speed: 0.8 } }\n")
    write("corpus/config/sim.pbtxt", b"sim { dribbler { width: 0.06 } }\n")
    write("reproducers/config/nan.pbtxt", b"skills { sda { delta: nan } }\n")
    write("reproducers/config/inf.pbtxt", b"sim { dribbler { width: inf } }\n")
    write("reproducers/config/negative_width.pbtxt", b"sim { dribbler { width: -1 } }\n")
    # Databases: a foreign SQLite header, an empty file, garbage.
    write("corpus/database/empty.db", b"")
    write("corpus/database/sqlite_header_only.db", b"SQLite format 3\x00" + b"\x10\x00\x01\x01" + bytes(80))
    write("reproducers/database/not_sqlite.db", b"this is not a database\n" * 10)


if __name__ == "__main__":
    main()
