#!/usr/bin/env python3
"""aloft-view's page in headless Chromium, against a live demo at 10x and then a replay of it.

Starts aloft-sim and aloftd at 10x on a private LCM URL with aloft-view and lcm-logger beside them,
then has Chromium (Debian's `chromium`) load the page and take a screenshot once it has drawn a
number of live updates. Checks, on the screenshot, the known colours of view.js at known places:
every building's grey inside its polygon, the finish areas' green, the vehicle's blue on the
track the view reported, the chosen action's green; and in the page's own probe that updates
arrived and nothing erred (Chromium's console is checked too). Then replays the recorded log,
paused at a known time, where the vehicle and the chosen path must be exactly where /state says.

usage: view_browser_test.py --view BIN --daemon BIN --sim BIN --scenario FILE --work DIR
                            [--port-base N] [--keep DIR]  (DIR: where to copy the screenshots)
"""

import argparse
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import time
import urllib.request
import zlib

WINDOW = (1200, 800)
COLOURS = {  # view.js's COLOURS, as RGB
    "building": (0x80, 0x80, 0x80),
    "finish": (0x3C, 0xB0, 0x43),
    "vehicle": (0x10, 0x60, 0xFF),
    "chosen": (0x00, 0xB0, 0x00),
}


# view.js's camera footprint, rgba(255, 190, 0, 0.28), over a colour.
def under_camera(colour):
    return tuple(round(0.72 * c + 0.28 * f) for c, f in zip(colour, (255, 190, 0)))


UNDER_CAMERA = {name: under_camera(colour) for name, colour in COLOURS.items()}


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


# ---- PNG (what Chromium writes: 8-bit RGB or RGBA, not interlaced) ----
def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace != 0:
                fail(f"{path}: PNG depth {depth} colour type {colour} interlace {interlace}")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        kind, row = line[0], bytearray(line[1:])
        for i in range(stride):
            left = row[i - channels] if i >= channels else 0
            up = previous[i]
            up_left = previous[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + left) & 0xFF
            elif kind == 2:
                row[i] = (row[i] + up) & 0xFF
            elif kind == 3:
                row[i] = (row[i] + (left + up) // 2) & 0xFF
            elif kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                predictor = left if pa <= pb and pa <= pc else up if pb <= pc else up_left
                row[i] = (row[i] + predictor) & 0xFF
        rows.append(row)
        previous = row
    return width, height, channels, rows


class Picture:
    def __init__(self, path):
        self.width, self.height, self.channels, self.rows = read_png(path)

    def rgb(self, x, y):
        x, y = int(round(x)), int(round(y))
        if not (0 <= x < self.width and 0 <= y < self.height):
            return None
        i = x * self.channels
        return tuple(self.rows[y][i:i + 3])

    def near(self, x, y, colour, radius=1, tolerance=8):
        """Whether `colour` is within `radius` px of (x, y)."""
        for dy in range(-radius, radius + 1):
            for dx in range(-radius, radius + 1):
                c = self.rgb(x + dx, y + dy)
                if c and all(abs(a - b) <= tolerance for a, b in zip(c, colour)):
                    return True
        return False

    def pixels(self, colour, box, tolerance=6):
        x0, y0, x1, y1 = box
        found = []
        for y in range(max(0, y0), min(self.height, y1)):
            for x in range(max(0, x0), min(self.width, x1)):
                c = self.rgb(x, y)
                if all(abs(a - b) <= tolerance for a, b in zip(c, colour)):
                    found.append((x, y))
        return found


# ---- view.js's world -> pixel transform (transform() there), for the screenshot's window ----
PANEL_PX, MARGIN_PX = 340, 12


def transform(mission):
    width, height = WINDOW[0] - PANEL_PX, WINDOW[1]
    (min_x, min_y), (max_x, max_y) = mission["bounds"]["min"], mission["bounds"]["max"]
    scale = min((width - 2 * MARGIN_PX) / (max_x - min_x),
                (height - 2 * MARGIN_PX) / (max_y - min_y))
    return {"width": width, "height": height, "scale": scale, "minX": min_x, "minY": min_y,
            "x0": MARGIN_PX + (width - 2 * MARGIN_PX - (max_x - min_x) * scale) / 2,
            "y0": height - MARGIN_PX - (height - 2 * MARGIN_PX - (max_y - min_y) * scale) / 2}


def to_px(t, p):
    return (t["x0"] + (p[0] - t["minX"]) * t["scale"], t["y0"] - (p[1] - t["minY"]) * t["scale"])


def to_world(t, q):
    return (t["minX"] + (q[0] - t["x0"]) / t["scale"], t["minY"] + (t["y0"] - q[1]) / t["scale"])


def inside(polygon, p):
    x, y, result = p[0], p[1], False
    for i in range(len(polygon)):
        (ax, ay), (bx, by) = polygon[i], polygon[i - 1]
        if (ay > y) != (by > y) and x < ax + (y - ay) * (bx - ax) / (by - ay):
            result = not result
    return result


def interior_points(polygon, t, margin_px=4):
    """Grid points of the polygon at least margin_px inside it (on the screen)."""
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    step = max(1.0, (max(xs) - min(xs)) / 6)
    margin = margin_px / t["scale"]
    points = []
    y = min(ys) + step / 2
    while y < max(ys):
        x = min(xs) + step / 2
        while x < max(xs):
            ring = [(x + dx * margin, y + dy * margin) for dx in (-1, 0, 1) for dy in (-1, 0, 1)]
            if all(inside(polygon, q) for q in ring):
                points.append((x, y))
            x += step
        y += step
    return points


# ---- processes ----
def wait_for_port(process, log_path, timeout_s=10.0):
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        with open(log_path) as f:
            match = re.search(r"serving http://127\.0\.0\.1:(\d+)/", f.read())
        if match:
            return int(match.group(1))
        if process.poll() is not None:
            fail(f"aloft-view exited with {process.returncode}: see {log_path}")
        time.sleep(0.05)
    fail("aloft-view did not say where it serves")


def get_json(port, path):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=5) as r:
        return json.load(r)


