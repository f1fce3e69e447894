"""Headless Chromium for the page tests: selenium 4.8 + Debian's chromedriver.

SwiftShader gives the page WebGL without a GPU; a fresh profile per run keeps
runs apart. Returns None when Chromium or its driver is missing, so the test can
skip (CTest SKIP_RETURN_CODE) rather than fail.
"""
import importlib.util
import os
import shutil
import tempfile

CHROMIUM_NAMES = ("chromium", "chromium-browser", "chromium-headless-shell")
DRIVER_NAMES = ("chromedriver",)
FLAGS = (
    "--headless", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox",
    "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
)


def find(names):
    """First of `names` on PATH (or /usr/bin, /usr/lib/chromium), else None."""
    for name in names:
        for where in (shutil.which(name), f"/usr/bin/{name}", f"/usr/lib/chromium/{name}"):
            if where and os.access(where, os.X_OK):
                return where
    return None


def missing():
    """A sentence naming what is missing for a browser test, or None."""
    if importlib.util.find_spec("selenium") is None:
        return "python3-selenium is not installed"
    if not find(CHROMIUM_NAMES):
        return "chromium is not installed"
    if not find(DRIVER_NAMES):
        return "chromedriver (chromium-driver) is not installed"
    return None


def start(width=1280, height=900):
    """A selenium WebDriver on a fresh headless Chromium (its own profile dir); end it with stop()."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="rheo-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = find(CHROMIUM_NAMES)
    for flag in FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={profile}")
    options.add_argument(f"--window-size={width},{height}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(find(DRIVER_NAMES)), options=options)
    driver.rheo_profile = profile
    return driver


def stop(driver):
    """Quits the browser and removes its profile."""
    try:
        driver.quit()
    finally:
        shutil.rmtree(driver.rheo_profile, ignore_errors=True)
