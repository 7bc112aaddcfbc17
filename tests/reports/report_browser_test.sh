#!/usr/bin/env bash
# The reports in a real browser: `mexi batch` of a passing and a failing scenario, two seeds each
# (with videos and --junit). Then headless Chromium renders DIR/index.html from the file system:
# the table has one row per run with the right cells, the failing runs come first, every <video>
# and <img> source exists, a screenshot is not blank, and the JUnit file is valid against the
# schema. Last, report_explorer_test.cjs drives a run's report.html (copied to another folder)
# and the batch's index.html with real input through playwright-core (installed with npm into
# NPM_CACHE once), in the same Chromium.
#   report_browser_test.sh MEXI_BINARY SOURCE_DIR NPM_CACHE
#   (exit 77: chromium, xmllint, node or npm not installed)
# MEXI_KEEP_REPORT_TMP=1 keeps the folder, with the explorer's screenshots.
set -uo pipefail
mexi=$(realpath "$1")
src=$(realpath "$2")
npm_cache=$3
playwright_version=1.66.1
for tool in chromium xmllint node npm; do
  command -v "$tool" >/dev/null || { echo "skip: $tool not installed (tools/setup.sh test)"; exit 77; }
done
tmp=$(mktemp -d /tmp/mexi_report.XXXXXX)
trap '[ -n "${MEXI_KEEP_REPORT_TMP:-}" ] || rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$mexi" batch "$src/scenarios/loud_noise.yaml" "$src/tests/cluster/fails.yaml" --seeds 2 --jobs 2 --record \
  --out "$tmp/batch" --junit "$tmp/results.xml" >"$tmp/batch.txt" 2>&1
[ $? -eq 1 ] || fail "mexi batch: expected exit 1 (fails.yaml fails); $(cat "$tmp/batch.txt")"
xmllint --noout --schema "$src/tests/reports/data/junit.xsd" "$tmp/results.xml" || fail "results.xml is not valid JUnit"

browser=(chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$tmp/profile")
"${browser[@]}" --dump-dom "file://$tmp/batch/index.html" >"$tmp/dom.html" 2>"$tmp/chromium.log" \
  || fail "chromium --dump-dom: $(tail -3 "$tmp/chromium.log")"
"${browser[@]}" --screenshot="$tmp/page.png" --window-size=1200,1600 "file://$tmp/batch/index.html" \
  >>"$tmp/chromium.log" 2>&1 || fail "chromium --screenshot: $(tail -3 "$tmp/chromium.log")"

/usr/bin/python3 - "$tmp" <<'PY' || fail "the rendered page is not what the batch ran"
import html.parser, pathlib, sys
tmp = pathlib.Path(sys.argv[1])

class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows, self.sources, self.cell, self.in_table = [], [], None, False
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table" and a.get("id") == "runs": self.in_table = True
        if self.in_table and tag == "tr" and "class" in a: self.rows.append([])
        if self.in_table and tag == "td": self.cell = ""
        if tag in ("video", "img") and "src" in a: self.sources.append((tag, a["src"]))
    def handle_endtag(self, tag):
        if tag == "table": self.in_table = False
        if tag == "td" and self.cell is not None: self.rows[-1].append(self.cell.strip()); self.cell = None
    def handle_data(self, data):
        if self.cell is not None: self.cell += data

page = Page()
page.feed((tmp / "dom.html").read_text())
print("rows:", page.rows)
assert len(page.rows) == 4, page.rows
for row, seed in zip(page.rows[:2], "12"):
    assert row[:3] == ["fails", seed, "FAIL"] and row[4] == "0/1", row
for row, seed in zip(page.rows[2:], "12"):
    assert row[:3] == ["loud_noise", seed, "ok"] and row[4] == "7/7", row
videos = [s for t, s in page.sources if t == "video"]
assert len(videos) == 4, page.sources
for tag, source in page.sources:
    assert (tmp / "batch" / source).is_file(), f"{tag} source {source} does not exist"

from PIL import Image
shot = Image.open(tmp / "page.png").convert("L")
low, high = shot.getextrema()
assert shot.size == (1200, 1600) and high - low > 100, f"a blank screenshot: {shot.size}, {low}..{high}"
print(f"{len(page.rows)} rows, failing runs first, {len(page.sources)} media sources present, screenshot {shot.size}")
PY

# playwright-core once into the build's cache; it drives the system's chromium, no browser download
playwright="$npm_cache/node_modules/playwright-core"
if [ ! -f "$playwright/package.json" ] || ! grep -q "\"version\": \"$playwright_version\"" "$playwright/package.json"; then
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --prefix "$npm_cache" --no-audit --no-fund --silent \
    "playwright-core@$playwright_version" >"$tmp/npm.log" 2>&1 ||
    fail "npm install playwright-core@$playwright_version into $npm_cache: $(tail -3 "$tmp/npm.log")"
fi
# a run's report from a copy of its folder: it must carry everything it needs
cp -r "$tmp/batch/loud_noise_s1" "$tmp/copied_run"
node "$src/tests/reports/report_explorer_test.cjs" "$playwright" "$tmp/copied_run" "$tmp/batch" "$tmp" ||
  fail "the explorer (report_explorer_test.cjs)"
