"""The checks of the live page's end-to-end test (test_live_page.py runs them).

Each check_* drives the page as a user would (real pointer events through
WebDriver, the panel's own controls) and reads the result from the server
(GET /api/state) or from window.rheo (web/src/main.js).
"""
import json
import os
import signal
import subprocess
import threading
import time
import urllib.request

from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select

import browser
import png

BACKGROUND = (0x1D, 0x21, 0x27)  # web/src/scene.js BACKGROUND
SERVE_SECONDS = 150  # --duration: the server stops by itself even if this test dies


class Failure(Exception):
    pass


T0 = time.monotonic()


def check(ok, what):
    print(f"{'ok  ' if ok else 'FAIL'} {time.monotonic() - T0:5.1f} s  {what}", flush=True)
    if not ok:
        raise Failure(what)


def wait_for(what, fn, timeout):
    """Polls fn() until it returns a true value; that value, else Failure."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = fn()
        if value:
            return value
        time.sleep(0.1)
    raise Failure(f"timed out after {timeout} s waiting for {what}")


class Server:
    """`rheo serve` on a free loopback port, stopped by stop()."""

    def __init__(self, rheo, scenario, log_path, port=0):
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen(
            [rheo, "serve", scenario, "--port", str(port), "--duration", str(SERVE_SECONDS)],
            stdout=subprocess.PIPE, stderr=self.log, text=True)
        self.lines = []
        first = threading.Event()

        def pump():
            for line in self.proc.stdout:
                self.lines.append(line.rstrip("\n"))
                self.log.write(line)
                first.set()
            first.set()

        self.pump = threading.Thread(target=pump, daemon=True)
        self.pump.start()
        if not first.wait(30) or not self.lines:
            raise Failure(f"rheo serve printed no URL (exit {self.proc.poll()}), see {log_path}")
        words = [w for w in self.lines[0].split() if w.startswith("http://")]
        if not words:
            raise Failure(f"first line of rheo serve has no URL: {self.lines[0]!r}")
        self.url = words[0]
        self.port = int(self.url.rstrip("/").rsplit(":", 1)[1])

    def state(self):
        with urllib.request.urlopen(self.url.rstrip("/") + "/api/state", timeout=5) as reply:
            return json.loads(reply.read())

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)  # Ctrl-C: a clean exit
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.pump.join(5)  # it ends at the end of the program's output
        if not self.log.closed:
            self.log.close()
        return self.proc.returncode


def distance(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5


def choose_vertex(scene, toward_camera):
    """A vertex of the top face: its centre, moved a quarter of the size towards the camera's corner."""
    n = len(scene["surface_vertices"])
    rest = [scene["rest_positions"][3 * i:3 * i + 3] for i in range(n)]
    lo = [min(p[c] for p in rest) for c in range(3)]
    hi = [max(p[c] for p in rest) for c in range(3)]
    shift = 0.25 if toward_camera else 0.0
    aim = [(lo[0] + hi[0]) / 2 + shift * (hi[0] - lo[0]), (lo[1] + hi[1]) / 2 - shift * (hi[1] - lo[1]), hi[2]]
    top = [i for i in range(n) if hi[2] - rest[i][2] < 1e-6 * (hi[2] - lo[2] + 1)]
    best = min(top, key=lambda i: distance(rest[i], aim))
    return scene["surface_vertices"][best], rest[best]


def canvas_png(driver, canvas):
    """The canvas as shown, with the text overlays hidden."""
    hide = "for (const id of ['info','legend','errors','banner']) document.getElementById(id).style.visibility = arguments[0];" \
           "document.querySelector('.lil-gui').style.visibility = arguments[0];"
    driver.execute_script(hide, "hidden")
    time.sleep(0.2)
    data = canvas.screenshot_as_png
    driver.execute_script(hide, "visible")
    return data


def save(driver, shots, name):
    if shots:
        path = os.path.join(shots, name)
        driver.save_screenshot(path)
        print(f"     wrote {path}")


def drag(driver, modifier, start, moves, hold):
    """Modifier + left button down at `start`, then relative `moves`, then waits `hold` s (button still down)."""
    chain = ActionChains(driver, duration=50)
    chain.w3c_actions.pointer_action.move_to_location(int(start["x"]), int(start["y"]))
    chain.key_down(modifier).click_and_hold()
    for dx, dy in moves:
        chain.move_by_offset(dx, dy)
    chain.pause(hold)
    chain.perform()


def release(driver, modifier):
    ActionChains(driver).release().key_up(modifier).perform()


def panel(driver, kind, name):
    """The panel's controller of `kind` (lil-gui: function, option, boolean, number) named `name`."""
    for controller in driver.find_elements(By.CSS_SELECTOR, f".lil-gui .lil-controller.lil-{kind}"):
        if controller.find_element(By.CSS_SELECTOR, ".lil-name").text == name:
            return controller
    raise Failure(f"no {kind} control '{name}' in the panel")


def panel_button(driver, name):
    panel(driver, "function", name).find_element(By.TAG_NAME, "button").click()


