#!/usr/bin/env python3
"""Drives the built web page in headless Chromium (Playwright, the system browser) on WebGPU and on
WebGL2: the first frame, fur beyond the bare torus, a click that wets the fur and the mask where it
lands, the soak key that clumps the coat, a mesh opened through the file picker, and the strand
step's time. Screenshots go to OUT (kept for a failing run); a JSON report is printed.

browser.py SITE_DIR OUT_DIR [MESH]     (MESH: a .glb/.obj to open through the picker)
"""
import functools
import http.server
import io
import json
import sys
import threading
import time

import numpy as np
from PIL import Image
from playwright.sync_api import sync_playwright

# What ../shared/notes/STACK.md records as working here: WebGPU on SwiftShader, WebGL2 on ANGLE
# over Mesa's GL, drawn into a canvas a screenshot can read; no lookups off 127.0.0.1.
CHROMIUM_ARGS = ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--ignore-gpu-blocklist",
                 "--use-gl=angle", "--use-angle=gl-egl",
                 "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1"]
START_SECONDS = 240
MASK = 160  # the mask thumbnail's edge, points, 8 from the view's bottom-left corner
# Frames the strand step is timed over, per mesh (SwiftShader draws about one frame in two seconds).
TIMED_FRAMES = 12
SHOT_MS = 180_000


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def serve(site):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".wasm": "application/wasm"}

        def log_message(self, *args):
            pass
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=site))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


class Page:
    def __init__(self, page, out, name):
        self.page, self.out, self.name = page, out, name
        self.console = []
        page.on("console", lambda m: self.console.append(f"{m.type}: {m.text[:500]}"))
        page.on("pageerror", lambda e: self.console.append(f"pageerror: {e}"))

    def status(self):
        return self.page.evaluate("() => window.pelage && window.pelage.status ? window.pelage.status() : {}")

    def failed(self):
        return self.page.evaluate("() => window.pelage && window.pelage.failed")

    def frames_after(self, extra, seconds=120):
        """Waits until `extra` more frames are drawn; returns the status."""
        target = self.status().get("frames", 0) + extra
        deadline = time.time() + seconds
        while time.time() < deadline:
            status = self.status()
            check(not self.failed(), f"{self.name}: the page failed: {self.failed()}")
            check(not status.get("error"), f"{self.name}: the viewer reports: {status.get('error')}")
            if status.get("frames", 0) >= target:
                return status
            self.page.wait_for_timeout(100)
        raise Failure(f"{self.name}: no {extra} new frames in {seconds} s (status {self.status()})")

    def shot(self, label):
        # A screenshot waits for the page's next frame: seconds on SwiftShader, more on a busy
        # machine (Playwright's 30 s default timed out here beside a compile).
        png = self.page.screenshot(path=f"{self.out}/{self.name}-{label}.png", timeout=SHOT_MS)
        return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.float64)


def view_of(status):
    x, y, w, h = (int(round(v)) for v in status["view"])
    return x, y, w, h


def fur_mask(image, status):
    """Pixels of the 3D view that differ from its background (the view's top-left pixel),
    the mask thumbnail left out."""
    x, y, w, h = view_of(status)
    view = image[y:y + h, x:x + w]
    covered = np.abs(view - view[2, 2]).max(axis=2) > 24
    covered[h - 8 - MASK:, :8 + MASK] = False
    return covered


def box(a, r):
    """Mean over a (2r+1)-pixel square, edges clamped."""
    k = 2 * r + 1
    c = np.pad(np.cumsum(np.cumsum(np.pad(a, r, mode="edge"), 0), 1), ((1, 0), (1, 0)))
    return (c[k:, k:] - c[:-k, k:] - c[k:, :-k] + c[:-k, :-k]) / (k * k)


def clump_contrast(image, status, covered):
    """Contrast at the clumps' scale over the fur: |3-px mean - 17-px mean| of the luminance (a
    box difference of Gaussians, as ../shared/tools/fur_metrics.py `dog` measures)."""
    x, y, w, h = view_of(status)
    lum = image[y:y + h, x:x + w] @ np.array([0.2126, 0.7152, 0.0722])
    return float(np.abs(box(lum, 1) - box(lum, 8))[covered].mean())


def window_change(a, b, cx, cy, r=24):
    return float(np.abs(a[cy - r:cy + r, cx - r:cx + r] - b[cy - r:cy + r, cx - r:cx + r]).mean())


