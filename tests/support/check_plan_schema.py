"""Validates a plan.json against examples/data/schema/plan.schema.json (JSON Schema 2020-12).

usage: python3 check_plan_schema.py SCHEMA PLAN
"""
import json
import sys

import jsonschema

schema_path, plan_path = sys.argv[1], sys.argv[2]
with open(schema_path, encoding="utf-8") as f:
    schema = json.load(f)
with open(plan_path, encoding="utf-8") as f:
    plan = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(plan), key=lambda e: list(e.path))
for e in errors:
    print(f"{plan_path}: {'/'.join(str(p) for p in e.path)}: {e.message}")
if errors:
    sys.exit(1)
print(f"{plan_path}: valid against {schema_path}")