def choose(driver, name, label):
    """Picks `label` in the panel's drop-down named `name`, as a user would."""
    Select(panel(driver, "option", name).find_element(By.TAG_NAME, "select")).select_by_visible_text(label)


def tick(driver, name):
    panel(driver, "boolean", name).find_element(By.TAG_NAME, "input").click()


def type_number(driver, name, value):
    field = panel(driver, "number", name).find_element(By.TAG_NAME, "input")
    field.send_keys(Keys.CONTROL, "a")
    field.send_keys(str(value), Keys.ENTER)


def js(driver, expression, *args):
    return driver.execute_script("return " + expression, *args)


def check_view(driver):
    """Frames arrive and the canvas shows the object; the scene."""
    wait_for("3 frames", lambda: js(driver, "window.rheo && window.rheo.framesReceived >= 3"), 90)
    check(js(driver, "window.rheo.status") == "open", "page connected to /ws")
    scene = js(driver, "window.rheo.scene")
    check(len(scene["triangles"]) > 0, f"scene: {len(scene['surface_vertices'])} surface vertices, "
          f"{len(scene['triangles']) // 3} triangles")
    canvas = driver.find_element(By.CSS_SELECTOR, "#view canvas")
    shown = png.fraction_unlike(canvas_png(driver, canvas), BACKGROUND)
    check(0.05 < shown < 0.95, f"canvas shows the object: {100 * shown:.1f} % of pixels differ from the background")
    return scene


def check_pause_step(driver, server, steps):
    """Through the panel: pause holds the step; reset, then `step` while paused runs exactly `steps` steps."""
    tick(driver, "pause")
    wait_for("the server to pause", lambda: js(driver, "window.rheo.stats && window.rheo.stats.paused"), 10)
    held = server.state()["step"]
    time.sleep(0.5)
    check(server.state()["step"] == held, f"pause holds the run at step {held}")
    scenes = js(driver, "window.rheo.scenesReceived")
    panel_button(driver, "reset to rest")
    wait_for("a new scene after reset", lambda: js(driver, "window.rheo.scenesReceived") > scenes, 10)
    type_number(driver, "steps per click", steps)
    panel_button(driver, "step (while paused)")
    wait_for(f"step {steps}", lambda: server.state()["step"] == steps, 10)
    wait_for(f"a frame of step {steps}", lambda: js(driver, "window.rheo.frameStep") == steps, 10)
    check(True, f"reset, then 'step' with {steps} steps per click while paused: the server and the page are at step {steps}")


def resume(driver, server):
    tick(driver, "pause")
    start = server.state()["step"]
    wait_for("the run to go on", lambda: server.state()["step"] > start + 100, 10)


def check_pull(driver, server, scene):
    """Shift-drag a top vertex: it follows while held, a dent remains after release."""
    vertex, rest = choose_vertex(scene, toward_camera=True)
    before = server.state()
    drag(driver, Keys.SHIFT, js(driver, "window.rheo.project(arguments[0])", vertex), [(0, -10)] * 6, 1.5)
    picked = js(driver, "window.rheo.picked()")
    check(picked == vertex, f"Shift+drag picked vertex {vertex} (page says {picked})")
    held = server.state()
    moved = distance(held["picked_position"], rest)
    check(moved > 0.05, f"vertex {vertex} follows the cursor: {moved:.3f} m from rest while held "
          f"(max displacement {before['max_displacement']:.4f} -> {held['max_displacement']:.4f} m)")
    return vertex, rest


def check_dent(driver, server, vertex, rest):
    """Release: the maximum and the vertex's displacement fall but stay above zero."""
    at_release = server.state()
    release(driver, Keys.SHIFT)
    dent_at_release = distance(at_release["picked_position"], rest)
    time.sleep(3.0)
    after = server.state()
    dent = distance(after["picked_position"], rest)
    check(0 < after["max_displacement"] < at_release["max_displacement"],
          f"after release max displacement {after['max_displacement']:.4f} m is above 0 and below "
          f"{at_release['max_displacement']:.4f} m at release")
    check(0.005 * dent_at_release < dent < dent_at_release,
          f"a dent remains at vertex {vertex}: {dent:.4f} m, was {dent_at_release:.4f} m at release")
    js(driver, "window.rheo.send({type: 'query'})")
    wait_for("a state reply on the socket", lambda: js(driver, "window.rheo.state"), 5)


def check_press(driver, scene):
    """Ctrl-drag the indenter into the centre of the top face: the tool force rises."""
    centre, _ = choose_vertex(scene, toward_camera=False)
    force_before = js(driver, "window.rheo.stats.tool_force")
    drag(driver, Keys.CONTROL, js(driver, "window.rheo.project(arguments[0])", centre), [(0, 12)] * 8, 1.0)
    force = wait_for("a tool force from the indenter", lambda: js(driver, "window.rheo.stats.tool_force") or 0, 5)
    check(force > 0, f"Ctrl+drag presses the indenter in: tool force {force_before} -> {force:.2f} N")


