#!/usr/bin/env bash
# End-to-end tests of `grasp view` and `grasp plan --html`, in a real browser
# (Debian's headless Chromium with SwiftShader's WebGL): the page is self-contained,
# deterministic, renders the object and the fingers (a screenshot that is not a
# blank canvas), reports its state in <body data-...>, and logs no error; the
# batch gallery renders every good object and lists the failed one; bad input is
# refused with a message naming the file.
# Usage: cli_view_test.sh GRASP_BINARY SOURCE_ROOT
set -u
grasp=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
py=/usr/bin/python3
chrome=$(command -v chromium || true)

browser() {  # FILE ARGS...: run headless Chromium on the page
  local page=$1
  shift
  timeout 120 "$chrome" --headless=new --no-sandbox --enable-unsafe-swiftshader \
    --use-angle=swiftshader --window-size=1200,800 --virtual-time-budget=8000 \
    --enable-logging=stderr --v=0 "$@" "file://$page"
}

# body_attr FILE NAME: a data- attribute of <body> in the DOM the browser dumped.
body_attr() {
  "$py" - "$1" "$2" <<'PY'
import re, sys
dom = open(sys.argv[1], encoding="utf-8", errors="replace").read()
m = re.search(r"<body([^>]*)>", dom)
a = re.search(r'data-%s="([^"]*)"' % re.escape(sys.argv[2]), m.group(1) if m else "")
print(a.group(1) if a else "")
PY
}

# --- The page from grasp plan --html and from grasp view are the same file.
"$grasp" plan "$root/meshes/mug.obj" --top 5 --seed 3 -o "$tmp/plan.json" --html "$tmp/plan.html" \
  2>"$tmp/err"
[ $? = 0 ] || bad "plan --html: exit $?: $(head -c 300 "$tmp/err")"
"$grasp" view "$tmp/plan.json" -o "$tmp/view.html" 2>"$tmp/err" || bad "view: $(cat "$tmp/err")"
cmp -s "$tmp/plan.html" "$tmp/view.html" && ok || bad "plan --html and view differ"
"$grasp" view "$tmp/plan.json" -o "$tmp/again.html" 2>/dev/null
cmp -s "$tmp/view.html" "$tmp/again.html" && ok || bad "view is not deterministic"

# --- Self-contained: no external scripts, styles or images in the markup, and
# the viewer's own code fetches nothing (three.js has loaders the page never calls;
# the browser check below counts what the page really loads).
if grep -Eq '<script[^>]*src=|<link[^>]*href=|<img[^>]*src=' "$tmp/view.html" ||
  grep -Eq 'fetch\(|XMLHttpRequest|import\(' "$root/src/io/viewer/viewer.js"; then
  bad "the page refers to something outside itself"
else
  ok
fi
grep -q 'window.GRASP_DATA' "$tmp/view.html" && ok || bad "no embedded data"

if [ -z "$chrome" ]; then
  echo "SKIP: no chromium: the browser checks need Debian's chromium (scripts/setup.sh installs it)"
  echo "cli_view: $pass passed, $fail failed (browser checks skipped)"
  [ $fail = 0 ] || exit 1
  exit 77
fi

# --- In the browser: state, grasps, no console errors, a drawing.
browser "$tmp/view.html" --dump-dom >"$tmp/dom.html" 2>"$tmp/console.log"
state=$(body_attr "$tmp/dom.html" state)
[ "$state" = ready ] && ok || bad "page state '$state' (error: $(body_attr "$tmp/dom.html" error))"
[ "$(body_attr "$tmp/dom.html" grasps)" = 5 ] && ok || bad "grasps: $(body_attr "$tmp/dom.html" grasps)"
[ "$(body_attr "$tmp/dom.html" selected)" = 1 ] && ok || bad "selected: $(body_attr "$tmp/dom.html" selected)"
[ "$(body_attr "$tmp/dom.html" contacts)" = 3 ] && ok || bad "contacts: $(body_attr "$tmp/dom.html" contacts)"
# The default three-finger hand is a URDF: every collision shape of its links is drawn.
shapes=$(grep -c "<collision" "$root/hands/three-finger.urdf")
[ "$(body_attr "$tmp/dom.html" links)" = "$shapes" ] && ok || bad "links: $(body_attr "$tmp/dom.html" links), wanted $shapes"
[ "$(body_attr "$tmp/dom.html" pregrasp)" = hidden ] && ok || bad "pre-grasp shown by default"
[ "$(body_attr "$tmp/dom.html" resources)" = 0 ] && ok ||
  bad "the page loaded: $(body_attr "$tmp/dom.html" resource-list)"
