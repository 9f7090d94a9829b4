#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""Fails on a broken link in the repository's Markdown.

    scripts/check-links.py [FILE.md ...]

Without arguments, every tracked *.md file. Each relative link or image,
[text](target) or ![text](target), must name a file or folder that exists
(relative to the page; ../shared, the data beside the repository, is
skipped), and a #anchor must be a heading of the page it points at, with
GitHub's rule for heading anchors. Web links (http, https, mailto) are not
fetched: CI has no network.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")


def anchors(path):
    """GitHub's anchors of a page's headings."""
    found, seen, fenced = set(), {}, False
    for line in open(path, encoding="utf-8"):
        if FENCE.match(line):
            fenced = not fenced
        if fenced or not line.startswith("#"):
            continue
        text = line.lstrip("#").strip().lower()
        text = re.sub(r"[`*_]", "", text)
        slug = re.sub(r"[^\w\- ]", "", text).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        found.add(slug if count == 0 else "%s-%d" % (slug, count))
    return found


def links(path):
    """(line number, target) of each link outside code blocks and spans."""
    fenced = False
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if fenced:
            continue
        for match in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
            yield number, match.group(1)


def check(path):
    problems = []
    for number, target in links(path):
        if re.match(r"^(https?|mailto):", target):
            continue
        file, _, anchor = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file)) if file else path
        if os.path.relpath(resolved, ROOT).startswith(os.path.join("..", "shared")):
            continue
        where = "%s:%d: %s" % (os.path.relpath(path, ROOT), number, target)
        if not os.path.exists(resolved):
            problems.append(where + ": no such file")
        elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
            problems.append(where + ": no heading #" + anchor)
    return problems


def main():
    files = sys.argv[1:] or [
        os.path.join(ROOT, f) for f in subprocess.run(
            ["git", "-C", ROOT, "ls-files", "*.md"], check=True, capture_output=True,
            text=True).stdout.split()]
    problems, count = [], 0
    for path in files:
        problems += check(os.path.abspath(path))
        count += sum(1 for _ in links(path))
    for problem in problems:
        print(problem)
    print("links: %d in %d files, %d broken" % (count, len(files), len(problems)))
    return 1 if problems else 0


sys.exit(main())
