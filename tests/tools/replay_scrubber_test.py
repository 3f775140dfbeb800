#!/usr/bin/python3
"""A replay page driven as a user drives it, in headless chromium through chromedriver (Debian's
chromium-driver and python3-selenium; the browser is started here and quit on every way out):
the page loads with no console error; its scene holds the expected link, object and goal meshes;
dragging the scrubber (a click on the slider, then arrow keys to the exact tick) to tick K shows
trace row K's belief of every estimator and goal, its mode, operator state, true goal, the goal
assistance pulls toward, α as a number and as the gauge's width, |u_h| and |u_blend|, and puts
the belief plot's cursor at K (an assisted trial, so that α and u_blend are not u_h's); the step
button shows row K+1; the estimator selector shows that estimator's MAP goal and confidence; play
moves the tick on.

usage: replay_scrubber_test.py PAGE.html TRACE.csv K OBJECTS
"""
import csv
import math
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select, WebDriverWait

PAGE, TRACE, K, OBJECTS = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
TIMEOUT_S = 90


def check(ok, what):
    if not ok:
        sys.exit("scrubber: " + what)


with open(TRACE, newline="") as f:
    rows = list(csv.DictReader(f))
header = list(rows[0].keys())
estimators = [c[:-4] for c in header if c.endswith(".map")]
goals = [c[len(estimators[0]) + 3:] for c in header if c.startswith(estimators[0] + ".p.")]
check(0 < K < len(rows) - 2, "K=%d is not inside the trace's %d rows" % (K, len(rows)))
check(float(rows[K]["alpha"]) > 0 and rows[K]["assist_goal"],
      "row %d has no assistance: replay an assisted trial" % K)


def start_browser(profile):
    options = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
              "--enable-unsafe-swiftshader", "--window-size=1280,800", "--no-first-run",
              "--disable-extensions", "--user-data-dir=" + profile):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_page_load_timeout(TIMEOUT_S)
    driver.set_script_timeout(TIMEOUT_S)
    return driver


def body(driver, name):
    return driver.find_element(By.TAG_NAME, "body").get_attribute("data-" + name)


def text(driver, element_id):
    return driver.find_element(By.ID, element_id).text


def wait_tick(driver, k):
    WebDriverWait(driver, TIMEOUT_S).until(lambda d: body(d, "tick") == str(k))


def check_row(driver, k, estimator):
    row = rows[k]
    for e in estimators:
        for g in goals:
            cell = driver.find_element(
                By.CSS_SELECTOR, '#beliefs td[data-estimator="%s"][data-goal="%s"]' % (e, g))
            want = float(row["%s.p.%s" % (e, g)])
            check(abs(float(cell.get_attribute("data-p")) - want) <= 1e-12,
                  "tick %d: %s p(%s) = %s, row %r" % (k, e, g, cell.get_attribute("data-p"), want))
    for element_id, column in (("mode", "mode"), ("operator", "operator"),
                               ("true-goal", "true_goal"), ("assist-goal", "assist_goal"),
                               ("map", estimator + ".map")):
        check(text(driver, element_id) == row[column],
              "tick %d: %s shows %r, row %r" % (k, element_id, text(driver, element_id),
                                                row[column]))
    for element_id, column in (("alpha", "alpha"), ("confidence", estimator + ".confidence")):
        check(abs(float(text(driver, element_id)) - float(row[column])) <= 1e-12,
              "tick %d: %s shows %r, row %r" % (k, element_id, text(driver, element_id),
                                                row[column]))
    gauge = driver.execute_script("return document.getElementById('alpha-bar').style.width")
    # CSS keeps a few digits of the width.
    check(gauge.endswith("%") and abs(float(gauge[:-1]) - 100 * float(row["alpha"])) <= 1e-3,
          "tick %d: the alpha gauge is %s wide, alpha %s" % (k, gauge, row["alpha"]))
    speed = lambda p: "%.3f" % math.hypot(*(float(row[p + c]) for c in ("_vx", "_vy", "_vz")))
    want = "%s, %s m/s" % (speed("uh"), speed("ub"))
    check(text(driver, "speeds") == want,
          "tick %d: |u_h|, |u_blend| shows %r, row %r" % (k, text(driver, "speeds"), want))


