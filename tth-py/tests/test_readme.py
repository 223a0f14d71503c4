"""The README's Python examples ("Use it as a library"), run as written."""

import re

import pytest

from conftest import ROOT


def python_examples():
    text = (ROOT / "README.md").read_text()
    section = text.split("### Python", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, flags=re.S)


def test_the_readme_has_its_python_examples():
    assert len(python_examples()) == 2


@pytest.mark.parametrize("k", range(2))
def test_readme_python_example_runs(k):
    exec(compile(python_examples()[k], f"README.md python example {k + 1}", "exec"), {})