triangles=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['mesh']['triangles'])" "$tmp/plan.json")
[ "$(body_attr "$tmp/dom.html" triangles)" = "$triangles" ] && ok || bad "triangles differ from the plan's"
if grep -E 'CONSOLE.*(Uncaught|Error|error)|Uncaught ' "$tmp/console.log" | grep -v 'dbus' >"$tmp/errors"; then
  bad "console errors: $(head -c 400 "$tmp/errors")"
else
  ok
fi

browser "$tmp/view.html" --screenshot="$tmp/shot.png" >/dev/null 2>&1
# The screenshot: the 3D view (left of the side list) has the object's grey and
# the fingers' blue, and is far from one flat colour.
"$py" - "$tmp/shot.png" <<'PY' && ok || bad "the screenshot does not show the object and the fingers"
import struct, sys, zlib

def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, chunks = 8, {}
    idat = b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    assert depth == 8 and colour in (2, 6), "unexpected PNG format"
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    rows, prev, stride = [], bytearray(w * bpp), w * bpp
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows

w, h, bpp, rows = read_png(sys.argv[1])
grey = blue = other = 0
for y in range(60, h, 2):
    for x in range(0, int(w * 0.7), 2):
        r, g, b = rows[y][x * bpp:x * bpp + 3]
        if abs(r - 0xf4) < 6 and abs(g - 0xf5) < 6 and abs(b - 0xf7) < 6:
            continue  # background
        if b > 120 and b > r + 60 and b > g + 40:
            blue += 1
        elif abs(r - g) < 20 and abs(g - b) < 25 and 60 < r < 230:
            grey += 1
        else:
            other += 1
total = ((h - 60) // 2) * (int(w * 0.7) // 2)
print(f"object grey {grey}, finger blue {blue}, other {other} of {total} sampled pixels")
# (The URDF hand covers much of the object, hence 1.5 %.)
sys.exit(0 if grey > 0.015 * total and blue > 0.005 * total else 1)
PY

# --- The batch gallery: every good object drawn, the bad one listed.
mkdir -p "$tmp/objects"
cp "$root/meshes/box.obj" "$root/meshes/cylinder.obj" "$tmp/objects/"
printf 'solid broken\nfacet normal 0 0 1\n' >"$tmp/objects/broken.stl"
"$grasp" batch "$tmp/objects" -o "$tmp/batch.jsonl" --candidates 200 --progress none 2>/dev/null
"$grasp" view "$tmp/batch.jsonl" -o "$tmp/gallery.html" 2>"$tmp/err" || bad "view .jsonl: $(cat "$tmp/err")"
browser "$tmp/gallery.html" --dump-dom >"$tmp/gdom.html" 2>/dev/null
[ "$(body_attr "$tmp/gdom.html" state)" = ready ] && ok || bad "gallery state: $(body_attr "$tmp/gdom.html" error)"
[ "$(body_attr "$tmp/gdom.html" items)" = 3 ] && ok || bad "gallery items: $(body_attr "$tmp/gdom.html" items)"
[ "$(body_attr "$tmp/gdom.html" rendered)" = 2 ] && ok || bad "gallery rendered: $(body_attr "$tmp/gdom.html" rendered)"
[ "$(body_attr "$tmp/gdom.html" errors)" = 1 ] && ok || bad "gallery errors: $(body_attr "$tmp/gdom.html" errors)"
[ "$(body_attr "$tmp/gdom.html" resources)" = 0 ] && ok || bad "the gallery loaded resources"
grep -q 'broken.stl' "$tmp/gdom.html" && ok || bad "the failed object is not listed"

# --- Bad input: a message naming the file, exit 2, nothing written.
"$grasp" view "$tmp/missing.json" -o "$tmp/x.html" >/dev/null 2>"$tmp/err"
[ $? = 2 ] && grep -q 'missing.json' "$tmp/err" && [ ! -e "$tmp/x.html" ] && ok || bad "missing input: $(cat "$tmp/err")"
echo '{"solve": 1}' >"$tmp/notplan.json"
"$grasp" view "$tmp/notplan.json" -o "$tmp/x.html" >/dev/null 2>"$tmp/err"
[ $? = 2 ] && grep -q 'notplan.json: grasps' "$tmp/err" && [ ! -e "$tmp/x.html" ] && ok || bad "not a plan: $(cat "$tmp/err")"
"$py" -c "
import json, sys
d = json.load(open(sys.argv[1])); d['mesh']['file'] = 'nowhere/gone.obj'
json.dump(d, open(sys.argv[2], 'w'))" "$tmp/plan.json" "$tmp/moved.json"
"$grasp" view "$tmp/moved.json" -o "$tmp/x.html" >/dev/null 2>"$tmp/err"
[ $? = 2 ] && grep -q "mesh.file 'nowhere/gone.obj' does not exist" "$tmp/err" && ok || bad "moved mesh: $(cat "$tmp/err")"

echo "cli_view: $pass passed, $fail failed"
[ $fail = 0 ]
