#!/usr/bin/env python3
"""Finds file-local names that two .cpp files of one target both define.

A unity build (TOPTRACE_UNITY_BUILD=ON, cmake/unity.cmake) compiles a target's .cpp files as one
translation unit, so a name in an anonymous namespace or a namespace-scope `static` in one file is
seen by the files after it: a second definition of it is a redefinition, or worse an overload that
quietly wins a call in the other file. The rule (docs/style.md, "Unity builds"): no two .cpp files
of a target define the same such name; name helpers after what they do, or move a shared one to a
header of its own. Aliases (`using X = T;`, `namespace fs = std::filesystem;`) may repeat when
they name the same thing.

    scripts/check_unity_names.py BUILD_DIR      (any build folder: unity or not)

Reads BUILD_DIR/compile_commands.json for the targets' sources (a unity batch's file is read for
the .cpp files it includes), so it checks what a unity build would put together without
compiling anything; exit status 1 and one line per name when it finds any. The parse is a
lexical one (comments, strings and braces), enough for this project's style, not a C++ parser.
"""
import collections
import json
import os
import re
import sys

IDENT = re.compile(r"[A-Za-z_]\w*")
KEYWORDS = {
    "const", "constexpr", "consteval", "constinit", "inline", "static", "extern", "thread_local",
    "volatile", "unsigned", "signed", "struct", "class", "enum", "union", "typename", "template",
    "noexcept", "override", "final", "auto", "decltype", "operator", "mutable", "explicit",
}


def strip_code(text):
    """The text with comments, string and character literals and preprocessor lines blanked."""
    out, i, n = [], 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            while i < n and text[i] != "\n":  # a directive, with its continuation lines
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    i += 1
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(" " + "\n" * text.count("\n", i, end))  # lines keep their numbers
            i = end
            continue
        m = re.match(r'(?:u8|u|U|L)?R"([^(\s]*)\(', text[i:i + 40])
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + m.group(1) + '"', i + m.end())
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, end))
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            i = j + 1
            out.append('""')
            continue
        if c == "\n":
            at_line_start = True
        elif not c.isspace():
            at_line_start = False
        out.append(c)
        i += 1
    return "".join(out)


def top_level(text, stop):
    """Index of the first character of `stop` outside () and [] in text, or -1."""
    depth = 0
    for i, c in enumerate(text):
        if depth == 0 and c in stop:
            if not (c == "=" and (text[i + 1:i + 2] == "=" or text[i - 1:i] in "=!<>")):
                return i
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
    return -1


