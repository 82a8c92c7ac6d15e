#!/usr/bin/env python3
"""Lists the C++ functions and files that are over the size limits (issue 18, item 7).

usage: scripts/size_report.py [--max-function 60] [--max-file 400] [--check] [PATH ...]

PATHs (default: the repository) are searched for .cpp/.hpp/.h/.cc files; folders named
build*, .git and third_party are skipped.

The rules:
  * a file's size is its physical line count (what `wc -l` says);
  * a function's size is its logic lines: the lines from its opening brace to its closing brace
    that hold code outside a braced data initialiser. Blank lines, lines that are only a
    comment, preprocessor lines and the inside of a braced initialiser (`= {...}`, `T{...}`,
    `f({...})`, a list of strings in a table) do not count; the line that opens a table and the
    one that closes it do. Lambdas and local classes count toward the function they are in.
    A function is a brace block at namespace or class scope whose header ends in a parameter
    list (plus qualifiers, a trailing return type or a constructor's initialiser list).

There is no lexer-grade C++ parsing here: comments, string/char literals and raw strings are
blanked first, then braces are matched. That is enough for this repository's clang-formatted
code; the counts agree with reading the functions by eye.

Exit status: 0, or with --check 1 when anything is over a limit.
"""

import argparse
import os
import re
import sys

SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")
SKIPPED_DIRS = re.compile(r"^(build.*|\.git|third_party|\.cache)$")


def blank_literals_and_comments(text):
    """The text with comments, string and char literals replaced by spaces (newlines kept), and
    a parallel list per line: True when the line held only a comment (or nothing)."""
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
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2 : j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c)
            i = j
        else:
            out.append(c)
            i += 1
    code = "".join(out)
    # Preprocessor lines (with their continuations) are not code for this purpose.
    lines = code.split("\n")
    in_directive = False
    for k, line in enumerate(lines):
        if in_directive or line.lstrip().startswith("#"):
            in_directive = line.rstrip().endswith("\\")
            lines[k] = " " * len(line)
    return "\n".join(lines)


QUALIFIERS = re.compile(
    r"^\s*((const|noexcept|override|final|mutable|volatile|&&|&)\b\s*|noexcept\s*\([^)]*\)\s*|->\s*[\w:<>,\s*&]+)*\s*$"
)


def matching_open(header, close_index):
    depth = 0
    for k in range(close_index, -1, -1):
        if header[k] == ")":
            depth += 1
        elif header[k] == "(":
            depth -= 1
            if depth == 0:
                return k
    return -1


def function_name(header):
    """The name of the function whose definition header this is, or None if it is not one."""
    h = header.strip()
    if not h or re.match(r"^(namespace|extern)\b", h):
        return None
    if re.search(r"\b(class|struct|union|enum)\b", h) and "(" not in h.split("{")[0]:
        return None
    # A constructor's initialiser list: cut at the ':' that follows the parameter list.
    m = re.search(r"\)\s*(noexcept\s*)?:(?!:)", h)
    if m:
        if not h.rstrip().endswith((")", "}")):
            return None  # a member's braced initialiser `b_{y}` inside the list, not the body
        h = h[: m.start() + 1]
    h = h.rstrip()
    if not h.endswith(")"):
        # qualifiers or a trailing return type after the parameter list
        close = h.rfind(")")
        if close < 0 or not QUALIFIERS.match(h[close + 1 :]):
            return None
        h = h[: close + 1]
    open_index = matching_open(h, len(h) - 1)
    if open_index <= 0:
        return None
    before = h[:open_index].rstrip()
    if re.search(r"=\s*$|\b(if|for|while|switch|return|catch)\s*$", before):
        return None
    if re.search(r"(^|[^=!<>])=([^=]|$)", before.replace("operator=", "operator")):
        return None  # an initialiser at namespace scope
    m = re.search(r"((?:[\w~]+::)*(?:operator\s*(?:\(\)|[^\w\s(]+|\w+)|~?\w+))\s*(<[^()]*>)?$", before)
    return m.group(1) if m else None


def is_block_brace(code, index):
    """Inside a function body: whether the '{' at index opens a statement block (else a braced
    initialiser)."""
    k = index - 1
    while k >= 0 and code[k].isspace():
        k -= 1
    if k < 0:
        return True
    prev = code[k]
    if prev in ");{}:":
        return True
    word = re.search(r"(\w+)$", code[: k + 1])
    if word and word.group(1) in ("else", "do", "try", "mutable", "noexcept", "const", "override"):
        return True
    # a lambda's trailing return type: [](...) -> T {
    stmt_start = max(code.rfind(";", 0, index), code.rfind("{", 0, index), code.rfind("}", 0, index))
    if re.search(r"\)\s*(mutable\s*)?->\s*[\w:<>,\s*&]+$", code[stmt_start + 1 : index]):
        return True
    # class/struct/enum bodies inside functions count as logic
    if re.search(r"\b(class|struct|union)\s+\w+(\s*:[^;{]*)?\s*$", code[stmt_start + 1 : index]):
        return True
    return False



