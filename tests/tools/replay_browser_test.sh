#!/bin/bash
# telos replay in a real headless browser (Debian's chromium, started and stopped here, each run
# bounded by `timeout`): a short trial of the paper's task 2 becomes one self-contained page that
# loads with no errors; its scene holds the MICO's 11 link meshes, the table and every object,
# and one mesh per goal; opened at #tick=K it shows row K's belief of every estimator and row K's
# mode; a screenshot at the page's fixed camera has arm-coloured pixels inside the arm's box on
# the page, and none there when the arm is hidden; the reference path is drawn. An assisted
# trial's page driven through chromedriver (replay_scrubber_test.py: scrubber, step, selector, play), and a
# rejected tick drawn and named. Then: a trace with a fifth estimator, key frames, the command's
# errors, stored sweep and study trials re-run, and a HIL trace.
#
# Usage: replay_browser_test.sh TELOS SOURCE_DIR FAKE_ARM [SCREENSHOT_COPY.png]
# The optional fourth argument keeps the screenshot (docs/figures/replay/replay.png is made so).
set -u
telos=$1
src=$2
fake=$3
keep=${4:-}
py=/usr/bin/python3
work=$(mktemp -d)
fake_pid=""
trap '[ -n "$fake_pid" ] && kill "$fake_pid" 2> /dev/null; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v chromium > /dev/null || fail "chromium is not installed (tools/setup.sh installs it)"
[ -x /usr/bin/chromedriver ] || fail "chromedriver is not installed (tools/setup.sh installs chromium-driver)"

scenario="$src/scenarios/paper/task2-joystick.yaml"
limit=trial.time_limit_s=4
"$telos" run "$scenario" --seed 3 --out "$work/run" --set "$limit" --quiet || fail "run"
"$telos" replay "$work/run/trace.csv" --out "$work/replay.html" --set "$limit" --quiet || fail "replay"
page="$work/replay.html"
grep -q '<script src=\|<link \|import(' "$page" && fail "the page loads something from outside itself"
grep -q 'WebGLRenderer' "$page" || fail "three.js is not inlined"

# One headless browser run, bounded; the browser is killed by its PID if it overstays.
browse() {  # browse OUTPUT_OPTION FRAGMENT
  local profile
  profile=$(mktemp -d -p "$work")
  timeout -k 5 90 chromium --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader \
    --use-angle=swiftshader --user-data-dir="$profile" --no-first-run --disable-extensions \
    --window-size=1280,800 --hide-scrollbars --virtual-time-budget=8000 \
    --enable-logging=stderr --v=0 "$1" "file://$page#$2" 2>> "$work/chromium.log"
}

K=250
browse --dump-dom "tick=$K&estimator=rbii-1" > "$work/dom.html" || fail "chromium --dump-dom"
browse --screenshot="$work/shot.png" "tick=$K" > /dev/null || fail "chromium --screenshot"
browse --screenshot="$work/no-arm.png" "tick=$K&arm=hidden" > /dev/null || fail "screenshot 2"
[ -s "$work/shot.png" ] && [ -s "$work/no-arm.png" ] || fail "no screenshot written"
# The page's own console, as chromium logs it: no uncaught exception, no console.error.
grep -E 'Uncaught|CONSOLE.*(Error|error)' "$work/chromium.log" && fail "the page logged errors"
objects=$(grep -c '^    - {name: .*shape:' "$scenario")

"$py" - "$work/dom.html" "$work/run/trace.csv" "$K" "$objects" "$work/shot.png" \
  "$work/no-arm.png" <<'EOF' || fail "page checks"
import csv, re, sys
from html.parser import HTMLParser
import matplotlib.image as mpimg

dom_path, trace_path, k, objects, shot, no_arm = sys.argv[1:]
k, objects = int(k), int(objects)

class Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.body, self.cells, self.ids, self.stack = {}, {}, {}, []
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        self.stack.append(a)
    def handle_endtag(self, tag):
        if self.stack:
            self.stack.pop()
    def handle_data(self, data):
        if not self.stack:
            return
        a = self.stack[-1]
        if "data-estimator" in a and "data-goal" in a:
            self.cells[(a["data-estimator"], a["data-goal"])] = (a.get("data-p"), data)
        if "id" in a:
            self.ids[a["id"]] = self.ids.get(a["id"], "") + data

page = Page()
page.feed(open(dom_path, encoding="utf-8").read())
b = page.body
def check(ok, what):
    if not ok:
        sys.exit("page: " + what)
check(b.get("data-ready") == "1", "never finished loading: %s" % page.ids.get("errors"))
check(b.get("data-errors") == "0", "errors: %s" % page.ids.get("errors"))
check(b.get("data-tick") == str(k), "not at tick %d: %s" % (k, b.get("data-tick")))

with open(trace_path, newline="") as f:
    rows = list(csv.reader(f))
header, row = rows[0], rows[1 + k]
col = {name: i for i, name in enumerate(header)}
estimators = [c[:-4] for c in header if c.endswith(".map")]
goals = [c[len(estimators[0]) + 3:] for c in header if c.startswith(estimators[0] + ".p.")]
check(len(estimators) >= 4, "expected at least four estimators in the trace")
check(b.get("data-links") == "11", "link meshes: %s" % b.get("data-links"))
check(b.get("data-objects") == str(1 + objects), "object meshes: %s" % b.get("data-objects"))
check(b.get("data-goals") == str(len(goals)), "goal meshes: %s" % b.get("data-goals"))
check(page.ids.get("mode") == row[col["mode"]], "mode %r, trace %r" % (page.ids.get("mode"), row[col["mode"]]))
check(page.ids.get("map") == row[col["rbii-1.map"]], "MAP %r" % page.ids.get("map"))
moved = 0
for e in estimators:
    for g in goals:
        shown = page.cells.get((e, g))
        check(shown is not None and shown[0] is not None, "no belief cell for %s %s" % (e, g))
        want = float(row[col["%s.p.%s" % (e, g)]])
        check(abs(float(shown[0]) - want) <= 1e-12, "%s p(%s) = %s, trace %r" % (e, g, shown, want))
        check(abs(float(shown[1]) - want) <= 5.1e-5, "%s p(%s) reads %s, trace %r" % (e, g, shown, want))
        moved += abs(want - 1.0 / len(goals)) > 1e-3
check(moved > 0, "row %d's beliefs are all uniform: pick another tick" % k)

def arm_pixels(path):
    img = mpimg.imread(path)[:, :, :3]
    x0, y0, x1, y1 = (int(v) for v in b["data-arm-bbox"].split(","))
    check(0 <= x0 < x1 <= img.shape[1] and 0 <= y0 < y1 <= img.shape[0], "arm box %s" % b["data-arm-bbox"])
    box = img[y0:y1, x0:x1]
    r, g, bl = box[..., 0], box[..., 1], box[..., 2]
    return int(((bl - r > 0.25) & (bl - g > 0.1)).sum()), box.size // 3
with_arm, area = arm_pixels(shot)
without, _ = arm_pixels(no_arm)
check(with_arm > 0.05 * area, "only %d of %d pixels in the arm's box are arm-coloured" % (with_arm, area))
check(without < 0.01 * area, "%d arm-coloured pixels with the arm hidden" % without)
print("page: %d link, %s object, %s goal meshes; %d arm pixels (%d hidden)"
      % (11, b["data-objects"], b["data-goals"], with_arm, without))
EOF
[ -n "$keep" ] && cp "$work/shot.png" "$keep"
# The page at tick K shows the reference path planned for that stretch of the trial.
grep -q 'data-reference-points="[1-9][0-9]*"' "$work/dom.html" || fail "no reference path at tick $K"

# An assisted trial's page driven as a user drives it (chromedriver): scrubber, step, selector,
# play; its --set values come from its summary.
"$telos" run "$scenario" --seed 3 --out "$work/assisted" --set "$limit" \
  --set assistance.estimator=rbii-2 --quiet || fail "assisted run"
