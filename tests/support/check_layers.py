"""Fails when a public header includes a module that its layer may not use (docs/architecture.md).

A module may include its own headers and those of the modules in lower layers, never a module of
its own layer or of a higher one. A module umbrella (include/toorad/<module>.hpp) includes only its
own module, and every header of it; include/toorad/toorad.hpp includes every umbrella.

usage: python3 check_layers.py INCLUDE_DIR
"""
import os
import re
import sys

# Lowest first. Keep in step with docs/architecture.md.
LAYERS = (
    ("core",),
    ("geometry", "optim", "neighbors", "ik_graph", "dexterity"),
    ("body", "robot", "cloth"),
    ("dressing",),
    ("control",),
    ("io", "viz"),
    ("urdf", "mpi"),
)
LAYER = {module: level for level, modules in enumerate(LAYERS) for module in modules}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]toorad/([A-Za-z0-9_]+)(/|\.hpp)', re.M)


def problems(include_dir):
    top = os.path.join(include_dir, "toorad")
    for name in sorted(os.listdir(top)):
        path = os.path.join(top, name)
        if os.path.isdir(path):
            if name not in LAYER:
                yield f"include/toorad/{name}/: module has no layer (add it to check_layers.py and docs/architecture.md)"
                continue
            for folder, _, files in os.walk(path):
                for header in sorted(f for f in files if f.endswith(".hpp")):
                    file = os.path.join(folder, header)
                    rel = os.path.relpath(file, include_dir)
                    with open(file, encoding="utf-8") as text:
                        for used, _ in INCLUDE.findall(text.read()):
                            if used == name:
                                continue
                            if used not in LAYER:
                                yield f"include/{rel}: includes toorad/{used}, which is not a module"
                            elif LAYER[used] >= LAYER[name]:
                                how = "the same layer" if LAYER[used] == LAYER[name] else "a higher layer"
                                yield f"include/{rel}: {name} includes {used}, {how}"
        elif name.endswith(".hpp") and name != "toorad.hpp":
            module = name[:-4]
            with open(path, encoding="utf-8") as text:
                umbrella = text.read()
            for used, sep in INCLUDE.findall(umbrella):
                if used != module or sep != "/":
                    yield f"include/toorad/{name}: the {module} umbrella includes toorad/{used}"
            folder = os.path.join(top, module)
            if os.path.isdir(folder):
                for header in sorted(f for f in os.listdir(folder) if f.endswith(".hpp")):
                    if f"toorad/{module}/{header}" not in umbrella:
                        yield f"include/toorad/{name}: the {module} umbrella does not include toorad/{module}/{header}"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    found = list(problems(sys.argv[1]))
    for line in found:
        print(line)
    if found:
        print(f"{len(found)} include(s) that cross a layer the wrong way")
        sys.exit(1)
    print("every include follows the layers")


if __name__ == "__main__":
    main()
