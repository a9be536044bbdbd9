"""Fails when a file of the repository cites something a reader of a clone cannot follow.

Checked in every text file under include/, tests/, examples/, bench/, docs/, cmake/ and .ci/, and
in the top-level Markdown files and build files:
  - every relative link target of a Markdown file, and every `*.md` file named anywhere in the text, exists,
    relative to the citing file's folder or to the repository root (URLs are not followed);
  - no text uses a phrase that points at documents kept outside the repository (FORBIDDEN).

usage: python3 check_references.py ROOT [FILE ...]
With FILEs, only those files are checked (the self-test feeds it a bad one).
"""
import os
import re
import sys

# Phrases (regular expressions) that point at documents kept outside the repository: the shared
# folder, a "*-facts" sheet, notes of a reference, the issue tracker.
FORBIDDEN = tuple(re.compile(p) for p in (r"shared/", r"\b\w+-facts\b", r"reference notes", r"the issue", r"issue's"))
SCANNED_DIRS = ("include", "tests", "examples", "bench", "docs", "cmake", ".ci")
TEXT_SUFFIXES = (".hpp", ".cpp", ".h", ".py", ".cmake", ".txt", ".md", ".json", ".in", "")
SKIPPED_DIRS = ("tests/fuzz/corpus-profile", "tests/fuzz/corpus-plan", "tests/fuzz/corpus-faults",
                "tests/fuzz/corpus-dataset", "tests/support/references_fixture", "examples/data/feasibility",
                "examples/data/fig3")

LINK = re.compile(r"\]\(([^)\s#]+)[^)]*\)")
MD_NAME = re.compile(r"(?<![A-Za-z0-9_./-])([A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md)(?![A-Za-z0-9_])")
URL = re.compile(r"[a-z]+://\S+")


def files_to_check(root):
    for name in sorted(os.listdir(root)):
        if name.endswith(".md") or name in ("CMakeLists.txt", "CMakePresets.json"):
            yield os.path.join(root, name)
    for top in SCANNED_DIRS:
        for folder, dirs, names in os.walk(os.path.join(root, top)):
            rel = os.path.relpath(folder, root).replace(os.sep, "/")
            dirs[:] = sorted(d for d in dirs if f"{rel}/{d}" not in SKIPPED_DIRS)
            for name in sorted(names):
                if os.path.splitext(name)[1] in TEXT_SUFFIXES:
                    yield os.path.join(folder, name)


def exists(root, folder, target):
    target = target.lstrip("/")  # as in ${PROJECT_SOURCE_DIR}/README.md
    return os.path.exists(os.path.join(folder, target)) or os.path.exists(os.path.join(root, target))


def problems_in(root, path):
    folder = os.path.dirname(path)
    rel = os.path.relpath(path, root)
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except UnicodeDecodeError:
        return
    in_code = False
    for number, line in enumerate(lines, 1):
        if path.endswith(".md") and line.lstrip().startswith("```"):
            in_code = not in_code
        if os.path.basename(path) != "check_references.py":
            for phrase in FORBIDDEN:
                found = phrase.search(line)
                if found:
                    yield f"{rel}:{number}: '{found.group(0)}' points at a document outside the repository"
        text = URL.sub(" ", line)
        for target in LINK.findall(text) if path.endswith(".md") and not in_code else ():
            if not exists(root, folder, target):
                yield f"{rel}:{number}: links to '{target}', which is not in the repository"
        for target in MD_NAME.findall(text):
            if not exists(root, folder, target):
                yield f"{rel}:{number}: names '{target}', which is not in the repository"


def main():
    root = os.path.abspath(sys.argv[1])
    paths = [os.path.abspath(p) for p in sys.argv[2:]] or list(files_to_check(root))
    found = [p for path in paths for p in problems_in(root, path)]
    for p in found:
        print(p)
    if found:
        print(f"{len(found)} reference(s) that a clone cannot follow")
        sys.exit(1)
    print(f"ok: {len(paths)} files cite only what the repository holds")


main()