def post(port, query):
    request = urllib.request.Request(f"http://127.0.0.1:{port}/control?{query}", data=b"",
                                     method="POST")
    with urllib.request.urlopen(request, timeout=5) as r:
        return json.load(r)


def chromium(url, work, name, dump_dom=False):
    """Chromium's screenshot (or DOM) of `url`, and every console line it logged."""
    out = os.path.join(work, name)
    args = ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--no-first-run", "--user-data-dir=" + os.path.join(work, "chromium-profile"),
            f"--window-size={WINDOW[0]},{WINDOW[1]}", "--virtual-time-budget=10000",
            "--enable-logging=stderr", "--v=0"]
    args += ["--dump-dom"] if dump_dom else ["--screenshot=" + out]
    result = subprocess.run(args + [url], capture_output=True, text=True, timeout=120)
    console = [line for line in result.stderr.splitlines() if ":CONSOLE(" in line]
    if result.returncode != 0:
        fail(f"chromium exited with {result.returncode}: {result.stderr[-2000:]}")
    if dump_dom:
        match = re.search(r'<pre id="probe"[^>]*>([^<]*)</pre>', result.stdout)
        if not match:
            fail("the page's probe is not in its DOM")
        return json.loads(match.group(1).replace("&quot;", '"').replace("&amp;", "&")), console
    return Picture(out), console


def probe_page(url, work, want_updates):
    """The page's probe once `want_updates` updates have reached it. Chromium's virtual time
    sometimes runs out before the event stream's first data arrives when the stream is quiet (a
    paused replay), so up to three loads are made; the first that got its updates is returned."""
    for _ in range(3):
        probe, console = chromium(url, work, "", dump_dom=True)
        if console or probe["errors"] or probe["updates"] >= want_updates:
            break
    return probe, console


def check_page(probe, console, want_updates, what):
    if console:
        fail(f"{what}: the browser's console logged:\n" + "\n".join(console))
    if probe["errors"]:
        fail(f"{what}: the page caught errors: {probe['errors']}")
    if probe["updates"] < want_updates:
        fail(f"{what}: {probe['updates']} updates arrived, wanted {want_updates}")


def check_world(picture, t, mission, what):
    buildings = [o for o in mission["obstacles"] if o["no_fly"] and o["blocks_sight"]]
    if not buildings:
        fail(f"{what}: the scenario has no building to look for")
    for k, building in enumerate(buildings):
        points = interior_points(building["polygon"], t)
        grey = sum(picture.near(*to_px(t, p), COLOURS["building"], radius=0) or
                   picture.near(*to_px(t, p), UNDER_CAMERA["building"], radius=0) for p in points)
        # Particles, plan edges and labels may lie on a building; most of it must show.
        if not points or grey < 0.6 * len(points):
            fail(f"{what}: building {k} shows its grey at {grey} of {len(points)} inner points")
    for k, area in enumerate(mission["finish_areas"]):
        (x0, y0), (x1, y1) = area["min"], area["max"]
        points = interior_points([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], t)
        green = sum(picture.near(*to_px(t, p), COLOURS["finish"], radius=0) or
                    picture.near(*to_px(t, p), UNDER_CAMERA["finish"], radius=0) for p in points)
        # As for buildings: the vehicle, its camera's footprint (its own blend, accepted), the
        # particles and the plan may lie over an area as it flies there; most of it must show.
        if not points or green < 0.6 * len(points):
            fail(f"{what}: finish area {k} shows its green at {green} of {len(points)} inner points")
    print(f"{what}: {len(buildings)} buildings and {len(mission['finish_areas'])} finish areas "
          "where the mission has them")


