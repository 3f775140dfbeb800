#!/usr/bin/python3
"""The layering of the libraries, checked three ways against one another.

1. Every `telos_library(NAME ... DEPS ...)` call in the tree's CMake files lists exactly the telos
   libraries that the dependency table of docs/design.md (section "Layers") gives for NAME, and
   the table names no library that CMake does not define. The graph has no cycle.
2. Every `#include "telos/..."` in a library's sources and headers names a header of the library
   itself or of a library it depends on (directly or not): no include points up or sideways, in
   particular none from a library into the headers of tools/ (the command-line tool).
3. No library folder reaches into tools/ by path (a script or a data file of the tool), and no
   CMake file includes another with OPTIONAL (a missing file must be a configure error).

usage: lint_layering.py ROOT       checks the tree at ROOT
       lint_layering.py --self-test  checks the checker on small trees with known faults
"""
import os
import re
import sys
import tempfile
import unittest

CALL = re.compile(r"\btelos_library\(\s*([A-Za-z0-9_]+)(.*?)\)", re.S)
KEYWORDS = {"SOURCES", "DEPS", "EXPORT", "NO_INSTALL", "INTERFACE"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"(telos/[^"]+)"', re.M)
TABLE_ROW = re.compile(r"^\|\s*`telos::([a-z_]+)`\s*\|\s*([^|]*)\|\s*([^|]*)\|", re.M)
OPTIONAL_INCLUDE = re.compile(r"\binclude\s*\([^)]*\bOPTIONAL\b", re.S)
SKIP_DIRS = {".git", "build", "__pycache__"}
CODE = (".cpp", ".hpp", ".h", ".cc")
# Top-level folders that hold no library: consumers above every library.
CONSUMERS = {"tools", "tests", "bench", "python", "docs"}


def walk(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS)
        for name in sorted(files):
            yield os.path.join(folder, name)


def strip_comments(text):
    return "\n".join(line.split("#", 1)[0] for line in text.splitlines())


class Library:
    def __init__(self, name, folder, interface, sources, deps, where):
        self.name, self.folder, self.interface = name, folder, interface
        self.sources, self.deps, self.where = sources, deps, where


def libraries(root):
    """Every telos_library call: name -> Library (folder relative to root, '' for cmake/)."""
    found = {}
    for path in walk(root):
        base = os.path.basename(path)
        if base != "CMakeLists.txt" and not base.endswith(".cmake"):
            continue
        text = strip_comments(open(path, encoding="utf-8").read())
        for m in CALL.finditer(text):
            if m.group(1) == "name":  # the helper's own definition
                continue
            words = m.group(2).split()
            section, parts = None, {"SOURCES": [], "DEPS": []}
            for w in words:
                if w in KEYWORDS:
                    section = w if w in parts else None
                elif section:
                    parts[section].append(w)
            rel = os.path.relpath(os.path.dirname(path), root)
            folder = "" if rel.split(os.sep)[0] == "cmake" else rel
            line = text[: m.start()].count("\n") + 1
            deps = {d[len("telos::"):] for d in parts["DEPS"] if d.startswith("telos::")}
            found[m.group(1)] = Library(m.group(1), folder, "INTERFACE" in words,
                                        parts["SOURCES"], deps,
                                        f"{os.path.relpath(path, root)}:{line}")
    return found


def design_table(root):
    """The dependency table of docs/design.md: name -> set of names it links."""
    text = open(os.path.join(root, "docs", "design.md"), encoding="utf-8").read()
    table = {}
    for m in TABLE_ROW.finditer(text):
        links = m.group(3).strip()
        names = set() if links in ("", "—", "-") else {
            n.strip().strip("`").removeprefix("telos::") for n in links.split(",")}
        table[m.group(1)] = names
    return table


def closure(libs, name):
    seen, todo = set(), [name]
    while todo:
        for dep in libs[todo.pop()].deps:
            if dep in libs and dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


def check_table(root, libs):
    problems = []
    table = design_table(root)
    if not table:
        return ["docs/design.md: no dependency table (rows '| `telos::name` | folder | links |')"]
    telos_libs = {n for n in libs}
    for name, lib in sorted(libs.items()):
        if name not in table:
            problems.append(f"{lib.where}: telos::{name} is missing from docs/design.md's table")
            continue
        deps = {d for d in lib.deps if d in telos_libs}
        if deps != table[name]:
            problems.append(
                f"{lib.where}: telos::{name} links {sorted(deps)} in CMake but "
                f"{sorted(table[name])} in docs/design.md")
    for name in sorted(set(table) - telos_libs):
        problems.append(f"docs/design.md: the table names telos::{name}, which CMake does not "
                        "define")
    return problems


