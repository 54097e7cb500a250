#!/usr/bin/env python3
"""Fails unless docs/ARCHITECTURE.md names every source file of the workspace in its crate's
section (`### \\`CRATE\\``): `PATH` relative to the crate's `src/` (`body/geometry.rs`), and
`src/main.rs` for the root package. `lib.rs` and a crate's `main.rs` are the section itself.

Usage: tools/architecture_check.py; exits 1 and lists what is missing."""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def sections(text):
    out, name = {}, None
    for line in text.splitlines():
        m = re.match(r"^### `([a-z_]+)`", line)
        if m:
            name = m.group(1)
            out[name] = ""
        elif line.startswith("## "):
            name = None
        elif name:
            out[name] += line + "\n"
    return out


def main():
    doc = sections((ROOT / "docs/ARCHITECTURE.md").read_text())
    missing = []
    for manifest in sorted(ROOT.glob("*/Cargo.toml")) + [ROOT / "Cargo.toml"]:
        crate = manifest.parent
        m = re.search(r'^name = "([^"]+)"', manifest.read_text(), re.M)
        if not m or not (crate / "src").is_dir():
            continue
        name = m.group(1)
        text = doc.get(name)
        if text is None:
            missing.append(f"the crate `{name}` has no section `### `{name}``")
            continue
        for f in sorted((crate / "src").rglob("*.rs")):
            rel = f.relative_to(crate / "src").as_posix()
            if crate == ROOT:
                rel = "src/" + rel
            elif rel in ("lib.rs", "main.rs"):
                continue
            if rel not in text:
                missing.append(f"{name}: `{rel}` is not in its section")
    for line in missing:
        print(f"docs/ARCHITECTURE.md: {line}")
    if not missing:
        print("docs/ARCHITECTURE.md names every source file of the workspace")
    sys.exit(1 if missing else 0)


main()