def chosen_path_points(state, t):
    """Screen points along the chosen fly action's path, clear of the vehicle's triangle."""
    plan, vehicle = state["plan"], to_px(t, state["vehicle"]["position"])
    edge = next(e for e in plan["edges"] if e["from"] == 0 and e["to"] == plan["chosen"]["node"])
    points = []
    for (ax, ay), (bx, by) in zip(edge["path"], edge["path"][1:]):
        for f in (0.3, 0.5, 0.7):
            p = to_px(t, (ax + f * (bx - ax), ay + f * (by - ay)))
            if ((p[0] - vehicle[0]) ** 2 + (p[1] - vehicle[1]) ** 2) ** 0.5 >= 15:
                points.append(p)
    return points


def map_box(t):
    return (0, 0, int(t["width"]), int(t["height"]))


def main():
    parser = argparse.ArgumentParser()
    for name in ("view", "daemon", "sim", "scenario", "work"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--port-base", type=int, default=7940)
    parser.add_argument("--keep", default="")
    a = parser.parse_args()
    if shutil.which("chromium") is None:
        fail("chromium is not installed (tools/aloft setup installs it)")
    os.makedirs(a.work, exist_ok=True)
    url = f"udpm://239.255.76.67:{a.port_base}?ttl=0"
    record = os.path.join(a.work, "browser-demo.lcmlog")
    children = []

    def start(args, name):
        log = open(os.path.join(a.work, name + ".log"), "w")
        process = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
        children.append(process)
        return process

    try:
        view_log = os.path.join(a.work, "browser-view.log")
        view = start([a.view, "--lcm-url", url, "--http", "127.0.0.1:0"], "browser-view")
        port = wait_for_port(view, view_log)
        logger = start(["lcm-logger", "--lcm-url=" + url, "--quiet", "--force", record],
                       "browser-logger")
        start([a.daemon, "--lcm-url", url, "--time-scale", "10", "--log-level", "warn"],
              "browser-daemon")
        sim = [start([a.sim, "--scenario", a.scenario, "--rate", "10", "--lcm-url", url],
                     "browser-sim")]

        def flying():
            """The state once a flight is under way with a plan, its sim starting a new flight
            when the last one ended or is near its end (a mission lasts seconds at 10x)."""
            deadline = time.time() + 30
            while True:
                state = get_json(port, "/state")
                v = state["vehicle"]
                late = v and v["sim_time_s"] > 0.7 * state["mission"]["duration_s"]
                if sim[0].poll() is not None or late:
                    sim[0].send_signal(signal.SIGINT)
                    sim[0].wait(10)
                    sim[0] = start([a.sim, "--scenario", a.scenario, "--rate", "10", "--lcm-url",
                                    url], "browser-sim")
                    time.sleep(1.0)
                    continue
                if state["plan"] and state["belief"] and v and not v["episode_over"]:
                    return state
                if time.time() > deadline:
                    fail("the live demo's plan, belief and vehicle did not reach aloft-view "
                         "in 30 s")
                time.sleep(0.2)

        state = flying()

        # ---- live ----
        page = f"http://127.0.0.1:{port}/?updates=15"
        probe, console = probe_page(page, a.work, 15)
        check_page(probe, console, 15, "live")
        # The chosen action is drawn only for a fly, and the plan changes several times a
        # second at 10x: one of up to five screenshots must show its green (its exact place is
        # checked on the replay below).
        t = transform(state["mission"])
        for attempt in range(5):
            flying()
            picture, console = chromium(page, a.work, "view-live.png")
            check_page({"errors": [], "updates": 15}, console, 15, "live screenshot")
            green = (picture.pixels(COLOURS["chosen"], map_box(t)) +
                     picture.pixels(UNDER_CAMERA["chosen"], map_box(t)))
            if len(green) >= 20:
                break
        t = transform(state["mission"])
        if (picture.width, picture.height) != WINDOW:
            fail(f"the screenshot is {picture.width}x{picture.height}, not {WINDOW}")
        check_world(picture, t, state["mission"], "live")
        blue = picture.pixels(COLOURS["vehicle"], map_box(t))
        if len(blue) < 40:
            fail(f"live: {len(blue)} pixels of the vehicle's blue, wanted at least 40")
        centre = (sum(p[0] for p in blue) / len(blue), sum(p[1] for p in blue) / len(blue))
        where = to_world(t, centre)
        track = get_json(port, "/state")["track"]
        nearest = min(((p[0] - where[0]) ** 2 + (p[1] - where[1]) ** 2) ** 0.5 for p in track)
        if nearest > 6.0:
            fail(f"live: the vehicle is drawn at {where}, {nearest:.1f} m from its track")
        if len(green) < 20:
            fail(f"live: {len(green)} pixels of the chosen action's green in the last of "
                 f"{attempt + 1} screenshots, wanted at least 20")
        print(f"live: {probe['updates']} updates, vehicle drawn {nearest:.1f} m from its track, "
              f"{len(green)} px of chosen action (screenshot {attempt + 1})")
        for process in children[2:]:
            if process.poll() is None:
                process.send_signal(signal.SIGINT)
        for process in children[2:]:
            process.wait(10)  # the daemon and the sims
        logger.send_signal(signal.SIGINT)
        logger.wait(10)
        view.send_signal(signal.SIGTERM)
        if view.wait(10) != 0:
            fail(f"aloft-view exited with {view.returncode} on SIGTERM: see {view_log}")

        # ---- replay of the same flight, paused at a known moment ----
        replay_log = os.path.join(a.work, "browser-replay.log")
        replay = start([a.view, "--log", record, "--http", "127.0.0.1:0"], "browser-replay")
        port = wait_for_port(replay, replay_log)
        post(port, "action=pause")
        duration = get_json(port, "/state")["replay"]["duration_s"]
        moment = None
        # A moment whose chosen fly action reaches beyond the vehicle's triangle on the screen.
        for fraction in (0.3, 0.4, 0.5, 0.6, 0.2, 0.7, 0.25, 0.35, 0.45, 0.55, 0.65, 0.15):
            post(port, f"action=seek&position_s={fraction * duration:.3f}")
            state = get_json(port, "/state")
            if (state["plan"] and state["plan"]["chosen"]["kind"] == "fly" and state["vehicle"]
                    and chosen_path_points(state, transform(state["mission"]))):
                moment = fraction * duration
                break
        if moment is None:
            fail("replay: no moment of the recorded flight has a fly action to look for")
        # Paused, the state does not change: what the page drew is what its GET /state brought
        # (the event stream then has nothing new to say, and headless Chromium may not wait for
        # its first message), so the check is that the page holds the state /state serves.
        probe, console = probe_page(f"http://127.0.0.1:{port}/?updates=1", a.work, 0)
        check_page(probe, console, 0, "replay")
        if probe["sequence"] != state["sequence"]:
            fail(f"replay: the page holds state {probe['sequence']}, /state serves "
                 f"{state['sequence']}")
        picture, console = chromium(f"http://127.0.0.1:{port}/?updates=1", a.work,
                                    "view-replay.png")
        check_page({"errors": [], "updates": 1}, console, 1, "replay screenshot")
        t = transform(state["mission"])
        check_world(picture, t, state["mission"], "replay")
        vehicle = to_px(t, state["vehicle"]["position"])
        if not picture.near(*vehicle, COLOURS["vehicle"], radius=3):
            fail(f"replay at {moment:.1f} s: no vehicle blue at {vehicle}")
        points = chosen_path_points(state, t)
        for p in points:
            # The camera's translucent footprint may lie over it.
            if not (picture.near(*p, COLOURS["chosen"], radius=2) or
                    picture.near(*p, UNDER_CAMERA["chosen"], radius=2)):
                fail(f"replay at {moment:.1f} s: the chosen path is not drawn at {p}")
        checked = len(points)
        print(f"replay at {moment:.1f} s of {duration:.1f}: vehicle and {checked} points of the "
              "chosen path where /state has them")
        if a.keep:
            os.makedirs(a.keep, exist_ok=True)
            for name in ("view-live.png", "view-replay.png"):
                shutil.copy(os.path.join(a.work, name), os.path.join(a.keep, name))
    finally:
        for process in children:
            if process.poll() is None:
                process.kill()
                process.wait()
    print("PASS")


if __name__ == "__main__":
    main()