def check_material(driver, name, label, value):
    """Types a material value into the panel: the server answers with params holding it."""
    type_number(driver, label, value)
    got = wait_for(f"params with {name} = {value}",
                   lambda: (js(driver, "window.rheo.params") or {}).get(name) == value and value, 10)
    check(got == value, f"the panel's {label} slider changes the running material: params.{name} = {got}")


def check_refused_grab(driver, scene):
    """Shift-drag on a fixed vertex: the server refuses, the page shows the error and drops the spring."""
    ids, rest = scene["surface_vertices"], scene["rest_positions"]
    lo = [min(rest[c::3]) for c in range(3)]
    hi = [max(rest[c::3]) for c in range(3)]
    aim = [(lo[0] + hi[0]) / 2, lo[1], lo[2]]
    fixed = min(scene["fixed"], key=lambda i: distance(rest[3 * i:3 * i + 3], aim))
    at = js(driver, "window.rheo.project(arguments[0])", ids[fixed])
    at["y"] -= 3  # just inside the front face: the bottom edge is the silhouette
    errors = len(js(driver, "window.rheo.errors"))
    drag(driver, Keys.SHIFT, at, [(0, -10)] * 3, 0.5)
    message = wait_for("the server's error", lambda: js(driver, "window.rheo.errors.slice(arguments[0])", errors), 10)
    tool = js(driver, "window.rheo.tool()")
    release(driver, Keys.SHIFT)
    check(message[0].startswith("grab") and tool is None,
          f"a grab of fixed vertex {ids[fixed]} is refused: {message[0]!r}, the page drops the spring ({tool})")
    return message


def check_reset(driver, server):
    """The panel's reset: a new scene comes, the run starts again from step 0, the pick is cleared."""
    scenes = js(driver, "window.rheo.scenesReceived")
    before = server.state()
    panel_button(driver, "reset to rest")
    wait_for("a new scene after reset", lambda: js(driver, "window.rheo.scenesReceived") > scenes, 10)
    reset = server.state()
    check(reset["picked_position"] is None and reset["step"] < before["step"],
          f"the panel's reset restarts the run: step {before['step']} -> {reset['step']}, "
          f"picked_position {reset['picked_position']}")


def check_reconnect(driver, server, args):
    """Ctrl-C the server: the page says so; a server on the same port again: the page reconnects."""
    code = server.stop()
    check(code == 0, f"rheo serve exits cleanly on Ctrl-C (SIGINT): {code}")
    wait_for("the page to notice", lambda: js(driver, "window.rheo.status") != "open", 10)
    banner = driver.find_element(By.ID, "banner")
    text = wait_for("the closed-socket banner", lambda: banner.is_displayed() and banner.text.startswith(
        "Not connected to rheo serve") and banner.text, 10)
    check(True, f"the page says the socket closed: {text!r}")
    scenes = js(driver, "window.rheo.scenesReceived")
    again = Server(args.rheo, args.scenario, os.path.join(args.workdir, "serve-again.log"), server.port)
    wait_for("the page to reconnect", lambda: js(driver, "window.rheo.status") == "open"
             and js(driver, "window.rheo.scenesReceived") > scenes, 30)
    check(not banner.is_displayed(), f"the page reconnects to {again.url} by itself and gets a new scene")
    return again


def run(args, shots):
    os.makedirs(args.workdir, exist_ok=True)
    server = Server(args.rheo, args.scenario, os.path.join(args.workdir, "serve.log"))
    driver = None
    try:
        check(server.url.startswith("http://127.0.0.1:"), f"rheo serve listens on loopback: {server.url}")
        driver = browser.start()
        driver.set_page_load_timeout(30)
        driver.get(server.url)
        scene = check_view(driver)
        check_pause_step(driver, server, 500)
        time.sleep(0.5)
        save(driver, shots, "live-page.png")  # t = 0.5 s: poke's load arrow is on
        resume(driver, server)
        vertex, rest = check_pull(driver, server, scene)
        save(driver, shots, "live-pull.png")
        check_dent(driver, server, vertex, rest)
        choose(driver, "colour by", "damper extension (l - l_v) / L, plastic")
        time.sleep(0.5)
        save(driver, shots, "live-dent.png")
        check_press(driver, scene)
        save(driver, shots, "live-press.png")
        release(driver, Keys.CONTROL)
        check_material(driver, "c2", "c2 (N s/m)", 600)
        errors = js(driver, "window.rheo.errors")
        check(errors == [], f"no error messages on the page so far: {errors}")
        check_refused_grab(driver, scene)
        check_reset(driver, server)
        server = check_reconnect(driver, server, args)
    finally:
        if driver is not None:
            for entry in driver.get_log("browser"):
                if entry["level"] == "SEVERE" and "favicon" not in entry["message"]:
                    print("     browser:", entry["message"][:200])
            browser.stop(driver)
        code = server.stop()
        print(f"     rheo serve exited with {code}")
    check(code == 0, "rheo serve exits cleanly (0) on Ctrl-C (SIGINT)")