"$telos" replay "$work/assisted/trace.csv" --out "$work/assisted.html" --quiet \
  || fail "replay of the assisted run"
timeout -k 5 400 "$py" "$src/tests/tools/replay_scrubber_test.py" "$work/assisted.html" \
  "$work/assisted/trace.csv" 150 "$objects" || fail "the page driven through chromedriver"

# A rejected tick: the link is drawn red and the panel names the pair, at that tick only.
mkdir -p "$work/hit"
"$py" - "$work/run/trace.csv" "$work/hit/trace.csv" <<'EOF' || fail "hit: trace"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
col = {c: i for i, c in enumerate(rows[0])}
r = rows[1 + 120]
r[col["collision"]], r[col["collision_a"]], r[col["collision_b"]] = "1", "wrist_2", "table"
csv.writer(open(sys.argv[2], "w", newline=""), lineterminator="\n").writerows(rows)
EOF
"$telos" replay "$work/hit/trace.csv" --scenario "$scenario" --set "$limit" --no-references \
  --out "$work/hit.html" --quiet || fail "replay of a trace with a rejected tick"
page="$work/hit.html"
browse --dump-dom "tick=120" > "$work/hit.dom" || fail "hit: dump-dom"
grep -q 'data-hit-link="wrist_2"' "$work/hit.dom" || fail "hit: wrist_2 is not drawn as hit"
grep -q '<div id="collision">motion rejected: wrist_2 – table</div>' "$work/hit.dom" \
  || fail "hit: the panel does not name the pair"
browse --dump-dom "tick=121" > "$work/hit2.dom" || fail "hit: dump-dom 2"
grep -q 'data-hit-link=""' "$work/hit2.dom" && grep -q '<div id="collision"></div>' "$work/hit2.dom" \
  || fail "hit: tick 121 is shown as rejected"
page="$work/replay.html"

