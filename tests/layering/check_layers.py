#!/usr/bin/env python3
"""Checks the libraries' layering against the table in docs/architecture.md ("Libraries").

Each row names a library, its folder and the project libraries it depends on (in backticks).
Fails, with file:line, on:
  - an include of a project library that the including library does not depend on, directly
    or through the libraries it depends on (an include against the order);
  - a library whose CMake DEPS name other project libraries than its row;
  - a dependency cycle in the table;
  - a library kept free of the simulation (reports) that reaches MuJoCo or OpenCV through its
    dependencies.
--inject FILE:HEADER pretends FILE includes HEADER, to show that the check catches it.
"""
import argparse
import pathlib
import re
import sys

# libraries that read only files the runs wrote: they must not link the simulation
NO_SIMULATION = {"reports": ("mujoco", "opencv", "osmesa", "glfw", "dlib")}

ROW = re.compile(r"^\|\s*`(mexi_\w+)`\s*\|\s*`([\w/]+)/`\s*\|([^|]*)\|")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([\w]+)/[^"]+"')
ADD_LIBRARY = re.compile(r"(?:mexi_add_library|add_library)\((mexi_\w+)(.*?)\)", re.S)


def read_table(root):
    """{folder name: (library, [direct dependencies])} from docs/architecture.md."""
    doc = root / "docs" / "architecture.md"
    rows, in_section = {}, False
    for line in doc.read_text().splitlines():
        if line.startswith("## "):
            in_section = line.strip() == "## Libraries"
            continue
        m = ROW.match(line) if in_section else None
        if m:
            folder = pathlib.PurePath(m.group(2)).name
            rows[folder] = (m.group(1), re.findall(r"`(\w+)`", m.group(3)), m.group(2))
    if not rows:
        sys.exit(f"{doc}: no library table under '## Libraries'")
    for folder, (_, deps, _) in rows.items():
        for d in deps:
            if d not in rows:
                sys.exit(f"{doc}: {folder} depends on `{d}`, which is no library of the table")
    return rows


def closure(rows, folder, path=()):
    """Every library `folder` depends on, directly or not; exits on a cycle."""
    if folder in path:
        sys.exit("docs/architecture.md: dependency cycle " + " -> ".join(path + (folder,)))
    seen = set()
    for d in rows[folder][1]:
        seen |= {d} | closure(rows, d, path + (folder,))
    return seen


def cmake_deps(root, rows, folder):
    """The project libraries and the other link items the folder's CMakeLists.txt names."""
    text = (root / rows[folder][2] / "CMakeLists.txt").read_text()
    text = re.sub(r"#.*", "", text)
    m = ADD_LIBRARY.search(text)
    if not m:
        return set(), set()
    body = m.group(2)
    deps = body.split("DEPS", 1)[1].split() if "DEPS" in body else []
    deps += re.findall(r"target_link_libraries\(" + m.group(1) + r"\s+\w+\s+([^)]*)\)", text)
    items = " ".join(deps).split()
    by_library = {lib: f for f, (lib, _, _) in rows.items()}
    project = {by_library[i] for i in items if i in by_library}
    return project, {i for i in items if i not in by_library and i not in ("PUBLIC", "PRIVATE", "INTERFACE")}


def check(root, injected):
    rows = read_table(root)
    errors = []
    for folder, (library, deps, path) in sorted(rows.items()):
        allowed = closure(rows, folder) | {folder}
        project, _ = cmake_deps(root, rows, folder)
        if project != set(deps):
            errors.append(f"{path}/CMakeLists.txt: {library} names {sorted(project)} in its DEPS, the table in "
                          f"docs/architecture.md {sorted(deps)}")
        for source in sorted((root / path).rglob("*")):
            if source.suffix not in (".h", ".cc"):
                continue
            rel = source.relative_to(root).as_posix()
            lines = source.read_text(errors="replace").splitlines()
            lines += [f'#include "{h}"' for f, h in injected if f == rel]
            for n, line in enumerate(lines, 1):
                m = INCLUDE.match(line)
                if m and m.group(1) in rows and m.group(1) not in allowed:
                    header = line.split('"')[1]
                    others = ", ".join(sorted(allowed - {folder})) or "nothing"
                    errors.append(f"{rel}:{n}: includes {header}, but {folder} depends only on {others} "
                                  f"(docs/architecture.md, 'Libraries')")
    for folder, banned in NO_SIMULATION.items():
        reach = closure(rows, folder) | {folder}
        for f in sorted(reach):
            _, external = cmake_deps(root, rows, f)
            for item in sorted(external):
                if any(b in item.lower() for b in banned):
                    errors.append(f"{rows[f][2]}/CMakeLists.txt: {rows[folder][0]} reaches {item} through "
                                  f"{rows[f][0]}; the reports must not link the simulation")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", type=pathlib.Path)
    parser.add_argument("--inject", action="append", default=[], metavar="FILE:HEADER")
    args = parser.parse_args()
    injected = [tuple(i.split(":", 1)) for i in args.inject]
    errors = check(args.root.resolve(), injected)
    for e in errors:
        print(e)
    print(f"layering: {len(errors)} violation(s)" if errors else "layering: every include follows the table")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
