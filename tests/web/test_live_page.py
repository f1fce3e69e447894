#!/usr/bin/python3
"""End-to-end test of the live view: `rheo serve` + the page in headless Chromium.

Starts `rheo serve SCENARIO --port 0` on loopback, loads the page, waits for the
first frames, checks that the canvas shows the object, pulls a top vertex with
Shift + left-drag (real pointer events through WebDriver), checks through
GET /api/state that the vertex moved while held and that after release a dent
remains (above zero, below the value at release), presses the indenter in with
Ctrl + left-drag (the tool force rises), resets through the panel, stops the
server with Ctrl-C (the page says the socket closed) and starts it again on the
same port (the page reconnects). Exit 77 (CTest SKIP) only when Chromium, its
driver or selenium is missing.

  test_live_page.py RHEO SCENARIO WORKDIR [--screenshots DIR]
RHEO_UPDATE_SCREENSHOTS=1 also writes the screenshots into --screenshots (docs/images).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402

SKIP = 77


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rheo")
    parser.add_argument("scenario")
    parser.add_argument("workdir")
    parser.add_argument("--screenshots", help="where RHEO_UPDATE_SCREENSHOTS=1 writes PNGs (docs/images)")
    args = parser.parse_args()
    why = browser.missing()
    if why:
        print(f"SKIP: {why}")
        return SKIP
    shots = args.screenshots if os.environ.get("RHEO_UPDATE_SCREENSHOTS") == "1" else None
    if shots:
        os.makedirs(shots, exist_ok=True)
    import live_checks  # needs selenium, present from here on
    try:
        live_checks.run(args, shots)
    except live_checks.Failure as failure:
        print(f"FAILED: {failure}")
        return 1
    print("live page: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
