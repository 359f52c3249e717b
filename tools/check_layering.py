#!/usr/bin/env python3
"""Checks that each folder includes only what the layering of docs/DESIGN.md allows.

    tools/check_layering.py [--root DIR]   exit 1 naming file:line and the rule for each violation
    tools/check_layering.py --self-test    plants one bad include per rule in a temporary copy
                                           of the tree and fails unless each one is caught

Parses every #include in the C++ files (.h, .hpp, .cpp, .cc) of core/, adm/, dis/, server/,
tools/, bench/ and tests/. Run by CTest as the tests `layering` and `layering_self_test`.
Standard library only.

Project includes are written "folder/x.h" from the source root ("core/units.h", "adm/aircraft.h");
a bare "x.h" must name a file of the including file's own folder (tests may also use their
private support folders). The rules:
  core     includes core only
  adm      includes core and adm; adm/navigation does not include adm/guidance (navigation
           returns its own types, guidance converts them)
  dis      includes core and dis only
  server   includes core, adm, dis and server
  bench    includes core, adm, dis and server (it measures the server's public API)
  tools/*  each tool its own folder and the libraries it links (TOOL_RULES below)
  tests    anything
core and adm are pure: no threads, clocks, logging, sockets or file I/O (PURE_FORBIDDEN); the
only I/O in adm is the start-up directory readers of the loaders (IO_ALLOWED).
"""

import os
import re
import shutil
import sys
import tempfile

SCANNED = ("core", "adm", "dis", "server", "tools", "bench", "tests")
CPP_SUFFIXES = (".h", ".hpp", ".cpp", ".cc")

LIBRARY_RULES = {
    "core": ("core",),
    "adm": ("core", "adm"),
    "dis": ("core", "dis"),
    "server": ("core", "adm", "dis", "server"),
    "bench": ("core", "adm", "dis", "server"),
}
# Each tool may include its own folder and the public headers of the libraries it links.
TOOL_RULES = {
    "tools/bench": ("core", "adm", "dis", "server"),  # tgf-bench drives the server's Simulation
    "tools/monitor": ("core", "dis"),                 # decodes DIS; knows no aircraft model
    "tools/perf": ("core", "adm"),
    "tools/validate_runner": ("core", "adm"),
    "tools/pilot": (),                                # speaks only the wire protocol
    # a DIS receiver like tgf-monitor (its entity table), tgf-pilot's control client, the nav
    # data loader for the map
    "tools/scope": ("core", "adm", "dis", "tools/monitor", "tools/pilot"),
    "tools/replay": ("core", "dis"),                  # reads a pcap, sends its datagrams
    # the server's parser, replies, session verbs and partition rule: the very protocol
    "tools/router": ("core", "server"),
    # loads each .scn as tgf-server does (the server's scenario reader and Simulation)
    "tools/scn_corpus": ("core", "adm", "server"),
}
# (including folder, included folder, why): narrower rules inside a library.
FORBIDDEN_PAIRS = (
    ("adm/navigation", "adm/guidance",
     "adm/navigation does not include adm/guidance (navigation returns its own types; guidance "
     "converts them)"),
)

