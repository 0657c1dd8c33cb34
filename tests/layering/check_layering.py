#!/usr/bin/env python3
"""The layering of libaloft, checked against lib/layers.txt, the one place that states it.

  check_layering.py --source-dir DIR [--links FILE]
      Fails (exit 1, one line per problem) when
      - a file of lib/PART (its sources, or its headers in lib/include/aloft/PART) includes
        aloft/OTHER/... where OTHER is neither PART nor below it;
      - FILE (the build's lib/layering-links.txt: each aloft_PART's LINK_LIBRARIES and
        INTERFACE_LINK_LIBRARIES) shows a part linking other parts than lib/layers.txt builds it
        on, or aloft_options outside $<BUILD_INTERFACE:...> (an export could not follow it);
      - docs/architecture.md's part table says a part is built on other parts than layers.txt.
  check_layering.py --self-test
      Plants one violation of each kind in a scratch tree and fails unless each is reported.
"""

import argparse
import os
import re
import shutil
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]aloft/([^">]*)[">]')
LINK_LINE = re.compile(r"^aloft_([a-z_]+) ([A-Z_]+): ?(.*)$")


def read_layers(path):
    """{part: [parts it is built on]}, bottom up as the file lists them."""
    layers = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            part, sep, on = line.partition(":")
            if not sep or not re.fullmatch(r"[a-z_]+", part.strip()):
                raise SystemExit(f"{path}:{number}: expected 'part: parts it is built on'")
            below = on.split()
            for lower in below:
                if lower not in layers:
                    raise SystemExit(f"{path}:{number}: {part} is built on '{lower}', "
                                     "which is not a part listed above it")
            layers[part.strip()] = below
    return layers


def below(layers):
    """{part: every part under it}, the closure of 'built on'."""
    result = {}
    for part, on in layers.items():  # bottom up, so each lower part is done already
        under = set()
        for lower in on:
            under.add(lower)
            under |= result[lower]
        result[part] = under
    return result


def relative(path, root):
    return os.path.relpath(path, root)


def check_includes(source_dir, layers):
    problems = []
    under = below(layers)
    lib = os.path.join(source_dir, "lib")
    headers = os.path.join(lib, "include", "aloft")
    folders = {name for name in os.listdir(lib)
               if os.path.isdir(os.path.join(lib, name)) and name != "include"}
    folders |= set(os.listdir(headers)) if os.path.isdir(headers) else set()
    for name in sorted(folders - set(layers)):
        problems.append(f"lib: '{name}' is a part folder that lib/layers.txt does not list")
    for part in layers:
        for top in (os.path.join(lib, part), os.path.join(headers, part)):
            for directory, _, files in os.walk(top):
                for name in sorted(files):
                    if not name.endswith((".cpp", ".hpp", ".h", ".cc")):
                        continue
                    path = os.path.join(directory, name)
                    with open(path, encoding="utf-8", errors="replace") as f:
                        for number, line in enumerate(f, 1):
                            match = INCLUDE.match(line)
                            if not match:
                                continue
                            target = match.group(1)
                            other = target.split("/", 1)[0] if "/" in target else None
                            where = f"{relative(path, source_dir)}:{number}"
                            if other is None or other not in layers:
                                problems.append(f"{where}: {part} includes aloft/{target}, "
                                                "which is no part of libaloft")
                            elif other != part and other not in under[part]:
                                on = " ".join(layers[part]) or "nothing"
                                problems.append(
                                    f"{where}: {part} includes aloft/{target}, but {other} is not "
                                    f"below {part} (lib/layers.txt: {part} is built on {on})")
    return problems


def check_links(links_path, layers):
    problems = []
    seen = set()
    with open(links_path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            match = LINK_LINE.match(line.rstrip("\n"))
            if not match:
                continue
            part, prop, entries = match.groups()
            where = f"{links_path}:{number}: aloft_{part} {prop}"
            if part not in layers:
                problems.append(f"{where}: aloft_{part} is no part in lib/layers.txt")
                continue
            seen.add(part)
            # aloft_options is the build's warnings and sanitizers: never part of an export.
            bare = re.sub(r"\$<BUILD_INTERFACE:aloft_options>", "", entries)
            if re.search(r"\baloft_options\b", bare):
                problems.append(f"{where}: links aloft_options outside $<BUILD_INTERFACE:...>")
            names = set(re.findall(r"\baloft_([a-z_]+)\b", bare))
            names.discard("options")
            for name in sorted(names - set(layers)):
                problems.append(f"{where}: links aloft_{name}, which is no part of libaloft")
            linked = names & set(layers)
            expected = set(layers[part])
            if linked != expected:
                problems.append(
                    f"{where}: links the parts {' '.join(sorted(linked)) or 'none'}, but "
                    f"lib/layers.txt builds {part} on {' '.join(sorted(expected)) or 'nothing'}")
    for part in layers:
        if part not in seen:
            problems.append(f"{links_path}: no line for aloft_{part}")
    return problems


def check_docs(source_dir, layers):
    path = os.path.join(source_dir, "docs", "architecture.md")
    problems = []
    rows = {}
    in_table = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
            if line.startswith("| part |") and cells[-1] == "built on":
                in_table = True
                continue
            if not in_table:
                continue
            if not line.startswith("|"):
                break
            name = re.fullmatch(r"`([a-z_]+)`", cells[0])
            if not name:
                continue
            on = [word for word in re.findall(r"`([a-z_]+)`", cells[-1]) if word in layers]
            rows[name.group(1)] = (number, on)
    where = relative(path, source_dir)
    if not rows:
        return [f"{where}: no table with a 'part' column and a 'built on' column"]
    for part, on in layers.items():
        if part not in rows:
            problems.append(f"{where}: the part table has no row for `{part}`")
            continue
        number, documented = rows[part]
        if sorted(documented) != sorted(on):
            problems.append(
                f"{where}:{number}: `{part}` is built on "
                f"{' '.join(f'`{p}`' for p in documented) or 'nothing'} by the table, on "
                f"{' '.join(on) or 'nothing'} by lib/layers.txt")
    for part in sorted(set(rows) - set(layers)):
        problems.append(f"{where}:{rows[part][0]}: `{part}` is no part in lib/layers.txt")
    return problems


def run(source_dir, links):
    layers = read_layers(os.path.join(source_dir, "lib", "layers.txt"))
    problems = check_includes(source_dir, layers) + check_docs(source_dir, layers)
    if links:
        problems += check_links(links, layers)
    return problems


def self_test(source_dir):
    """Each check must catch its planted violation, and only it."""
    failures = []
    with tempfile.TemporaryDirectory() as scratch:
        os.makedirs(os.path.join(scratch, "lib"))
        os.makedirs(os.path.join(scratch, "docs"))
        shutil.copy(os.path.join(source_dir, "lib", "layers.txt"), os.path.join(scratch, "lib"))
        shutil.copytree(os.path.join(source_dir, "lib", "include"),
                        os.path.join(scratch, "lib", "include"))
        for part in read_layers(os.path.join(scratch, "lib", "layers.txt")):
            os.makedirs(os.path.join(scratch, "lib", part), exist_ok=True)
        docs = os.path.join(scratch, "docs", "architecture.md")
        shutil.copy(os.path.join(source_dir, "docs", "architecture.md"), docs)
        links = os.path.join(scratch, "links.txt")
        layers = read_layers(os.path.join(scratch, "lib", "layers.txt"))
        with open(links, "w", encoding="utf-8") as f:
            for part, on in layers.items():
                entries = " ".join(["$<BUILD_INTERFACE:aloft_options>"] + [f"aloft_{p}" for p in on])
                f.write(f"aloft_{part} LINK_LIBRARIES: {entries}\n")
        clean = run(scratch, links)
        if clean:
            failures.append("the unplanted scratch tree has problems: " + "; ".join(clean))

        def expect(what, pattern):
            problems = run(scratch, links)
            hits = [p for p in problems if re.search(pattern, p)]
            if len(problems) != 1 or not hits:
                failures.append(f"{what}: expected one problem matching {pattern!r}, got "
                                f"{problems!r}")

        planted = os.path.join(scratch, "lib", "geometry", "planted.cpp")
        with open(planted, "w", encoding="utf-8") as f:
            f.write('#include "aloft/geometry/vec2.hpp"\n#include "aloft/planning/plan.hpp"\n')
        expect("an upward include", r"lib/geometry/planted\.cpp:2: geometry includes "
                                    r"aloft/planning/plan\.hpp, but planning is not below")
        os.remove(planted)

        header = os.path.join(scratch, "lib", "include", "aloft", "world", "planted.hpp")
        with open(header, "w", encoding="utf-8") as f:
            f.write('#pragma once\n#include "aloft/config/config.hpp"\n')
        expect("an upward include in a header", r"world/planted\.hpp:2: world includes "
                                                r"aloft/config/config\.hpp")
        os.remove(header)

        with open(links, encoding="utf-8") as f:
            text = f.read()
        with open(links, "w", encoding="utf-8") as f:
            f.write(text.replace("aloft_world LINK_LIBRARIES: ",
                                 "aloft_world LINK_LIBRARIES: aloft_config "))
        expect("an upward link", r"aloft_world LINK_LIBRARIES: links the parts config geometry")
        with open(links, "w", encoding="utf-8") as f:
            f.write(text.replace("aloft_sim LINK_LIBRARIES: $<BUILD_INTERFACE:aloft_options>",
                                 "aloft_sim LINK_LIBRARIES: aloft_options"))
        expect("a bare aloft_options", r"aloft_sim .*outside \$<BUILD_INTERFACE")
        with open(links, "w", encoding="utf-8") as f:
            f.write(text)

        with open(docs, encoding="utf-8") as f:
            text = f.read()
        row = re.compile(r"^(\| `sim` \|.*\| )[^|]*\|$", re.M)
        if not row.search(text):
            failures.append("docs/architecture.md has no `sim` row to plant into")
        else:
            with open(docs, "w", encoding="utf-8") as f:
                f.write(row.sub(lambda m: m.group(1) + "`belief` |", text))
            expect("a wrong docs row", r"`sim` is built on `belief` by the table, on world")
    for failure in failures:
        print(f"self-test: {failure}")
    if not failures:
        print("self-test: every planted violation (an include from a source and from a header, "
              "an upward link, a bare aloft_options, a wrong docs row) was reported")
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--source-dir",
                        default=os.path.dirname(os.path.dirname(os.path.dirname(
                            os.path.abspath(__file__)))))
    parser.add_argument("--links", help="the build's lib/layering-links.txt")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test(args.source_dir)
    problems = run(args.source_dir, args.links)
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} layering problem(s); the layering is lib/layers.txt "
              "(docs/architecture.md, libaloft)")
        return 1
    print("layering holds: includes, links and docs/architecture.md agree with lib/layers.txt")
    return 0


if __name__ == "__main__":
    sys.exit(main())
