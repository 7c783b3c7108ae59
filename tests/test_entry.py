"""The entry parser: bounded work on any text, a polite message for every refusal."""

import time

import pytest

from polar2d.entry import MAX_ENTRY_LENGTH, parse_entry


@pytest.mark.parametrize(
    "text, value",
    [
        ("1/4", 0.25),
        ("-0,5", -0.5),
        ("−2", -2.0),
        (" 3 / 4 ", 0.75),
        ("2.5e-3", 0.0025),
        (".5", 0.5),
        ("5.", 5.0),
        ("+3", 3.0),
        ("1/-2", -0.5),
        ("5e-324", 5e-324),
        ("1.7976931348623157e308", 1.7976931348623157e308),
        # huge exponents that cancel: the value is moderate, and found without
        # expanding 10**100000000
        ("1e100000000/1e100000000", 1.0),
        ("3e400/1e400", 3.0),
        ("1e-400", 0.0),
        ("0e100000000/1", 0.0),
    ],
)
def test_parses_numbers_and_fractions(text, value):
    assert parse_entry(text, "m11") == (value, None)


@pytest.mark.parametrize(
    "text, words",
    [
        ("1e400/1", "is too large"),
        ("1e400", "is too large"),
        ("-1e100000000/1", "is too large"),
        ("1/1e-400", "is too large"),
        ("1.7976931348623159e308", "is too large"),
        ("1/0", "divides by zero"),
        ("0/0.0", "divides by zero"),
        ("nan", "is not a finite number"),
        ("inf/1", "is not a finite number"),
        ("1/2/3", "is not a number"),
        ("1e", "is not a number"),
        ("/3", "is not a number"),
        ("--1", "is not a number"),
    ],
)
def test_refusals_say_what_is_wrong(text, words):
    value, message = parse_entry(text, "m12")
    assert value is None
    assert message.startswith("m12") and words in message


@pytest.mark.parametrize("text", ["1e100000000/1", "1e10000000/1", "9" * 60 + "e999999/1"])
def test_huge_exponents_take_no_time(text):
    start = time.perf_counter()
    parse_entry(text)
    assert time.perf_counter() - start < 0.05  # was minutes for 1e100000000/1


@pytest.mark.parametrize("n", [MAX_ENTRY_LENGTH + 1, 1000, 100_000])
def test_long_entries_are_refused_without_echo(n):
    text = "1" * n
    start = time.perf_counter()
    value, message = parse_entry(text, "m21")
    assert time.perf_counter() - start < 0.05
    assert value is None
    assert message == f"m21 is too long ({n} characters): type at most {MAX_ENTRY_LENGTH}."


def test_the_longest_entry_is_still_read():
    assert parse_entry("0." + "5" * (MAX_ENTRY_LENGTH - 2))[1] is None


def test_messages_quote_at_most_a_short_excerpt():
    text = "x" * MAX_ENTRY_LENGTH
    _, message = parse_entry(text, "m22")
    assert "is not a number" in message
    assert len(message) < 60 and text not in message
