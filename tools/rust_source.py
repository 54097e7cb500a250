"""Rust source as the CI scripts read it (tools/long_fns.py, tools/module_cycles.py)."""
import re


def strip(text):
    """The text without comments, string and char literals: each removed span becomes its
    newlines (a string becomes `""` followed by them), so line numbers stay true."""
    out, i, n = [], 0, len(text)

    def drop(a, b):
        out.append("\n" * text.count("\n", a, b))

    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            a, depth, i = i, 1, i + 2
            while i < n and depth:
                if text.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                elif text.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                else:
                    i += 1
            drop(a, i)
        elif c in "rb" and re.match(r'(br|r)#*"', text[i:]) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'(br|r)(#*)"', text[i:])
            end = text.find('"' + m.group(2), i + len(m.group(0)))
            a, i = i, n if end < 0 else end + 1 + len(m.group(2))
            out.append('""')
            drop(a, i)
        elif c == '"':
            a, i = i, i + 1
            while i < n and text[i] != '"':
                i += 2 if text[i] == "\\" else 1
            i += 1
            out.append('""')
            drop(a, i)
        elif c == "'" and re.match(r"'(\\[^']+|[^\\'])'", text[i:]):
            i += len(re.match(r"'(\\[^']+|[^\\'])'", text[i:]).group(0))
            out.append("' '")
        else:
            out.append(c)
            i += 1
    return "".join(out)
