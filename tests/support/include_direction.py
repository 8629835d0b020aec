#!/usr/bin/env python3
"""The direction of dependencies (DESIGN.md section 2), checked on every #include of the sources.

Arrows point only down: sweeps/ -> engine/ -> kernels/, and results_schema/ (HDF5) beside them.
  - kernels/ includes nothing of ours, and neither HDF5 nor oneTBB (hot loops, no policy);
  - engine/ includes kernels/ and itself, never results_schema/, sweeps/ or HDF5; inside it, a module
    includes only itself, the modules listed before it in engine/CMakeLists.txt (RS_ENGINE_MODULES)
    and the headers at engine/'s top;
  - results_schema/ includes none of engine/, kernels/ or sweeps/ (it knows the cube, not the rotor);
  - sweeps/ may use everything above.
Usage: include_direction.py ROOT. Prints FILE:LINE: what, one line per upward include, and exits 1
if there is any (0 otherwise).
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
SOURCES = (".hpp", ".cpp", ".h", ".cu", ".cuh", ".in")
OURS = ("kernels", "engine", "results_schema", "sweeps", "rotorsweep")


def engine_modules(root):
    text = open(os.path.join(root, "engine", "CMakeLists.txt")).read()
    m = re.search(r"set\(RS_ENGINE_MODULES([^)]*)\)", text)
    if not m:
        sys.exit(f"{root}/engine/CMakeLists.txt: no set(RS_ENGINE_MODULES ...)")
    return m.group(1).split()


def upward(top, rel, header, modules):
    """Why including `header` from `rel` (under `top`) points up, or None."""
    first = header.split("/")[0]
    hdf5 = header.startswith(("hdf5", "H5"))
    if top == "kernels":
        if first in OURS and first != "kernels":
            return "kernels/ may use nothing of ours"
        if hdf5 or header.startswith(("tbb/", "oneapi/")):
            return "kernels/ has no HDF5 and no thread pools"
    if top == "engine":
        if first in ("results_schema", "sweeps", "rotorsweep") or hdf5:
            return "engine/ may use only kernels/ (no HDF5)"
        parts, target = rel.split("/"), header.split("/")
        if first == "engine" and len(parts) > 2 and len(target) > 2:
            mine, theirs = parts[1], target[1]
            if mine in modules and theirs in modules and modules.index(theirs) > modules.index(mine):
                return f"engine/{mine} may use only the modules listed before it (engine/CMakeLists.txt)"
    if top == "results_schema" and first in ("engine", "kernels", "sweeps", "rotorsweep"):
        return "results_schema/ knows the cube, not the rotor: it uses HDF5 only"
    return None


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    modules = engine_modules(root)
    found = 0
    for top in ("kernels", "engine", "results_schema", "sweeps"):
        for dirpath, _, files in sorted(os.walk(os.path.join(root, top))):
            for name in sorted(files):
                if not name.endswith(SOURCES):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                with open(path, errors="replace") as f:
                    for line_no, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        why = m and upward(top, rel, m.group(1), modules)
                        if why:
                            print(f"{rel}:{line_no}: includes '{m.group(1)}': {why} (DESIGN.md section 2)")
                            found += 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
