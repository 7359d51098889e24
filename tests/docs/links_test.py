#!/usr/bin/python3
"""Every relative link of README.md and docs/**/*.md points to a file or folder that exists.

Usage: links_test.py SOURCE_DIR
"""
import glob
import os
import re
import sys


def main():
    source = os.path.realpath(sys.argv[1])
    pages = [os.path.join(source, "README.md")]
    pages += glob.glob(os.path.join(source, "docs", "**", "*.md"), recursive=True)
    broken = []
    for page in sorted(pages):
        with open(page, encoding="utf-8") as f:
            text = f.read()
        for m in re.finditer(r"\]\(([^)\s]+)\)", text):
            target = m.group(1).split("#", 1)[0]
            if not target or re.match(r"^[a-z]+:", target):
                continue  # an anchor on the same page, or a web address
            if not os.path.exists(os.path.join(os.path.dirname(page), target)):
                broken.append(f"{os.path.relpath(page, source)}: ({m.group(1)})")
    if broken:
        print("broken links:\n  " + "\n  ".join(broken))
        return 1
    print(f"{len(pages)} pages, every relative link resolves")
    return 0


if __name__ == "__main__":
    sys.exit(main())
