"""The report in a real browser: headless Chromium opens each page of the report (synthetic results,
and a small study's) and a script of this test, put at the top of a copy of the page, reports what
the browser saw: every image and animation loaded (naturalWidth > 0), no error event or console
error, the matrix of verdicts on the first screen. This test then checks that every link the
browser resolved points at a file that exists and, for a fragment, at an id of that page; that each
GIF has more than one frame; and keeps a screenshot of the first screen beside the report
(report/first_screen.png, and at ODEVAL_SCREENSHOT when that is set).

Chromium is required: without it the test fails, saying so (Debian: chromium)."""

import html.parser
import json
import os
import re
import shutil
import subprocess
import urllib.parse

import pytest
from PIL import Image

from odeval_report import cli as report_cli
from study_results import study_results
from test_report import write_synthetic_results

WINDOW = (1280, 900)
CHECK_ID = "odeval-browser-check"
PROBE = """<script>
window.__problems = [];
window.addEventListener("error", function (e) {
  var t = e.target || {};
  window.__problems.push("error event: " + (e.message || t.src || t.href || String(e)));
}, true);
(function () {
  var original = console.error;
  console.error = function () {
    window.__problems.push("console.error: " + Array.prototype.join.call(arguments, " "));
    return original.apply(console, arguments);
  };
})();
window.addEventListener("load", function () {
  var images = Array.prototype.slice.call(document.images);
  Promise.all(images.map(function (i) {
    return i.complete ? null : new Promise(function (r) { i.onload = i.onerror = r; });
  })).then(function () {
    var glance = document.querySelector("table.glance");
    var report = {
      images: images.map(function (i) { return {src: i.getAttribute("src"), width: i.naturalWidth}; }),
      links: Array.prototype.map.call(document.querySelectorAll("a[href]"), function (a) { return a.href; }),
      ids: Array.prototype.map.call(document.querySelectorAll("[id]"), function (e) { return e.id; }),
      glance_top: glance ? glance.getBoundingClientRect().top : null,
      problems: window.__problems
    };
    var out = document.createElement("pre");
    out.id = "%s";
    out.textContent = JSON.stringify(report);
    document.body.appendChild(out);
  });
});
</script>""" % CHECK_ID


def chromium():
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        pytest.fail("chromium is not installed (Debian: apt-get install chromium): the report's browser test "
                    "needs it")
    return found


def browser(*args, timeout=120):
    command = [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
               "--hide-scrollbars", f"--window-size={WINDOW[0]},{WINDOW[1]}", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, check=False)


