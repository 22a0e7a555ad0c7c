#!/usr/bin/env python3
"""Every Markdown link of the project's docs points at a file of the repository itself.

A newcomer has only the clone: a link to a sibling folder (../shared/...) or to an absolute
path of some machine is a dead link for them. Web links (http, https, mailto) and anchors
are left alone. Usage: doc_links_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
skip = {"node_modules", ".git"}
link = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
bad = []
files = [p for p in root.rglob("*.md")
         if not any(part in skip or part.startswith("build") for part in p.relative_to(root).parts)]
for md in files:
    in_code = False
    for n, line in enumerate(md.read_text(encoding="utf-8").splitlines(), 1):
        if line.lstrip().startswith("```"):
            in_code = not in_code
            continue
        if in_code:
            continue
        for target in link.findall(re.sub(r"`[^`]*`", "", line)):
            if re.match(r"^(https?:|mailto:|#)", target):
                continue
            path = target.split("#", 1)[0]
            resolved = (md.parent / path).resolve()
            where = f"{md.relative_to(root)}:{n}: ({target})"
            if root not in resolved.parents and resolved != root:
                bad.append(f"{where} leaves the repository")
            elif not resolved.exists():
                bad.append(f"{where} names nothing in the repository")
if bad:
    print("\n".join(bad))
    sys.exit(1)
print(f"ok: every link of {len(files)} Markdown files stays in the repository and exists")