def run(browser, base, out, backend, mesh):
    context = browser.new_context(viewport={"width": 860, "height": 520})
    tab = Page(context.new_page(), out, backend)
    report = {"backend": backend}
    try:
        t0 = time.time()
        tab.page.goto(f"{base}/index.html?backend={backend}")
        status = tab.frames_after(3, START_SECONDS)
        report["first_frame_s"] = round(status["first_frame_ms"] / 1000, 2)
        report["wall_to_third_frame_s"] = round(time.time() - t0, 1)
        expected = "WebGL2" if backend == "webgl2" else "WebGPU"
        check(status["backend"] == expected, f"{backend}: drew with {status['backend']}, not {expected}")
        report["adapter"] = status["adapter"] or "(the browser does not say)"
        dry = tab.shot("dry")
        covered = fur_mask(dry, status)
        check(covered.mean() > 0.1, f"{backend}: the view is blank ({covered.mean():.1%} covered)")

        # Fur beyond the bare torus: the same view with no fur length.
        tab.page.evaluate("() => window.pelage.open_file('bare.toml', new TextEncoder().encode('[fur]\\nlength = 0.0\\n'))")
        bare_status = tab.frames_after(3)
        bare = fur_mask(tab.shot("bare"), bare_status)
        report["coverage_fur"], report["coverage_bare"] = round(float(covered.mean()), 4), round(float(bare.mean()), 4)
        check(covered.mean() > bare.mean() * 1.08,
              f"{backend}: the fur covers {covered.mean():.1%} of the view, the bare torus {bare.mean():.1%}")
        tab.page.evaluate("() => window.pelage.open_file('default.toml', new Uint8Array())")
        status = tab.frames_after(4)
        dry = tab.shot("dry-again")
        covered = fur_mask(dry, status)

        # A click on the fur wets it there, and the mask.
        x, y, w, h = view_of(status)
        rows, cols = np.nonzero(covered)
        cy = int(np.median(rows))
        row = np.nonzero(covered[cy])[0]
        cx = int(row[len(row) // 7])  # inside the ring's left side, past the fringe of tips and fins
        far = int(row[-1 - len(row) // 7])  # the right side, which the click must not wet
        # Held over two frames: at a software rasterizer's frame rate a quick click lands whole
        # in one frame, which is not what a person does.
        tab.page.mouse.move(x + cx, y + cy)
        tab.frames_after(1)
        tab.page.mouse.down()
        tab.frames_after(2)
        tab.page.mouse.up()
        status = tab.frames_after(6)
        clicked = tab.shot("clicked")
        report["wet_after_click"] = round(status["wet_fraction"], 5)
        check(0 < status["wet_fraction"] < 0.2, f"{backend}: a click wet {status['wet_fraction']:.1%} of the mask")
        near_change = window_change(dry, clicked, x + cx, y + cy)
        far_change = window_change(dry, clicked, x + far, y + cy)
        report["change_at_click"], report["change_far_away"] = round(near_change, 2), round(far_change, 2)
        check(near_change > 2.0 and near_change > 3 * far_change,
              f"{backend}: the click changed the picture by {near_change:.2f} there and {far_change:.2f} across")
        mask_region = (slice(y + h - 8 - MASK, y + h - 8), slice(x + 8, x + 8 + MASK))
        mask_change = float(np.abs(clicked[mask_region] - dry[mask_region]).max())
        check(mask_change > 40, f"{backend}: the mask thumbnail did not change ({mask_change:.0f})")

        # The soak key: all wet, clumped.
        tab.page.keyboard.press("s")
        status = tab.frames_after(8)
        soaked = tab.shot("soaked")
        check(status["wet_fraction"] > 0.9, f"{backend}: soaking wet only {status['wet_fraction']:.1%}")
        soaked_covered = fur_mask(soaked, status)
        report["coverage_soaked"] = round(float(soaked_covered.mean()), 4)
        dry_cc, wet_cc = clump_contrast(dry, status, covered), clump_contrast(soaked, status, soaked_covered)
        report["clump_contrast_dry"], report["clump_contrast_soaked"] = round(dry_cc, 2), round(wet_cc, 2)
        # Wet strands gather into clumps toward the skin: the coat shrinks and breaks into tufts.
        check(soaked_covered.mean() < covered.mean() * 0.85,
              f"{backend}: soaked fur covers {soaked_covered.mean():.1%}, dry {covered.mean():.1%}: it did not clump in")
        check(wet_cc > dry_cc * 1.1,
              f"{backend}: clump-scale contrast {wet_cc:.2f} soaked, {dry_cc:.2f} dry: no clumps to see")

        # The strand step on the torus, then on a mesh opened through the page's file picker.
        # The page averages the step over the frames since the mesh opened (up to 60).
        report["step_ms_torus"] = round(tab.frames_after(TIMED_FRAMES)["step_ms"], 2)
        if mesh:
            with tab.page.expect_file_chooser() as chooser:
                tab.page.evaluate("() => document.getElementById('pick-mesh').click()")
            chooser.value.set_files(mesh)
            deadline = time.time() + 180
            while tab.status().get("mesh") != mesh.split("/")[-1] and time.time() < deadline:
                check(not tab.status().get("error"), f"{backend}: opening {mesh}: {tab.status().get('error')}")
                tab.page.wait_for_timeout(200)
            status = tab.frames_after(TIMED_FRAMES)
            check(status["mesh"] == mesh.split("/")[-1], f"{backend}: the picker did not open {mesh}")
            report["mesh"], report["mesh_triangles"] = status["mesh"], status["triangles"]
            report["step_ms_mesh"] = round(status["step_ms"], 2)
            tab.shot("mesh")
        report["ok"] = True
    except Exception as e:
        report["ok"] = False
        report["failure"] = str(e)
        report["console"] = tab.console[-20:]
        try:
            tab.shot("failure")
        except Exception:
            pass
    context.close()
    return report


def main():
    site, out = sys.argv[1], sys.argv[2]
    mesh = sys.argv[3] if len(sys.argv) > 3 else None
    server = serve(site)
    base = f"http://127.0.0.1:{server.server_address[1]}"
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS)
        reports = [run(browser, base, out, backend, mesh) for backend in ("auto", "webgl2")]
        browser.close()
    print(json.dumps(reports, indent=1))
    return 0 if all(r["ok"] for r in reports) else 1


if __name__ == "__main__":
    sys.exit(main())
