#!/usr/bin/env python3
"""Lists the longest functions in C++ files: a brace-matching count, good enough
for a size review (namespaces, classes and structs are looked through).

    python3 scripts/function_lengths.py [--over N] FILE_OR_DIR...
"""
import os
import re
import sys


def strip(line, in_comment):
    """The line without comments and string literals; and whether a /* */ is still open."""
    out, i = [], 0
    while i < len(line):
        if in_comment:
            j = line.find("*/", i)
            if j < 0:
                return "".join(out), True
            i, in_comment = j + 2, False
        elif line.startswith("//", i):
            break
        elif line.startswith("/*", i):
            in_comment, i = True, i + 2
        elif line[i] in "\"'":
            q, i = line[i], i + 1
            while i < len(line) and line[i] != q:
                i += 2 if line[i] == "\\" else 1
            i += 1
        else:
            out.append(line[i])
            i += 1
    return "".join(out), in_comment


SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b[^;()]*$")


def functions(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    stack, found, in_comment, pending = [], [], False, ""
    for n, raw in enumerate(lines, 1):
        code, in_comment = strip(raw, in_comment)
        for ch in code:
            if ch == "{":
                head = pending.strip()
                inside_function = any(kind == "fn" for kind, _, _ in stack)
                if inside_function:
                    kind = "block"
                elif SCOPE.search(head) or head.endswith("=") or not head:
                    kind = "scope"
                elif "(" in head:
                    kind = "fn"
                else:
                    kind = "scope"
                name = re.findall(r"([~\w:<>]+)\s*\(", head)
                stack.append((kind, n, name[0] if name else head[-40:]))
                pending = ""
            elif ch == "}":
                if stack:
                    kind, start, name = stack.pop()
                    if kind == "fn":
                        found.append((n - start + 1, name, path, start))
                pending = ""
            elif ch == ";":
                pending = ""
            else:
                pending += ch
        pending += " "
    return found


def main(argv):
    over = 0
    if len(argv) > 1 and argv[0] == "--over":
        over, argv = int(argv[1]), argv[2:]
    files = []
    for a in argv:
        if os.path.isdir(a):
            for root, _, names in os.walk(a):
                files += [os.path.join(root, x) for x in names if x.endswith((".cpp", ".hpp", ".h"))]
        else:
            files.append(a)
    rows = sorted((r for f in sorted(files) for r in functions(f)), reverse=True)
    for length, name, path, start in rows:
        if length > over or (over == 0 and rows.index((length, name, path, start)) < 15):
            print(f"{length:5d}  {path}:{start}  {name}")


if __name__ == "__main__":
    main(sys.argv[1:])
