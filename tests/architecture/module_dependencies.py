#!/usr/bin/env python3
"""Dependencies point one way (docs/architecture.md): each module's sources include only the
headers of the modules it may depend on, and its CMake target links only those. The table below
is the rule; a new include across modules that it does not allow fails here, naming the file and
line, before it turns into a cycle.

Usage: module_dependencies.py SOURCE_DIR
"""
import os
import re
import sys

# module -> the pfnav modules it may use (directly or not: what its headers may name).
ALLOWED = {
    "common": set(),
    "yaml": {"common"},
    "robot_api": set(),
    "petri": {"common"},
    "fault_handling": {"petri", "common", "yaml"},
    "fuzzy": {"common"},
    "navigation": {"fuzzy", "common"},
    "mapping": set(),
    "world": {"common", "yaml"},
    "robot": {"robot_api", "world", "common", "yaml"},
    "perception": {"common"},
    "supervisor": {"petri", "fuzzy", "navigation", "mapping", "perception", "robot_api", "common",
                   "yaml"},
    "simulation": {"supervisor", "link", "link_c", "robot", "robot_api", "world", "petri",
                   "fuzzy", "navigation", "mapping", "perception", "common", "yaml"},
    "link": {"link_c", "robot", "robot_api", "world", "common", "yaml"},
    "monitor": {"simulation", "supervisor", "link", "link_c", "robot", "robot_api", "world", "petri", "fuzzy",
                "navigation", "mapping", "perception", "common", "yaml"},
}
C_HEADERS = {"pfnav_link.h": "link_c", "pfnav_dxl.h": "link_c"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](pfnav/(\w+)/[^">]+|pfnav_\w+\.h)[">]')


def main():
    root = sys.argv[1]
    problems = []
    for module, allowed in ALLOWED.items():
        folder = os.path.join(root, "src", module)
        if not os.path.isdir(folder):
            problems.append(f"src/{module}: listed in the rule but missing")
            continue
        for dirpath, _, files in os.walk(folder):
            for name in files:
                if not name.endswith((".cpp", ".hpp", ".h", ".c")):
                    continue
                path = os.path.join(dirpath, name)
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        used = m.group(2) if m.group(2) else C_HEADERS.get(m.group(1))
                        if used and used != module and used not in allowed:
                            rel = os.path.relpath(path, root)
                            problems.append(f"{rel}:{number}: error: module '{module}' includes "
                                            f"'{m.group(1)}' of '{used}', which it may not use")
    modules = {d for d in os.listdir(os.path.join(root, "src")) if d != "cli"}
    for missing in sorted(modules - set(ALLOWED)):
        problems.append(f"src/{missing}: a module the rule does not list (add it to "
                        "tests/architecture/module_dependencies.py and docs/architecture.md)")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"{len(ALLOWED)} modules, every include allowed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