class PreText(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.inside, self.text = False, []

    def handle_starttag(self, tag, attrs):
        self.inside = self.inside or (tag == "pre" and dict(attrs).get("id") == CHECK_ID)

    def handle_endtag(self, tag):
        if tag == "pre":
            self.inside = False

    def handle_data(self, data):
        if self.inside:
            self.text.append(data)


def what_the_browser_saw(report, page):
    """Opens a copy of PAGE (beside it, so its relative links are the same) with the probe at the top
    of its head; returns the probe's report."""
    with open(os.path.join(report, page), encoding="utf-8") as f:
        text = f.read()
    probed = os.path.join(report, f".probe-{page}")
    with open(probed, "w", encoding="utf-8") as f:
        f.write(text.replace("<head>", "<head>\n" + PROBE, 1))
    try:
        done = browser("--virtual-time-budget=30000", "--dump-dom", "file://" + probed)
    finally:
        os.remove(probed)
    assert done.returncode == 0, done.stderr[-2000:]
    parser = PreText()
    parser.feed(done.stdout)
    assert parser.text, f"{page}: the probe never reported (the page did not finish loading): {done.stderr[-2000:]}"
    seen = json.loads("".join(parser.text))
    seen["stderr"] = done.stderr
    # links to the page itself: to the page, not to its probed copy
    seen["links"] = [link.replace(f"/.probe-{page}", f"/{page}", 1) for link in seen["links"]]
    return seen


def report_of(folder):
    assert report_cli.main([folder]) == 0
    return os.path.join(folder, "report")


@pytest.fixture(scope="module", params=["synthetic", "study"])
def report(request, tmp_path_factory):
    target = tmp_path_factory.mktemp("browser", numbered=True) / request.param / "results"
    if request.param == "synthetic":
        return report_of(write_synthetic_results(str(target)))
    source, why_not = study_results(tmp_path_factory.mktemp("study-run"))
    if source is None:
        pytest.fail(why_not)
    shutil.copytree(source, target, ignore=shutil.ignore_patterns("report"))
    return report_of(str(target))


def pages_of(report):
    return sorted(n for n in os.listdir(report) if n.endswith(".html"))


@pytest.fixture(scope="module")
def seen(report):
    """page -> what the browser saw on it (one browser run per page)."""
    return {page: what_the_browser_saw(report, page) for page in pages_of(report)}


def test_every_image_and_animation_loads_without_errors(seen):
    assert "index.html" in seen and "tables.html" in seen
    for page, saw in seen.items():
        broken = [i["src"] for i in saw["images"] if not i["width"] > 0]
        assert not broken, f"{page}: images that did not load: {broken}"
        assert not saw["problems"], f"{page}: {saw['problems']}"
        assert "Uncaught" not in saw["stderr"], saw["stderr"][-2000:]
    assert any(i["src"].endswith(".gif") for i in seen["index.html"]["images"]), "index.html shows no animation"
    assert any(i["src"].endswith(".png") for i in seen["index.html"]["images"]), "index.html shows no figure"


def test_every_gif_has_more_than_one_frame(report):
    gifs = [n for n in sorted(os.listdir(report)) if n.endswith(".gif")]
    assert gifs, "no animation was written"
    for name in gifs:
        with Image.open(os.path.join(report, name)) as image:
            assert image.format == "GIF" and image.n_frames > 1, f"{name}: {image.n_frames} frame(s)"


def test_every_internal_link_resolves(report, seen):
    ids = {page: set(saw["ids"]) for page, saw in seen.items()}
    results = os.path.dirname(report)
    for page, saw in seen.items():
        assert saw["links"], f"{page} has no links"
        for link in saw["links"]:
            url = urllib.parse.urlparse(link)
            assert url.scheme == "file", f"{page}: a link out of the report: {link}"
            path = urllib.parse.unquote(url.path)
            assert os.path.isfile(path), f"{page}: a link to a missing file: {link}"
            assert os.path.realpath(path).startswith(os.path.realpath(results)), f"{page}: {link} is outside"
            if url.fragment:
                target = os.path.basename(path)
                assert target in ids, f"{page}: a fragment into a file that is not a page: {link}"
                assert urllib.parse.unquote(url.fragment) in ids[target], f"{page}: no id for {link}"


def test_first_screen_shows_the_matrix_and_is_kept(report, seen):
    top = seen["index.html"]["glance_top"]
    assert top is not None, "index.html has no matrix of verdicts (table.glance)"
    assert top < WINDOW[1] * 0.75, f"the matrix starts {top} px down: not on the first screen"
    shot = os.path.join(report, "first_screen.png")
    done = browser(f"--screenshot={shot}", "file://" + os.path.join(report, "index.html"))
    assert done.returncode == 0 and os.path.isfile(shot), done.stderr[-2000:]
    with Image.open(shot) as image:
        assert image.size == WINDOW
        colours = image.convert("RGB").getcolors(maxcolors=1 << 16)
        assert colours is None or len(colours) > 20, "the first screen is (nearly) blank"
    keep = os.environ.get("ODEVAL_SCREENSHOT")
    if keep and report.endswith(os.path.join("study", "results", "report")):
        os.makedirs(os.path.dirname(keep) or ".", exist_ok=True)
        shutil.copyfile(shot, keep)


def test_the_report_carries_no_script_of_its_own(report):
    """The probe is the only script the browser ran: the pages are static."""
    for page in pages_of(report):
        with open(os.path.join(report, page), encoding="utf-8") as f:
            assert not re.search(r"<script\b", f.read()), page