def check_cycles(libs):
    state, problems = {}, []

    def visit(name, path):
        state[name] = "open"
        for dep in sorted(libs[name].deps):
            if dep not in libs:
                continue
            if state.get(dep) == "open":
                problems.append("dependency cycle: " + " -> ".join(path + [dep]))
            elif dep not in state:
                visit(dep, path + [dep])
        state[name] = "done"

    for name in sorted(libs):
        if name not in state:
            visit(name, [name])
    return problems


def owners(root, libs):
    """Library folders (deepest first) and each public header's owning library."""
    by_folder = {}
    for lib in libs.values():
        if lib.folder and not lib.interface:
            by_folder.setdefault(lib.folder, []).append(lib)
    headers = {}
    for folder, in_folder in by_folder.items():
        include = os.path.join(root, folder, "include")
        for path in walk(include) if os.path.isdir(include) else ():
            rel = os.path.relpath(path, include).replace(os.sep, "/")
            headers[rel] = owner_of(path, in_folder)
    # The tool's own headers (tools/telos/*.hpp, included as "telos/<name>.hpp").
    tools = os.path.join(root, "tools")
    for path in walk(tools) if os.path.isdir(tools) else ():
        if path.endswith(CODE):
            headers.setdefault(os.path.relpath(path, tools).replace(os.sep, "/"), "tools")
    return by_folder, headers


def owner_of(path, in_folder):
    """The library of `in_folder` whose sources name this file's stem, else the first one."""
    stem = os.path.splitext(os.path.basename(path))[0]
    for lib in in_folder:
        if any(os.path.splitext(os.path.basename(s))[0] == stem for s in lib.sources):
            return lib.name
    return in_folder[0].name


def library_files(root, by_folder):
    """(path, owning library) of every code file inside a library folder."""
    folders = sorted(by_folder, key=lambda f: -f.count(os.sep))
    for path in walk(root):
        if not path.endswith(CODE):
            continue
        rel = os.path.relpath(path, root)
        if rel.split(os.sep)[0] in CONSUMERS:
            continue
        for folder in folders:
            if rel.startswith(folder + os.sep):
                yield path, owner_of(path, by_folder[folder])
                break


def check_includes(root, libs):
    by_folder, headers = owners(root, libs)
    problems = []
    for path, lib in library_files(root, by_folder):
        allowed = closure(libs, lib) | {lib}
        text = open(path, encoding="utf-8", errors="replace").read()
        for m in INCLUDE.finditer(text):
            header = m.group(1)
            line = text[: m.start()].count("\n") + 1
            where = f"{os.path.relpath(path, root)}:{line}"
            owner = headers.get(header)
            if owner is None:
                problems.append(f'{where}: "{header}" is no library\'s public header')
            elif owner not in allowed:
                problems.append(f'{where}: telos::{lib} includes "{header}" of '
                                f"{'the tool (tools/)' if owner == 'tools' else 'telos::' + owner}"
                                f", which it does not depend on")
    return problems


def check_paths(root, libs):
    """No library folder names a file of tools/; no OPTIONAL include anywhere."""
    by_folder, _ = owners(root, libs)
    problems = []
    tool_path = re.compile(r'(PROJECT_SOURCE_DIR\}/tools/|"tools/)')
    for path in walk(root):
        rel = os.path.relpath(path, root)
        base = os.path.basename(path)
        is_cmake = base == "CMakeLists.txt" or base.endswith(".cmake")
        if not is_cmake and not path.endswith(CODE):
            continue
        text = open(path, encoding="utf-8", errors="replace").read()
        if is_cmake:
            for m in OPTIONAL_INCLUDE.finditer(strip_comments(text)):
                line = strip_comments(text)[: m.start()].count("\n") + 1
                problems.append(f"{rel}:{line}: include(... OPTIONAL) hides a missing file")
        in_library = rel.split(os.sep)[0] not in CONSUMERS and any(
            rel.startswith(f + os.sep) for f in by_folder)
        if in_library:
            for n, line in enumerate(text.splitlines(), 1):
                code = strip_comments(line) if is_cmake else line.split("//", 1)[0]
                if tool_path.search(code):
                    problems.append(f"{rel}:{n}: a library names a file of the tool (tools/)")
    return problems


def check(root):
    libs = libraries(root)
    if not libs:
        return [f"{root}: no telos_library call found"]
    return (check_table(root, libs) + check_cycles(libs) + check_includes(root, libs) +
            check_paths(root, libs))


