#!/usr/bin/env bash
# A manual check of the viewer's transfer-function editor with real X pointer events
# (XTest through ctypes, libXtst): on meshes/post.vtk at 900x800, a click on the opacity
# canvas adds a point, a drag moves it, a right click on the first point removes it,
# ctrl+z brings it back, a click on the colour bar adds a colour point, 'q' quits, and --camera-out saves the edited function and prints it as --tf. The
# coordinates are the panel's layout at this size (the canvas spans x 16..336, y
# 287..407); prints the saved opacity points. Run: xvfb-run -a tools/tf_editor_mouse_check.sh
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(mktemp -d)
cat > "$dir/xtest.py" <<'PY'
import ctypes, sys, time
x11 = ctypes.CDLL("libX11.so.6"); xt = ctypes.CDLL("libXtst.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
xt.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
xt.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
xt.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
x11.XFlush.argtypes = [ctypes.c_void_p]
d = x11.XOpenDisplay(None)
def flush(t=0.4): x11.XFlush(d); time.sleep(t)
def move(x, y): xt.XTestFakeMotionEvent(d, -1, x, y, 0); flush()
def button(b, down): xt.XTestFakeButtonEvent(d, b, 1 if down else 0, 0); flush()
time.sleep(float(sys.argv[1]))
move(100, 320); button(1, True); button(1, False)        # add
time.sleep(3)
move(100, 320); button(1, True)                           # drag it
for k in range(1, 6): move(100 + 10 * k, 320 - 4 * k)
button(1, False)
time.sleep(3)
move(16, 405); button(3, True); button(3, False)          # right click: remove the first point
time.sleep(3)
def key(*syms):
    codes = [x11.XKeysymToKeycode(d, s) for s in syms]
    for c in codes: xt.XTestFakeKeyEvent(d, c, 1, 0); flush(0.05)
    for c in reversed(codes): xt.XTestFakeKeyEvent(d, c, 0, 0); flush(0.05)
    flush()
move(700, 400); key(0xffe3, 0x7a)                         # ctrl+z: the removed point is back
time.sleep(3)
move(250, 418); button(1, True); button(1, False)         # a click on the colour bar: a colour point
time.sleep(3)
kc = x11.XKeysymToKeycode(d, 0x71)  # q
move(700, 400)
xt.XTestFakeKeyEvent(d, kc, 1, 0); flush(); xt.XTestFakeKeyEvent(d, kc, 0, 0); flush()
PY
build/release/ptvr view meshes/post.vtk --size 900,800 --camera-out --screenshot-prefix "$dir/shot" \
  > "$dir/out.txt" 2> "$dir/err.txt" &
pid=$!
python3 "$dir/xtest.py" 8
sleep 5
if kill "$pid" 2>/dev/null; then echo "the viewer did not quit on 'q'"; fi
wait "$pid"
cat "$dir/out.txt" "$dir/err.txt"
python3 -c "import json, sys; p = json.load(open(sys.argv[1]))[0]; print('saved opacity points (x, a, midpoint, sharpness):', p['Points']); print('colour points:', len(p['RGBPoints']) // 4)" "$dir/shot-tf-1.json"
