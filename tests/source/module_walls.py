#!/usr/bin/env python3
"""Module walls: every #include "..." of a module may name only a header of
that module or of a module it may know, as the table "Modules and who may
know whom" of docs/architecture.md says. Knowing is transitive through the
table (coupling knows dem, so it knows spatial and core too). Also checked:
header and source names are distinct across src/ (headers are included by
name), headers are included by name only, and the module dependencies of
src/CMakeLists.txt stay inside the table.

Covers src/<module>/ and the test folders tests/unit/<module>/ and
tests/validation/<module>/, which may also include the test support headers
of their module's test folders.

Usage: module_walls.py SOURCE_DIR. Prints every violation (file, line,
header, rule) and exits 1 if there is one.
"""
import re
import sys
from pathlib import Path

TABLE_TITLE = "## Modules and who may know whom"
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def read_table(architecture):
    """{module: set of modules it names in "knows"}, in table order."""
    lines = architecture.read_text().splitlines()
    try:
        start = lines.index(TABLE_TITLE)
    except ValueError:
        sys.exit(f"{architecture}: no section '{TABLE_TITLE}'")
    rows = []
    for line in lines[start + 1:]:
        if line.startswith("## "):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 3 or not cells[0].startswith("`src/"):
            continue
        rows.append((cells[0].strip("`")[len("src/"):], cells[2]))
    if not rows:
        sys.exit(f"{architecture}: the table of '{TABLE_TITLE}' has no module rows")
    modules = [m for m, _ in rows]
    direct = {}
    for i, (module, knows) in enumerate(rows):
        if knows.strip() in ("-", ""):
            direct[module] = set()
        elif knows.strip() == "everything above":
            direct[module] = set(modules[:i])
        else:
            # Names that are not modules (Eigen, ...) are external libraries.
            names = {n.strip() for n in knows.split(",")}
            direct[module] = {n for n in names if n in modules}
    return modules, direct


def closure(direct):
    known = {}
    for module in direct:
        seen, todo = set(), list(direct[module])
        while todo:
            m = todo.pop()
            if m not in seen:
                seen.add(m)
                todo.extend(direct.get(m, ()))
        known[module] = seen
    return known


def main(source):
    src = source / "src"
    modules, direct = read_table(source / "docs" / "architecture.md")
    known = closure(direct)
    problems = []

    # Header (and source) names distinct across src/.
    owner, places = {}, {}
    for path in sorted(src.glob("*/*")):
        if path.suffix in (".hpp", ".h", ".cpp") and path.parent.name in modules:
            places.setdefault(path.name, []).append(path.relative_to(source))
            if path.suffix != ".cpp":
                owner[path.name] = path.parent.name
    for name, paths in places.items():
        if len(paths) > 1:
            problems.append(f"{name}: the same file name in {', '.join(map(str, paths))} "
                            "(rule: file names are distinct across src/; headers are included by name)")
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        if folder.name not in modules:
            problems.append(f"src/{folder.name}/: a module folder missing from the table of "
                            f"docs/architecture.md ('{TABLE_TITLE}')")

    def check(path, module):
        rel = path.relative_to(source)
        allowed = known[module] | {module}
        for number, line in enumerate(path.read_text().splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            header = match.group(1)
            where = f"{rel}:{number}: #include \"{header}\""
            if "/" in header:
                target = (path.parent / header).resolve()
                support = {(source / "tests" / k / module).resolve() for k in ("unit", "validation")}
                if target.is_file() and target.parent in support:
                    continue  # a test support header of the same module's tests
                problems.append(f"{where}: headers are included by name, without a folder "
                                "(each module's include path is its own folder)")
                continue
            if (path.parent / header).is_file():
                continue  # the including file's own folder comes first for "..."
            if header not in owner:
                problems.append(f"{where}: not a header of any module in src/")
                continue
            of = owner[header]
            if of not in allowed:
                may = ", ".join(m for m in modules if m in known[module]) or "no other module"
                problems.append(f"{where}: a header of {of}; {module} may know {may} "
                                f"(docs/architecture.md, '{TABLE_TITLE}', knowing is transitive)")

    for module in modules:
        folder = src / module
        if not folder.is_dir():
            continue
        for path in sorted(folder.iterdir()):
            if path.suffix in (".hpp", ".h", ".cpp"):
                check(path, module)
        for kind in ("unit", "validation"):
            tests = source / "tests" / kind / module
            if not tests.is_dir():
                continue
            for path in sorted(tests.iterdir()):
                if path.suffix in (".hpp", ".h", ".cpp"):
                    check(path, module)

    # The link graph of src/CMakeLists.txt inside the table.
    cmake = src / "CMakeLists.txt"
    for number, line in enumerate(cmake.read_text().splitlines(), 1):
        match = re.match(r"\s*laden_module\((\w+)\s+DEPS\s+([^)]*)\)", line)
        if not match:
            continue
        module, deps = match.group(1), match.group(2).split()
        for dep in deps:
            if dep.startswith("laden_") and dep[len("laden_"):] not in known.get(module, set()):
                problems.append(f"src/CMakeLists.txt:{number}: laden_{module} links {dep}, a module {module} "
                                f"may not know (docs/architecture.md, '{TABLE_TITLE}')")

    for problem in problems:
        print(problem)
    if problems:
        print(f"module walls: {len(problems)} violation(s)")
        return 1
    count = sum(1 for m in modules for p in (src / m).glob("*") if p.suffix in (".hpp", ".h", ".cpp"))
    print(f"module walls: ok ({len(modules)} modules, {count} files in src/)")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: module_walls.py SOURCE_DIR")
    sys.exit(main(Path(sys.argv[1])))