# Estimators come from the trace's columns: one more (rbii-2's columns copied under another
# name) gets its own option, column and numbers.
mkdir -p "$work/extra"
"$py" - "$work/run/trace.csv" "$work/extra/trace.csv" <<'EOF' || fail "extra: trace"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
extra = [i for i, c in enumerate(rows[0]) if c.startswith("rbii-2.")]
with open(sys.argv[2], "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(rows[0] + [rows[0][i].replace("rbii-2.", "rbii-2-copy.", 1) for i in extra])
    for r in rows[1:]:
        w.writerow(r + [r[i] for i in extra])
EOF
# The run's own estimators (one ".confidence" column each), plus the copy.
n_est=$(( $(head -1 "$work/run/trace.csv" | tr ',' '\n' | grep -c '\.confidence$') + 1 ))
[ "$n_est" -ge 5 ] || fail "extra: expected at least four estimators in the run's trace"
"$telos" replay "$work/extra/trace.csv" --scenario "$scenario" --set "$limit" --no-references \
  --out "$work/extra.html" --quiet || fail "replay with an extra estimator"
page="$work/extra.html"
browse --dump-dom "tick=$K&estimator=rbii-2-copy" > "$work/extra.dom" || fail "extra: dump-dom"
grep -q 'data-ready="1" data-errors="0"' "$work/extra.dom" || fail "extra: the page did not load cleanly"
[ "$(grep -o '<option value="[a-z0-9-]*"' "$work/extra.dom" | grep -c 'rbii\|amnesic\|memory')" -eq "$n_est" ] \
  || fail "extra: expected $n_est estimator options"
[ "$(grep -o '<th data-estimator="[a-z0-9-]*"' "$work/extra.dom" | wc -l)" -eq "$n_est" ] \
  || fail "extra: expected $n_est estimator columns"
grep -q 'data-estimator="rbii-2-copy" data-goal="cup_right"' "$work/extra.dom" \
  || fail "extra: no belief cell of the copied estimator"
grep -q 'data-estimator="rbii-2-adaptive" data-goal="cup_right"' "$work/extra.dom" \
  || fail "extra: no belief cell of rbii-2-adaptive"
page="$work/replay.html"

# Key frames: one 300 dpi PNG per time.
"$telos" replay "$work/run/trace.csv" --set "$limit" --out "$work/r2.html" --frames 0.5,3.5 --png "$work/frames" \
  --quiet || fail "key frames"
[ "$(ls "$work/frames" | grep -c '^frame-.*\.png$')" -eq 2 ] || fail "expected two frames: $(ls "$work/frames")"
"$py" -c "
import sys
from PIL import Image
im = Image.open('$work/frames/frame-000050.png')
(w, h), dpi = im.size, im.info.get('dpi', (0, 0))
ok = w > 1000 and h > 1000 and all(abs(d - 300) < 1 for d in dpi)
sys.exit(0 if ok else 'frame is %dx%d at %s dpi, not 300 dpi' % (w, h, dpi))" || fail "frame size"
# The same as SVG: a vector drawing with the arm's shapes in it.
"$telos" replay "$work/run/trace.csv" --out "$work/r3.html" --frames 2 --png "$work/svg" --svg \
  --no-references --quiet || fail "key frames as SVG"
[ "$(ls "$work/svg")" = "frame-000200.svg" ] || fail "expected one SVG frame: $(ls "$work/svg")"
grep -q '<svg' "$work/svg/frame-000200.svg" && [ "$(grep -c '<path' "$work/svg/frame-000200.svg")" -gt 20 ] \
  || fail "the SVG frame draws nothing"

# Errors: one line, exit 2.
expect_error() {  # expect_error PATTERN ARGS...
  local pattern=$1
  shift
  local out
  out=$("$telos" replay "$@" 2>&1)
  [ $? -eq 2 ] || fail "exit code for $*: $out"
  echo "$out" | grep -q -- "$pattern" || fail "message for $*: $out"
}
cp -r "$work/run" "$work/edited"
sed -i 's/"scenario_hash": "[0-9a-f]*"/"scenario_hash": "0123456789abcdef"/' "$work/edited/summary.json"
expect_error "no such trace file" "$work/absent/trace.csv"
expect_error "scenario_hash 0123456789abcdef is not that of" "$work/edited/trace.csv"
expect_error "the run had other --set values" "$work/run/trace.csv" --set "$limit" \
  --set inference.beta=3
# Without --set, the run's own --set values come from its summary's provenance; a summary
# without them (an older one) needs them given.
"$telos" replay "$work/run/trace.csv" --out "$work/noset.html" --quiet \
  || fail "replay with the --set values recorded in the summary"
cp -r "$work/run" "$work/old"
jq 'del(.provenance)' "$work/run/summary.json" > "$work/old/summary.json"
expect_error "the run had other --set values" "$work/old/trace.csv"
expect_error "^telos: --png: expected --frames" "$work/run/trace.csv" --png "$work/f3"
expect_error "^telos: --svg: expected --frames and --png" "$work/run/trace.csv" --svg
expect_error "expected times in seconds" "$work/run/trace.csv" --set "$limit" --frames 1,x \
  --png "$work/f2"
mkdir -p "$work/bad"
head -3 "$work/run/trace.csv" | sed '3s/^\([^,]*\),[^,]*,/\1,zz,/' > "$work/bad/trace.csv"
expect_error "trace.csv:3:.*column 'q1': expected a finite number, got 'zz'" "$work/bad/trace.csv" \
  --scenario "$scenario" --set "$limit"

# A stored sweep trial, run again: the same trial, and the title names the sweep, cell and seed.
"$telos" sweep "$scenario" --beta 0.5,2 --trials 1 --set trial.time_limit_s=2 --progress none \
  --db "$work/sweep.db" > /dev/null || fail "sweep"
seed=$(sqlite3 "$work/sweep.db" "SELECT seed FROM trials WHERE cell = 1 AND trial = 0")
"$telos" replay --db "$work/sweep.db" --cell 1 --trial 0 --scenario "$scenario" \
  --set trial.time_limit_s=2 --out "$work/sweep.html" --quiet || fail "replay --db"
title=$(grep -o '<title>[^<]*</title>' "$work/sweep.html")
echo "$title" | grep -q "cell 1 (inference.beta=2) · trial 0 · seed $seed" || fail "title: $title"
expect_error "the sweep's scenario hash is" --db "$work/sweep.db" --cell 1 --trial 0 \
  --scenario "$scenario"
expect_error "no stored trial at cell 1, trial 5" --db "$work/sweep.db" --cell 1 --trial 5 \
  --scenario "$scenario" --set trial.time_limit_s=2
# A stored study trial (stage two, RBII-2 at the subject's β*): its scenario is found beside the
# study file (what-if re-runs with --set: replay_what_if_test.sh).
# (A study of one novice, few trials: cheap under ASan too.)
cp -r "$src/scenarios/paper" "$work/paper"
cp "$src/tests/tools/one_novice_study.yaml" "$work/paper/"
study="$work/paper/one_novice_study.yaml"
"$telos" study "$study" --threads 2 --progress none --no-report --no-robustness \
  --out "$work/study" > /dev/null || fail "study"
cell=$(sqlite3 "$work/study/study.db" \
  "SELECT cell FROM cells WHERE key = 'assistance.estimator' AND value = 'rbii-2' LIMIT 1")
seed=$(sqlite3 "$work/study/study.db" "SELECT seed FROM trials WHERE cell = $cell AND trial = 0")
"$telos" replay --db "$work/study/study.db" --cell "$cell" --trial 0 --scenario "$study" \
  --out "$work/study.html" --quiet || fail "replay of a study trial"
title=$(grep -o '<title>[^<]*</title>' "$work/study.html")
echo "$title" | grep -q "^<title>study [0-9a-f]* · cell $cell (.*inference.beta=.*) · trial 0 · seed $seed<" \
  || fail "study title: $title"

# A HIL trace (telos hil against telos-fake-arm for 2 s, both bounded): the measured joints drive
# the arm, and the page loads as for a simulated trial.
"$fake" --port 0 --max-s 20 > "$work/fake.log" 2>&1 &
fake_pid=$!
port=""
for _ in $(seq 1 50); do
  port=$(head -1 "$work/fake.log" | sed -n 's/.*"event":"listening","port":\([0-9]*\).*/\1/p')
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || fail "the fake arm did not start: $(cat "$work/fake.log")"
hil_scenario="$src/scenarios/paper/task1-joystick.yaml"
# On a loaded machine the pacer may end the run early (exit 4, "fell-behind"); the trace up to
# there is still a HIL trace, which is all this needs.
timeout 30 "$telos" hil "$hil_scenario" --robot "udp://127.0.0.1:$port" --input sim --seed 1 \
  --duration 2 --out "$work/hil" > "$work/hil.out" 2>&1
code=$?
[ $code -eq 0 ] || [ $code -eq 4 ] || fail "telos hil exit code $code: $(cat "$work/hil.out")"
kill "$fake_pid" 2> /dev/null
fake_pid=""
rows=$(($(wc -l < "$work/hil/trace.csv") - 1))
[ "$rows" -ge 2 ] || fail "the HIL trace has $rows rows"
"$telos" replay "$work/hil/trace.csv" --out "$work/hil.html" --quiet || fail "replay of a HIL trace"
page="$work/hil.html"
tick=$((rows / 2))
browse --dump-dom "tick=$tick" > "$work/hil.dom" || fail "hil: dump-dom"
grep -q 'data-ready="1" data-errors="0"' "$work/hil.dom" && grep -q "data-tick=\"$tick\"" "$work/hil.dom" \
  || fail "hil: the page did not load cleanly at tick $tick"
grep -E 'Uncaught|CONSOLE.*(Error|error)' "$work/chromium.log" && fail "a page logged errors"
echo "replay: all checks passed"
