#!/usr/bin/env python3
"""Mutation fuzz of the mesh loader: `grasp plan` on mutated copies of meshes/ and
tests/data/mesh/ must exit 0, 1 or 2, never crash, hang or abort.

    scripts/fuzz_mesh.py GRASP [--count N] [--seed S] [--jobs J] [--timeout T]
                         [--compare OLD_GRASP] [--keep DIR]

Seeded and reproducible: case i of seed S is always the same file (its own
random.Random(f"{S}:{i}")), whatever --jobs is. Mutations: byte flips, 32-bit
fields set to extreme values, truncations, insertions, deletions, duplicated
chunks, number tokens of text formats replaced; for 3MF, zip-level damage
(local headers, compressed data) and packages re-zipped around a mutated entry
(so that the CRCs hold and assimp's XML reader sees the damage); for GLB,
damaged chunk headers and JSON or BIN chunks mutated with the lengths kept right.

A case fails on an exit code other than 0, 1 or 2, a signal, or a timeout; the
mutated file is kept in --keep (default fuzz_failures/) with the command. With
--compare, OLD_GRASP runs on each case too, and cases whose exit code or
output (timings aside) differ are counted and listed (not failures).
Standard library only.
"""

import argparse
import concurrent.futures
import io
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import warnings
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCES = [os.path.join(ROOT, "meshes"), os.path.join(ROOT, "tests", "data", "mesh")]
TEXT_EXTS = {"obj", "off", "ply", "stl", "dae", "gltf"}
INTERESTING_32 = [0, 1, 0x7F, 0x80, 0xFF, 0x7FFF, 0xFFFF, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF]
INTERESTING_TOKENS = [b"0", b"-1", b"1e39", b"-1e39", b"nan", b"inf", b"4294967295",
                      b"2147483648", b"99999999999", b"3.5", b"x", b"", b"1 2", b"#", b"<"]


def inputs():
    files = []
    for d in SOURCES:
        for name in sorted(os.listdir(d)):
            if name.endswith(".md"):
                continue
            path = os.path.join(d, name)
            if os.path.isfile(path) and os.path.getsize(path) > 0:
                files.append(path)
    return files


# --- byte-level mutations ---------------------------------------------------

def flip(rng, b):
    b = bytearray(b)
    for _ in range(rng.randint(1, 8)):
        i = rng.randrange(len(b))
        b[i] ^= 1 << rng.randrange(8)
    return bytes(b)


def random_bytes(rng, b):
    b = bytearray(b)
    for _ in range(rng.randint(1, 4)):
        b[rng.randrange(len(b))] = rng.randrange(256)
    return bytes(b)


def field32(rng, b):
    if len(b) < 4:
        return flip(rng, b)
    i = rng.randrange(len(b) - 3)
    return b[:i] + struct.pack("<I", rng.choice(INTERESTING_32)) + b[i + 4:]


def truncate(rng, b):
    return b[:rng.randrange(len(b))]


def insert(rng, b):
    i = rng.randrange(len(b) + 1)
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 64)))
    return b[:i] + junk + b[i:]


def delete(rng, b):
    i = rng.randrange(len(b))
    return b[:i] + b[i + rng.randint(1, 64):]


def duplicate(rng, b):
    i = rng.randrange(len(b))
    j = min(len(b), i + rng.randint(1, 256))
    k = rng.randrange(len(b) + 1)
    return b[:k] + b[i:j] * rng.randint(1, 4) + b[k:]


def token(rng, b):
    """Replaces a number (or, sometimes, any word) with an odd value."""
    spans = [m.span() for m in re.finditer(rb"[-+]?[0-9][0-9.eE+-]*|[A-Za-z_]+", b)]
    if not spans:
        return insert(rng, b)
    for _ in range(rng.randint(1, 3)):
        s, e = rng.choice(spans)
        if e > len(b):
            continue
        b = b[:s] + rng.choice(INTERESTING_TOKENS) + b[e:]
    return b


BYTE_MUTATIONS = [flip, random_bytes, field32, truncate, insert, delete, duplicate]


def mutate_bytes(rng, b, ext):
    ops = BYTE_MUTATIONS + ([token, token, token] if ext in TEXT_EXTS else [])
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        if not b:
            break
        b = rng.choice(ops)(rng, b)
    return b


# --- container-aware mutations ------------------------------------------------

def mutate_3mf(rng, b):
    """Damages the zip itself, or re-zips the package around a mutated entry."""
    try:
        z = zipfile.ZipFile(io.BytesIO(b))
        infos = z.infolist()
        entries = [(i.filename, z.read(i.filename), i.compress_type) for i in infos]
    except Exception:
        return mutate_bytes(rng, b, "3mf")
    kind = rng.randrange(4)
    if kind == 0:  # a local header field, or the data of one entry
        info = rng.choice(infos)
        off = info.header_offset + rng.randrange(30 + len(info.filename) + info.compress_size)
        off = min(off, len(b) - 1)
        bb = bytearray(b)
        bb[off] ^= 1 << rng.randrange(8)
        return bytes(bb)
    name_i = rng.randrange(len(entries))
    name, data, method = entries[name_i]
    if kind == 1 and data:
        data = mutate_bytes(rng, data, "dae")  # XML-like text mutations
    elif kind == 2:
        data = b""
    else:  # rename, drop or duplicate an entry
        choice = rng.randrange(3)
        if choice == 0:
            entries[name_i] = (name + rng.choice(["x", "/", ""]), data, method)
        elif choice == 1:
            entries.pop(name_i)
        else:
            entries.append((name, data, method))
        data = None
    if data is not None:
        entries[name_i] = (name, data, method)
    out = io.BytesIO()
    warnings.simplefilter("ignore")  # a duplicated entry is meant
    with zipfile.ZipFile(out, "w") as w:
        for n, d, m in entries:
            zi = zipfile.ZipInfo(n, date_time=(2020, 1, 1, 0, 0, 0))
            zi.compress_type = rng.choice([m, zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED])
            w.writestr(zi, d)
    return out.getvalue()


