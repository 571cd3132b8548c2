#!/usr/bin/env python3
"""Checks the project's size rules (docs/architecture.md): no C++ file over MAX_FILE lines and
no function body over MAX_FUNCTION lines.

Usage: check_code_size.py [--max-file N] [--max-function N] [--allow FILE] PATH...
PATH is a file or a folder (searched for *.cpp, *.hpp, *.h, *.cc). Exit status 1 and one line
per violation ("file:line: ...") if any rule is broken, 0 otherwise.

Functions are found by brace matching on the source with comments, string and character
literals removed: a '{' at namespace or class scope opens a function body when the text
before it (since the last ';', '{' or '}' at that scope, nested groups collapsed) ends with
a parameter list ')' plus qualifiers (const, noexcept, override, -> type, ...) or with a
constructor's initializer list. Lambdas and local classes count towards their function. A
function's length is the number of lines from its opening to its closing brace.
"""
import argparse
import os
import re
import sys

MAX_FILE = 500
MAX_FUNCTION = 80
EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")


def strip_code(text):
    """Comments and string / char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + (m.group(1) if m else "") + '"', i)
            j = n if end < 0 else end + len(m.group(1) if m else "") + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else " " * (j - i))
            i = j
        elif c == "#" and (i == 0 or text[i - 1] == "\n" or text[:i].rsplit("\n", 1)[-1].isspace()):
            j = i
            while True:  # the directive, with its continuation lines
                k = text.find("\n", j)
                k = n if k < 0 else k
                if k > 0 and text[k - 1] == "\\" and k < n:
                    j = k + 1
                    continue
                break
            out.append(re.sub(r"[^\n]", " ", text[i:k]))
            i = k
        else:
            out.append(c)
            i += 1
    return "".join(out)


_QUALIFIERS = r"(?:\s*(?:const|noexcept(?:\s*\(\s*\w*\s*\))?|override|final|mutable|volatile|&&?|" \
              r"->\s*[\w:<>,\s\*&]+|requires\b.*))*\s*$"
_FUNCTION_END = re.compile(r"\)" + _QUALIFIERS, re.S)
_INIT_LIST = re.compile(r"\)\s*(?:noexcept\s*)?:[^:].*[\)\}]\s*$", re.S)
_NAMESPACE = re.compile(r"(?:^|\s)(?:inline\s+)?namespace\b[\w:\s]*$|extern\s*\"\s*\"\s*$", re.S)
_CLASS = re.compile(r"(?:^|[\s>])(?:class|struct|union|enum)\b", re.S)


def classify(preamble):
    p = preamble.strip()
    if _NAMESPACE.search(p) or p.startswith("namespace") or p == 'extern ""':
        return "scope"
    outside = p
    while True:  # parenthesized parts (parameters, default arguments) removed
        reduced = re.sub(r"\([^()]*\)", "", outside)
        if reduced == outside:
            break
        outside = reduced
    if "=" in outside and not re.search(r"\boperator\b", p):
        return "other"  # an initializer (also a lambda at namespace scope)
    if re.search(r"\boperator\b", p) or "(" in p:
        if _FUNCTION_END.search(p) or _INIT_LIST.search(p):
            return "function"
    if _CLASS.search(p):
        return "scope"
    return "other"


def functions(code):
    """(start_line, end_line, preamble) of every function body at namespace / class scope."""
    stack = []  # entries: [kind, start_line, preamble]
    buffers = [""]  # statement text per depth
    line = 1
    found = []
    for c in code:
        if c == "\n":
            line += 1
        if c == "{":
            outer = all(entry[0] == "scope" for entry in stack)
            kind = classify(buffers[-1]) if outer else "inner"
            stack.append([kind, line, buffers[-1]])
            buffers.append("")
        elif c == "}":
            if not stack:
                continue
            kind, start, pre = stack.pop()
            buffers.pop()
            if kind == "function":
                found.append((start, line, pre))
            buffers[-1] = "" if kind in ("function", "scope") else buffers[-1] + "{...}"
        elif c == ";" and (not stack or stack[-1][0] == "scope"):
            buffers[-1] = ""
        else:
            buffers[-1] += c
    return found


def name_of(preamble):
    p = re.sub(r"\s+", " ", preamble).strip()
    m = re.search(r"([~\w:<>]+(?:operator\s*\S+)?)\s*\(", p)
    return m.group(1) if m else p[-60:]


def read_allowed(path):
    """Known violations still to be split: "<path suffix> <function> <lines>" per line; such a
    function passes while it does not grow (a tolerated debt, listed in the file)."""
    allowed = []
    if path:
        with open(path, encoding="utf-8") as f:
            for line in f:
                line = line.split("#", 1)[0].split()
                if len(line) == 3:
                    allowed.append((line[0], line[1], int(line[2])))
    return allowed


def is_allowed(allowed, path, name, length):
    return any(path.replace(os.sep, "/").endswith(suffix) and name == fn and length <= limit
               for suffix, fn, limit in allowed)


def check_file(path, max_file, max_function, allowed=()):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    problems = []
    nlines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
    if nlines > max_file:
        problems.append(f"{path}:1: file has {nlines} lines (max {max_file})")
    for start, end, pre in functions(strip_code(text)):
        length = end - start + 1
        if length > max_function and not is_allowed(allowed, path, name_of(pre), length):
            problems.append(f"{path}:{start}: function {name_of(pre)} has {length} lines "
                            f"(max {max_function})")
    return problems


def files_under(paths):
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in sorted(os.walk(p)):
                for name in sorted(names):
                    if name.endswith(EXTENSIONS):
                        yield os.path.join(root, name)
        else:
            yield p


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-file", type=int, default=MAX_FILE)
    ap.add_argument("--max-function", type=int, default=MAX_FUNCTION)
    ap.add_argument("--allow", help="file of known violations (see read_allowed)")
    ap.add_argument("paths", nargs="+")
    a = ap.parse_args()
    allowed = read_allowed(a.allow)
    problems = []
    count = 0
    for path in files_under(a.paths):
        count += 1
        problems += check_file(path, a.max_file, a.max_function, allowed)
    for p in problems:
        print(p)
    if count == 0:
        print("check_code_size: no C++ files found in", " ".join(a.paths))
        return 1
    print(f"check_code_size: {count} files, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
