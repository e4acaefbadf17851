"""The study tests share the tiny study (tests/tiny_study.py; its fixture is registered in tests/conftest.py so that
the reliability tests use the same run)."""

from ..tiny_study import (BAD, GOOD, STUDY, TINY_SET, contraction, good_member_copy, read_json,  # noqa: F401
                          sweep_args, tree_state)