def glb_chunks(b):
    if len(b) < 20 or b[:4] != b"glTF":
        return None
    chunks, p = [], 12
    while p + 8 <= len(b):
        n, t = struct.unpack_from("<II", b, p)
        chunks.append((t, b[p + 8:p + 8 + n]))
        p += 8 + n
    return chunks


def mutate_glb(rng, b):
    """Damages a chunk header, or mutates the JSON or BIN chunk with the lengths right."""
    chunks = glb_chunks(b)
    if not chunks or rng.random() < 0.3:
        return field32(rng, b) if rng.random() < 0.5 else mutate_bytes(rng, b, "glb")
    i = rng.randrange(len(chunks))
    t, data = chunks[i]
    if t == 0x4E4F534A and rng.random() < 0.7:  # JSON: change numbers and names
        data = token(rng, data) if data else data
    elif data:
        data = mutate_bytes(rng, data, "bin")
    data += b" " * (-len(data) % 4)
    chunks[i] = (t, data)
    body = b"".join(struct.pack("<II", len(d), t) + d for t, d in chunks)
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def mutate(rng, path):
    b = open(path, "rb").read()
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext == "3mf" and rng.random() < 0.6:
        return mutate_3mf(rng, b)
    if ext == "glb" and rng.random() < 0.6:
        return mutate_glb(rng, b)
    return mutate_bytes(rng, b, ext)


# --- running ----------------------------------------------------------------

def run(grasp, path, timeout):
    """(exit code or 'signal N' or 'timeout', stdout without timings, stderr)."""
    cmd = [grasp, "plan", os.path.basename(path), "--candidates", "20", "--threads", "1"]
    try:
        p = subprocess.run(cmd, cwd=os.path.dirname(path), capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", b"", b""
    rc = p.returncode if p.returncode >= 0 else "signal %d" % -p.returncode
    out = p.stdout
    try:
        d = json.loads(out)
        d.get("stats", {}).pop("seconds", None)
        out = json.dumps(d, sort_keys=True).encode()
    except (ValueError, AttributeError):
        pass
    return rc, out, p.stderr


def case(args, files, i):
    rng = random.Random("%d:%d" % (args.seed, i))
    src = rng.choice(files)
    data = mutate(rng, src)
    tmp = tempfile.mkdtemp(prefix="fuzz_mesh_")
    try:
        path = os.path.join(tmp, os.path.basename(src))
        with open(path, "wb") as f:
            f.write(data)
        rc, out, err = run(args.grasp, path, args.timeout)
        result = {"i": i, "src": os.path.relpath(src, ROOT), "rc": rc}
        if rc not in (0, 1, 2):
            keep = os.path.join(args.keep, "case_%d_%s" % (i, os.path.basename(src)))
            os.makedirs(args.keep, exist_ok=True)
            shutil.copy(path, keep)
            result["kept"] = keep
            result["stderr"] = err.decode(errors="replace")[-500:]
        if args.compare:
            old_rc, old_out, old_err = run(args.compare, path, args.timeout)
            result["old_rc"] = old_rc
            result["same"] = old_rc == rc and old_out == out
            result["same_err"] = old_err == err
            if not (result["same"] and result["same_err"]):
                result["err"] = err.decode(errors="replace")[-300:]
                result["old_err"] = old_err.decode(errors="replace")[-300:]
        return result
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("grasp", help="the grasp executable")
    ap.add_argument("--count", type=int, default=10000, help="mutated files to run")
    ap.add_argument("--start", type=int, default=0, help="first case number")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per run")
    ap.add_argument("--compare", help="an older grasp executable to compare with")
    ap.add_argument("--keep", default="fuzz_failures", help="where failing files go")
    ap.add_argument("--log", help="write one JSON line per case here")
    args = ap.parse_args()
    args.grasp = os.path.abspath(args.grasp)
    if args.compare:
        args.compare = os.path.abspath(args.compare)
    files = inputs()
    counts, failures, differ, err_differ = {}, [], [], 0
    log = open(args.log, "w") if args.log else None
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(case, args, files, i)
                   for i in range(args.start, args.start + args.count)]
        for n, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            r = fut.result()
            counts[str(r["rc"])] = counts.get(str(r["rc"]), 0) + 1
            if "kept" in r:
                failures.append(r)
                print("FAIL case %d (%s): %s -> %s" % (r["i"], r["src"], r["rc"], r["kept"]),
                      flush=True)
            if args.compare and not r["same"]:
                differ.append(r)
            if args.compare and not r["same_err"]:
                err_differ += 1
            if log:
                log.write(json.dumps(r) + "\n")
                log.flush()
            if n % 500 == 0:
                print("fuzz: %d/%d, exit codes %s, %d failures" % (n, args.count, counts,
                                                                 len(failures)), flush=True)
    print("fuzz: %d mutated files (seed %d, cases %d..%d), exit codes %s" %
          (args.count, args.seed, args.start, args.start + args.count - 1, counts))
    if args.compare:
        print("fuzz: %d cases differ from %s in exit code or output, %d in stderr" %
              (len(differ), args.compare, err_differ))
        for r in sorted(differ, key=lambda r: r["i"])[:50]:
            print("  case %d (%s): old %s, new %s" % (r["i"], r["src"], r["old_rc"], r["rc"]))
    print("fuzz: %d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