def split_top_level(text):
    """text split at the commas outside (), [], {} and template brackets."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "([{" or (c == "<" and i > 0 and (text[i - 1].isalnum() or text[i - 1] == "_")):
            depth += 1
        elif c in ")]}" or (c == ">" and depth > 0 and text[i - 1] != "-"):
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return parts


def last_ident(text):
    names = [m.group(0) for m in IDENT.finditer(text) if m.group(0) not in KEYWORDS]
    return names[-1] if names else None


def declared(statement, ends_with_brace):
    """(kind, name, what) for a namespace-scope statement, or None when it defines nothing."""
    s = " ".join(statement.split())
    s = re.sub(r"^template\s*<.*?>\s*(?=[A-Za-z_])", "", s)  # one level of template head
    s = re.sub(r"\[\[.*?\]\]\s*", "", s)
    if not s:
        return None
    m = re.match(r"(?:static\s+)?(?:struct|class|union|enum(?:\s+class|\s+struct)?)\s+([A-Za-z_]\w*)", s)
    if m and (ends_with_brace or ":" in s[m.end():]):
        return ("type", m.group(1), "")
    if m:
        return None  # a forward declaration
    m = re.match(r"(?:using|namespace)\s+([A-Za-z_]\w*)\s*=\s*(.*)$", s)
    if m:
        return ("alias", m.group(1), m.group(2).replace(" ", ""))
    if s.startswith("using ") or s.startswith("static_assert") or s.startswith("friend "):
        return None
    eq = top_level(s, "=")
    paren = top_level(s, "(")
    if eq >= 0 and (paren < 0 or eq < paren):
        # `constexpr int kW = 320, kH = 240;`: every declarator after a comma outside brackets
        names = [last_ident(s[:eq])]
        for part in split_top_level(s[eq:])[1:]:
            m = re.match(r"\s*([A-Za-z_]\w*)\s*(=|\{|\[|$)", part)
            if m:
                names.append(m.group(1))
        return ("variable", names, "")
    if paren >= 0:
        name = last_ident(s[:paren])
        if name is None or re.fullmatch(r"[A-Z][A-Z0-9_]*", name):
            return None  # a macro's use (TEST, INSTANTIATE_TEST_SUITE_P ...)
        if not ends_with_brace and not re.search(r"\)\s*(const\s*)?$", s) and "{" not in s:
            return ("variable", name, "")  # a constructor call: Type name(args);
        return ("function", name, "") if ends_with_brace else None  # a prototype defines nothing
    name = last_ident(s)
    return ("variable", name, "") if name else None


def file_local_names(path):
    """{name: (kind, what, line)} of the names a .cpp file defines that only it may see."""
    with open(path, encoding="utf-8", errors="replace") as f:
        code = strip_code(f.read())
    found = {}
    stack = []  # per open brace: "ns", "anon" or "other"
    start = 0  # where the statement being read started

    def at_namespace_scope():
        return all(k in ("ns", "anon") for k in stack)

    def record(statement, brace):
        if not at_namespace_scope():
            return
        text = statement.strip()
        is_static = re.match(r"(template\s*<.*?>\s*)?static\b", " ".join(text.split())) is not None
        if "anon" not in stack and not is_static:
            return
        d = declared(text, brace)
        if d and d[1]:
            first = start + len(statement) - len(statement.lstrip())
            for name in d[1] if isinstance(d[1], list) else [d[1]]:
                if name:
                    found.setdefault(name, (d[0], d[2], code.count("\n", 0, first) + 1))

    i, n = 0, len(code)
    while i < n:
        c = code[i]
        if c == "{":
            statement = code[start:i]
            kind = "other"
            if at_namespace_scope():
                head = " ".join(statement.split())
                if re.fullmatch(r"(inline\s+)?namespace", head):
                    kind = "anon"
                elif re.fullmatch(r"(inline\s+)?namespace\s+[\w:]+", head) or head == 'extern ""':
                    kind = "ns"
                else:
                    record(statement, True)
            stack.append(kind)
            start = i + 1
        elif c == "}":
            kind = stack.pop() if stack else "ns"
            start = i + 1
        elif c == ";":
            if at_namespace_scope():
                record(code[start:i], False)
            start = i + 1
        i += 1
    return found


def target_sources(build_dir):
    """{target: [source files]} from the build folder's compile database."""
    with open(os.path.join(build_dir, "compile_commands.json"), encoding="utf-8") as f:
        entries = json.load(f)
    targets = collections.defaultdict(list)
    for e in entries:
        args = e.get("arguments") or e["command"].split()
        out = e.get("output") or next((args[k + 1] for k, a in enumerate(args[:-1]) if a == "-o"), "")
        m = re.search(r"CMakeFiles/([^/]+)\.dir/", out)
        target = m.group(1) if m else e["file"]
        src = e["file"] if os.path.isabs(e["file"]) else os.path.join(e["directory"], e["file"])
        if "/Unity/unity_" in src:
            with open(src, encoding="utf-8") as u:
                for inc in re.findall(r'^#include "(.+)"', u.read(), re.M):
                    targets[target].append(inc)
        else:
            targets[target].append(src)
    return targets


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print("usage: check_unity_names.py BUILD_DIR", file=sys.stderr)
        return 2
    build_dir = sys.argv[1]
    if not os.path.isfile(os.path.join(build_dir, "compile_commands.json")):
        print(f"check_unity_names: no compile_commands.json in {build_dir}", file=sys.stderr)
        return 2
    root = os.path.commonpath([os.path.abspath(build_dir), os.path.dirname(os.path.abspath(__file__))])
    problems = []
    for target, sources in sorted(target_sources(build_dir).items()):
        seen = collections.defaultdict(list)  # name -> [(file, kind, what, line)]
        for src in sorted(set(sources)):
            if not src.endswith((".cpp", ".cc", ".cxx")) or not os.path.isfile(src):
                continue
            for name, (kind, what, line) in file_local_names(src).items():
                seen[name].append((os.path.relpath(src, root), kind, what, line))
        for name, where in sorted(seen.items()):
            if len(where) < 2:
                continue
            if all(k == "alias" for _, k, _, _ in where) and len({w for _, _, w, _ in where}) == 1:
                continue  # the same alias twice is allowed and means the same
            files = ", ".join(f"{p}:{line}" for p, _, _, line in where)
            problems.append(f"{target}: '{name}' is file-local in {len(where)} files: {files}")
    for p in problems:
        print(p)
    if problems:
        print(f"check_unity_names: {len(problems)} file-local names defined twice in a target; "
              "rename each after what it does, or move a shared one to a header "
              "(docs/style.md, \"Unity builds\")", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