class SelfTest(unittest.TestCase):
    """The checker on a small tree: clean, then with one fault at a time."""

    DESIGN_TABLE = ("| target | folder | links |\n|---|---|---|\n"
              "| `telos::core` | `core/` | — |\n"
              "| `telos::models` | `models/` | core |\n")

    def tree(self, files):
        self.dir = tempfile.TemporaryDirectory()
        base = {
            "docs/design.md": self.DESIGN_TABLE,
            "core/CMakeLists.txt": "telos_library(core SOURCES src/a.cpp DEPS Eigen3::Eigen)\n",
            "core/include/telos/core/a.hpp": "#pragma once\n",
            "core/src/a.cpp": '#include "telos/core/a.hpp"\n',
            "models/CMakeLists.txt": "telos_library(models SOURCES src/b.cpp DEPS telos::core)\n",
            "models/include/telos/models/b.hpp": '#include "telos/core/a.hpp"\n',
            "models/src/b.cpp": '#include "telos/models/b.hpp"\n',
            "tools/telos/command_x.hpp": "#pragma once\n",
            "tools/CMakeLists.txt": "include(telos/command_x.cmake)\n",
        }
        base.update(files)
        for rel, text in base.items():
            path = os.path.join(self.dir.name, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        return check(self.dir.name)

    def tearDown(self):
        self.dir.cleanup()

    def test_a_clean_tree_passes(self):
        self.assertEqual(self.tree({}), [])

    def test_a_dependency_the_table_lacks(self):
        p = self.tree({"docs/design.md": self.DESIGN_TABLE.replace("| core |", "| — |")})
        self.assertEqual(len(p), 1)
        self.assertIn("telos::models links ['core'] in CMake but [] in docs/design.md", p[0])

    def test_a_library_the_table_lacks_and_a_row_cmake_lacks(self):
        p = self.tree({"docs/design.md": self.DESIGN_TABLE.replace("telos::models", "telos::model")})
        self.assertTrue(any("telos::models is missing" in x for x in p), p)
        self.assertTrue(any("telos::model, which CMake does not define" in x for x in p), p)

    def test_an_include_pointing_up(self):
        p = self.tree({"core/src/a.cpp": '#include "telos/models/b.hpp"\n'})
        self.assertEqual(len(p), 1)
        self.assertIn('core/src/a.cpp:1: telos::core includes "telos/models/b.hpp" of '
                      "telos::models", p[0])

    def test_an_include_of_the_tool(self):
        p = self.tree({"models/src/b.cpp": '// x\n#include "telos/command_x.hpp"\n'})
        self.assertEqual(len(p), 1)
        self.assertIn("models/src/b.cpp:2", p[0])
        self.assertIn("the tool (tools/)", p[0])

    def test_an_unknown_header(self):
        p = self.tree({"models/src/b.cpp": '#include "telos/models/gone.hpp"\n'})
        self.assertEqual(p, ['models/src/b.cpp:1: "telos/models/gone.hpp" is no library\'s '
                             "public header"])

    def test_a_cycle(self):
        p = self.tree({
            "core/CMakeLists.txt": "telos_library(core SOURCES src/a.cpp DEPS telos::models)\n",
            "docs/design.md": self.DESIGN_TABLE.replace("| `core/` | — |", "| `core/` | models |")})
        self.assertEqual(p, ["dependency cycle: core -> models -> core"])

    def test_an_optional_include(self):
        p = self.tree({"tools/CMakeLists.txt": "include(telos/command_x.cmake OPTIONAL)\n"})
        self.assertEqual(p, ["tools/CMakeLists.txt:1: include(... OPTIONAL) hides a missing file"])

    def test_a_library_naming_a_file_of_the_tool(self):
        p = self.tree({"models/CMakeLists.txt":
                       "telos_library(models SOURCES src/b.cpp DEPS telos::core)\n"
                       'set(S "${PROJECT_SOURCE_DIR}/tools/x.py")\n'})
        self.assertEqual(p, ["models/CMakeLists.txt:2: a library names a file of the tool "
                             "(tools/)"])


def main():
    if sys.argv[1:] == ["--self-test"]:
        sys.argv[1:] = []
        unittest.main(verbosity=1)
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    libs = libraries(sys.argv[1])
    print(f"layering: {len(libs)} libraries, their CMake dependencies, docs/design.md's table "
          "and every telos include agree")


if __name__ == "__main__":
    main()
