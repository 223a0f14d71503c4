"""The Python examples of the README and of the book's library chapter, run as written."""

import re

import pytest

from conftest import ROOT

# The pages whose Python blocks are examples to run; `tests/book.rs` checks that no other page
# of the book holds a Python block, so that none goes untested.
PAGES = ["README.md", "docs/library.md"]


def python_examples():
    found = []
    for page in PAGES:
        text = (ROOT / page).read_text()
        for k, block in enumerate(re.findall(r"```python\n(.*?)```", text, flags=re.S)):
            found.append((f"{page} python example {k + 1}", block))
    return found


def test_the_pages_have_their_python_examples():
    names = [name for name, _ in python_examples()]
    assert names == ["README.md python example 1", "docs/library.md python example 1"]


@pytest.mark.parametrize("k", range(2))
def test_python_example_runs(k):
    name, block = python_examples()[k]
    exec(compile(block, name, "exec"), {})
