#!/usr/bin/env python3
"""Runs every command of the README's "Use", "Animation" and "Python" sections, as a user of a
fresh clone would, and fails when one fails (CTest: readme.commands).

    python3 scripts/checks/check_readme.py [--build build/release] [--python /usr/bin/python3] [--size 96]
                                    [--readme README.md] [--keep]

Each shell line of a ```sh block runs in one scratch folder that links the repository's
scenes/, data/, scripts/, examples/ and build/, with the built `focal` first on PATH, in README
order (a later command may read what an earlier one wrote). Renders run at a small size: the
line gets `--size N` unless it names pixels (`--focus-pixel`) or already sets a size; scripts
listed in SMALL get their own small options. Each ```python block runs as a script with the
interpreter the Python module was built for. Setup lines (the install and build commands that
scripts/test.sh has already run) are listed and skipped. Standard library only.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SECTIONS = ("Use", "Animation", "Python")
LINKED = ("scenes", "data", "scripts", "examples", "build", "python")
# small options for the README's scripts (their defaults take minutes)
SMALL = {
    "scripts/figures/dof_error_decomposition.sh": "--size 32 --large 0 --lens-samples 8 --scenes demo --rates 0.05",
}
SIZED = ("render", "bench", "animate")
SETUP = re.compile(r"^(bash scripts/setup/install-deps\.sh|cmake )")


def readme_blocks(text):
    """(section, language, code) of every fenced block under the SECTIONS headings."""
    section, blocks = None, []
    lines = iter(text.splitlines())
    for line in lines:
        heading = re.match(r"^## (.+)$", line)
        if heading:
            section = heading.group(1).strip()
            continue
        fence = re.match(r"^```(\w*)\s*$", line)
        if fence:
            body = []
            for inner in lines:
                if inner.startswith("```"):
                    break
                body.append(inner)
            if section in SECTIONS:
                blocks.append((section, fence.group(1), "\n".join(body)))
    return blocks


def strip_comment(line):
    """The line without a trailing `# comment` (a # outside quotes, after a blank)."""
    quote = None
    for i, c in enumerate(line):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip()
    return line.rstrip()


def shell_commands(code):
    """The commands of an sh block, one a line."""
    return [c for c in (strip_comment(line.strip()) for line in code.splitlines()) if c]


def small(command, size):
    """The command with the options that make it quick."""
    words = shlex.split(command)
    program = next((i for i, w in enumerate(words) if "=" not in w), None)
    if program is None:
        return command
    if words[program] in SMALL:
        return command + " " + SMALL[words[program]]
    if words[program] == "focal" and len(words) > program + 1 and words[program + 1] in SIZED:
        if not any(w in ("--focus-pixel", "--size", "--width", "--height") for w in words):
            return command + f" --size {size}"
    return command


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build" / "release"))
    parser.add_argument("--python", default=sys.executable, help="interpreter of the Python module")
    parser.add_argument("--size", type=int, default=96)
    parser.add_argument("--keep", action="store_true", help="keep the scratch folder")
    parser.add_argument("--readme", default=str(ROOT / "README.md"), help="the file to check (default: README.md)")
    args = parser.parse_args()

    build = Path(args.build).resolve()
    focal = build / "apps" / "focal" / "focal"
    if not focal.exists():
        sys.exit(f"check_readme: {focal} does not exist: build first (cmake --build --preset release)")
    blocks = readme_blocks(Path(args.readme).read_text())
    if not blocks:
        sys.exit(f"check_readme: {args.readme} has no code blocks under " + ", ".join(SECTIONS))

    scratch = Path(tempfile.mkdtemp(prefix="focal_readme_"))
    for name in LINKED:
        if (ROOT / name).exists():
            (scratch / name).symlink_to(ROOT / name)
    env = dict(os.environ)
    env["PATH"] = f"{focal.parent}{os.pathsep}{env.get('PATH', '')}"
    env["FOCAL"] = str(focal)
    env["PYTHONPATH"] = str(build / "python") + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")

    passed, failed, skipped = [], [], []
    for section, language, code in blocks:
        if language == "python":
            runs = [(f"python block in {section}", [args.python, "-c", code])]
        elif language in ("sh", "bash", ""):
            runs = []
            for command in shell_commands(code):
                if SETUP.match(command):
                    skipped.append(command)
                    continue
                runs.append((command, ["bash", "-c", "set -eo pipefail; " + small(command, args.size)]))
        else:
            continue
        for label, argv in runs:
            start = time.monotonic()
            run = subprocess.run(argv, cwd=scratch, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 text=True, check=False)
            seconds = time.monotonic() - start
            status = "ok" if run.returncode == 0 else f"FAILED (exit {run.returncode})"
            print(f"[{section}] {status:>16} {seconds:6.1f} s  {label}", flush=True)
            if run.returncode == 0:
                passed.append(label)
            else:
                failed.append(label)
                print("    " + "\n    ".join(run.stdout.strip().splitlines()[-15:]))
    for command in skipped:
        print(f"[setup] skipped (scripts/test.sh ran it): {command}")
    if args.keep:
        print(f"check_readme: outputs kept in {scratch}")
    else:
        subprocess.run(["rm", "-rf", str(scratch)], check=False)
    print(f"check_readme: {len(passed)} passed, {len(failed)} failed, {len(skipped)} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