# The x of the belief plot's cursor: the column of the canvas that is black top to bottom.
CURSOR_JS = """
const c = document.getElementById('plot-belief');
const img = c.getContext('2d').getImageData(0, 0, c.width, c.height);
const dark = [];
for (let x = 0; x < c.width; ++x) {
  let n = 0;
  for (let y = 0; y < c.height; ++y) {
    const i = 4 * (y * c.width + x);
    if (img.data[i] < 80 && img.data[i + 1] < 80 && img.data[i + 2] < 80) ++n;
  }
  if (n > 0.8 * c.height) dark.push(x);
}
return [c.width, dark];
"""

with tempfile.TemporaryDirectory() as profile:
    driver = start_browser(profile)
    try:
        driver.get("file://" + PAGE)
        WebDriverWait(driver, TIMEOUT_S).until(lambda d: body(d, "ready") == "1")
        check(body(driver, "errors") == "0", "page errors: %s" % text(driver, "errors"))
        check(body(driver, "links") == "11", "link meshes: %s" % body(driver, "links"))
        check(body(driver, "objects") == str(1 + OBJECTS), "objects: %s" % body(driver, "objects"))
        check(body(driver, "goals") == str(len(goals)), "goal meshes: %s" % body(driver, "goals"))
        check(body(driver, "tick") == "0", "the page opened at tick %s" % body(driver, "tick"))

        # Drag: a click on the slider where tick K sits, then arrow keys to K exactly.
        scrubber = driver.find_element(By.ID, "scrubber")
        width = scrubber.size["width"]
        offset = int(round((K / (len(rows) - 1) - 0.5) * width))
        ActionChains(driver).move_to_element_with_offset(scrubber, offset, 0).click().perform()
        landed = int(body(driver, "tick"))
        check(landed != 0 and abs(landed - K) <= 20,
              "a click on the slider at tick %d went to tick %d" % (K, landed))
        key = Keys.ARROW_RIGHT if landed < K else Keys.ARROW_LEFT
        for _ in range(abs(K - landed)):
            scrubber.send_keys(key)
        wait_tick(driver, K)
        check(scrubber.get_attribute("value") == str(K), "slider value %s" %
              scrubber.get_attribute("value"))
        shown = Select(driver.find_element(By.ID, "estimator")).first_selected_option.text
        check_row(driver, K, shown)
        plot_width, dark = driver.execute_script(CURSOR_JS)
        want_x = 30 + (plot_width - 36) * K / (len(rows) - 1)
        check(dark and all(abs(x - want_x) <= 1.5 for x in dark),
              "the belief plot's cursor is at columns %s, not at %.1f" % (dark[:5], want_x))

        driver.find_element(By.ID, "step-forward").click()
        wait_tick(driver, K + 1)
        check_row(driver, K + 1, shown)

        other = next(e for e in estimators if e != shown)
        Select(driver.find_element(By.ID, "estimator")).select_by_value(other)
        check_row(driver, K + 1, other)

        driver.find_element(By.ID, "play").click()
        deadline = time.monotonic() + TIMEOUT_S
        while int(body(driver, "tick")) <= K + 1 and time.monotonic() < deadline:
            time.sleep(0.2)
        driver.find_element(By.ID, "play").click()
        check(int(body(driver, "tick")) > K + 1, "play did not move the tick on")

        severe = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        check(not severe, "console errors: %s" % severe)
        check(body(driver, "errors") == "0", "page errors: %s" % text(driver, "errors"))
    finally:
        driver.quit()
print("scrubber: tick %d of %d rows matches the trace; step, selector and play work"
      % (K, len(rows)))
