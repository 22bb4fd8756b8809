#!/usr/bin/python3
"""docs/case-keys.md against `wisp check --keys`: the same keys in the same order, each with
the same type, default and allowed values, and every evidence link pointing at a heading
that exists. Usage: case_keys_doc.py WISP SOURCE_DIR. Exit 1 with one line a difference."""
import os
import re
import subprocess
import sys

wisp, source = sys.argv[1], sys.argv[2]
printed = subprocess.run([wisp, "check", "--keys"], capture_output=True, text=True, check=True).stdout.splitlines()
if not printed or re.split(r"  +", printed[0].strip()) != ["key", "type", "default", "allowed"]:
    sys.exit("wisp check --keys: no header 'key  type  default  allowed'")
engine = [re.split(r"  +", line.strip()) for line in printed[1:]]


def cells(line):   # a table row's cells, "\|" kept as "|" inside a cell
    parts = re.split(r"(?<!\\)\|", line.strip())[1:-1]
    return [p.strip().replace("\\|", "|") for p in parts]


def plain(cell):   # a cell as the engine prints it: no code marks
    return cell.replace("`", "")


doc_path = os.path.join(source, "docs", "case-keys.md")
rows = [cells(l) for l in open(doc_path, encoding="utf-8") if l.startswith("| `")]
problems = []
doc_keys = [plain(r[0]) for r in rows]
engine_keys = [e[0] for e in engine]
for k in sorted(set(engine_keys) - set(doc_keys)):
    problems.append(f"{k}: a key of the engine that docs/case-keys.md lacks")
for k in sorted(set(doc_keys) - set(engine_keys)):
    problems.append(f"{k}: in docs/case-keys.md but not a key of the engine")
if not problems and doc_keys != engine_keys:
    problems.append("docs/case-keys.md lists the keys in another order than wisp check --keys")
by_key = {e[0]: e for e in engine}
for r in rows:
    key = plain(r[0])
    if key not in by_key:
        continue
    if len(r) != 6:
        problems.append(f"{key}: {len(r)} cells, expected 6 (key, type, default, allowed, meaning, evidence)")
        continue
    for name, doc, eng in zip(("type", "default", "allowed"), map(plain, r[1:4]), by_key[key][1:4]):
        if doc != eng:
            problems.append(f"{key}: {name} is '{doc}' in docs/case-keys.md, '{eng}' by wisp check --keys")
    if not r[4]:
        problems.append(f"{key}: no meaning")
    for target, anchor in re.findall(r"\]\(([^)#]*)#([^)]*)\)", r[5]):
        path = os.path.join(source, "docs", target)
        if not os.path.exists(path):
            problems.append(f"{key}: its evidence link names docs/{target}, which does not exist")
            continue
        headings = [l.lstrip("#").strip() for l in open(path, encoding="utf-8") if l.startswith("#")]
        # GitHub's anchors: lower case, code marks and punctuation but - and _ dropped, spaces to -.
        anchors = {re.sub(r"[^a-z0-9 _-]", "", h.lower()).replace(" ", "-") for h in headings}
        if anchor not in anchors:
            problems.append(f"{key}: its evidence link {target}#{anchor} names no heading of docs/{target}")
for p in problems:
    print("case_keys_doc:", p)
print(f"case_keys_doc: {len(rows)} keys in docs/case-keys.md, {len(engine)} by wisp check --keys, "
      f"{len(problems)} differences")
sys.exit(1 if problems else 0)