# System headers core and adm may not include: <header or prefix> -> what it brings.
PURE_FORBIDDEN = (
    ("thread", "threads"), ("mutex", "threads"), ("shared_mutex", "threads"),
    ("condition_variable", "threads"), ("future", "threads"), ("atomic", "threads"),
    ("semaphore", "threads"), ("latch", "threads"), ("barrier", "threads"),
    ("stop_token", "threads"), ("pthread.h", "threads"),
    ("chrono", "clocks"), ("ctime", "clocks"), ("time.h", "clocks"), ("sys/time.h", "clocks"),
    ("spdlog/", "logging"), ("boost/asio", "sockets"), ("sys/socket.h", "sockets"),
    ("netinet/", "sockets"), ("arpa/", "sockets"), ("netdb.h", "sockets"), ("unistd.h", "I/O"),
    ("iostream", "I/O"), ("fstream", "I/O"), ("filesystem", "I/O"), ("cstdio", "I/O"),
    ("stdio.h", "I/O"),
)
# The exceptions: core's bounded input-file reader, the start-up readers of the BADA, open-fleet and nav-data loaders, and the
# PTF table's snprintf formatting (text out, no file access).
IO_ALLOWED = {
    "core/input_file.cpp": ("filesystem", "fstream"),  # the one bounded file reader
    "adm/navigation/nav_directory_loader.cpp": ("filesystem", "fstream"),
    "adm/performance/bada_loader.h": ("filesystem",),
    "adm/performance/bada_loader.cpp": ("filesystem", "fstream"),
    "adm/performance/fleet_loader.h": ("filesystem",),
    "adm/performance/fleet_loader.cpp": ("filesystem", "fstream"),
    "adm/performance/ptf_table.cpp": ("cstdio",),
}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def area_of(path):
    """The layering area of a root-relative path: 'tools/<tool>' for tools, else the top folder."""
    parts = path.split("/")
    if parts[0] == "tools" and len(parts) > 2:
        return "tools/" + parts[1]
    return parts[0]


def allowed_areas(area):
    """The folders `area` may include, or None for anything (tests)."""
    if area == "tests":
        return None
    if area in LIBRARY_RULES:
        return LIBRARY_RULES[area]
    if area in TOOL_RULES:
        return TOOL_RULES[area] + (area,)
    return ()


def rule_text(area):
    allowed = allowed_areas(area)
    if area in TOOL_RULES:
        libs = ", ".join(TOOL_RULES[area]) or "no library"
        return "%s includes its own folder and %s" % (area, libs)
    return "%s includes %s only" % (area, ", ".join(allowed))


def cpp_files(root):
    for top in SCANNED:
        base = os.path.join(root, top)
        for d, dirs, files in os.walk(base):
            dirs[:] = sorted(x for x in dirs if x not in ("node_modules",))
            for f in sorted(files):
                if f.endswith(CPP_SUFFIXES):
                    yield os.path.relpath(os.path.join(d, f), root).replace(os.sep, "/")


def check_file(root, rel):
    """Violations of one file, each 'file:line: rule: include'."""
    out = []
    area = area_of(rel)
    if area.startswith("tools/") and area not in TOOL_RULES:
        return ["%s:1: no layering rule for %s: add it to tools/check_layering.py TOOL_RULES and "
                "docs/DESIGN.md" % (rel, area)]
    allowed = allowed_areas(area)
    pure = area in ("core", "adm")
    with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as fh:
        lines = fh.read().split("\n")
    for n, line in enumerate(lines, 1):
        m = INCLUDE.match(line)
        if not m:
            continue
        kind, name = m.group(1), m.group(2).strip()
        where = "%s:%d" % (rel, n)
        if kind == "<":
            if pure:
                for header, what in PURE_FORBIDDEN:
                    # "a/b" entries are prefixes (<boost/asio.hpp>, <spdlog/spdlog.h>).
                    hit = name.startswith(header) if "/" in header else name == header
                    if hit and header.rstrip("/") not in IO_ALLOWED.get(rel, ()):
                        out.append("%s: %s stays free of %s (DESIGN.md purity rule): <%s>"
                                   % (where, area, what, name))
            continue
        target = name
        if name.split("/")[0] not in SCANNED:
            local = os.path.normpath(os.path.join(os.path.dirname(rel), name)).replace(os.sep, "/")
            if os.path.isfile(os.path.join(root, local)):
                target = local
            elif area == "tests":
                continue  # a private support folder of the suite
            else:
                out.append('%s: "%s" is neither folder/x.h from the source root nor a file of '
                           "this folder" % (where, name))
                continue
        if allowed is None:
            continue
        t_area = area_of(target)
        if t_area not in allowed:
            out.append('%s: %s: "%s"' % (where, rule_text(area), name))
            continue
        for src, dst, why in FORBIDDEN_PAIRS:
            if (rel + "/").startswith(src + "/") and (target + "/").startswith(dst + "/"):
                out.append('%s: %s: "%s"' % (where, why, name))
    return out


def check(root):
    out = []
    for rel in cpp_files(root):
        out.extend(check_file(root, rel))
    return out