def end_of_block(code, i):
    """The index just past the brace that closes the one at code[i]."""
    depth, j = 1, i + 1
    while j < len(code) and depth:
        depth += {"{": 1, "}": -1}.get(code[j], 0)
        j += 1
    return j

def scan(path):
    """(functions, line count): each function as (name, first line, logic lines, span), the span
    being the physical lines from its opening brace to its closing one."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    code = blank_literals_and_comments(text)
    line_of = []
    for k, line in enumerate(code.split("\n")):
        line_of.extend([k] * (len(line) + 1))
    n_lines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)

    functions = []
    # Scope stack at namespace/class level: entries are 'scope' (namespace, class: look for
    # functions inside) or 'data' (skip to its close).
    stack = []
    header_start = 0
    i, n = 0, len(code)
    while i < n:
        c = code[i]
        if c in ";}":
            if c == "}" and stack:
                stack.pop()
            header_start = i + 1
            i += 1
            continue
        if c != "{":
            i += 1
            continue
        header = code[header_start:i]
        name = function_name(header)
        if name is None:
            # a constructor's member initialiser `b_{y}` inside a header that is a function
            if re.search(r"\)\s*(noexcept\s*)?:(?!:)", header) and re.search(r"\w\s*$", header):
                i = end_of_block(code, i)
                continue
            is_scope = re.match(r"^\s*(namespace|extern)\b", header) or (
                re.search(r"\b(class|struct|union)\b", header) and "=" not in header
            )
            if is_scope:
                stack.append("scope")
                header_start = i + 1
                i += 1
                continue
            # data at namespace/class scope (an initialiser, an enum): skip it whole
            i = end_of_block(code, i)
            continue
        # A function body: walk it, marking the lines that hold code at block level.
        first_line = line_of[i]
        logic_lines = {first_line}
        kinds = ["block"]
        j = i + 1
        while j < n and kinds:
            ch = code[j]
            if ch == "{":
                if kinds[-1] == "block" and is_block_brace(code, j):
                    kinds.append("block")
                else:
                    kinds.append("data")
                if kinds[-2] == "block":
                    logic_lines.add(line_of[j])
            elif ch == "}":
                kinds.pop()
                if not kinds or kinds[-1] == "block":
                    logic_lines.add(line_of[j])
            elif not ch.isspace() and kinds[-1] == "block":
                logic_lines.add(line_of[j])
            j += 1
        functions.append((name.strip(), first_line + 1, len(logic_lines), line_of[j - 1] - first_line + 1))
        header_start = j
        i = j
    return functions, n_lines


def source_files(paths):
    for root_path in paths:
        if os.path.isfile(root_path):
            yield root_path
            continue
        for root, dirs, files in os.walk(root_path):
            dirs[:] = sorted(d for d in dirs if not SKIPPED_DIRS.match(d))
            for name in sorted(files):
                if name.endswith(SOURCE_EXTENSIONS):
                    yield os.path.join(root, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paths", nargs="*")
    parser.add_argument("--max-function", type=int, default=60)
    parser.add_argument("--max-file", type=int, default=400)
    parser.add_argument("--check", action="store_true", help="exit 1 when anything is over")
    args = parser.parse_args()
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    paths = args.paths or [repo]

    long_functions, long_files = [], []
    for path in source_files(paths):
        functions, n_lines = scan(path)
        shown = os.path.relpath(path, repo) if not args.paths else path
        if n_lines > args.max_file:
            long_files.append((n_lines, shown))
        for name, line, size, span in functions:
            if size > args.max_function:
                long_functions.append((size, span, shown, line, name))

    print(f"functions over {args.max_function} logic lines: {len(long_functions)} (logic lines, span)")
    for size, span, shown, line, name in sorted(long_functions, key=lambda f: (-f[0], f[2])):
        print(f"  {size:4d} {span:4d}  {shown}:{line}  {name}")
    print(f"files over {args.max_file} lines: {len(long_files)}")
    for n_lines, shown in sorted(long_files, key=lambda f: (-f[0], f[1])):
        print(f"  {n_lines:4d}  {shown}")
    return 1 if args.check and (long_functions or long_files) else 0


if __name__ == "__main__":
    sys.exit(main())
