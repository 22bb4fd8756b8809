#!/usr/bin/python3
"""Every relative link of the project's Markdown (README.md, docs/, perf/) names a file that
exists and, with a #fragment, a heading of that file; no document points outside the
project. Usage: docs_links.py SOURCE_DIR. Exit 1 with one line a broken link."""
import glob
import os
import re
import sys

source = os.path.abspath(sys.argv[1])
pages = [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs", "*.md"))) + \
    sorted(glob.glob(os.path.join(source, "perf", "*.md")))


def anchors(path):   # GitHub's: lower case, punctuation but - and _ dropped, spaces to -
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"(?ms)^```.*?^```", "", text)   # no headings inside code blocks
    heads = [l.lstrip("#").strip() for l in text.splitlines() if re.match(r"#{1,6} ", l)]
    return {re.sub(r"[^a-z0-9 _-]", "", h.lower()).replace(" ", "-") for h in heads}


broken, count = [], 0
for page in pages:
    text = re.sub(r"(?ms)^```.*?^```", "", open(page, encoding="utf-8").read())
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target):   # http(s) and mail: not checked here
            continue
        count += 1
        path, _, fragment = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
        where = os.path.relpath(page, source)
        if not resolved.startswith(os.path.normpath(source) + os.sep):
            broken.append(f"{where}: {target} points outside the project")
        elif not os.path.exists(resolved):
            broken.append(f"{where}: {target}: no such file")
        elif fragment and resolved.endswith(".md") and fragment not in anchors(resolved):
            broken.append(f"{where}: {target}: no heading #{fragment} in {os.path.relpath(resolved, source)}")
for b in broken:
    print("docs_links:", b)
print(f"docs_links: {count} links in {len(pages)} pages, {len(broken)} broken")
sys.exit(1 if broken else 0)
