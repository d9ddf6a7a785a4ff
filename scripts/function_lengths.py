#!/usr/bin/env python3
"""Lists the functions of soarsim's C++ sources whose bodies are longer than a limit.

    scripts/function_lengths.py [--limit N] [--all] [PATH ...]

Without PATH it reads common/, thermals/, planner/, flightlog/, sim/, python/, bench/ and tests/.
A function's length is the number of lines from its opening brace to its
closing brace, both included; lambdas count toward the function they are
written in. Prints one line per function over the limit (FILE:LINE: NAME: N
lines) and exits 1 if there is any, so a test can keep the rule; --all prints
every function with its length.

It reads the code, not a compiler's parse: comments, strings and character
literals are blanked first, then braces are matched; a brace opens a function
when it follows a parameter list at namespace or class scope.
"""
import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_DIRS = ["common", "thermals", "planner", "flightlog", "sim", "python", "bench", "tests"]
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|return)\b")


def blank(text: str) -> str:
    """The text with comments, strings and char literals replaced by spaces (newlines kept)."""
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
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text: str):
    """(name, first line, line count) of every function body at namespace or class scope."""
    code = blank(text)
    # Preprocessor lines are not code for this purpose.
    code = re.sub(r"(?m)^[ \t]*#.*(\\\n.*)*$", lambda m: re.sub(r"[^\n]", " ", m.group(0)), code)
    stack = []  # kinds: ns, class, fn, block
    header_start = 0
    found = []
    fn_start = None
    for i, c in enumerate(code):
        if c in ";":
            header_start = i + 1
        elif c == "{":
            header = code[header_start:i]
            inside_fn = any(k[0] == "fn" for k in stack)
            kind = "block"
            if not inside_fn:
                h = " ".join(header.split())
                if re.search(r"\bnamespace\b", h) or re.match(r'^extern\s*$', h):
                    kind = "ns"
                elif re.search(r"\b(class|struct|union|enum)\b[^()]*$", h) and "(" not in h.split("=")[0][-1:]:
                    kind = "class"
                elif re.search(r"\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>,\s*&]+|\s)*$", h) \
                        and not CONTROL.search(h.split("(")[0] if "(" in h else h) and "=" not in h.split("(")[0]:
                    kind = "fn"
                elif re.search(r"\)\s*:\s*", h) and "(" in h and not re.search(r"[\w>]\s*$", h):
                    kind = "fn"
                elif re.search(r"\)\s*:", h) and re.search(r"\)\s*$", h):
                    kind = "fn"
            if kind == "fn":
                name_m = re.search(r"([~\w:<>]+(?:operator\s*[^\s(]+)?)\s*\(", " ".join(header.split()))
                fn_start = (name_m.group(1) if name_m else "?", code.count("\n", 0, i) + 1)
            stack.append((kind, fn_start if kind == "fn" else None))
            header_start = i + 1
        elif c == "}":
            if stack:
                kind, start = stack.pop()
                if kind == "fn" and start is not None:
                    last = code.count("\n", 0, i) + 1
                    found.append((start[0], start[1], last - start[1] + 1))
            header_start = i + 1
    return found


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=int, default=60)
    ap.add_argument("--all", action="store_true")
    ap.add_argument("paths", nargs="*")
    args = ap.parse_args()
    paths = [pathlib.Path(p) for p in args.paths] or [ROOT / d for d in DEFAULT_DIRS]
    files = []
    for p in paths:
        if p.is_dir():
            files += sorted(f for f in p.rglob("*") if f.suffix in (".cpp", ".hpp", ".h", ".cc"))
        else:
            files.append(p)
    over = 0
    for f in files:
        for name, line, count in functions(f.read_text(encoding="utf-8", errors="replace")):
            try:
                shown = f.resolve().relative_to(ROOT)
            except ValueError:
                shown = f
            if args.all or count > args.limit:
                print(f"{shown}:{line}: {name}: {count} lines")
            over += count > args.limit
    if over:
        print(f"function_lengths: {over} function(s) over {args.limit} lines", file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
