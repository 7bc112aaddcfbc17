#!/usr/bin/env bash
# The batch report in a real browser: `mexi batch` of one passing and one failing run (with videos
# and --junit), then headless Chromium renders DIR/index.html from the file system. Checks: the
# table has one row per run with the right cells, the failing run comes first, every <video> and
# <img> source exists, a screenshot is not blank, and the JUnit file is valid against the schema.
#   report_browser_test.sh MEXI_BINARY SOURCE_DIR      (exit 77: chromium or xmllint not installed)
set -uo pipefail
mexi=$(realpath "$1")
src=$(realpath "$2")
for tool in chromium xmllint; do
  command -v "$tool" >/dev/null || { echo "skip: $tool not installed (tools/setup.sh test)"; exit 77; }
done
tmp=$(mktemp -d /tmp/mexi_report.XXXXXX)
trap '[ -n "${MEXI_KEEP_REPORT_TMP:-}" ] || rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$mexi" batch "$src/scenarios/loud_noise.yaml" "$src/tests/cluster/fails.yaml" --jobs 2 --record \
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
assert len(page.rows) == 2, page.rows
assert page.rows[0][:3] == ["fails", "1", "FAIL"] and page.rows[0][4] == "0/1", page.rows[0]
assert page.rows[1][:3] == ["loud_noise", "1", "ok"] and page.rows[1][4] == "7/7", page.rows[1]
videos = [s for t, s in page.sources if t == "video"]
assert len(videos) == 2, page.sources
for tag, source in page.sources:
    assert (tmp / "batch" / source).is_file(), f"{tag} source {source} does not exist"

from PIL import Image
shot = Image.open(tmp / "page.png").convert("L")
low, high = shot.getextrema()
assert shot.size == (1200, 1600) and high - low > 100, f"a blank screenshot: {shot.size}, {low}..{high}"
print(f"{len(page.rows)} rows, failing run first, {len(page.sources)} media sources present, screenshot {shot.size}")
PY
