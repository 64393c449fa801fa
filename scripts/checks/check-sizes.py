#!/usr/bin/env python3
"""Fails when a tracked file under src/, apps/ or python/ has more than 500 lines, or a function
in one has more than 120 (issue 28, "Sizes"). Prints each offender as PATH:LINE.

C++ functions are found by a brace-matching heuristic over the text with comments, strings and
preprocessor lines blanked: a '{' at namespace or class scope whose header (the text since the
previous ';', '{' or '}') has a parameter list and is not a namespace, class, enum or an
initialiser opens a function body; its length runs from the header's first line to the closing
'}'. A constructor's brace-initialised members (`x_{a}`) are skipped. Python functions are `def`
lines; a body runs while the lines are blank or indented deeper than the `def`.

    python3 scripts/checks/check-sizes.py [--list] [--max-file N] [--max-function N] [PATH...]

--list prints every file and function with its length (longest first) and never fails.
"""

import argparse
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DIRS = ("src", "apps", "python")
CPP_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".cxx", ".inl"}
SCOPE_WORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b")


def blank_cpp(text):
    """The text with comments, string and character literals and preprocessor lines replaced by
    spaces (newlines kept, so offsets map to the same lines)."""
    out = list(text)
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":  # preprocessor line, with its continuations
            j = i
            while j < n and not (text[j] == "\n" and text[j - 1] != "\\"):
                j += 1
            for k in range(i, j):
                if out[k] != "\n":
                    out[k] = " "
            i = j
            continue
        if c == "\n":
            line_start = True
            i += 1
            continue
        if c in " \t":
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator: 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
        else:
            i += 1
            continue
        for k in range(i, j):
            if out[k] != "\n":
                out[k] = " "
        i = j
    return "".join(out)


def function_name(header):
    """The name before the parameter list of a function header (`A::b`, `operator()`...)."""
    m = re.search(r"((?:[A-Za-z_~]\w*::)*(?:operator\s*\S+?|~?[A-Za-z_]\w*))\s*\(", header)
    return m.group(1) if m else header.strip()[:40]


def header_offset(header):
    """Where a function header starts: past leading blanks and access labels (`public:`)."""
    m = re.match(r"(\s*(?:(?:public|private|protected)\s*:(?!:))?)*\s*", header)
    return m.end()


def strip_templates(header):
    """The header without its template parameter lists (`template <class T>`)."""
    while True:
        m = re.search(r"\btemplate\s*<", header)
        if not m:
            return header
        depth, j = 0, m.end() - 1
        for j in range(m.end() - 1, len(header)):
            depth += {"<": 1, ">": -1}.get(header[j], 0)
            if depth == 0:
                break
        header = header[: m.start()] + header[j + 1:]


def is_function_header(header):
    h = header.strip()
    if "(" not in h or ")" not in h:
        return False
    h = strip_templates(h)
    if "(" not in h:
        return False
    before_paren = h[: h.index("(")]
    if SCOPE_WORDS.search(before_paren):
        return False
    # an initialiser (`T x = f(...) {`, `auto f = [](int) {`), but not `operator=`
    before_paren = re.sub(r"operator\s*[^\s(]+", "", before_paren)
    if re.search(r"(?<![=!<>+\-*/%&|^])=(?!=)", before_paren):
        return False
    return not h.startswith("extern ")


def cpp_functions(text):
    """(name, first line, line count) of each function body at namespace or class scope."""
    code = blank_cpp(text)
    line_of = []
    line = 1
    for ch in code:
        line_of.append(line)
        if ch == "\n":
            line += 1
    found = []
    # stack of scope kinds: 'scope' (namespace, class, extern, other braces outside functions)
    stack = []
    header_start = 0
    i, n = 0, len(code)
    while i < n:
        c = code[i]
        if c == ";":
            header_start = i + 1
        elif c == "}":
            if stack:
                stack.pop()
            header_start = i + 1
        elif c == "{":
            header = code[header_start:i]
            if is_function_header(header):
                j = skip_member_inits(code, header_start, i)
                if j is not None:
                    i = j
                    continue
                end = match_brace(code, i)
                first = header_start + header_offset(header)
                found.append((function_name(header), line_of[first],
                              line_of[min(end, n - 1)] - line_of[first] + 1))
                i = end + 1
                header_start = i
                continue
            stack.append("scope")
            header_start = i + 1
        i += 1
    return found


def skip_member_inits(code, start, brace):
    """Within a constructor's initialiser list, a '{' right after a name (`x_{a}`) initialises a
    member: returns the offset after its matching '}', or None when `brace` opens the body."""
    header = code[start:brace]
    if (code[brace - 1].isalnum() or code[brace - 1] in "_>") and \
            re.search(r"\)\s*(noexcept\s*)?:(?!:)", header):
        return match_brace(code, brace) + 1
    return None


def match_brace(code, i):
    depth = 0
    for j in range(i, len(code)):
        if code[j] == "{":
            depth += 1
        elif code[j] == "}":
            depth -= 1
            if depth == 0:
                return j
    return len(code) - 1


def python_functions(text):
    lines = text.splitlines()
    found = []
    for k, line in enumerate(lines):
        m = re.match(r"(\s*)(?:async\s+)?def\s+(\w+)", line)
        if not m:
            continue
        indent = len(m.group(1).expandtabs())
        last = k
        for j in range(k + 1, len(lines)):
            s = lines[j]
            if not s.strip():
                continue
            if len(s) - len(s.lstrip()) <= indent and not s.lstrip().startswith((")", "]", "}")):
                break
            last = j
        found.append((m.group(2), k + 1, last - k + 1))
    return found


def tracked_files(paths):
    if paths:
        return [Path(p) for p in paths]
    out = subprocess.run(["git", "ls-files", *DIRS], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout.split()
    return [Path(p) for p in out]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--max-file", type=int, default=500)
    ap.add_argument("--max-function", type=int, default=120)
    ap.add_argument("--list", action="store_true")
    ap.add_argument("paths", nargs="*")
    args = ap.parse_args()

    files, functions = [], []
    for rel in tracked_files(args.paths):
        path = rel if rel.is_absolute() else ROOT / rel
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        files.append((text.count("\n") + (0 if text.endswith("\n") or not text else 1), rel))
        if path.suffix in CPP_SUFFIXES:
            funcs = cpp_functions(text)
        elif path.suffix == ".py":
            funcs = python_functions(text)
        else:
            funcs = []
        functions += [(count, rel, line, name) for name, line, count in funcs]

    if args.list:
        for count, rel in sorted(files, reverse=True):
            print(f"{count:6d}  {rel}")
        for count, rel, line, name in sorted(functions, reverse=True):
            print(f"{count:6d}  {rel}:{line}  {name}")
        return 0

    status = 0
    for count, rel in sorted(files, reverse=True):
        if count > args.max_file:
            print(f"check-sizes: {rel} has {count} lines (limit {args.max_file})", file=sys.stderr)
            status = 1
    for count, rel, line, name in sorted(functions, reverse=True):
        if count > args.max_function:
            print(f"check-sizes: {rel}:{line} {name} has {count} lines "
                  f"(limit {args.max_function})", file=sys.stderr)
            status = 1
    if status == 0:
        print(f"check-sizes: no file over {args.max_file} lines, no function over {args.max_function} "
              f"({len(files)} files, {len(functions)} functions)")
    return status


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # --list | head
        sys.exit(0)
