"""The examples in the stub's docstrings run, and every public name is documented."""

import doctest

import fracosc


def test_docstring_examples_run():
    r = doctest.testmod(fracosc, optionflags=doctest.ELLIPSIS)
    assert r.failed == 0
    assert r.attempted >= 10


def test_every_public_name_has_a_docstring():
    for name in fracosc.__all__:
        if name.isupper() or name.startswith("__"):
            continue
        assert getattr(fracosc, name).__doc__, name
