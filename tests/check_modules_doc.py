#!/usr/bin/env python3
"""check_modules_doc.py MODULES_TXT ARCHITECTURE_MD: the architecture doc's module table must
list every module the build declares (modules.txt, written by cmake's svo_write_module_table:
"name|dep,dep|owns" per line), with the same dependencies and the same line of what it owns,
and no module the build does not declare. Exit 1 naming each difference."""
import re
import sys


def main() -> int:
    declared = {}
    for line in open(sys.argv[1], encoding="utf-8"):
        line = line.rstrip("\n")
        if not line:
            continue
        name, deps, owns = line.split("|", 2)
        declared[name] = (sorted(d for d in deps.split(",") if d), owns)
    documented = {}
    for line in open(sys.argv[2], encoding="utf-8"):
        m = re.match(r"^\| `([a-z]+)` \| ([^|]*) \| (.*) \|$", line.rstrip("\n"))
        if m:
            deps = [] if m.group(2).strip() == "—" else [d.strip() for d in m.group(2).split(",")]
            documented[m.group(1)] = (sorted(deps), m.group(3).strip())
    problems = []
    for name, (deps, owns) in declared.items():
        if name not in documented:
            problems.append(f"module {name} is declared in CMakeLists.txt but not in the doc's table")
            continue
        if documented[name][0] != deps:
            problems.append(f"module {name}: the build declares dependencies {deps}, the doc {documented[name][0]}")
        if documented[name][1] != owns:
            problems.append(f"module {name}: the build says it owns '{owns}', the doc '{documented[name][1]}'")
    for name in documented:
        if name not in declared:
            problems.append(f"module {name} is in the doc's table but not declared in CMakeLists.txt")
    if not declared:
        problems.append(f"{sys.argv[1]}: no module declared")
    for p in problems:
        print(p)
    print(f"{len(declared)} modules declared, {len(documented)} documented, {len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
