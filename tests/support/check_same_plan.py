"""Fails unless a plan.json equals a committed one in every value but the wall times.

The planner is deterministic for a seed, whatever the thread count and the compiler (g++ in the
release preset, clang++ in the sanitize preset), so a plan that changes is a change in behaviour,
never noise. Numbers are compared exactly as written (17 significant digits).

usage: python3 check_same_plan.py EXPECTED ACTUAL
After an intended change of the plans, regenerate EXPECTED with the release preset:
  build/release/examples/toorad_plan --profile examples/data/profiles/P.json --out /tmp/p
  cp /tmp/p/plan.json tests/data/golden/plan-P-fast.json
"""
import json
import sys

IGNORED = {"seconds"}  # wall times: every other key must match


def differences(expected, actual, path=""):
    if isinstance(expected, dict) and isinstance(actual, dict):
        for key in sorted(set(expected) | set(actual)):
            if key in IGNORED:
                continue
            if key not in actual or key not in expected:
                yield f"{path}/{key}: only in {'the expected' if key in expected else 'the actual'} plan"
                continue
            yield from differences(expected[key], actual[key], f"{path}/{key}")
    elif isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            yield f"{path}: {len(expected)} entries expected, {len(actual)} found"
            return
        for i, (e, a) in enumerate(zip(expected, actual)):
            yield from differences(e, a, f"{path}[{i}]")
    elif type(expected) is not type(actual) or expected != actual:
        yield f"{path}: expected {expected!r}, found {actual!r}"


def main():
    expected_path, actual_path = sys.argv[1], sys.argv[2]
    with open(expected_path, encoding="utf-8") as f:
        expected = json.load(f)
    with open(actual_path, encoding="utf-8") as f:
        actual = json.load(f)
    found = list(differences(expected, actual))
    for d in found[:20]:
        print(f"{actual_path}: {d}")
    if found:
        print(f"{len(found)} value(s) differ from {expected_path}")
        sys.exit(1)
    print(f"{actual_path}: the same plan as {expected_path}")


main()
