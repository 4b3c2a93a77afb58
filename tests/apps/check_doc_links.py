"""Every relative link and image in the project's markdown (README, docs/, models/, experiments/)
names a file that exists. Usage: check_doc_links.py SOURCE_DIR"""
import glob
import os
import re
import sys

LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")

root = sys.argv[1]
pages = [os.path.join(root, "README.md")] + [
    p for d in ("docs", "models", "experiments", "examples")
    for p in glob.glob(os.path.join(root, d, "**", "*.md"), recursive=True)]
broken = []
for page in pages:
    with open(page) as f:
        text = f.read()
    for target in LINK.findall(text):
        if target.startswith(("http://", "https://", "mailto:")):
            continue
        if not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(page), target))):
            broken.append(f"{os.path.relpath(page, root)}: {target}")
assert len(pages) > 10, pages
assert not broken, "broken links:\n" + "\n".join(broken)
print(f"doc-links-ok ({len(pages)} pages)")