def copy_tree(root, dest):
    for rel in cpp_files(root):
        os.makedirs(os.path.join(dest, os.path.dirname(rel)), exist_ok=True)
        shutil.copyfile(os.path.join(root, rel), os.path.join(dest, rel))


# (file to plant in, include line, text the violation must contain); None = must stay clean.
PLANTED = (
    ("core/units.h", '#include "adm/aircraft.h"', "core includes core only"),
    ("adm/atmosphere.cpp", '#include "dis/records.h"', "adm includes core, adm only"),
    ("adm/atmosphere.cpp", '#include "server/reply.h"', "adm includes core, adm only"),
    ("adm/navigation/geodesy.h", '#include "adm/guidance/lateral/route.h"',
     "adm/navigation does not include adm/guidance"),
    ("dis/records.h", '#include "adm/aircraft.h"', "dis includes core, dis only"),
    ("server/reply.h", '#include "tools/bench/dis_sink.h"', "server includes core, adm, dis, server"),
    ("bench/tick_bench.cpp", '#include "tools/bench/traffic_mix.h"', "bench includes"),
    ("tools/monitor/main.cpp", '#include "adm/aircraft.h"', "tools/monitor includes its own folder"),
    ("tools/pilot/pilot.cpp", '#include "server/command.h"', "tools/pilot includes its own folder"),
    ("adm/atmosphere.cpp", "#include <thread>", "free of threads"),
    ("adm/atmosphere.cpp", "#include <mutex>", "free of threads"),
    ("adm/atmosphere.cpp", "#include <chrono>", "free of clocks"),
    ("adm/atmosphere.cpp", "#include <spdlog/spdlog.h>", "free of logging"),
    ("adm/atmosphere.cpp", "#include <boost/asio.hpp>", "free of sockets"),
    ("adm/atmosphere.cpp", "#include <sys/socket.h>", "free of sockets"),
    ("adm/atmosphere.cpp", "#include <fstream>", "free of I/O"),
    ("core/earth.cpp", "#include <filesystem>", "free of I/O"),
    ("adm/atmosphere.cpp", '#include "isa_tables.h"', "neither folder/x.h"),
    ("tests/core/earth_test.cpp", '#include "tools/bench/dis_sink.h"', None),
    ("server/reply.cpp", "#include <thread>", None),
)


def self_test(root):
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        clean = os.path.join(tmp, "clean")
        copy_tree(root, clean)
        base = check(clean)
        if base:
            failures.append("the unmodified tree is not clean:\n  " + "\n  ".join(base))
        for i, (rel, line, expect) in enumerate(PLANTED):
            work = os.path.join(tmp, "case%d" % i)
            copy_tree(root, work)
            path = os.path.join(work, rel)
            if not os.path.isfile(path):
                failures.append("%s: the file to plant in is gone; update PLANTED" % rel)
                continue
            with open(path, encoding="utf-8") as fh:
                text = fh.read().split("\n")
            at = next((k for k, l in enumerate(text) if INCLUDE.match(l)), 0)
            text.insert(at, line)
            with open(path, "w", encoding="utf-8") as fh:
                fh.write("\n".join(text))
            found = [v for v in check(work) if v not in base]
            want = "%s:%d:" % (rel, at + 1)
            if expect is None:
                if found:
                    failures.append("%s in %s should pass, got: %s" % (line, rel, found))
            elif not any(v.startswith(want) and expect in v for v in found):
                failures.append("%s in %s not caught as '%s' at %s; got: %s"
                                % (line, rel, expect, want, found))
    for f in failures:
        print("check_layering self-test: " + f)
    print("check_layering self-test: %d planted includes, %d failures" % (len(PLANTED), len(failures)))
    return 1 if failures else 0


def main(argv):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if "--root" in argv:
        root = argv[argv.index("--root") + 1]
    if "--self-test" in argv:
        return self_test(root)
    violations = check(root)
    for v in violations:
        print(v)
    print("check_layering: %d files, %d violations" % (sum(1 for _ in cpp_files(root)), len(violations)))
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
