"""docs/python.md's tutorial runs as written, and the example figure script runs."""

import os
import re
import runpy
import sys

import pytest


def python_blocks(path):
    """The ```python code blocks of a Markdown file, in order."""
    with open(path, encoding="utf-8") as f:
        return re.findall(r"```python\n(.*?)```", f.read(), re.S)


def test_the_tutorial_runs_as_written(tmp_path, monkeypatch, source_dir):
    pytest.importorskip("nibabel")
    blocks = python_blocks(os.path.join(source_dir, "docs", "python.md"))
    assert len(blocks) >= 5
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "tutorial"}
    exec(compile("\n".join(blocks), "docs/python.md", "exec"), namespace)
    assert (tmp_path / "focus-pull.png").stat().st_size > 0
    assert (tmp_path / "last-frame.png").stat().st_size > 0
    assert len(namespace["frames"]) == 5
    assert namespace["frames"][0].shape == (256, 256, 4)
    assert namespace["np"].shares_memory(namespace["volume"].array, namespace["data"])


def test_the_example_figure_script_runs(tmp_path, monkeypatch, source_dir):
    output = tmp_path / "figure.png"
    script = os.path.join(source_dir, "examples", "dof_comparison.py")
    monkeypatch.setattr(sys, "argv", [script, "-o", str(output), "--size", "48", "--lens-samples", "4"])
    runpy.run_path(script, run_name="__main__")
    assert output.stat().st_size > 0
